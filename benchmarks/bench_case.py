"""Benchmark of the case-file layer: `turboflutter check` and `turboflutter run` of the Table 6.1
case (wall time of the command, imports included), with the run's breakdown; with --dask, a
rpm boundary and a Monte Carlo locally vs through `--dask local:N`.

Targets (issue: case files): check <= 0.5 s, run of compressor_rotor.toml <= 2 s including outputs
and plots.  Figures and their log: benchmarks/README.md.

Run:  PYTHONPATH=build-dev/python python benchmarks/bench_case.py [--repeat 5] [--dask]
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


def dask_bench(repeat, n_points, samples):
    text = CASE.read_text().replace('type = "pk"', f'type = "boundary"\nparameter = "rpm"\nstart = 14000.0\n'
                                                     f'stop = 20000.0\nnum = {n_points}')
    mc = CASE.read_text().replace('type = "pk"', f'type = "mistuned"\nsamples = {samples}\nfrequency_std = 0.01\n'
                                                 f'seed = 1')
    mc = "\n".join(ln for ln in mc.splitlines() if not ln.startswith("ibpa_deg"))
    with tempfile.TemporaryDirectory() as d:
        b = pathlib.Path(d) / "boundary.toml"
        b.write_text(text)
        m = pathlib.Path(d) / "mc.toml"
        m.write_text(mc)
        out = pathlib.Path(d) / "out"
        tl = timed(f"run {n_points}-point rpm boundary, local --threads 2",
                   lambda: command("run", b, "-o", out, "--threads", "2", "--quiet", "--no-plots"), repeat)
        td = timed(f"run {n_points}-point rpm boundary, --dask local:2",
                   lambda: command("run", b, "-o", out, "--dask", "local:2", "--quiet", "--no-plots"), repeat)
        print(f"  dask / local = {td / tl:.2f}")
        t1 = timed(f"run {samples}-sample Monte Carlo, local --threads 2",
                   lambda: command("run", m, "-o", out, "--threads", "2", "--quiet", "--no-plots"), repeat)
        for n in (1, 2):
            tn = timed(f"run {samples}-sample Monte Carlo, --dask local:{n}",
                       lambda: command("run", m, "-o", out, "--dask", f"local:{n}", "--quiet", "--no-plots"), repeat)
            print(f"  dask local:{n} / local 2 threads = {tn / t1:.2f}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--dask", action="store_true")
    ap.add_argument("--points", type=int, default=100)
    ap.add_argument("--samples", type=int, default=16)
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
        dask_bench(max(1, a.repeat // 2), a.points, a.samples)


if __name__ == "__main__":
    main()
