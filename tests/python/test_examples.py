"""Smoke tests: every examples/python/NN_name.py runs to completion.

Each example runs in a fresh temporary directory (its working directory, also given as
TURBOFLUTTER_OUTPUT_DIR) with the non-interactive matplotlib backend Agg.
"""

import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXAMPLES = sorted((ROOT / "examples" / "python").glob("[0-9][0-9]_*.py"))


def test_examples_exist():
    assert EXAMPLES, "no examples/python/NN_name.py found"


@pytest.mark.parametrize("script", EXAMPLES, ids=[p.stem for p in EXAMPLES])
def test_example_runs(script, tmp_path):
    env = dict(os.environ)
    env["MPLBACKEND"] = "Agg"
    env["TURBOFLUTTER_OUTPUT_DIR"] = str(tmp_path)
    # the package under test: whatever this interpreter imports (installed, or PYTHONPATH)
    import turboflutter

    # (not resolved: in the developer tree the .py files are symlinks next to the built _core)
    pkg_parent = os.path.dirname(os.path.dirname(os.path.abspath(turboflutter.__file__)))
    env["PYTHONPATH"] = os.pathsep.join([pkg_parent] + [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p])
    proc = subprocess.run([sys.executable, str(script)], cwd=tmp_path, env=env, capture_output=True, text=True,
                          timeout=900)
    assert proc.returncode == 0, f"{script.name} failed:\n--- stdout\n{proc.stdout}\n--- stderr\n{proc.stderr}"
    for png in tmp_path.glob("**/*.png"):
        assert png.stat().st_size > 0, f"{png.name} is empty"


CASES = sorted((ROOT / "examples" / "cases").glob("*.toml"))


@pytest.mark.parametrize("case", CASES, ids=[p.stem for p in CASES])
def test_example_case_runs(case, tmp_path):
    """Every examples/cases/*.toml runs through the turboflutter command and writes its files."""
    import turboflutter

    env = dict(os.environ)
    env["MPLBACKEND"] = "Agg"
    pkg_parent = os.path.dirname(os.path.dirname(os.path.abspath(turboflutter.__file__)))
    env["PYTHONPATH"] = os.pathsep.join([pkg_parent] + [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p])
    out = tmp_path / case.stem
    proc = subprocess.run([sys.executable, "-m", "turboflutter", "run", str(case), "-o", str(out), "--threads", "2"],
                          env=env, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, f"{case.name} failed:\n--- stdout\n{proc.stdout}\n--- stderr\n{proc.stderr}"
    assert "Traceback" not in proc.stderr
    for name in ("results.nc", "summary.csv", "flutter_summary.txt"):
        assert (out / name).stat().st_size > 0, name
    pngs = list(out.glob("*.png"))
    assert pngs and all(p.stat().st_size > 0 for p in pngs)
