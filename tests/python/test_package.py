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


def test_core_stubs_cover_every_compiled_name():
    # every public name of every compiled submodule is declared in _core.pyi (a binding added
    # without its stub fails here)
    import ast

    stub = ast.parse((pathlib.Path(tf.__file__).parent / "_core.pyi").read_text())
    declared = {}
    for node in stub.body:
        if isinstance(node, ast.AnnAssign) and isinstance(node.annotation, ast.Name):
            declared[node.target.id] = node.annotation.id
    classes = {n.name: n for n in stub.body if isinstance(n, ast.ClassDef)}
    for name in _core.__modules__:
        assert name in declared, f"_core.pyi declares no stub for submodule {name}"
        body = classes[declared[name]].body
        names = {n.name for n in body if isinstance(n, (ast.ClassDef, ast.FunctionDef))}
        names |= {n.target.id for n in body if isinstance(n, ast.AnnAssign)}
        public = {x for x in dir(getattr(_core, name)) if not x.startswith("_")}
        missing = sorted(public - names)
        assert not missing, f"_core.pyi lacks stubs for _core.{name}: {missing}"
