"""Shared pytest fixtures of the Python test suite."""
from pathlib import Path

import pytest

_TEST_DATA = Path(__file__).resolve().parents[1] / "data"


@pytest.fixture(scope="session")
def test_data() -> Path:
    """The reference-data directory tests/data/ of the repository (sources: tests/data/README.md)."""
    assert (_TEST_DATA / "linsub_reference.json").is_file(), f"reference data missing from {_TEST_DATA}"
    return _TEST_DATA
