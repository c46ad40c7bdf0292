"""Simulation, observer design and estimation through the Python module (docs/python.md)."""
import numpy as np

import moto


def test_simulate_holds_the_equilibrium(vehicle, eq80):
    tr = moto.simulate(vehicle, eq80.X, eq80.u, duration=1.0, sample_dt=0.01)
    assert tr.status == "completed"
    assert tr.Z.shape == (101, 16) and tr.u.shape == (101, 4) and tr.t.shape == (101,)
    # Started at an equilibrium whose scaled residual is < 1e-10 and integrated at rel 1e-8:
    # the states drift by far less than 1e-6 of their size in 1 s (v_x 22 m/s, forces ~1e2 N).
    drift = np.abs(tr.Z[-1, :14] - eq80.X) / np.maximum(np.abs(eq80.X), 1.0)
    assert np.max(drift) < 1e-6
    # x advances at v_x for 1 s, y stays 0 (straight running).
    assert abs(tr.Z[-1, 14] - eq80.X[moto.state_index("v_x")] * 1.0) < 1e-6
    assert abs(tr.Z[-1, 15]) < 1e-9


def test_simulate_inputs_forms_agree(vehicle, eq80):
    u = np.tile(eq80.u, (50, 1))
    u[10:20, 0] = 2.0  # 2 N m steering-torque pulse over 0.1 s
    by_array = moto.simulate(vehicle, eq80.X, u, duration=0.5, sample_dt=0.01)
    by_callable = moto.simulate(vehicle, eq80.X, lambda t, Z: u[min(int(round(t / 0.01)), 49)], duration=0.5,
                                sample_dt=0.01)
    # Same inputs at the same sample times through the same integrator: identical trajectories.
    np.testing.assert_array_equal(by_array.Z, by_callable.Z)
    np.testing.assert_array_equal(by_array.u, by_callable.u)
    assert np.max(np.abs(by_array.Z[:, moto.state_index("phi")])) > 1e-4  # the pulse does something


def test_design_paper_sensors_80kph(vehicle):
    d = moto.design_observer(vehicle, moto.paper_sensor_set(), 80.0 / 3.6)
    assert d.G.shape == (14, 4) and d.C.shape == (4, 14)
    assert d.riccati_residual <= 1e-9  # the design's own limit (docs/observer.md sec. 2)
    psi = moto.state_index("psi")
    assert d.undetectable_states == [psi] and np.array_equal(d.G[psi], np.zeros(4))
    # G = P C^T R^-1 (docs/observer.md sec. 2): products of entries up to ~1e6 carry ~1e-10 relative
    # round-off; 1e-8 of the largest |G| entry is a safe bound.
    G = d.P @ d.C.T @ np.linalg.inv(d.R)
    assert np.max(np.abs(G - d.G)) <= 1e-8 * np.max(np.abs(d.G))
    # Slowest observer pole with identity process weights at 80 km/h: -0.597 1/s
    # (docs/observer.md sec. 4, printed to 3 digits: half a unit of the last digit).
    assert abs(d.slowest_pole - (-0.597)) <= 0.0005
    assert d.discrete is not None and abs(d.discrete.dt - 1.0 / 200.0) < 1e-15


def test_estimate_converges_on_simulated_measurements(vehicle, eq80):
    s = moto.paper_sensor_set()
    d = moto.design_observer(vehicle, s, 80.0 / 3.6)
    dt = d.discrete.dt
    n = 1000  # 5 s at 200 Hz
    u = np.tile(eq80.u, (n + 1, 1))
    tr = moto.simulate(vehicle, eq80.X, u, duration=n * dt, sample_dt=dt)
    # Sample k (docs/observer.md sec. 5): t_k = k dt, u_k applied from t_k on, y_k read with u_k.
    y = np.array([moto.measure(vehicle, s, tr.Z[k, :14], tr.u[k]) for k in range(n)])
    X0 = eq80.X.copy()
    X0[moto.state_index("v_x")] += 1.0  # 1 m/s initial speed error: the slowest mode
    X_hat = moto.estimate(d, tr.u[:n], y, X0=X0)
    assert X_hat.shape == (n, 14)
    err = np.abs(X_hat[:, moto.state_index("v_x")] - tr.Z[:n, moto.state_index("v_x")])
    # After the fast modes have died out (by 2 s the next discrete eigenvalue, |z| = 0.963, has
    # shrunk (0.963 / 0.997)^400 ~ 1e-6 relative to the slowest), the speed error decays exactly at
    # the slowest discrete observer eigenvalue's rate ln|z| / dt (about -0.585 1/s, the sampled
    # -0.597 1/s pole): 1e-4 relative covers the 1e-6 contamination with margin.
    rate = np.log(err[799] / err[399]) / (400 * dt)
    expected = np.log(np.max(np.abs(d.discrete.eigenvalues))) / dt
    assert abs(rate - expected) <= 1e-4 * abs(expected)
    # From a 1 m/s start the error is below 0.1 m/s after 5 s (exp(-0.585 * 5) = 0.054 of the slow
    # mode's amplitude, which the first correction leaves below the initial 1 m/s).
    assert err[-1] < 0.1
