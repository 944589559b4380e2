"""Fixtures shared by the module's tests: the repository's examples and the `culture` driver.

ctest runs these with PYTHONPATH=<build>/python and CULTURE_BIN=<build>/culture
(python/CMakeLists.txt), the tests marked slow apart; run by hand the same way:
    PYTHONPATH=build/python CULTURE_BIN=build/culture python3 -m pytest python/tests
"""

import os
import subprocess
from pathlib import Path

import pytest

import culture

ROOT = Path(__file__).resolve().parents[2]


def pytest_configure(config):
    # `-m "not slow"` is ctest's python_module, `-m slow` its python_module_figures (label slow).
    config.addinivalue_line("markers", "slow: draws report figures (matplotlib): tens of seconds")
EXAMPLES = ROOT / "examples"


@pytest.fixture(scope="session")
def examples() -> Path:
    return EXAMPLES


@pytest.fixture(scope="session")
def seat() -> culture.Culture:
    return culture.compile(EXAMPLES / "seat.culture")


@pytest.fixture(scope="session")
def cli():
    """Runs the `culture` driver; returns its CompletedProcess (text)."""
    binary = os.environ.get("CULTURE_BIN")
    if not binary or not Path(binary).exists():
        pytest.skip("CULTURE_BIN (the culture driver) is not set")

    def run(*args, check=True):
        done = subprocess.run([binary, *map(str, args)], capture_output=True, text=True)
        if check and done.returncode != 0:
            raise AssertionError(f"culture {' '.join(map(str, args))}: exit "
                                 f"{done.returncode}\n{done.stderr}")
        return done
    return run
