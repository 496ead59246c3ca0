"""Case runs on a Dask LocalCluster equal local runs bit for bit, also when a worker process is
killed while tasks are in flight; the CLI's --dask local:2 writes the same files."""

import os
import signal
import sys
import threading
import time

import numpy as np
import pytest

import turboflutter as tf

from test_case import BOUNDARY, CROSSING, MISTUNED, edit

distributed = pytest.importorskip("dask.distributed")

MC = edit(edit(MISTUNED, "n_blades = 20", "n_blades = 8"), "samples = 3", "samples = 24")


def _equal(a, b):
    assert set(a.data_vars) == set(b.data_vars)
    for k in a.data_vars:
        va, vb = a[k].values, b[k].values
        if va.dtype.kind == "f":
            np.testing.assert_array_equal(va, vb, err_msg=k)
        else:
            assert (va == vb).all(), k


@pytest.fixture(scope="module")
def client():
    env = {"PYTHONPATH": os.pathsep.join([os.path.dirname(os.path.dirname(tf.__file__))]
                                         + os.environ.get("PYTHONPATH", "").split(os.pathsep))}
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                                  scheduler_kwargs={"dashboard_address": ":0"}, env=env) as cluster, distributed.Client(cluster) as c:
        yield c


# a boundary of 6 continuation chains with crossings (some not converged)
LONG_BOUNDARY = edit(CROSSING, "num = 17", "num = 48")


def test_monte_carlo_and_boundary_on_dask_equal_local(client):
    for text in (MC, BOUNDARY, CROSSING):
        case = tf.case.loads(text)
        _equal(case.run(client=client, progress=False), case.run(progress=False))
    ds = tf.case.loads(CROSSING).run(client=client, progress=False)
    # the case has crossings and at least one whose refinement stops (a root goes non-oscillatory
    # inside its bracket): that one is an estimate inside the bracket, with no root
    assert ds.sizes["crossing"] >= 3 and not ds.crossing_converged.values.all()
    assert np.all(np.isnan(ds.crossing_growth_rate.values[~ds.crossing_converged.values]))
    # samples whose draw is invalid (a stiffness deviation <= -100 %) are failed points, as locally
    case = tf.case.loads(edit(MC, "frequency_std = 0.02", "stiffness_std = 0.6"))
    ds = case.run(client=client, progress=False)
    _equal(ds, case.run(progress=False))
    assert (ds.status.values == "failed").any() and (ds.status.values == "ok").any()
    assert all("<= -100 %" in m for m in ds.message.values[ds.status.values == "failed"])


def test_the_same_case_run_again_on_one_client_equals_the_local_run(client):
    # each run scatters the case under a key of its own: the release of one run's copy (its future
    # collected) cannot take the data from under the next run's tasks
    case = tf.case.loads(BOUNDARY)
    ref = case.run(progress=False)
    for _ in range(3):
        ds = case.run(client=client, progress=False)
        assert (ds.status.values == "ok").all()
        _equal(ds, ref)
        del ds


def _kill_a_busy_worker(client, killed):
    """SIGKILL the process of the first worker seen running one of the run's tasks."""
    pids = client.run(os.getpid)
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        busy = [w for w, keys in client.processing().items() if any(str(k).startswith("turboflutter-") for k in keys)]
        if busy:
            os.kill(pids[busy[0]], signal.SIGKILL)
            killed.append(pids[busy[0]])
            return
        time.sleep(0.01)


@pytest.mark.parametrize("text", [MC, LONG_BOUNDARY], ids=["monte_carlo", "boundary"])
def test_a_killed_worker_loses_no_point(client, text):
    case = tf.case.loads(text)
    local = case.run(progress=False)
    killed = []
    t = threading.Thread(target=_kill_a_busy_worker, args=(client, killed))
    t.start()
    ds = case.run(client=client, progress=False)
    t.join()
    assert killed
    assert killed[0] not in client.run(os.getpid).values()  # the worker was replaced
    _equal(ds, local)
    assert (ds.status.values == "ok").all()
    client.wait_for_workers(2, timeout=60)


@pytest.mark.parametrize("text", [edit(MC, "samples = 24", "samples = 4"), CROSSING], ids=["monte_carlo", "boundary"])
def test_cli_dask_local_2_writes_the_same_files(tmp_path, text):
    import xarray as xr

    from test_cli import cli

    f = tmp_path / "case.toml"
    f.write_text(text)
    r1 = cli("run", f, "-o", tmp_path / "local", "--quiet")
    r2 = cli("run", f, "-o", tmp_path / "dask", "--quiet", "--dask", "local:2")
    assert r1.returncode == 0 and r2.returncode == 0, r2.stderr
    assert r1.stderr == r2.stderr  # the same warning lines (the crossing that did not converge)
    a = xr.load_dataset(tmp_path / "local" / "results.nc", engine="h5netcdf")
    b = xr.load_dataset(tmp_path / "dask" / "results.nc", engine="h5netcdf")
    _equal(a, b)
    provenance = {"run_options"}  # threads and the scheduler's address
    assert {k: v for k, v in a.attrs.items() if k not in provenance} == \
        {k: v for k, v in b.attrs.items() if k not in provenance}
    assert (tmp_path / "local" / "summary.csv").read_text() == (tmp_path / "dask" / "summary.csv").read_text()
    assert (tmp_path / "local" / "flutter_summary.txt").read_text() == \
        (tmp_path / "dask" / "flutter_summary.txt").read_text()
    assert sorted(p.name for p in (tmp_path / "local").iterdir()) == sorted(p.name for p in (tmp_path / "dask").iterdir())


def _descendants(root):
    """Every process below ``root`` (from /proc)."""
    parent = {}
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                with open(f"/proc/{d}/stat") as f:
                    parent[int(d)] = int(f.read().rsplit(")", 1)[1].split()[1])
            except (OSError, ValueError, IndexError):
                pass
    out, front = set(), {root}
    while front:
        front = {p for p, pp in parent.items() if pp in front} - out
        out |= front
    return out


def _alive(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


@pytest.mark.skipif(not os.path.isdir("/proc"), reason="needs /proc to find the worker processes")
def test_ctrl_c_cancels_and_closes_the_cluster_the_command_started(tmp_path):
    import pty
    import re
    import select

    from test_cli import _env, _read_all

    f = tmp_path / "mc.toml"
    f.write_text(edit(MC, "samples = 24", "samples = 400"))
    args = [sys.executable, "-m", "turboflutter", "run", str(f), "-o", str(tmp_path / "out"), "--dask", "local:2"]
    pid, fd = pty.fork()
    if pid == 0:  # child: a terminal, as when a user presses Ctrl-C
        signal.signal(signal.SIGINT, signal.SIG_DFL)  # a test runner started in the background ignores SIGINT
        os.execve(sys.executable, args, _env())
    out, seen, t0 = b"", set(), time.monotonic()
    while time.monotonic() - t0 < 120 and not re.search(rb"\(dask\).*\d+/400", out):
        if select.select([fd], [], [], 0.2)[0]:
            try:
                out += os.read(fd, 4096)
            except OSError:
                break
        seen |= _descendants(pid)
    assert re.search(rb"\(dask\).*\d+/400", out), out  # the cluster's progress, counted in tasks
    assert len(seen) >= 2, seen  # the worker processes
    os.killpg(pid, signal.SIGINT)  # Ctrl-C: SIGINT to the terminal's foreground process group
    text = out.decode(errors="replace") + _read_all(fd, timeout=60.0)
    _, status = os.waitpid(pid, 0)
    assert os.waitstatus_to_exitcode(status) == 1, text
    assert "turboflutter: interrupted" in text and "Traceback" not in text, text
    assert not (tmp_path / "out" / "results.nc").exists()
    deadline = time.monotonic() + 20
    while time.monotonic() < deadline and any(_alive(p) for p in seen):
        time.sleep(0.2)
    assert not [p for p in seen if _alive(p)], "worker processes left running"


def test_the_case_is_scattered_once_and_every_task_gets_it(client, monkeypatch):
    case = tf.case.loads(MC)
    scattered, submitted = [], []
    scatter, submit = client.scatter, client.submit

    def counting_scatter(data, *a, **k):
        scattered.append(data)
        return scatter(data, *a, **k)

    def counting_submit(fn, *args, **k):
        submitted.append(args[0])
        return submit(fn, *args, **k)

    monkeypatch.setattr(client, "scatter", counting_scatter)
    monkeypatch.setattr(client, "submit", counting_submit)
    case.run(client=client, progress=False)
    assert len(scattered) == 1 and scattered[0] is case
    assert len(submitted) == len(tf.case.chunks(case)) > 1
    assert all(s is submitted[0] for s in submitted)  # one future of the case, not the case itself
    assert not isinstance(submitted[0], tf.case.Case)


def test_results_do_not_depend_on_the_order_tasks_finish_in():
    from turboflutter.case import _run

    for text in (MC, BOUNDARY):
        case = tf.case.loads(text)
        tasks = tf.case.chunks(case)
        order = np.random.default_rng(3).permutation(len(tasks))
        slices = [None] * len(tasks)
        for i in order:  # computed in a shuffled order, assembled by position
            slices[i] = tf.case.run_chunk(case, tasks[i])
        _equal(_run.assemble(case, tasks, slices, dict(threads=1)), case.run(progress=False))


def test_without_dask_the_command_says_how_to_get_it(tmp_path):
    from test_cli import _env

    block = tmp_path / "no_dask"
    (block / "dask").mkdir(parents=True)
    (block / "dask" / "__init__.py").write_text("raise ImportError(\"No module named 'dask'\")\n")
    f = tmp_path / "mc.toml"
    f.write_text(edit(MC, "samples = 24", "samples = 2"))
    env = _env()
    env["PYTHONPATH"] = os.pathsep.join([str(block), env["PYTHONPATH"]])
    import subprocess

    r = subprocess.run([sys.executable, "-m", "turboflutter", "run", str(f), "-o", str(tmp_path / "out"), "--dask",
                        "local:2"], capture_output=True, text=True, env=env)
    assert r.returncode == 1, r.stderr
    assert "pip install 'turboflutter[dask]'" in r.stderr and "Traceback" not in r.stderr, r.stderr
    assert not (tmp_path / "out").exists()
