"""Case runs on a Dask LocalCluster equal local runs bit for bit, also when a worker process is
killed while tasks are in flight; the CLI's --dask local:2 writes the same files."""

import os
import signal
import threading
import time

import numpy as np
import pytest

import turboflutter as tf

from test_case import BOUNDARY, MISTUNED, edit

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
                                  env=env) as cluster, distributed.Client(cluster) as c:
        yield c


def test_monte_carlo_and_boundary_on_dask_equal_local(client):
    for text in (MC, BOUNDARY):
        case = tf.case.loads(text)
        _equal(case.run(client=client, progress=False), case.run(progress=False))


def test_a_killed_worker_loses_no_point(client):
    case = tf.case.loads(MC)
    local = case.run(progress=False)
    pids = list(client.run(os.getpid).values())
    killed = []

    def kill():
        time.sleep(0.5)
        os.kill(pids[0], signal.SIGKILL)
        killed.append(pids[0])

    t = threading.Thread(target=kill)
    t.start()
    ds = case.run(client=client, progress=False)
    t.join()
    assert killed
    assert pids[0] not in client.run(os.getpid).values()  # the worker was replaced
    _equal(ds, local)
    assert (ds.status.values == "ok").all()


def test_cli_dask_local_2_writes_the_same_files(tmp_path):
    import xarray as xr

    from test_cli import cli

    f = tmp_path / "mc.toml"
    f.write_text(edit(MC, "samples = 24", "samples = 4"))
    r1 = cli("run", f, "-o", tmp_path / "local", "--quiet")
    r2 = cli("run", f, "-o", tmp_path / "dask", "--quiet", "--dask", "local:2")
    assert r1.returncode == 0 and r2.returncode == 0, r2.stderr
    a = xr.load_dataset(tmp_path / "local" / "results.nc", engine="h5netcdf")
    b = xr.load_dataset(tmp_path / "dask" / "results.nc", engine="h5netcdf")
    _equal(a, b)
    assert (tmp_path / "local" / "summary.csv").read_text() == (tmp_path / "dask" / "summary.csv").read_text()
    assert (tmp_path / "local" / "flutter_summary.txt").read_text() == \
        (tmp_path / "dask" / "flutter_summary.txt").read_text()
