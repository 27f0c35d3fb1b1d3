"""Shared fixtures: the source tree (models, reference data) and the build's command-line tools."""

import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("MSK_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
BINARY = pathlib.Path(os.environ.get("MSK_BINARY_DIR", SOURCE / "build"))


def source(relative):
    """A file of the repository (models/, data/, tests/reference/)."""
    return str(SOURCE / relative)


def run_tool(name, *args):
    """Runs one of the build's command-line tools; returns the completed process."""
    return subprocess.run([str(BINARY / "apps" / name), *map(str, args)], capture_output=True, text=True, check=False)


@pytest.fixture
def tool():
    return run_tool
