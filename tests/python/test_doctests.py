"""The docstring examples of every public turboflutter module run as doctests.

Each docstring with an ``Examples`` section is one test; its printed output must match. Modules
whose optional dependency is missing are skipped (reported as such).
"""

import doctest
import importlib
import pkgutil
import warnings

import pytest

import turboflutter

OPTIONFLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE


def _public_modules():
    names = ["turboflutter"]
    for info in pkgutil.walk_packages(turboflutter.__path__, prefix="turboflutter."):
        if any(part.startswith("_") for part in info.name.split(".")[1:]):
            continue
        names.append(info.name)
    return sorted(names)


def _collect():
    cases = []
    finder = doctest.DocTestFinder(exclude_empty=True)
    for name in _public_modules():
        try:
            with warnings.catch_warnings():  # a deprecated alias module warns on import
                warnings.simplefilter("ignore", DeprecationWarning)
                module = importlib.import_module(name)
        except ImportError as exc:  # an optional dependency (e.g. dask) that is not installed
            cases.append(pytest.param(name, None, marks=pytest.mark.skip(reason=str(exc)), id=name))
            continue
        for test in finder.find(module, name):
            if test.examples:
                cases.append(pytest.param(name, test, id=test.name))
    return cases


CASES = _collect()


def test_docstring_examples_exist():
    # The package documents its main entry points with runnable examples.
    assert sum(1 for c in CASES if c.values[1] is not None) >= 5


@pytest.mark.parametrize("module_name, test", CASES)
def test_doctest(module_name, test, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # examples that write files write them here
    monkeypatch.setenv("MPLBACKEND", "Agg")
    runner = doctest.DocTestRunner(optionflags=OPTIONFLAGS)
    out = []
    runner.run(test, out=out.append)
    result = runner.summarize(verbose=False)
    assert result.failed == 0, "".join(out)
