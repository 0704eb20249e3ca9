# The examples' pytest setup: the Cadmus plugin's fixtures and where the
# repository's scenarios are. A test file of your own needs only the first line.
import pathlib

import pytest

pytest_plugins = ["cadmus.pytest_plugin"]

REPOSITORY = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture
def scenarios():
    return REPOSITORY / "scenarios"
