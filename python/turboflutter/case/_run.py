"""Running a case: a run is a list of pure tasks ``run_chunk(case, chunk)`` whose slices (plain
NumPy arrays and strings, picklable) are assembled into one ``xarray.Dataset``.

Chunks: "pk" - one per nodal-diameter group (one group unless the modes are disk-coupled);
"boundary" - one per group (the library's flutter_boundary over that group's IBPAs and the sweep's
valid points); "mistuned" - blocks of Monte-Carlo samples (one tf.flutter.mistuned_monte_carlo of
explicit patterns per block).  A chunk that raises is recorded as
failed points with its message; the other chunks are unaffected.  Results do not depend on the
order in which chunks run or on where they run.
"""

from __future__ import annotations

import json
import math
import sys
from dataclasses import dataclass
from typing import Callable, List, Optional, Tuple

import numpy as np

from . import _forced, _spec

MAX_LISTED = 10  # failed points listed one per line; beyond, an aggregated count


@dataclass(frozen=True)
class Chunk:
    """One task of a run: ``kind`` ('pk', 'boundary', 'mistuned'), nodal-diameter ``group``
    (None: every IBPA), and ``index``: IBPA positions (pk, boundary) or sample numbers (mistuned)."""

    kind: str
    group: Optional[int]
    index: Tuple[int, ...]


def chunks(case, samples_per_chunk: int = 1) -> List[Chunk]:
    """The tasks of a run of ``case``, in a fixed order."""
    spec = case.spec
    kind = spec.analysis["type"]
    if kind == "forced":
        return [Chunk(kind, None, ())]
    if kind == "mistuned":
        n = int(spec.analysis["samples"])
        return [Chunk(kind, None, tuple(range(i, min(n, i + samples_per_chunk))))
                for i in range(0, n, samples_per_chunk)]
    out = []
    nd = spec.nodal_diameter(spec.ibpa_deg)
    for g in spec.groups():
        idx = tuple(range(spec.ibpa_deg.size)) if g is None else \
            tuple(int(i) for i in np.flatnonzero([spec.group_key(n) == g for n in nd]))
        out.append(Chunk(kind, g, idx))
    return out


def _pk_options(spec, threads):
    o = dict(spec.options)
    o["threads"] = threads
    return o


def _boundary_options(spec, threads):
    o = _pk_options(spec, threads)
    for k in ("xtol", "max_refine"):
        if k in spec.analysis:
            o[k] = spec.analysis[k]
    return o


def _roots(r) -> dict:
    """A PkResult's arrays (no eigenvectors)."""
    return dict(eigenvalues=np.asarray(r.eigenvalues), damping_ratio=np.asarray(r.damping_ratio),
                frequency_hz=np.asarray(r.frequency_hz), reduced_frequency=np.asarray(r.reduced_frequency),
                converged=np.asarray(r.converged, dtype=bool), iterations=np.asarray(r.iterations),
                messages=[[str(m) for m in row] for row in r.messages])


def run_chunk(case, chunk: Chunk, threads: int = 1, tick: Optional[Callable[[int], None]] = None) -> dict:
    """Compute one chunk; never raises for a failure of the computation (the slice then carries
    ``error``).  ``tick(n)`` reports n finished points (optional)."""
    spec = case.spec
    try:
        if chunk.kind == "pk":
            from .. import flutter as fl

            model = _spec.blade_model(spec, chunk.group)
            r = fl.pk(model, spec.ibpa_deg[list(chunk.index)], **_pk_options(spec, threads))
            out = dict(_roots(r), error="")
        elif chunk.kind == "boundary":
            out = _boundary_chunk(spec, chunk, threads, tick)
        elif chunk.kind == "forced":
            out = _forced.run_chunk(spec, threads)
        else:
            out = _mistuned_chunk(spec, chunk, threads, tick)
    except (ValueError, RuntimeError, ArithmeticError) as e:  # recorded, the other chunks go on
        out = dict(error=_one_line(e))
    if tick is not None and chunk.kind in ("pk", "forced"):
        tick(1)
    return out


def _one_line(e) -> str:
    s = " ".join(str(e).split())
    return s if len(s) <= 300 else s[:297] + "..."


def sweep_points(spec, group) -> Tuple[List[str], List[int]]:
    """Every sweep point checked before the work (its strips and structure built): the message of
    each invalid one ('' when valid) and the indices of the valid ones."""
    par = spec.analysis["parameter"]
    values = spec.values
    errors = [""] * values.size
    for j, v in enumerate(values):
        try:
            _spec.blade_model(spec, group, **{par: float(v)})
        except ValueError as e:
            errors[j] = f"{par} = {v:g}: {_one_line(e)}"
    return errors, [j for j in range(values.size) if not errors[j]]


def empty_boundary_slice(spec, chunk, errors) -> dict:
    """A boundary slice with every root NaN / not converged and no crossing."""
    n_v, n_ib, p, m = spec.values.size, len(chunk.index), spec.structure_for(chunk.group).n_modes, spec.n_strips
    return dict(errors=errors, crossings=[], critical_parameter=float("nan"), error="",
                eigenvalues=np.full((n_v, n_ib, p), np.nan + 1j * np.nan),
                damping_ratio=np.full((n_v, n_ib, p), np.nan),
                frequency_hz=np.full((n_v, n_ib, p), np.nan),
                reduced_frequency=np.full((n_v, n_ib, p, m), np.nan),
                converged=np.zeros((n_v, n_ib, p), dtype=bool),
                iterations=np.zeros((n_v, n_ib, p), dtype=int),
                messages=[[[""] * p for _ in range(n_ib)] for _ in range(n_v)])


def _boundary_chunk(spec, chunk, threads, tick) -> dict:
    """Every sweep point is checked first; the invalid ones are recorded with their message and
    flutter_boundary runs over the others."""
    from .. import flutter as fl

    par = spec.analysis["parameter"]
    values = spec.values
    errors, ok = sweep_points(spec, chunk.group)
    out = empty_boundary_slice(spec, chunk, errors)
    if tick is not None and values.size - len(ok):
        tick(values.size - len(ok))
    if len(ok) < 2:
        for j in ok:
            errors[j] = f"{par} = {values[j]:g}: fewer than two valid sweep points, not computed"
        return out
    model, parameter = _spec.boundary_model(spec, chunk.group)
    if callable(model) and tick is not None:
        seen, wanted, inner = set(), set(values[ok].tolist()), model

        def model(v):  # noqa: F811  (the progress of the sweep: first build of each sweep value)
            if v in wanted and v not in seen:
                seen.add(v)
                tick(1)
            return inner(v)
    b = fl.flutter_boundary(model, values[ok], spec.ibpa_deg[list(chunk.index)], parameter=parameter,
                            **_boundary_options(spec, threads))
    if tick is not None and not callable(model):
        tick(len(ok))
    point_failed = getattr(b, "point_failed", None)
    point_messages = getattr(b, "point_messages", None)
    for jj, (j, r) in enumerate(zip(ok, b.sweep)):
        d = _roots(r)
        for k in ("eigenvalues", "damping_ratio", "frequency_hz", "reduced_frequency", "converged", "iterations"):
            out[k][j] = d[k]
        out["messages"][j] = d["messages"]
        if point_failed is not None and bool(point_failed[jj]):
            errors[j] = f"{par} = {values[j]:g}: " + (str(point_messages[jj]) if point_messages is not None else "failed")
    out["crossings"] = [dict(parameter=float(c.parameter), ibpa_deg=float(c.ibpa_deg), mode=int(c.mode),
                             growth_rate=float(np.real(c.eigenvalue)), frequency_hz=float(c.frequency_hz),
                             direction=int(c.direction), converged=bool(c.converged), message=str(c.message))
                        for c in b.crossings]
    out["critical_parameter"] = float(b.critical_parameter)
    return out


def mistuning_draws(spec) -> np.ndarray:
    """(samples, N) relative stiffness deviations eps (K_j = (1 + eps_j) K) of every sample: sample i
    draws N standard normals from ``default_rng([seed, i])`` scaled by the standard deviation; a
    frequency deviation e gives eps = (1 + e)^2 - 1."""
    an = spec.analysis
    n, seed = int(an["samples"]), int(an.get("seed", 0))
    std = float(an.get("frequency_std", an.get("stiffness_std", 0.0)))
    e = np.array([np.random.default_rng([seed, i]).standard_normal(spec.n_blades) * std for i in range(n)])
    if "frequency_std" in an:
        return (1.0 + e) ** 2 - 1.0
    return e


def _ibpa_content(vec: np.ndarray, n_blades: int, p: int) -> np.ndarray:
    """Fraction of a blade-major vector's energy in each travelling wave n (IBPA 360 n / N):
    ``c_n = (1/N) sum_j q_j exp(-i j sigma_n)`` per mode, summed over modes."""
    q = np.asarray(vec).reshape(n_blades, p)
    c = np.fft.fft(q, axis=0) / n_blades  # exp(-2 pi i j n / N)
    e = np.sum(np.abs(c) ** 2, axis=1)
    tot = e.sum()
    return e / tot if tot > 0 else np.full(n_blades, np.nan)


def _mistuned_chunk(spec, chunk, threads, tick) -> dict:
    from .. import flutter as fl

    model = _spec.blade_model(spec)
    eps_all = mistuning_draws(spec)
    n, p = spec.n_blades, model.n_modes
    rows = {i: dict(sample=i, eps=eps_all[i], error="") for i in chunk.index}
    ok = []
    for i in chunk.index:
        if np.any(eps_all[i] <= -1.0):
            rows[i]["error"] = (f"sample {i}: a blade's stiffness deviation is <= -100 % "
                                f"({eps_all[i].min():.3g}); reduce the standard deviation")
        else:
            ok.append(i)
    if ok:  # one Monte Carlo over the chunk's samples: the tuned reference and tables are shared
        try:
            r = fl.mistuned_monte_carlo(model, n, stiffness_mistuning=eps_all[ok], threads=threads,
                                        **{k: v for k, v in spec.options.items() if k != "selection"})
            for q, i in enumerate(ok):
                s = r.eigenvalue[q]
                if not np.isfinite(r.least_damping_ratio[q]):
                    rows[i]["error"] = _one_line(r.messages[q] or "no converged root")
                    continue
                v = np.asarray(r.eigenvector[q]).reshape(n, p)
                rows[i].update(damping_ratio=float(r.least_damping_ratio[q]), growth_rate=float(s.real),
                               frequency_hz=float(s.imag / (2 * math.pi)),
                               mode=int(np.argmax(np.sum(np.abs(v) ** 2, axis=0))),
                               content=_ibpa_content(r.eigenvector[q], n, p), converged=True,
                               all_converged=bool(r.converged[q]),
                               message="" if r.converged[q] else _one_line(r.messages[q]))
        except (ValueError, RuntimeError, ArithmeticError) as e:
            for i in ok:
                rows[i]["error"] = _one_line(e)
    if tick is not None:
        tick(len(chunk.index))
    return dict(rows=[rows[i] for i in chunk.index], error="")


# --- local execution ----------------------------------------------------------------------------

def progress_bar(progress, total, desc, unit="pt"):
    """A tqdm bar on stderr when ``progress`` is True, or None and stderr is a terminal; else None."""
    show = progress if progress is not None else (hasattr(sys.stderr, "isatty") and sys.stderr.isatty())
    if not show:
        return None
    import shutil

    from tqdm import tqdm

    # the size from the terminal, else $COLUMNS/$LINES, else 80 x 24 (a pseudo-terminal may report
    # 0 x 0, for which tqdm would print nothing)
    size = shutil.get_terminal_size(fallback=(80, 24))
    return tqdm(total=total, desc=desc, unit=unit, file=sys.stderr, leave=False, ncols=max(40, size.columns),
                nrows=max(2, size.lines))


def work_units(case, tasks) -> int:
    spec = case.spec
    if spec.analysis["type"] == "boundary":
        return len(tasks) * spec.values.size
    if spec.analysis["type"] == "mistuned":
        return int(spec.analysis["samples"])
    return len(tasks)  # pk: one per group; forced: one


def local_samples_per_chunk(case) -> int:
    """Samples per "mistuned" chunk of a local run: about 50 chunks (the progress steps), each one
    Monte Carlo whose tuned reference p-k and aerodynamic tables serve all its samples."""
    if case.spec.analysis["type"] != "mistuned":
        return 1
    return max(1, math.ceil(int(case.spec.analysis["samples"]) / 50))


def run_local(case, threads=1, progress=None):
    tasks = chunks(case, samples_per_chunk=local_samples_per_chunk(case))
    bar = progress_bar(progress, work_units(case, tasks), f"{case.spec.analysis['type']}")
    tick = bar.update if bar is not None else None
    try:
        slices = [run_chunk(case, c, threads=threads, tick=tick) for c in tasks]
    finally:
        if bar is not None:
            bar.close()
    return assemble(case, tasks, slices, dict(threads=threads))


# --- assembly -----------------------------------------------------------------------------------

def failure_lines(messages: List[str]) -> List[str]:
    """One line per failed point, at most MAX_LISTED, then an aggregated count."""
    bad = [m for m in messages if m]
    out = bad[:MAX_LISTED]
    if len(bad) > MAX_LISTED:
        out.append(f"... and {len(bad) - MAX_LISTED} more failed points ({len(bad)} in all)")
    return out


def _attrs(case, run_opts) -> dict:
    from .. import __version__

    spec = case.spec
    opts = dict(spec.options)
    opts.update({k: spec.analysis[k] for k in ("xtol", "max_refine", "samples", "frequency_std", "stiffness_std",
                                               "seed", "parameter") if k in spec.analysis})
    return dict(turboflutter_version=__version__, case_sha256=case.sha256, case_file=case.source,
                title=case.data.get("title", ""), analysis=spec.analysis["type"], n_blades=spec.n_blades,
                rpm=spec.rpm, options=json.dumps(opts, sort_keys=True), run_options=json.dumps(run_opts, sort_keys=True),
                case_toml=case.text)


def _root_vars(prefix_dims, ev, damping_ratio, frequency_hz, rf, converged, iterations, messages):
    dims = prefix_dims + ("ibpa_deg", "mode")
    growth = np.real(ev)
    with np.errstate(invalid="ignore", divide="ignore"):
        logdec = -2.0 * math.pi * growth / np.imag(ev)
    return {
        "growth_rate": (dims, growth, {"units": "1/s", "long_name": "growth rate Re s (stable < 0)"}),
        "frequency_hz": (dims, frequency_hz, {"units": "Hz", "long_name": "frequency Im s / (2 pi)"}),
        "damping_ratio": (dims, damping_ratio, {"units": "1", "long_name": "damping ratio -Re s / |s|"}),
        "damping_g": (dims, 2.0 * damping_ratio, {"units": "1", "long_name": "structural damping g = 2 zeta"}),
        "log_decrement": (dims, logdec, {"units": "1", "long_name": "logarithmic decrement -2 pi Re s / Im s"}),
        "converged": (dims, converged, {"long_name": "root converged"}),
        "iterations": (dims, iterations, {"long_name": "eigen-solves"}),
        "root_message": (dims, np.array(messages, dtype=object).reshape(converged.shape).astype(str),
                         {"long_name": "non-convergence message ('' when converged)"}),
        "reduced_frequency": (dims + ("strip",), rf, {"units": "1", "long_name": "reduced frequency w c / V per strip"}),
    }


def assemble(case, tasks: List[Chunk], slices: List[dict], run_opts: dict):
    """The Dataset of a run from its chunks' slices (in any order of computation)."""
    import xarray as xr

    spec = case.spec
    kind = spec.analysis["type"]
    attrs = _attrs(case, run_opts)
    if kind == "mistuned":
        return _assemble_mistuned(spec, tasks, slices, attrs)
    if kind == "forced":
        return _forced.assemble(spec, slices, attrs)
    n_ib, m = spec.ibpa_deg.size, spec.n_strips
    p = max(s.n_modes for s in spec.structure.values())
    coords = {"ibpa_deg": ("ibpa_deg", spec.ibpa_deg, {"units": "deg", "long_name": "inter-blade phase angle"}),
              "nodal_diameter": ("ibpa_deg", spec.nodal_diameter(spec.ibpa_deg),
                                 {"long_name": "harmonic index n (IBPA = 360 n / N)"}),
              "mode": ("mode", np.arange(p)), "strip": ("strip", np.arange(m)),
              "radius": ("strip", spec.radius, {"units": "m"})}
    lead = () if kind == "pk" else (spec.analysis["parameter"],)
    shape = tuple(spec.values.size for _ in lead) + (n_ib, p)
    ev = np.full(shape, np.nan + 1j * np.nan)
    zeta, freq = np.full(shape, np.nan), np.full(shape, np.nan)
    rf = np.full(shape + (m,), np.nan)
    conv, iters = np.zeros(shape, dtype=bool), np.zeros(shape, dtype=int)
    msgs = np.full(shape, "", dtype=object)
    if kind == "pk":
        status = np.full(n_ib, "ok", dtype=object)
        message = np.full(n_ib, "", dtype=object)
    else:
        status = np.full((spec.values.size, n_ib), "ok", dtype=object)
        message = np.full((spec.values.size, n_ib), "", dtype=object)
    crossings = []
    critical = []
    for c, s in zip(tasks, slices):
        idx = list(c.index)
        if s.get("error"):
            if kind == "pk":
                status[idx], message[idx] = "failed", s["error"]
            else:
                status[:, idx], message[:, idx] = "failed", s["error"]
            continue
        sel = (slice(None),) * len(lead) + (idx,)
        ev[sel] = s["eigenvalues"]
        zeta[sel], freq[sel], rf[sel] = s["damping_ratio"], s["frequency_hz"], s["reduced_frequency"]
        conv[sel], iters[sel] = s["converged"], s["iterations"]
        mm = np.empty(np.shape(s["converged"]), dtype=object)
        mm[...] = _nested(s["messages"], np.shape(s["converged"]))
        msgs[sel] = mm
        if kind == "boundary":
            for j, e in enumerate(s["errors"]):
                if e:
                    status[j, idx], message[j, idx] = "failed", e
            crossings += s["crossings"]
            critical.append(s["critical_parameter"])
    data = _root_vars(lead, ev, zeta, freq, rf, conv, iters, msgs)
    sdims = lead + ("ibpa_deg",)
    data["status"] = (sdims, status.astype(str), {"long_name": "'ok' or 'failed' (see message)"})
    data["message"] = (sdims, message.astype(str), {"long_name": "why a point failed ('' when ok)"})
    if kind == "boundary":
        par = lead[0]
        coords[par] = (par, spec.values, {"units": {"rpm": "rev/min", "density": "kg/m^3", "inflow_mach": "1"}[par]})
        crossings.sort(key=lambda x: (x["parameter"], x["ibpa_deg"], x["mode"]))
        cx = {k: ("crossing", np.array([x[k] for x in crossings], dtype=t))
              for k, t in (("parameter", float), ("ibpa_deg", float), ("mode", int), ("growth_rate", float),
                           ("frequency_hz", float), ("direction", int), ("converged", bool), ("message", str))}
        for k, v in cx.items():
            data[f"crossing_{k}"] = v
        if crossings:
            data["crossing_nodal_diameter"] = ("crossing", spec.nodal_diameter(cx["ibpa_deg"][1]))
        onset = [x["parameter"] for x in crossings if x["direction"] > 0]
        attrs["critical_parameter"] = float(min(onset)) if onset else float("nan")
    ds = xr.Dataset(data, coords=coords, attrs=attrs)
    failed = [str(x) for x in np.unique(message[message != ""])]
    ds.attrs["failed_points"] = int(np.count_nonzero(status == "failed"))
    ds.attrs["failure_summary"] = "\n".join(failure_lines(failed))
    return ds


def _nested(x, shape):
    a = np.empty(shape, dtype=object)
    for i in np.ndindex(*shape):
        v = x
        for k in i:
            v = v[k]
        a[i] = v
    return a


def _assemble_mistuned(spec, tasks, slices, attrs):
    import xarray as xr

    n_s, n = int(spec.analysis["samples"]), spec.n_blades
    eps = mistuning_draws(spec)
    out = {k: np.full(n_s, np.nan) for k in ("damping_ratio", "growth_rate", "frequency_hz")}
    mode = np.full(n_s, -1)
    conv = np.zeros(n_s, dtype=bool)
    content = np.full((n_s, n), np.nan)
    status = np.full(n_s, "ok", dtype=object)
    message = np.full(n_s, "", dtype=object)
    for c, s in zip(tasks, slices):
        if s.get("error"):
            status[list(c.index)], message[list(c.index)] = "failed", s["error"]
            continue
        for r in s["rows"]:
            i = r["sample"]
            if r["error"]:
                status[i], message[i] = "failed", r["error"]
                continue
            for k in out:
                out[k][i] = r[k]
            mode[i], conv[i], content[i] = r["mode"], r["converged"], r["content"]
            if r["message"]:
                message[i] = r["message"]
    ibpa = 360.0 * np.arange(n) / n
    dominant = np.where(np.isfinite(content).all(axis=1), ibpa[np.argmax(np.nan_to_num(content, nan=-1), axis=1)],
                        np.nan)
    with np.errstate(invalid="ignore", divide="ignore"):
        logdec = -2.0 * math.pi * out["growth_rate"] / (2.0 * math.pi * out["frequency_hz"])
    data = {
        "damping_ratio": ("sample", out["damping_ratio"], {"long_name": "least damping ratio of the rotor"}),
        "damping_g": ("sample", 2.0 * out["damping_ratio"]),
        "log_decrement": ("sample", logdec),
        "growth_rate": ("sample", out["growth_rate"], {"units": "1/s"}),
        "frequency_hz": ("sample", out["frequency_hz"], {"units": "Hz"}),
        "mode": ("sample", mode, {"long_name": "blade mode with the most energy in the least damped root"}),
        "converged": ("sample", conv),
        "ibpa_content": (("sample", "ibpa_deg"), content,
                         {"long_name": "energy fraction of the least damped root per travelling wave"}),
        "dominant_ibpa_deg": ("sample", dominant, {"units": "deg"}),
        "mistuning": (("sample", "blade"), eps, {"long_name": "relative stiffness deviation K_j / K - 1"}),
        "status": ("sample", status.astype(str)),
        "message": ("sample", message.astype(str)),
    }
    coords = {"sample": np.arange(n_s), "blade": np.arange(n),
              "ibpa_deg": ("ibpa_deg", ibpa, {"units": "deg"}), "nodal_diameter": ("ibpa_deg", np.arange(n))}
    ds = xr.Dataset(data, coords=coords, attrs=attrs)
    failed = [str(m) for m, st in zip(message, status) if st == "failed"]
    ds.attrs["failed_points"] = len(failed)
    ds.attrs["failure_summary"] = "\n".join(failure_lines(failed))
    return ds
