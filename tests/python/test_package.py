"""Packaging: version, typing marker and stub, compiled submodules."""

import pathlib
import re

import turboflutter as tf
from turboflutter import _core

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_version_matches_version_file():
    text = (ROOT / "VERSION").read_text().strip()
    assert re.match(r"^\d+\.\d+\.\d+", text)
    assert tf.__version__ == text
    assert _core.__version__ == text


def test_installed_metadata_version_when_installed():
    from importlib import metadata

    try:
        v = metadata.version("turboflutter")
    except metadata.PackageNotFoundError:  # developer tree on PYTHONPATH, not installed
        return
    if pathlib.Path(tf.__file__).resolve().is_relative_to(ROOT):
        return  # imported from the source tree; an installed copy elsewhere may differ
    assert v == tf.__version__


def test_typing_files_shipped():
    pkg = pathlib.Path(tf.__file__).parent
    assert (pkg / "py.typed").exists()
    assert (pkg / "_core.pyi").exists()


def test_compiled_submodules():
    assert "cascade" in _core.__modules__
    for name in _core.__modules__:
        assert hasattr(_core, name)


def test_have_suitesparse_is_bool():
    assert isinstance(tf.have_suitesparse(), bool)


def test_all_names_exist():
    for name in tf.__all__:
        assert hasattr(tf, name), name
