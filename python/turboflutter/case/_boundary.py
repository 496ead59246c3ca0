"""A flutter boundary as independent tasks (``Case.run(client=...)``).

The library's ``flutter_boundary`` (src/flutter/boundary.cpp) in its three steps, each a pure
function: (1) the continuation chains of the sweep (``min(8, n // 8)`` consecutive valid points,
at least 1; a layout fixed by the number of points), one task each; (2) on the client, the MAC
tracking of the modes along the sweep (``track_sweep``); (3) the refinement of each sign change of
``Re s``, one task each.  The steps repeat the library's operations in the same order (the same
``pk`` calls, starts, MAC matrices and assignments), so the assembled slice equals the one of a
local run, which calls ``flutter_boundary``, bit for bit.  Tasks return plain arrays and strings.
"""

from __future__ import annotations

import math
from typing import Callable, List, Optional, Sequence

import numpy as np

from . import _spec

MAX_CHAIN, MIN_CHAINS = 8, 8  # boundary.cpp: kMaxChain, kMinChains
_KDEG = 57.29577951308232  # degrees per radian, as the binding converts Crossing.ibpa


def chain_layout(n: int) -> List[range]:
    """The continuation chains of ``n`` sweep points (positions among the valid points)."""
    length = max(1, min(MAX_CHAIN, n // MIN_CHAINS))
    return [range(j0, min(n, j0 + length)) for j0 in range(0, n, length)]


def _prec(x: float) -> str:
    """A float as the library writes it in messages (shortest round trip, no trailing '.0')."""
    s = repr(float(x))
    return s[:-2] if s.endswith(".0") else s


def _pk_args(spec):
    """The p-k options of flutter_boundary(**case options), converted as the library does."""
    from .. import _args

    o = spec.options
    return dict(tol=_args.real(o.get("tol", 1e-8), "tol"), max_iter=_args.integer(o.get("max_iter", 50), "max_iter"),
                secant=True, selection=_args.text(o.get("selection", "frequency"), "selection"),
                aero=_args.aero(o.get("aero")), n_points=_args.n_points(o.get("n_points")),
                kernel=_args.text(o.get("kernel", "auto"), "kernel"))


def _builder(spec, group) -> Callable[[float], object]:
    """The core BladeModel at a sweep value, built as flutter_boundary's builder builds it."""
    from .. import flutter as fl

    model, par = _spec.boundary_model(spec, group)
    if isinstance(model, fl.RotorBlade):  # sweep_builder(RotorBlade): a copy with one field replaced
        base = model._c

        def build(v):
            c = fl._c.RotorBlade(base.strips, base.structure)
            p = c.strips
            setattr(p, par, float(v))
            c.strips = p
            return c.model()
        return build
    return lambda v: model(v)._c


def chain_cost(spec, group, values: Sequence[float]) -> float:
    """An estimate of a chain task's cost, to submit the costly chains first: the summed LINSUB
    cost estimates (``linsub_cost_estimate``) of the strips at the blade's structural frequencies,
    at the chain's first and last values.  0 where a model cannot be built."""
    build = _builder(spec, group)
    total = 0.0
    for v in {values[0], values[-1]}:
        try:
            m = build(v)
            st = m.structure
            lam = np.linalg.eigvals(np.linalg.solve(np.asarray(st.mass), np.asarray(st.stiffness)))
            omega = np.sqrt(np.abs(lam.real))
            for s in m.strips:
                for w in omega:
                    total += _strip_cost(s, float(w))
        except (ValueError, RuntimeError, ArithmeticError, np.linalg.LinAlgError):
            continue
    return total


def _strip_cost(strip, omega: float) -> float:
    from .. import cascade

    return cascade.linsub_cost_estimate(strip.gap_chord, math.degrees(strip.stagger), strip.mach,
                                        max(omega * strip.chord / strip.velocity, 1e-6))


def _ibpa(spec, ibpa_index) -> List[float]:
    from ..flutter import _ibpa_rad

    return _ibpa_rad(spec.ibpa_deg[list(ibpa_index)])


def _point(r) -> dict:
    """A PkResult's arrays, with what the tracking and the refinement need."""
    mf = r.mass_factor
    return dict(eigenvalues=np.asarray(r.eigenvalues), damping_ratio=np.asarray(r.damping_ratio),
                frequency_hz=np.asarray(r.frequency_hz), reduced_frequency=np.asarray(r.reduced_frequency),
                converged=np.asarray(r.converged, dtype=bool), iterations=np.asarray(r.iterations),
                messages=[[str(m) for m in row] for row in r.messages], eigenvectors=np.asarray(r.eigenvectors),
                mass_factor=None if mf is None else np.asarray(mf), n_modes=int(r.n_modes))


def _continuation_start(sweep, values, j0, j, n_ibpa, pm) -> np.ndarray:
    """boundary.cpp continuation_start: per IBPA and branch, the Lagrange extrapolation of the
    branch's converged frequencies at up to three of the latest points of the chain.  ``sweep[q]``:
    (n_modes, start_mode, converged, eigenvalues) of the chain's point q."""
    start = np.full((n_ibpa, pm), np.nan)
    for i in range(n_ibpa):
        for b in range(pm):
            xs, ws = [], []
            for q in range(j - 1, j0 - 1, -1):
                if len(xs) == 3:
                    break
                n_modes, sm, conv, ev = sweep[q]
                if n_modes != pm:
                    break
                c = [c for c in range(pm) if sm[i, c] == b]
                if not c or not conv[i, c[-1]]:
                    break
                xs.append(values[q])
                ws.append(float(ev[i, c[-1]].imag))
            if not xs:
                continue
            w = 0.0
            for a in range(len(xs)):
                lag = 1.0
                for e in range(len(xs)):
                    if e != a:
                        lag *= (values[j] - xs[e]) / (xs[a] - xs[e])
                w += lag * ws[a]
            start[i, b] = w if (math.isfinite(w) and w > 0) else ws[0]
    return start


def chain(case, group, ibpa_index: Sequence[int], points: Sequence[int], chain_points: Sequence[int],
          threads: int = 1) -> dict:
    """Task (1): p-k along one continuation chain.  ``points``: the sweep's valid value indices
    (in order), ``chain_points``: positions in ``points`` of this chain.  Returns ``points`` (the
    value indices computed) and one array dict per point, or ``error``."""
    from .. import flutter as fl

    from ._run import _one_line

    spec = case.spec
    try:
        values = [float(spec.values[j]) for j in points]
        build, ib, kw = _builder(spec, group), _ibpa(spec, ibpa_index), _pk_args(spec)
        sweep, state = {}, {}
        j0 = chain_points[0]
        for j in chain_points:
            m = build(values[j])
            pm = m.n_modes
            if j == j0 or state[j - 1][0] != pm:
                r = fl._c.pk(m, ib, threads=threads, track=True, **kw)
            else:
                start = _continuation_start(state, values, j0, j, len(ib), pm)
                r = fl._c.pk(m, ib, threads=threads, track=True, start_frequency=start, **kw)
                if not r.all_converged:  # boundary.cpp: solve again from pk's own starts, keep the better
                    own = fl._c.pk(m, ib, threads=threads, track=True, **kw)
                    if np.count_nonzero(own.converged) > np.count_nonzero(r.converged):
                        r = own
            sweep[j] = r
            state[j] = (r.n_modes, np.asarray(r.start_mode), np.asarray(r.converged), np.asarray(r.eigenvalues))
        return dict(error="", points=[points[j] for j in chain_points], results=[_point(sweep[j]) for j in chain_points])
    except (ValueError, RuntimeError, ArithmeticError) as e:
        return dict(error=_one_line(e))


def _weighted(factor, v: np.ndarray) -> np.ndarray:
    """common.hpp mac_coordinates: L^T v (columns of v), or v when there is no factor of its size;
    the products summed over the inner index in increasing order."""
    v = np.asarray(v, dtype=complex)
    if factor is None or factor.shape != (v.shape[0], v.shape[0]):
        return v
    f = factor.astype(complex)
    out = np.zeros_like(v)
    for k in range(v.shape[0]):
        out = out + np.multiply.outer(f[:, k], v[k]) if v.ndim == 2 else out + f[:, k] * v[k]
    return out


def track(sweep: List[dict]) -> None:
    """Step (2), tracking.cpp track_sweep on the arrays: for every IBPA, mode k at point j + 1 is
    the root best matching mode k at point j (mass-weighted MAC, one-to-one)."""
    from .. import flutter as fl

    keys = ("eigenvalues", "damping_ratio", "frequency_hz", "reduced_frequency", "converged", "iterations",
            "eigenvectors")
    for j in range(1, len(sweep)):
        if sweep[j]["n_modes"] != sweep[0]["n_modes"]:
            raise ValueError(f"results[{j}] must have the IBPAs and modes of results[0] (track_sweep follows "
                             "each IBPA's modes from point to point)")
        prev_r, r = sweep[j - 1], sweep[j]
        p = r["n_modes"]
        for i in range(r["eigenvalues"].shape[0]):
            prev = np.eye(p, dtype=complex)  # vectors_of with the identity as fallback
            for k in range(p):
                e = prev_r["eigenvectors"][i, k]
                if np.all(np.isfinite(e)):
                    prev[:, k] = _weighted(prev_r["mass_factor"], e)
            cand = np.zeros((p, p), dtype=complex)
            for k in range(p):
                cand[:, k] = _weighted(r["mass_factor"], r["eigenvectors"][i, k])
            perm = list(fl._c.assign_max(fl._c.mac_matrix(prev, cand)))
            for key in keys:
                r[key][i] = r[key][i][perm]
            r["messages"][i] = [r["messages"][i][q] for q in perm]


def _vectors(rows, fallback) -> np.ndarray:
    """boundary.cpp's root_vectors: column k is rows[k] (a root's eigenvector) where it is finite,
    else column k of ``fallback`` (an unconverged root has a NaN vector)."""
    out = np.array(fallback, dtype=complex)
    for k in range(out.shape[1]):
        v = np.asarray(rows[k])
        if v.shape == (out.shape[0],) and np.all(np.isfinite(v)):
            out[:, k] = v
    return out


def crossing_jobs(sweep: List[dict], values: List[float]) -> List[dict]:
    """The sign changes of Re s between consecutive converged roots of a tracked mode (a point
    where the root did not converge in between is skipped: the bracket spans it), in the order of
    boundary.cpp (IBPA, mode, point), each with what its refinement needs."""
    jobs = []
    n_ib, p = sweep[0]["eigenvalues"].shape
    for i in range(n_ib):
        for k in range(p):
            last = None  # latest point with a converged root
            for j in range(len(sweep)):
                b = sweep[j]
                if not b["converged"][i, k]:
                    continue
                if last is not None:
                    a = sweep[last]
                    fa, fb = float(a["eigenvalues"][i, k].real), float(b["eigenvalues"][i, k].real)
                    if (fa < 0 and fb >= 0) or (fa > 0 and fb <= 0):
                        jobs.append(dict(ibpa_index=i, mode=k, a=values[last], b=values[j],
                                         ra=(complex(a["eigenvalues"][i, k]), float(a["frequency_hz"][i, k])),
                                         rb=(complex(b["eigenvalues"][i, k]), float(b["frequency_hz"][i, k])),
                                         ref=_vectors(a["eigenvectors"][i], np.eye(p, dtype=complex)),
                                         mass_factor=a["mass_factor"]))
                last = j
    return jobs


def refine(case, group, ibpa_index: Sequence[int], job: dict, threads: int = 1) -> dict:
    """Task (3): boundary.cpp's refinement of one crossing (Illinois regula falsi, bisection when
    it stalls; the mode at each trial point identified by MAC against the bracket)."""
    from .. import flutter as fl

    from ._run import _one_line

    spec = case.spec
    try:
        build, kw = _builder(spec, group), _pk_args(spec)
        xtol = float(spec.analysis.get("xtol", 1e-6))
        max_refine = int(spec.analysis.get("max_refine", 60))
        ibpa = _ibpa(spec, ibpa_index)[job["ibpa_index"]]
        mode = job["mode"]
        a, b = job["a"], job["b"]
        (ea, ha), (eb, hb) = job["ra"], job["rb"]
        fa, fb = ea.real, eb.real
        direction = 1 if (fb - fa) * (b - a) > 0 else -1
        width0 = abs(b - a)
        ref = np.array(job["ref"], dtype=complex)
        p = ref.shape[1]
        ref_w = _weighted(job["mass_factor"], ref)
        best, xbest = ((ea, ha), a) if abs(fa) < abs(fb) else ((eb, hb), b)
        side, converged, message, iterations = 0, False, "", 0
        if fb == 0.0:
            best, xbest, converged = (eb, hb), b, True
        it = 1
        while it <= max_refine and not converged:
            x = b - fb * (b - a) / (fb - fa)
            if not math.isfinite(x) or (x - a) * (x - b) >= 0:
                x = 0.5 * (a + b)
            r = fl._c.pk(build(x), [ibpa], threads=threads, track=True, **kw)
            iterations = it
            vec = np.asarray(r.eigenvectors)[0]
            mf = r.mass_factor
            mf = None if mf is None else np.asarray(mf)
            cand = np.zeros((p, p), dtype=complex)
            for k in range(p):
                if vec.shape[1] == p and np.all(np.isfinite(vec[k])):
                    cand[:, k] = vec[k]
            perm = list(fl._c.assign_max(fl._c.mac_matrix(ref_w, _weighted(mf, cand))))
            q = perm[mode]
            if not bool(r.converged[0, q]):
                message = f"refinement stopped: p-k not converged at parameter = {_prec(x)}: {r.messages[0][q]}"
                break
            ref = _vectors(np.array([vec[perm[k]] for k in range(p)]), ref)
            ref_w = _weighted(mf, ref)
            ex = complex(r.eigenvalues[0, q])
            fx = ex.real
            best, xbest = (ex, float(r.frequency_hz[0, q])), x
            if fx == 0.0:
                a = b = x
                converged = True
                break
            if (fx > 0) == (fb > 0):  # x replaces b; a retained (Illinois: halve fa if retained twice)
                if side == -1:
                    fa *= 0.5
                side = -1
            else:
                a, fa, side = b, fb, 1
            b, fb = x, fx
            if abs(b - a) <= xtol * width0 or abs(fx) <= 1e-12 * abs(ex):
                converged = True
            it += 1
        lo, hi = min(a, b), max(a, b)
        if not converged and not message:
            message = f"bracket not reduced to xtol within max_refine = {max_refine} p-k solves"
        if not converged:
            # boundary.cpp: the crossing lies in the last bracket (Re s of opposite signs at its
            # ends): the linear interpolation of Re s there, flagged, and no root
            with np.errstate(all="ignore"):
                xi = a - fa * (b - a) / (fb - fa) if fb != fa else math.nan
            xbest = xi if math.isfinite(xi) and lo <= xi <= hi else 0.5 * (lo + hi)
            best = (complex(math.nan, math.nan), math.nan)
            message += f" (parameter: the linear interpolation of Re s in the bracket [{_prec(lo)}, {_prec(hi)}])"
        return dict(error="", crossing=dict(parameter=float(xbest), ibpa_deg=float(ibpa * _KDEG), mode=int(mode),
                                            growth_rate=float(best[0].real), frequency_hz=float(best[1]),
                                            direction=int(direction), converged=bool(converged),
                                            message=str(message), iterations=iterations))
    except (ValueError, RuntimeError, ArithmeticError) as e:
        return dict(error=_one_line(e))


Mapper = Callable[[Callable, List[tuple]], List[dict]]


def prepare(case, chunks) -> list:
    """Per chunk: (messages of the invalid sweep points, indices of the valid ones)."""
    from ._run import sweep_points

    return [sweep_points(case.spec, c.group) for c in chunks]


def n_chains(prep) -> int:
    """The number of chain tasks (the first step) of a prepared boundary."""
    return sum(len(chain_layout(len(ok))) for _, ok in prep if len(ok) >= 2)


def run(case, chunks, mapper: Mapper, threads: int = 1, prep=None) -> List[dict]:
    """The boundary slices of ``chunks`` (one per nodal-diameter group, as _run.chunks gives them),
    computed by ``mapper(fn, [args, ...]) -> [fn(case, *args), ...]`` (in order; any executor);
    ``prep``: :func:`prepare`'s result, if the caller has it."""
    spec = case.spec
    prep = prepare(case, chunks) if prep is None else prep
    chain_args, costs = [], []
    for g, c in enumerate(chunks):
        errors, ok = prep[g]
        if len(ok) >= 2:
            for ch in chain_layout(len(ok)):
                chain_args.append((g, (c.group, c.index, tuple(ok), tuple(ch), threads)))
                costs.append(chain_cost(spec, c.group, [float(spec.values[ok[j]]) for j in ch]))
    # handed to the mapper costliest first (an executor starts them in that order; the results
    # are put back by position, so the order changes nothing in them)
    order = sorted(range(len(chain_args)), key=lambda i: -costs[i])
    done: List[dict] = [dict()] * len(chain_args)
    if chain_args:
        for i, res in zip(order, mapper(chain, [chain_args[i][1] for i in order])):
            done[i] = res
    sweeps = [dict() for _ in chunks]
    errs: List[Optional[str]] = [None] * len(chunks)
    for (g, _), res in zip(chain_args, done):
        if res.get("error"):
            errs[g] = errs[g] or res["error"]
            continue
        for j, pt in zip(res["points"], res["results"]):
            sweeps[g][j] = pt
    refine_args, refine_of = [], []
    tracked = [None] * len(chunks)
    for g, c in enumerate(chunks):
        errors, ok = prep[g]
        if len(ok) < 2 or errs[g]:
            continue
        sw = [sweeps[g][j] for j in ok]
        try:
            track(sw)
        except ValueError as e:
            errs[g] = str(e)
            continue
        tracked[g] = sw
        for job in crossing_jobs(sw, [float(spec.values[j]) for j in ok]):
            refine_args.append((c.group, c.index, job, threads))
            refine_of.append(g)
    refined = mapper(refine, refine_args) if refine_args else []
    crossings = [[] for _ in chunks]
    for g, res in zip(refine_of, refined):
        if res.get("error"):
            errs[g] = errs[g] or res["error"]
        else:
            crossings[g].append(res["crossing"])
    return [_slice(spec, c, prep[g], tracked[g], crossings[g], errs[g]) for g, c in enumerate(chunks)]


def _slice(spec, chunk, prep, sweep, crossings, error) -> dict:
    """The slice _run._boundary_chunk returns for the same group."""
    from ._run import empty_boundary_slice

    if error:
        return dict(error=error)
    errors, ok = prep
    out = empty_boundary_slice(spec, chunk, errors)
    par = spec.analysis["parameter"]
    if len(ok) < 2:
        for j in ok:
            errors[j] = f"{par} = {spec.values[j]:g}: fewer than two valid sweep points, not computed"
        return out
    for j, d in zip(ok, sweep):
        for k in ("eigenvalues", "damping_ratio", "frequency_hz", "reduced_frequency", "converged", "iterations"):
            out[k][j] = d[k]
        out["messages"][j] = d["messages"]
    out["crossings"] = [{k: v for k, v in x.items() if k != "iterations"} for x in crossings]
    onset = [x["parameter"] for x in crossings if x["direction"] > 0]
    out["critical_parameter"] = float(min(onset)) if onset else float("nan")
    return out
