"""The tests import the module built in build/release/python (or BLOBTEX_PYTHON_DIR) and
compare it with the command line built beside it (or BLOBTEX_CLI)."""

import os
import pathlib
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
PYTHON_DIR = pathlib.Path(os.environ.get("BLOBTEX_PYTHON_DIR", ROOT / "build/release/python"))
CLI = pathlib.Path(os.environ.get("BLOBTEX_CLI", ROOT / "build/release/blobtex"))
sys.path.insert(0, str(PYTHON_DIR))


@pytest.fixture(scope="session")
def cli():
    if not CLI.exists():
        pytest.fail(f"the command line is not built: {CLI}")
    return str(CLI)


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def python_dir():
    return PYTHON_DIR
