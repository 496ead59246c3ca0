"""Running a case's tasks on a Dask cluster (``Case.run(client=...)``, ``turboflutter run --dask``).

The case travels once (scattered to every worker); each task is ``run_chunk(case, chunk)``, a pure
function of the case and the chunk, so a task lost with a worker is recomputed by the scheduler
with the same result, and the assembled Dataset equals a local run's bit for bit (whatever the
number of workers or the order in which tasks finish).  See docs/dask.md.
"""

from __future__ import annotations

import sys

from . import _run

INSTALL_HINT = "Dask is not installed: pip install 'turboflutter[dask]' (dask[distributed])"


def _distributed():
    try:
        import dask.distributed as dd
    except ImportError:
        raise RuntimeError(INSTALL_HINT) from None
    return dd


def run(case, client, threads: int = 1, progress=None, samples_per_chunk: int = 1):
    """Submit the case's chunks to ``client``; Ctrl-C cancels the submitted tasks."""
    dd = _distributed()
    tasks = _run.chunks(case, samples_per_chunk=samples_per_chunk)
    remote_case = client.scatter(case, broadcast=True)
    futures = [client.submit(_run.run_chunk, remote_case, c, threads, key=f"turboflutter-{case.sha256[:16]}-{i}",
                             pure=False) for i, c in enumerate(tasks)]
    index = {f.key: i for i, f in enumerate(futures)}
    slices = [None] * len(tasks)
    bar = _run.progress_bar(progress, len(tasks), f"{case.spec.analysis['type']} (dask)")
    try:
        for fut in dd.as_completed(futures):
            slices[index[fut.key]] = _result(fut, tasks[index[fut.key]])
            if bar is not None:
                bar.update(1)
    except KeyboardInterrupt:
        client.cancel(futures)
        raise
    finally:
        if bar is not None:
            bar.close()
    return _run.assemble(case, tasks, slices, dict(threads=threads, dask=str(client.scheduler.address)))


def _result(fut, chunk):
    """A task's slice; a task that raised anyway (an unexpected exception type, a worker lost more
    often than the scheduler allows) records its points as failed."""
    try:
        return fut.result()
    except Exception as e:  # noqa: BLE001  (recorded like a local failure)
        return dict(error=_run._one_line(f"{type(e).__name__}: {e}"))


def _local_cluster(dd, n: int):
    """A LocalCluster of n single-threaded worker processes that ignore SIGINT: Ctrl-C on a
    terminal reaches the whole process group, and only this process should act on it (cancel the
    tasks, close the cluster); the workers inherit the ignored signal from the process that spawns
    them."""
    import logging
    import signal

    def start():  # Dask's own log lines: errors only (its warnings are about its internals)
        return dd.LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None,
                               silence_logs=logging.ERROR)

    try:
        previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    except ValueError:  # not the main thread: leave the signals as they are
        return start()
    try:
        return start()
    finally:
        signal.signal(signal.SIGINT, previous)


def _quiet_teardown():
    """After Ctrl-C the scheduler and client report the comms closed under them: not news."""
    import logging

    for name in ("distributed", "tornado", "asyncio"):
        logging.getLogger(name).setLevel(logging.CRITICAL + 1)


def run_cli(case, address: str, threads: int = 1, progress=None):
    """``--dask ADDRESS`` (a scheduler) or ``--dask local:N`` (N single-threaded worker processes
    started and stopped here)."""
    dd = _distributed()
    cluster = None
    if address.startswith("local:"):
        try:
            n = int(address.split(":", 1)[1])
            if n < 1:
                raise ValueError
        except ValueError:
            raise ValueError(f"--dask local:N needs N >= 1 worker processes, got {address!r}") from None
        cluster = _local_cluster(dd, n)
        client = dd.Client(cluster)
    else:
        client = dd.Client(address, timeout=30)
    try:
        return run(case, client, threads=threads, progress=progress)
    except KeyboardInterrupt:
        _quiet_teardown()
        raise
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
        sys.stderr.flush()
