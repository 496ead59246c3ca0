"""Validation of case-file data: the JSON Schema first (types, ranges, unknown keys), then the
semantic checks the schema cannot express (lengths per mode and per strip, alternatives given
together or not at all, monotone sweeps).  Every problem is a :class:`Problem` with a key path;
the line number is looked up in the TOML text when there is one."""

from __future__ import annotations

import difflib
import json
import math
import re
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import List, Optional

SCHEMA_PATH = Path(__file__).with_name("schema.json")


@dataclass(frozen=True)
class Problem:
    """One problem of a case file: ``path`` like ``structure.frequency_hz[2]``, what was expected."""

    path: str
    message: str
    line: Optional[int] = None

    def format(self, source: str) -> str:
        where = f"{source}:{self.line}" if self.line else source
        return f"{where}: {self.path}: {self.message}" if self.path else f"{where}: {self.message}"


class CaseError(ValueError):
    """An invalid case file: ``problems`` lists every problem found (one line each in ``str``)."""

    def __init__(self, problems: List[Problem], source: str = "case.toml"):
        self.problems = list(problems)
        self.source = source
        super().__init__("\n".join(p.format(source) for p in self.problems))


@lru_cache(maxsize=1)
def schema() -> dict:
    """The case-file JSON Schema (draft 2020-12) shipped with the package."""
    return json.loads(SCHEMA_PATH.read_text(encoding="utf-8"))


def _path(parts) -> str:
    out = ""
    for p in parts:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out


def _type_name(v) -> str:
    if isinstance(v, bool):
        return "a boolean"
    if isinstance(v, int):
        return "an integer"
    if isinstance(v, float):
        return "a number"
    if isinstance(v, str):
        return "a string"
    if isinstance(v, list):
        return "an array"
    if isinstance(v, dict):
        return "a table"
    return type(v).__name__


_TYPES = {"number": "a number", "integer": "an integer", "string": "a string", "array": "an array",
          "object": "a table", "boolean": "a boolean"}


def _schema_problems(data) -> List[Problem]:
    import jsonschema

    validator = jsonschema.Draft202012Validator(schema())
    out = []
    for e in sorted(validator.iter_errors(data), key=lambda e: (list(map(str, e.absolute_path)), e.validator)):
        parts = list(e.absolute_path)
        v, inst = e.validator, e.instance
        if v == "additionalProperties":
            allowed = sorted(e.schema.get("properties", {}))
            for k in sorted(set(inst) - set(allowed)):
                near = difflib.get_close_matches(k, allowed, n=1)
                hint = f" (did you mean '{near[0]}'?)" if near else f" (allowed: {', '.join(allowed)})"
                out.append(Problem(_path(parts + [k]), f"unknown key{hint}"))
            continue
        if v == "required":
            m = re.match(r"'([^']+)'", e.message)
            key = m.group(1) if m else "?"
            out.append(Problem(_path(parts + [key]), "missing key"))
            continue
        if v == "type":
            want = e.validator_value if isinstance(e.validator_value, list) else [e.validator_value]
            what = " or ".join(_TYPES.get(t, t) for t in want)
            msg = f"expected {what}, got {_type_name(inst)} {_short(inst)}"
        elif v == "enum":
            msg = f"expected one of {', '.join(json.dumps(x) for x in e.validator_value)}, got {_short(inst)}"
        elif v in ("minimum", "exclusiveMinimum", "maximum", "exclusiveMaximum"):
            op = {"minimum": ">=", "exclusiveMinimum": ">", "maximum": "<=", "exclusiveMaximum": "<"}[v]
            msg = f"expected a value {op} {e.validator_value}, got {_short(inst)}"
        elif v == "minItems":
            msg = f"expected at least {e.validator_value} value(s), got {len(inst)}"
        else:
            msg = e.message
        out.append(Problem(_path(parts), msg))
    return out


def _short(v) -> str:
    s = json.dumps(v) if not isinstance(v, float) or math.isfinite(v) else repr(v)
    return s if len(s) <= 40 else s[:37] + "..."


# --- line numbers -------------------------------------------------------------------------------

_HEADER = re.compile(r"^\s*\[\[?\s*([A-Za-z0-9_.\-\s\"']+?)\s*\]\]?\s*(#.*)?$")
_KEY = re.compile(r"^\s*([A-Za-z0-9_\-]+)\s*=")


def line_of(text: Optional[str], path: str) -> Optional[int]:
    """1-based line of the key ``path`` (indices dropped; the n-th ``[[array]]`` entry honoured) in
    ``text``, or of its table header, or None."""
    if not text:
        return None
    parts = re.findall(r"([A-Za-z0-9_\-]+)(?:\[(\d+)\])?", path)
    if not parts:
        return None
    lines = text.splitlines()
    # walk the headers: the deepest table (or array entry) that is a prefix of path
    best_line, best_depth, table = None, -1, []
    counts: dict = {}
    names = [p[0] for p in parts]
    for i, raw in enumerate(lines, 1):
        m = _HEADER.match(raw)
        if m:
            table = [t.strip().strip("\"'") for t in m.group(1).split(".")]
            if raw.lstrip().startswith("[["):
                counts[tuple(table)] = counts.get(tuple(table), -1) + 1
            continue
        k = _KEY.match(raw)
        if not k:
            continue
        full = table + [k.group(1)]
        n = len(full)
        if names[:n] == full and n > best_depth and _entries_match(parts, table, counts):
            best_line, best_depth = i, n
    if best_line is None:
        for i, raw in enumerate(lines, 1):
            m = _HEADER.match(raw)
            if m and [t.strip() for t in m.group(1).split(".")] == names[:len(m.group(1).split("."))]:
                return i
    return best_line


def _entries_match(parts, table, counts) -> bool:
    """For a path through an array of tables (``structure.table[2].rpm``), the current entry's
    index must be the path's."""
    for depth in range(1, len(table) + 1):
        key = tuple(table[:depth])
        if key in counts and depth - 1 < len(parts) and parts[depth - 1][1]:
            if counts[key] != int(parts[depth - 1][1]):
                return False
    return True


def with_lines(problems: List[Problem], text: Optional[str]) -> List[Problem]:
    return [p if p.line else Problem(p.path, p.message, line_of(text, p.path)) for p in problems]


def toml_error(e, source: str) -> CaseError:
    """A TOMLDecodeError as a one-problem CaseError (with the parser's line number)."""
    msg = str(e)
    m = re.search(r"\(at line (\d+), column (\d+)\)", msg)
    line = int(m.group(1)) if m else getattr(e, "lineno", None)
    msg = re.sub(r"\s*\(at line \d+, column \d+\)", "", msg)
    col = f" (column {m.group(2)})" if m else ""
    return CaseError([Problem("", f"invalid TOML: {msg}{col}", line)], source)


def check_schema(data) -> List[Problem]:
    if not isinstance(data, dict):
        return [Problem("", "a case must be a table")]
    return _schema_problems(data)


def schema_markdown() -> str:
    """The key reference of docs/case-files.md, generated from the schema's description strings."""
    s = schema()
    defs = s.get("$defs", {})

    def resolve(node):
        while "$ref" in node:
            ref = defs[node["$ref"].split("/")[-1]]
            node = {**ref, **{k: v for k, v in node.items() if k != "$ref"}}
        return node

    def typ(node):
        t = node.get("type") or ("one of " + ", ".join(json.dumps(x) for x in node["enum"]) if "enum" in node else "")
        t = " or ".join(t) if isinstance(t, list) else t
        t = t.replace("object", "table")
        if node.get("type") == "array" and "items" in node and resolve(node["items"]).get("type") == "object":
            t = "array of tables"
        rng = []
        for k, op in (("minimum", ">="), ("exclusiveMinimum", ">"), ("maximum", "<="), ("exclusiveMaximum", "<")):
            if k in node:
                rng.append(f"{op} {node[k]}")
        if "default" in node:
            rng.append(f"default {json.dumps(node['default'])}")
        return t + (f" ({', '.join(rng)})" if rng else "")

    lines = []

    def walk(node, path, level):
        node = resolve(node)
        props = node.get("properties")
        if props is None and node.get("type") == "array" and "items" in node:
            props = resolve(node["items"]).get("properties")
        if not props:
            return
        req = set(node.get("required", []) or resolve(node.get("items", {})).get("required", []))
        for k, v in props.items():
            v = resolve(v)
            full = f"{path}.{k}" if path else k
            mark = " **required**" if k in req else ""
            lines.append(f"{'  ' * level}- `{full}` - {typ(v)}{mark}: {v.get('description', '')}".rstrip(": "))
            walk(v, full, level + 1)

    walk(s, "", 0)
    return "\n".join(lines) + "\n"
