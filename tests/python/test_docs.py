"""The documentation site's generated parts and its coverage of the package (docs/).

The site itself is built by scripts/docs.sh (Sphinx, warnings are errors); these checks run without
Sphinx: every public module has an API page, and the case-file key reference that
docs/_ext/case_schema.py puts into docs/case-files.md lists every key of the JSON Schema with its
description, walked here independently of the generator.
"""

import importlib
import pkgutil
import sys
from pathlib import Path

import pytest

import turboflutter

DOCS = Path(__file__).resolve().parents[2] / "docs"
# Not documented as API: the command line (docs/case-files.md).
NOT_API = {"turboflutter.cli"}

pytestmark = pytest.mark.skipif(not (DOCS / "conf.py").is_file(), reason="docs/ not next to tests/")


def _public_modules():
    names = ["turboflutter"]
    for info in pkgutil.walk_packages(turboflutter.__path__, prefix="turboflutter."):
        if not any(part.startswith("_") for part in info.name.split(".")[1:]):
            names.append(info.name)
    return sorted(set(names) - NOT_API)


def test_every_public_module_has_an_api_page():
    pages = {p.stem for p in (DOCS / "api").glob("*.rst")}
    missing = []
    for name in _public_modules():
        stem = name.split(".", 1)[1] if "." in name else name
        text = (DOCS / "api" / f"{stem}.rst").read_text() if stem in pages else ""
        if f"automodule:: {name}\n" not in text:
            missing.append(name)
    assert not missing, f"modules without a docs/api/<module>.rst automodule page: {missing}"


def _schema_keys(schema):
    """(dotted path, description) of every key, following $ref and arrays of tables."""
    defs = schema.get("$defs", {})

    def resolve(node):
        while "$ref" in node:
            node = {**defs[node["$ref"].rsplit("/", 1)[-1]], **{k: v for k, v in node.items() if k != "$ref"}}
        return node

    out = []

    def walk(node, prefix):
        node = resolve(node)
        if "properties" not in node and node.get("type") == "array":
            node = resolve(node.get("items", {}))
        for key, sub in node.get("properties", {}).items():
            sub = resolve(sub)
            path = f"{prefix}.{key}" if prefix else key
            out.append((path, sub.get("description", "")))
            walk(sub, path)

    walk(schema, "")
    return out


def test_case_file_key_reference_lists_every_schema_key():
    sys.path.insert(0, str(DOCS / "_ext"))
    try:
        case_schema = importlib.import_module("case_schema")
    finally:
        sys.path.pop(0)
    source = [(DOCS / "case-files.md").read_text()]
    case_schema._source_read(None, "case-files", source)
    lines = {}
    for line in source[0].splitlines():
        if line.lstrip().startswith("- `"):
            lines[line.lstrip()[3:].split("`", 1)[0]] = line
    keys = _schema_keys(turboflutter.case.schema())
    assert len(keys) > 50
    for path, description in keys:
        assert path in lines, f"case-file key {path} missing from the generated reference"
        assert description in lines[path], f"{path}: description not in the reference line"
