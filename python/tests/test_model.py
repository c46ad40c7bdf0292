"""Vehicle loading, equilibrium and linearization through the Python module (docs/python.md)."""
import numpy as np
import pytest

import moto
from conftest import data_path


def test_vehicle_and_names(vehicle):
    # Table 1 masses sum to 303.0 kg (docs/model.md sec. 7), printed to 0.1 kg: half a unit.
    assert abs(vehicle.total_mass - 303.0) <= 0.05
    assert vehicle.has_rigid_body_inertias
    assert not moto.load_vehicle(data_path("vehicles", "gsxr1000_paper.toml")).has_rigid_body_inertias
    assert len(moto.state_names) == 14 and moto.state_names[moto.state_index("F_rx")] == "F_rx"
    assert moto.input_names == ["tau", "tau_D", "tau_Bf", "tau_Br"]


def test_bad_file_raises_input_error(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[vehicle]\nname = 'x'\n")
    with pytest.raises(moto.InputError):
        moto.load_vehicle(str(bad))
    with pytest.raises(ValueError):
        moto.ModelConfig(profile="literal")


def test_equilibrium_matches_reference_values(eq80):
    X, u = eq80.X, eq80.u
    assert X.shape == (14,) and u.shape == (4,)
    # docs/model.md sec. 11 prints 92.91 N, 2.457e-3, 75.006 rad/s, 78.802 rad/s, 27.59 N m:
    # half a unit of the last printed digit each.
    assert abs(X[moto.state_index("F_rx")] - 92.91) <= 0.005
    assert abs(X[moto.state_index("theta_r_dot")] - 75.006) <= 0.0005
    assert abs(X[moto.state_index("theta_f_dot")] - 78.802) <= 0.0005
    assert abs(u[moto.input_index("tau_D")] - 27.59) <= 0.005
    assert eq80.residual < 1e-10  # the solver's convergence criterion (docs/model.md sec. 11)


def test_h_vanishes_at_equilibrium(vehicle, eq80):
    # Scaled residual < 1e-10 (docs/model.md sec. 11): the largest scale is the rear load 1478 N/s,
    # so every entry of h is below 1e-10 * 1478.1 < 2e-7 in its unit per second.
    assert np.max(np.abs(moto.h(vehicle, eq80.X, eq80.u))) < 2e-7


def test_linearization_against_central_differences(vehicle, eq80):
    lin = moto.linearize(vehicle, eq80.X, eq80.u)
    assert lin.A.shape == (14, 14) and lin.B.shape == (14, 4)
    assert np.array_equal(lin.A[:, moto.state_index("psi")], np.zeros(14))  # heading-invariant (sec. 2)
    X0, u0 = eq80.X, eq80.u
    scale = np.maximum(np.abs(X0), 1.0)
    A_fd = np.zeros((14, 14))
    for j in range(14):
        d = 1e-5 * scale[j]
        e = np.zeros(14)
        e[j] = d
        A_fd[:, j] = (moto.h(vehicle, X0 + e, u0) - moto.h(vehicle, X0 - e, u0)) / (2 * d)
    # Central differences err by O(d^2 h''') + O(eps |h| / d): with d = 1e-5 of the state's size
    # and |h| ~ |A| |X| the round-off part is ~1e-16 / 1e-5 = 1e-11 of the row scale, the
    # truncation part ~1e-10 for third derivatives of the size of the first; 1e-6 of the row's
    # largest entry bounds both with margin.
    row = np.max(np.abs(lin.A), axis=1, keepdims=True) + 1e-300
    assert np.max(np.abs(A_fd - lin.A) / row) < 1e-6


def test_paper_outputs_are_rows_of_A_and_unit_rows(vehicle, eq80):
    # Paper set: C = [H A; F], D = [H B; 0] exactly (docs/model.md sec. 12), H selecting v_x, v_y,
    # F selecting psi_dot then phi_dot.
    s = moto.paper_sensor_set()
    assert s.channels == ["v_x_dot", "v_y_dot", "psi_dot", "phi_dot"]
    out = moto.linearize_outputs(vehicle, s, eq80.X, eq80.u)
    lin = moto.linearize(vehicle, eq80.X, eq80.u)
    H = [moto.state_index("v_x"), moto.state_index("v_y")]
    np.testing.assert_array_equal(out.C[:2], lin.A[H])
    np.testing.assert_array_equal(out.D[:2], lin.B[H])
    np.testing.assert_array_equal(out.C[2], np.eye(14)[moto.state_index("psi_dot")])
    np.testing.assert_array_equal(out.C[3], np.eye(14)[moto.state_index("phi_dot")])


def test_modes_are_eigenvalues_of_A(vehicle):
    speeds = [v / 3.6 for v in (40.0, 60.0, 80.0, 100.0)]
    ma = moto.modal_analysis(vehicle, speeds)
    names = [m.name for m in ma.modes]
    assert {"weave", "wobble", "capsize"} <= set(names)
    lin = moto.linearize(vehicle, moto.equilibrium(vehicle, speeds[2]).X, moto.equilibrium(vehicle, speeds[2]).u)
    ev = np.linalg.eigvals(lin.A)
    for m in ma.modes:
        lam = m.eigenvalues[2]
        # The subsystem blocks are exact sub-blocks of A (the coupling is zero at straight running),
        # so each tracked root is an eigenvalue of the full A up to the eigensolvers' accuracy:
        # eps ||A|| ~ 2e-16 ||A|| times the root's condition number; 1e-9 ||A|| allows a condition
        # number up to ~5e6 and is still far below the distance between distinct roots.
        assert np.min(np.abs(ev - lam)) <= 1e-9 * np.linalg.norm(lin.A, 1), m.name
