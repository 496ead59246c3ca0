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


def _mapper(client, remote_case, prefix: str, bar):
    """``mapper(fn, [args, ...])``: one task ``fn(case, *args)`` per entry, the results in order;
    Ctrl-C cancels the submitted tasks."""
    dd = _distributed()
    calls = [0]

    def mapper(fn, args_list):
        calls[0] += 1
        futures = [client.submit(fn, remote_case, *a, key=f"{prefix}-{calls[0]}-{i}", pure=False)
                   for i, a in enumerate(args_list)]  # Dask starts them in this order (FIFO)
        index = {f.key: i for i, f in enumerate(futures)}
        out = [None] * len(futures)
        if bar is not None and calls[0] > 1:  # a later step: its tasks join the bar
            bar.total += len(futures)
            bar.refresh()
        try:
            for fut in dd.as_completed(futures):
                out[index[fut.key]] = _result(fut)
                if bar is not None:
                    bar.update(1)
        except KeyboardInterrupt:
            client.cancel(futures)
            raise
        return out
    return mapper


def run(case, client, threads: int = 1, progress=None, samples_per_chunk: int = 1):
    """Submit the case's tasks to ``client`` (a boundary: its continuation chains, then its
    crossings' refinements; see _boundary); Ctrl-C cancels the submitted tasks."""
    import uuid

    from . import _boundary

    tasks = _run.chunks(case, samples_per_chunk=samples_per_chunk)
    remote_case = client.scatter(case, broadcast=True, hash=False)  # a key of its own: a second run of
    # the same case on this client must not share (and release) the first run's data
    prefix = f"turboflutter-{case.sha256[:12]}-{uuid.uuid4().hex[:8]}"
    kind = case.spec.analysis["type"]
    prep = _boundary.prepare(case, tasks) if kind == "boundary" else None
    n_first = _boundary.n_chains(prep) if kind == "boundary" else len(tasks)
    bar = _run.progress_bar(progress, n_first, f"{kind} (dask)", unit="task")
    mapper = _mapper(client, remote_case, prefix, bar)
    try:
        if kind == "boundary":
            slices = _boundary.run(case, tasks, mapper, threads=threads, prep=prep)
        else:
            slices = mapper(_run.run_chunk, [(c, threads) for c in tasks])
    finally:
        if bar is not None:
            bar.close()
    return _run.assemble(case, tasks, slices, dict(threads=threads, dask=str(client.scheduler.address)))


def _result(fut):
    """A task's slice; a task that raised anyway (an unexpected exception type, a worker lost more
    often than the scheduler allows) records its points as failed."""
    try:
        return fut.result()
    except Exception as e:  # noqa: BLE001  (recorded like a local failure)
        return dict(error=_run._one_line(f"{type(e).__name__}: {e}"))


def _local_cluster(dd, n: int):
    """A LocalCluster of n single-threaded worker processes that ignore SIGINT: Ctrl-C on a
    terminal reaches the whole process group, and only this process should act on it (cancel the
    tasks, close the cluster); the workers inherit the ignored signal from the process that starts
    them.  On Linux the workers are forked from this process (Dask's
    ``distributed.worker.multiprocessing-method = "fork"``), which has imported Dask and the library
    already: they start in a fraction of the time of fresh interpreters (benchmarks/README.md)."""
    import logging
    import signal

    import dask

    method = "fork" if sys.platform.startswith("linux") else dask.config.get(
        "distributed.worker.multiprocessing-method", "spawn")

    def start():  # Dask's own log lines: errors only (its warnings are about its internals); no
        # dashboard, and the scheduler's HTTP endpoint on a free port (8787 may be taken)
        with dask.config.set({"distributed.worker.multiprocessing-method": method}):
            return dd.LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None,
                                   scheduler_kwargs={"dashboard_address": ":0"}, silence_logs=logging.ERROR)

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
