"""Shared fixtures of the Python suite (run by ctest: python/CMakeLists.txt sets PYTHONPATH to the
build's package, ROBOSMC_CLI to the build's robosmc and ROBOSMC_SOURCE_DIR)."""

import os
import pathlib

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("ROBOSMC_SOURCE_DIR",
                                         pathlib.Path(__file__).resolve().parents[2]))


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE_DIR


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("ROBOSMC_CLI")
    if not path or not os.access(path, os.X_OK):
        pytest.fail("ROBOSMC_CLI must name the robosmc executable (ctest sets it)")
    return path
