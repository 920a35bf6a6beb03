"""Fixtures of the Python module's tests (tests/python/CMakeLists.txt runs them with ctest).

Environment: ARMBENCH_SOURCE_DIR (experiments/, models/, results/), ARMBENCH_EXE (the armbench
program the results are compared with), ARMBENCH_TRACE_EXE (closed_loop_trace), and
ARMBENCH_EXPECT_PREFIX: when set, the module must be imported from under that prefix (the
installed copy, not the build tree).
"""
import os
from pathlib import Path

import pytest

import armbench


def _env_path(name):
    value = os.environ.get(name)
    if not value:
        pytest.fail(f"{name} is not set (run the tests through ctest)")
    return Path(value)


@pytest.fixture(scope="session")
def source_dir():
    return _env_path("ARMBENCH_SOURCE_DIR")


@pytest.fixture(scope="session")
def armbench_exe():
    return _env_path("ARMBENCH_EXE")


@pytest.fixture(scope="session")
def trace_exe():
    return _env_path("ARMBENCH_TRACE_EXE")


@pytest.fixture(scope="session", autouse=True)
def imported_from_prefix():
    prefix = os.environ.get("ARMBENCH_EXPECT_PREFIX")
    if prefix:
        where = Path(armbench.__file__).resolve()
        assert Path(prefix).resolve() in where.parents, f"armbench imported from {where}, not from {prefix}"
