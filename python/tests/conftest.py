"""Fixtures of the moto Python tests: the shipped vehicle and the 80 km/h equilibrium."""
import os

import pytest

import moto

SOURCE_DIR = os.environ.get("MOTO_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))


def data_path(*parts):
    return os.path.join(SOURCE_DIR, "data", *parts)


@pytest.fixture(scope="session")
def vehicle():
    return moto.load_vehicle(data_path("vehicles", "gsxr1000.toml"))


@pytest.fixture(scope="session")
def eq80(vehicle):
    return moto.equilibrium(vehicle, 80.0 / 3.6)
