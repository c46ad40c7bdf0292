"""moto: four-body motorcycle model (Jourdain), equilibrium, exact linearization, modes, LQR
observer design, simulation and estimation. Reference: docs/python.md of the moto repository."""
from ._moto import *  # noqa: F401,F403
from ._moto import __version__, state_names, state_units, input_names  # noqa: F401


def state_index(name):
    """Index of a state of X by name (moto.state_names), e.g. state_index("F_rx")."""
    return state_names.index(name)


def input_index(name):
    """Index of an input of u by name (moto.input_names), e.g. input_index("tau_D")."""
    return input_names.index(name)
