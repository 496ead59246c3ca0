"""The turboflutter command: exit codes, messages without tracebacks, output files equal to the
library's results, the progress bar on a terminal only."""

import json
import os
import pathlib
import pty
import re
import select
import subprocess
import sys

import numpy as np
import pytest

import turboflutter as tf
from turboflutter.cli import main

from test_case import BOUNDARY, CROSSING, MALFORMED, SMALL, edit, line_of

ROOT = pathlib.Path(__file__).resolve().parents[2]


def _env():
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(pathlib.Path(tf.__file__).parents[1])] + sys.path)
    env["MPLBACKEND"] = "Agg"
    return env


def cli(*args, **kw):
    return subprocess.run([sys.executable, "-m", "turboflutter", *map(str, args)], capture_output=True, text=True,
                          env=_env(), **kw)


def test_version_and_schema(capsys):
    assert main(["--version"]) == 0
    assert capsys.readouterr().out.strip() == f"turboflutter {tf.__version__}"
    assert main(["schema"]) == 0
    assert json.loads(capsys.readouterr().out) == tf.case.schema()


@pytest.mark.parametrize("change,path,what,line", MALFORMED, ids=[f"{i}-{m[1] or 'toml'}" for i, m in
                                                                  enumerate(MALFORMED)])
def test_malformed_case_exits_2_with_key_path(tmp_path, capsys, change, path, what, line):
    f = tmp_path / "bad.toml"
    bad = edit(SMALL, *change)
    f.write_text(bad)
    assert main(["check", str(f)]) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err
    where = f"bad.toml:{line_of(bad, line)}:" if line else "bad.toml:"
    assert err.startswith(where) and what in err and (f" {path}: " in err or not path), err
    assert main(["run", str(f), "-o", str(tmp_path / "out")]) == 2
    assert not (tmp_path / "out").exists()


def test_subprocess_exit_codes_and_no_traceback(tmp_path):
    bad = tmp_path / "case.toml"
    bad.write_text(edit(SMALL, "frequency_hz = [300.0, 900.0]", "frequency_hz = [300.0, 900.0, 1.0]"))
    r = cli("check", bad)
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert r.stderr.startswith("case.toml:16: structure.frequency_hz: expected 2 values (one per mode), got 3"), r.stderr
    r = cli("check", tmp_path / "missing.toml")
    assert r.returncode == 1 and "no such case file" in r.stderr and "Traceback" not in r.stderr
    r = cli("run")
    assert r.returncode == 1 and "Traceback" not in r.stderr
    good = tmp_path / "good.toml"
    good.write_text(SMALL)
    r = cli("check", good)
    assert r.returncode == 0, r.stderr
    assert "ok (pk, 20 blades, 3 strips, 2 modes, 4 IBPAs)" in r.stdout


def test_run_writes_results_equal_to_the_library(tmp_path):
    import xarray as xr

    f = tmp_path / "case.toml"
    f.write_text(SMALL)
    out = tmp_path / "out"
    assert main(["run", str(f), "-o", str(out), "--quiet", "--threads", "2"]) == 0
    for name in ("results.nc", "summary.csv", "flutter_summary.txt", "damping_vs_ibpa.png", "root_locus.png"):
        assert (out / name).stat().st_size > 0, name
    ds = xr.load_dataset(out / "results.nc", engine="h5netcdf")
    from test_case import small_model

    r = tf.flutter.pk(small_model(), [0.0, 18.0, -90.0, 180.0])
    np.testing.assert_array_equal(ds.growth_rate.values, r.eigenvalues.real)
    np.testing.assert_array_equal(ds.frequency_hz.values, r.frequency_hz)
    np.testing.assert_array_equal(ds.reduced_frequency.values, r.reduced_frequency)
    assert ds.attrs["case_sha256"] == tf.case.load(f).sha256
    rows = (out / "summary.csv").read_text().splitlines()
    assert len(rows) == 1 + 4 * 2  # one per root
    head = rows[0].split(",")
    assert {"ibpa_deg", "nodal_diameter", "log_decrement", "damping_g"} <= set(head)
    # the least stable root is marked once, and it is the smallest damping ratio
    text = (out / "flutter_summary.txt").read_text()
    assert "FLUTTER  SUMMARY" in text
    marked = [ln for ln in text.splitlines() if ln.startswith(" *") and "DEG" not in ln]
    assert len(marked) == 1
    i, k = np.unravel_index(np.argmin(r.damping_ratio), r.damping_ratio.shape)
    assert f"{r.ibpa_deg[i]:9.3f}" in marked[0] and f"{2 * r.damping_ratio[i, k]:13.5E}" in marked[0]


def test_plotting_process_draws_the_in_process_plots_and_reports_their_errors(tmp_path):
    # the command draws its plots in a forked process (case/_plotter.py): the PNG files are those
    # write_plots draws in process, an error of the plotting reaches the caller as itself, and
    # close() ends a process that is still drawing
    import time

    from turboflutter.case._output import write_plots
    from turboflutter.case._plotter import Plotter

    f = tmp_path / "case.toml"
    f.write_text(SMALL)
    case = tf.case.load(f)
    ds = case.run(progress=False)
    strips = case.strips()
    here, there = tmp_path / "here", tmp_path / "there"
    here.mkdir()
    there.mkdir()
    ref = write_plots(ds, here, strips=strips)
    pl = Plotter(strips)
    if not pl.active:
        pytest.skip("no plotting process on this platform (one CPU or not Linux)")
    try:
        assert pl.send(ds, there)
        got = pl.receive()
    finally:
        pl.close()
    assert [p.name for p in got] == [p.name for p in ref]
    for a, b in zip(ref, got):
        assert a.read_bytes() == b.read_bytes(), a.name
    pl = Plotter(strips)
    try:
        assert pl.send(ds.drop_vars("growth_rate"), there)
        with pytest.raises(Exception) as err:
            pl.receive()
    finally:
        pl.close()
    with pytest.raises(type(err.value)):
        write_plots(ds.drop_vars("growth_rate"), here, strips=strips)
    pl = Plotter(strips)
    proc = pl._proc
    assert pl.send(ds, there)
    t0 = time.perf_counter()
    pl.close()
    assert not proc.is_alive() and time.perf_counter() - t0 < 5.0


@pytest.mark.skipif(not os.path.isdir("/proc"), reason="needs /proc to follow the plotting process")
def test_plotting_process_ends_when_the_main_process_dies(tmp_path):
    # a main process killed without closing its end of the pipe (os._exit) leaves no orphan
    import time

    code = ("import os, sys\nfrom turboflutter.case._plotter import Plotter\npl = Plotter()\n"
            "print(pl._proc.pid if pl.active else -1, flush=True)\nos._exit(0)\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    pid = int(r.stdout.split()[0])
    if pid < 0:
        pytest.skip("no plotting process on this platform (one CPU or not Linux)")
    def running():
        try:
            with open(f"/proc/{pid}/stat") as f:  # a zombie (reaped by init later) has ended too
                return not f.read().split(") ")[-1].startswith("Z")
        except FileNotFoundError:
            return False

    deadline = time.monotonic() + 30
    while running() and time.monotonic() < deadline:
        time.sleep(0.2)
    assert not running()


def test_boundary_run_writes_results_equal_to_flutter_boundary(tmp_path):
    import xarray as xr

    from test_case import small_model

    f = tmp_path / "case.toml"
    f.write_text(CROSSING)
    out = tmp_path / "out"
    assert main(["run", str(f), "-o", str(out), "--quiet", "--threads", "2"]) == 0
    ds = xr.load_dataset(out / "results.nc", engine="h5netcdf")
    values = np.linspace(1000.0, 12000.0, 17)
    ibpa = [0.0, 54.0, 90.0, 126.0, 180.0]

    def model(rpm):  # the case built by hand: torsion at 60 Hz, pitch axis at quarter chord
        shapes = np.zeros((3, 2, 2))
        shapes[:, 0, 0] = [0.1, 0.5, 1.0]
        shapes[:, 1, 1] = [0.1, 0.5, 1.0]
        strips = tf.flutter.rotor_strips(radius=[0.16, 0.20, 0.24], span=[0.04] * 3, chord=[0.06] * 3,
                                         stagger_deg=[35.0, 45.0, 55.0], n_blades=20, inflow_mach=0.4,
                                         temperature=288.15, density=1.2, rpm=rpm, mode_shapes=shapes,
                                         pitch_axis=0.25)
        m, k, _ = tf.flutter.modal_structure([0.05, 2e-5], [300.0, 60.0])
        return tf.flutter.BladeModel(mass=m, stiffness=k, strips=strips)

    b = tf.flutter.flutter_boundary(model, values, ibpa)
    np.testing.assert_array_equal(ds.rpm.values, values)
    np.testing.assert_array_equal(ds.growth_rate.values, b.real_part())
    np.testing.assert_array_equal(ds.frequency_hz.values, np.array([r.frequency_hz for r in b.sweep]))
    np.testing.assert_array_equal(ds.damping_ratio.values, np.array([r.damping_ratio for r in b.sweep]))
    np.testing.assert_array_equal(ds.crossing_parameter.values, [c.parameter for c in b.crossings])
    np.testing.assert_array_equal(ds.crossing_ibpa_deg.values, [c.ibpa_deg for c in b.crossings])
    np.testing.assert_array_equal(ds.crossing_growth_rate.values, [c.eigenvalue.real for c in b.crossings])
    assert ds.attrs["critical_parameter"] == b.critical_parameter
    # the case's crossings, incl. some whose refinement stops (flagged, an estimate with no root)
    assert len(b.crossings) >= 3 and all(c.converged or np.isnan(c.frequency_hz) for c in b.crossings)
    rows = (out / "summary.csv").read_text().splitlines()
    assert len(rows) == 1 + 17 * 5 * 2  # one per root


def test_boundary_run_with_a_failed_point_exits_0_and_warns(tmp_path):
    f = tmp_path / "sweep.toml"
    f.write_text(edit(BOUNDARY, "values = [4000.0, 6000.0, 8000.0, 10000.0]",
                      "values = [4000.0, 6000.0, 8000.0, 60000.0]"))
    r = cli("run", f, "-o", tmp_path / "out")
    assert r.returncode == 0, r.stderr
    warn = [ln for ln in r.stderr.splitlines() if "warning" in ln]
    assert len(warn) == 1 and "rpm = 60000" in warn[0], r.stderr
    assert "Traceback" not in r.stderr
    assert (tmp_path / "out" / "stability_map.png").exists()


def _read_all(fd, timeout=120.0):
    out = b""
    while True:
        r, _, _ = select.select([fd], [], [], timeout)
        if not r:
            break
        try:
            chunk = os.read(fd, 4096)
        except OSError:
            break
        if not chunk:
            break
        out += chunk
    return out.decode(errors="replace")


def test_progress_bar_on_a_terminal_and_not_in_a_pipe(tmp_path):
    f = tmp_path / "sweep.toml"
    f.write_text(BOUNDARY)
    args = [sys.executable, "-m", "turboflutter", "run", str(f), "-o", str(tmp_path / "tty"), "--no-plots"]
    pid, fd = pty.fork()
    if pid == 0:  # child: stdout and stderr are the pseudo-terminal
        os.execve(sys.executable, args, _env())
    text = _read_all(fd)
    _, status = os.waitpid(pid, 0)
    assert os.waitstatus_to_exitcode(status) == 0, text
    assert re.search(r"boundary: +\d+%\|.*\| [0-4]/4 \[", text), text  # tqdm's bar: n/total points
    r = cli("run", f, "-o", tmp_path / "pipe", "--no-plots")
    assert r.returncode == 0
    assert "/4 [" not in r.stderr and "\r" not in r.stderr, r.stderr
    pid, fd = pty.fork()
    if pid == 0:
        os.execve(sys.executable, args + ["--quiet"], _env())
    text = _read_all(fd)
    os.waitpid(pid, 0)
    assert "/4 [" not in text, text
