"""Fixture ROMs written by the C++ test programs (ctest sets these variables, see
tests/python/CMakeLists.txt):
  ISOQUAD_TEST_ROMS   folder of runtime.make_test_roms (cylinder, twist, twist_rbf, twist_corrupt)
  ISOQUAD_UNITS_ROM   a ROM built by `isoquad rom` from a params.csv with `name[unit]` headers
To run by hand: ISOQUAD_TEST_ROMS=build/test_out/runtime \\
  ISOQUAD_UNITS_ROM=build/test_out/rom_cli/train.iqrom python3 -m pytest python/tests
"""
import os

import pytest


def _env_path(name):
    value = os.environ.get(name)
    if not value or not os.path.exists(value):
        pytest.fail("%s=%r: set it to the fixture path (see python/tests/conftest.py)" % (name, value))
    return value


@pytest.fixture(scope="session")
def rom_dir():
    return _env_path("ISOQUAD_TEST_ROMS")


@pytest.fixture(scope="session")
def units_rom():
    return _env_path("ISOQUAD_UNITS_ROM")
