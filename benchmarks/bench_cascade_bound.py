"""Bounded cascade solve times: every solve inside the bound, everything else refused up front.

Draws seeded random valid cascades, asks linsub for each (allow_slow=False) and records whether
it was solved (its CPU time, one thread, and wall time) or refused (the time to the refusal).
Two samples: the slow corner of issue 19 (M 0.9-0.99, lambda 10-60, s/c 0.5-100) and the whole
input domain (s/c 0.05-100, stagger +-85 deg, M 0-0.99, lambda 0-60).  Exits 1 when a solve took
more CPU time than the bound (the bound is stated for one core of the reference machine; the wall
time on a shared machine is reported beside it).

    PYTHONPATH=build/python python benchmarks/bench_cascade_bound.py [n_corner] [n_domain]
"""
import math
import sys
import time

import numpy as np

import turboflutter as tf
from turboflutter import _core

BOUND = _core.cascade.kSolveTimeBound


def draw(rng, corner):
    if corner:
        s, m, lam = 10 ** rng.uniform(math.log10(0.5), 2.0), rng.uniform(0.9, 0.99), rng.uniform(10.0, 60.0)
    else:
        s, m, lam = 10 ** rng.uniform(math.log10(0.05), 2.0), rng.uniform(0.0, 0.99), rng.uniform(0.0, 60.0)
    return dict(gap_chord=s, stagger_deg=rng.uniform(-85.0, 85.0), mach=m, reduced_frequency=lam,
                ibpa_deg=rng.uniform(-180.0, 180.0))


def run(name, n, corner, seed):
    rng = np.random.default_rng(seed)
    solved, refused, other = [], [], []
    for _ in range(n):
        kw = draw(rng, corner)
        c0, w0 = time.thread_time(), time.perf_counter()
        try:
            tf.linsub(**kw)
            solved.append((time.thread_time() - c0, time.perf_counter() - w0, tf.linsub_cost_estimate(**kw), kw))
        except ValueError as err:
            dt = time.perf_counter() - w0
            if getattr(err, "parameter", "") == "allow_slow":
                refused.append((dt, kw))
            else:  # other refusals: a default needing > 1024 points (up front), or not verifying
                other.append((dt, err.parameter, "does not verify" in str(err)))
    cpu = np.array([x[0] for x in solved]) if solved else np.zeros(1)
    wall = np.array([x[1] for x in solved]) if solved else np.zeros(1)
    ref = np.array([x[0] for x in refused]) if refused else np.zeros(1)
    big = [x for x in solved if x[2] >= 0.1]  # the estimate's envelope where the bound matters
    ratio = np.array([x[0] / x[2] for x in big]) if big else np.zeros(1)
    oth = np.array([x[0] for x in other]) if other else np.zeros(1)
    verify = sum(1 for x in other if x[2])
    print(f"{name}: {n} cascades (seed {seed}): {len(solved)} solved, {len(refused)} refused up front "
          f"(allow_slow), {len(other)} other refusals ({verify} after the default's verification)")
    print(f"  solved: CPU median {np.median(cpu) * 1e3:.1f} ms, p99 {np.percentile(cpu, 99) * 1e3:.0f} ms, "
          f"max {cpu.max() * 1e3:.0f} ms (bound {BOUND * 1e3:.0f} ms); wall max {wall.max() * 1e3:.0f} ms; "
          f"CPU / estimate (estimates >= 0.1 s, {len(big)} solves) max {ratio.max():.2f}, median {np.median(ratio):.2f}")
    print(f"  refusals: allow_slow max {ref.max() * 1e3:.2f} ms to the ValueError; other max {oth.max() * 1e3:.0f} ms")
    return cpu.max() <= BOUND


def main():
    n_corner = int(sys.argv[1]) if len(sys.argv) > 1 else 300
    n_domain = int(sys.argv[2]) if len(sys.argv) > 2 else 300
    ok = run("slow corner (M 0.9-0.99, lambda 10-60, s/c 0.5-100)", n_corner, True, 20261225)
    ok &= run("whole domain (s/c 0.05-100, M 0-0.99, lambda 0-60)", n_domain, False, 20261226)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
