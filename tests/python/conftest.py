"""Shared by the Python tests: the repository's paths. The plugin's tests need pytester:
run them with `-p pytester` (as CTest does)."""
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture
def fixtures():
    return REPO / "fixtures"
