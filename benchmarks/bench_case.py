"""Benchmark of the case-file layer: `turboflutter check` and `turboflutter run` of the Table 6.1
case (wall time of the command, imports included), with the run's breakdown; with --dask, a
rpm boundary and a Monte Carlo locally vs through `--dask local:N`.

Targets: check <= 0.5 s, run of compressor_rotor.toml <= 2 s including outputs and plots; a
100-point rpm boundary of the Table 6.1 rotor through --dask local:2 <= 1.15x the local two-thread
run; the scaling of a larger boundary with the number of workers (measured).  Figures and their
log: benchmarks/README.md.

Run:  PYTHONPATH=build-dev/python python benchmarks/bench_case.py [--repeat 5] [--dask [--points 100]
      [--scaling-points 160] [--workers 1 2 3]]
"""

import argparse
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
CASE = ROOT / "examples" / "cases" / "compressor_rotor.toml"


def command(*args):
    t0 = time.perf_counter()
    r = subprocess.run([sys.executable, "-m", "turboflutter", *map(str, args)], capture_output=True, text=True,
                       env=dict(os.environ, MPLBACKEND="Agg"))
    dt = time.perf_counter() - t0
    if r.returncode != 0:
        sys.exit(f"turboflutter {' '.join(map(str, args))} failed ({r.returncode}):\n{r.stderr}")
    return dt


def timed(label, fn, repeat):
    ts = [fn() for _ in range(repeat)]
    print(f"{label:58s} median {statistics.median(ts):7.3f} s   min {min(ts):7.3f} s   ({repeat} runs)")
    return statistics.median(ts)


def breakdown():
    t0 = time.perf_counter()
    import turboflutter as tf

    t1 = time.perf_counter()
    case = tf.case.load(CASE)
    t2 = time.perf_counter()
    ds = case.run(threads=2, progress=False)
    t3 = time.perf_counter()
    from turboflutter.case._output import write_all

    with tempfile.TemporaryDirectory() as d:
        t4 = time.perf_counter()
        write_all(ds, pathlib.Path(d), plots=False)
        t5 = time.perf_counter()
        write_all(ds, pathlib.Path(d), plots=True)
        t6 = time.perf_counter()
    print(f"  in-process breakdown: import turboflutter {t1 - t0:.3f} s, load+check {t2 - t1:.3f} s, run (xarray "
          f"import included) {t3 - t2:.3f} s, nc+csv+txt {t5 - t4:.3f} s, all files with plots (matplotlib "
          f"import included) {t6 - t5:.3f} s")


def boundary_text(n_points, start=12000.0, stop=22000.0):
    """The Table 6.1 case as an rpm boundary (the range of bench_flutter's boundary)."""
    return CASE.read_text().replace('type = "pk"', f'type = "boundary"\nparameter = "rpm"\nstart = {start}\n'
                                                   f'stop = {stop}\nnum = {n_points}')


def dask_bench(repeat, n_points, samples, scaling_points, workers):
    import dask.distributed as dd

    import turboflutter as tf

    text = boundary_text(n_points)
    mc = CASE.read_text().replace('type = "pk"', f'type = "mistuned"\nsamples = {samples}\nfrequency_std = 0.01\n'
                                                 f'seed = 1')
    mc = "\n".join(ln for ln in mc.splitlines() if not ln.startswith("ibpa_deg"))
    with tempfile.TemporaryDirectory() as d:
        b = pathlib.Path(d) / "boundary.toml"
        b.write_text(text)
        m = pathlib.Path(d) / "mc.toml"
        m.write_text(mc)
        out = pathlib.Path(d) / "out"
        print(f"-- the command (wall time, imports and, with --dask, the cluster's start and stop included)")
        tl, td = [], []
        for _ in range(repeat):  # alternated, so that a change of the machine's speed hits both
            t = command("run", b, "-o", out, "--threads", "2", "--quiet", "--no-plots")
            tl.append(t)
            t = command("run", b, "-o", out, "--dask", "local:2", "--quiet", "--no-plots")
            td.append(t)
        print(f"run {n_points}-point rpm boundary, local --threads 2: {fmt(tl)}")
        print(f"run {n_points}-point rpm boundary, --dask local:2:    {fmt(td)}")
        print(f"  dask / local = {statistics.median(td) / statistics.median(tl):.2f} (target <= 1.15); "
              f"per pair: {', '.join(f'{x / y:.2f}' for x, y in zip(td, tl))}")
        if samples:
            t1 = timed(f"run {samples}-sample Monte Carlo, local --threads 2",
                       lambda: command("run", m, "-o", out, "--threads", "2", "--quiet", "--no-plots"), repeat)
            tn = timed(f"run {samples}-sample Monte Carlo, --dask local:2",
                       lambda: command("run", m, "-o", out, "--dask", "local:2", "--quiet", "--no-plots"), repeat)
            print(f"  dask local:2 / local 2 threads = {tn / t1:.2f}")

    print("-- in-process Case.run (a running cluster: its start is not counted)")
    case = tf.case.loads(text)
    start = time.perf_counter()
    with dd.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                         scheduler_kwargs={"dashboard_address": ":0"}) as cluster, dd.Client(cluster) as client:
        t_start = time.perf_counter() - start
        client.run(lambda: __import__("turboflutter.case"))  # the workers' imports
        tl, td = [], []
        for _ in range(repeat):
            t0 = time.perf_counter()
            case.run(threads=2, progress=False)
            tl.append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            case.run(client=client, progress=False)
            td.append(time.perf_counter() - t0)
    print(f"  LocalCluster(2) start {t_start:.2f} s")
    print(f"{n_points}-point boundary, Case.run(threads=2):        {fmt(tl)}")
    print(f"{n_points}-point boundary, Case.run(client) 2 workers: {fmt(td)}")
    print(f"  dask / local = {statistics.median(td) / statistics.median(tl):.2f}")

    print(f"-- scaling: {scaling_points}-point boundary, Case.run(client) with n single-threaded workers")
    big = tf.case.loads(boundary_text(scaling_points))
    from turboflutter.case import _boundary, _run

    n_chains = len(_boundary.chain_layout(len(_run.sweep_points(big.spec, None)[1])))
    t0 = time.perf_counter()
    ref = big.run(threads=1, progress=False)
    t_ref = time.perf_counter() - t0
    print(f"  {n_chains} chain tasks, {ref.sizes['crossing']} crossing tasks; Case.run(threads=1) {t_ref:.2f} s")
    for n in workers:
        with dd.LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None,
                             scheduler_kwargs={"dashboard_address": ":0"}) as cluster, dd.Client(cluster) as client:
            client.run(lambda: __import__("turboflutter.case"))
            t0 = time.perf_counter()
            big.run(client=client, progress=False)
            t = time.perf_counter() - t0
        print(f"  {n} worker(s): {t:.2f} s, speed-up over threads=1 {t_ref / t:.2f}")


def fmt(ts):
    return f"median {statistics.median(ts):7.3f} s   min {min(ts):7.3f} s   ({len(ts)} runs: " + \
        ", ".join(f"{t:.2f}" for t in ts) + ")"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--dask", action="store_true")
    ap.add_argument("--points", type=int, default=100)
    ap.add_argument("--samples", type=int, default=0, help="a Monte Carlo of this many samples too (0: none)")
    ap.add_argument("--scaling-points", type=int, default=160)
    ap.add_argument("--workers", type=int, nargs="+", default=[1, 2, 3])
    a = ap.parse_args()
    import turboflutter as tf

    print(f"turboflutter {tf.__version__}, {os.cpu_count()} CPUs, Python {sys.version.split()[0]}")
    tc = timed("turboflutter check compressor_rotor.toml", lambda: command("check", CASE), a.repeat)
    with tempfile.TemporaryDirectory() as d:
        tr = timed("turboflutter run compressor_rotor.toml --threads 2 (+ files, plots)",
                   lambda: command("run", CASE, "-o", pathlib.Path(d) / "out", "--threads", "2", "--quiet"), a.repeat)
    print(f"  targets: check {tc:.3f} s <= 0.5 s: {'met' if tc <= 0.5 else 'NOT met'}; run {tr:.3f} s <= 2 s: "
          f"{'met' if tr <= 2.0 else 'NOT met'}")
    breakdown()
    if a.dask:
        dask_bench(max(1, a.repeat // 2), a.points, a.samples, a.scaling_points, a.workers)


if __name__ == "__main__":
    main()
