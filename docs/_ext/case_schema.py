"""Sphinx extension: the key reference of docs/case-files.md, generated from the case-file JSON Schema.

The text between the ``<!-- BEGIN SCHEMA REFERENCE -->`` and ``<!-- END SCHEMA REFERENCE -->``
markers of ``case-files.md`` is replaced, when Sphinx reads the page, by one line per key (its
path, type, range, default, whether it is required, and the schema's description string), from
the schema of the documented package (``turboflutter case``'s ``schema.json``, the one
``turboflutter schema`` prints). Nothing in the source page needs updating when the schema changes.
"""

import re

DOCNAME = "case-files"
BLOCK = re.compile(r"(<!-- BEGIN SCHEMA REFERENCE[^>]*-->\n).*?(<!-- END SCHEMA REFERENCE -->)", re.S)


def schema_reference() -> str:
    """The Markdown list of every case-file key, from the schema's description strings."""
    from turboflutter.case._check import schema_markdown

    return schema_markdown()


def _source_read(app, docname, source):
    if docname != DOCNAME:
        return
    text, n = BLOCK.subn(lambda m: m.group(1) + schema_reference() + m.group(2), source[0], count=1)
    if n != 1:
        raise RuntimeError(f"{DOCNAME}.md: the BEGIN/END SCHEMA REFERENCE markers are missing")
    source[0] = text


def setup(app):
    app.connect("source-read", _source_read)
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True}
