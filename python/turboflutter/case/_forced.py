"""Case files, ``[analysis] type = "forced"``: the forced response of the rotor at its operating
point (turboflutter.forced.response) over a frequency sweep, tuned or with the given stiffness
mistuning (then also the tuned reference and the amplification factor).

Keys (besides the common tol/aero/kernel/n_points, of which n_points and kernel apply):
``frequency_hz`` (array) or ``frequency_start_hz``, ``frequency_stop_hz``, ``frequency_num``;
exactly one of ``ibpa_deg`` (one value) and ``engine_order`` (with optional ``rotation`` +1/-1);
at least one of ``vorticity`` [m/s], ``pressure_upstream``, ``pressure_downstream`` [Pa] (one
real amplitude for every strip, or one per strip, in phase at the leading edges of blade 0);
optional ``stiffness_mistuning`` (N values), ``coupling_neighbours``, ``solver``.

One chunk; the Dataset has dims ``frequency_hz``, ``blade``, ``mode`` (``amplitude`` = |q| and
``phase_deg``), ``peak_amplitude`` and ``peak_frequency_hz`` per blade and mode.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np

KEYS = {"frequency_hz", "frequency_start_hz", "frequency_stop_hz", "frequency_num", "engine_order", "rotation",
        "vorticity", "pressure_upstream", "pressure_downstream", "stiffness_mistuning", "coupling_neighbours",
        "solver"}
WAVES = ("vorticity", "pressure_upstream", "pressure_downstream")


def check(c, an, n_blades, n_strips, st, modes):
    """Semantic checks of a forced analysis (problems added to ``c`` by key path)."""
    lin = [k for k in ("frequency_start_hz", "frequency_stop_hz", "frequency_num") if k in an]
    if "frequency_hz" in an and lin:
        c.add("analysis.frequency_hz", "give frequency_hz or frequency_start_hz/frequency_stop_hz/frequency_num, "
                                       "not both")
    elif "frequency_hz" not in an and len(lin) != 3:
        miss = [k for k in ("frequency_start_hz", "frequency_stop_hz", "frequency_num") if k not in an]
        c.add("analysis.frequency_hz" if not lin else f"analysis.{miss[0]}",
              "missing key (give frequency_hz, or frequency_start_hz, frequency_stop_hz and frequency_num)")
    elif lin and not 0 < float(an["frequency_start_hz"]) < float(an["frequency_stop_hz"]):
        c.add("analysis.frequency_stop_hz", "expected 0 < frequency_start_hz < frequency_stop_hz")
    has_ib, has_eo = "ibpa_deg" in an, "engine_order" in an
    if has_ib == has_eo:
        c.add("analysis.engine_order" if not has_ib else "analysis.ibpa_deg",
              "give exactly one of ibpa_deg (the forcing IBPA [deg]) and engine_order" + (" (both given)" if has_ib
                                                                                         else ""))
    if has_ib:
        ib = np.atleast_1d(np.array(an["ibpa_deg"], dtype=float))
        if ib.size != 1:
            c.add("analysis.ibpa_deg", f"expected one forcing IBPA for a forced analysis, got {ib.size}")
        else:
            x = ib[0] * n_blades / 360.0
            if abs(x - round(x)) > 1e-9 * max(1.0, abs(x)):
                c.add("analysis.ibpa_deg", f"expected a multiple of 360/N = {360.0 / n_blades:g} deg, got {ib[0]:g}")
    if "rotation" in an and not has_eo:
        c.add("analysis.rotation", "only used with engine_order")
    if not any(k in an for k in WAVES):
        c.add("analysis.vorticity", "missing excitation: give vorticity [m/s], pressure_upstream or "
                                    "pressure_downstream [Pa]")
    for k in WAVES:
        if k in an and isinstance(an[k], list) and len(an[k]) != n_strips:
            c.add(f"analysis.{k}", f"expected one value for every strip or one per strip (M = {n_strips}), "
                                   f"got {len(an[k])}")
    if "stiffness_mistuning" in an and len(an["stiffness_mistuning"]) != n_blades:
        c.add("analysis.stiffness_mistuning", f"expected one value per blade (N = {n_blades}), "
                                              f"got {len(an['stiffness_mistuning'])}")
    if "nodal_diameter" in st or "nodal_diameter" in modes:
        c.add("analysis.type", "forced needs one blade structure and mode set (not per nodal diameter)")


def frequencies(an) -> np.ndarray:
    if "frequency_hz" in an:
        return np.asarray(an["frequency_hz"], dtype=float)
    return np.linspace(float(an["frequency_start_hz"]), float(an["frequency_stop_hz"]), int(an["frequency_num"]))


def _kwargs(spec, threads):
    an = spec.analysis
    kw = {k: an[k] for k in WAVES + ("stiffness_mistuning", "coupling_neighbours", "solver") if k in an}
    kw.update({k: an[k] for k in ("n_points", "kernel") if k in an})
    if "engine_order" in an:
        kw["engine_order"] = int(an["engine_order"])
        if "rotation" in an:
            kw["rotation"] = int(an["rotation"])
    else:
        kw["ibpa_deg"] = float(np.atleast_1d(an["ibpa_deg"])[0])
    kw["threads"] = threads
    return kw


def run_chunk(spec, threads) -> dict:
    """The chunk's slice (plain arrays); raises ValueError/RuntimeError for the caller to record."""
    from .. import forced
    from . import _spec

    model = _spec.blade_model(spec)
    kw = _kwargs(spec, threads)
    f = frequencies(spec.analysis)
    r = forced.response(model, f, spec.n_blades, **kw)
    out = dict(amplitude=np.abs(r.modal_amplitude), phase_deg=np.rad2deg(np.angle(r.modal_amplitude)),
               peak_amplitude=r.peak_amplitude, peak_frequency_hz=r.peak_frequency_hz,
               tuned_damping_ratio=r.tuned_damping_ratio, ibpa_deg=r.ibpa_deg, solver_used=r.solver_used,
               coupling_dropped=r.coupling_dropped, residual=r.residual, amplification_factor=float("nan"),
               message=r.message, error="")
    if r.mistuned:
        tkw = {k: v for k, v in kw.items() if k not in ("stiffness_mistuning", "coupling_neighbours", "solver")}
        t = forced.response(model, f, spec.n_blades, **tkw)
        out["amplification_factor"] = forced.amplification_factor(r, t)
    return out


def assemble(spec, slices, attrs):
    import xarray as xr

    an = spec.analysis
    f = frequencies(an)
    n = spec.n_blades
    p = max(s.n_modes for s in spec.structure.values())
    s = slices[0]
    failed = bool(s.get("error"))
    nan3, nan2 = np.full((f.size, n, p), np.nan), np.full((n, p), np.nan)
    data = {
        "amplitude": (("frequency_hz", "blade", "mode"), nan3 if failed else s["amplitude"],
                      {"long_name": "modal amplitude |q| of every blade"}),
        "phase_deg": (("frequency_hz", "blade", "mode"), nan3 if failed else s["phase_deg"], {"units": "deg"}),
        "peak_amplitude": (("blade", "mode"), nan2 if failed else s["peak_amplitude"],
                           {"long_name": "largest |q| over the sweep"}),
        "peak_frequency_hz": (("blade", "mode"), nan2 if failed else s["peak_frequency_hz"], {"units": "Hz"}),
        "tuned_damping_ratio": (("mode",), np.full(p, np.nan) if failed else s["tuned_damping_ratio"],
                                {"long_name": "p-k damping ratio of the tuned rotor at the forcing IBPA"}),
    }
    coords = {"frequency_hz": ("frequency_hz", f, {"units": "Hz"}), "blade": np.arange(n), "mode": np.arange(p)}
    if "stiffness_mistuning" in an:
        data["mistuning"] = (("blade",), np.asarray(an["stiffness_mistuning"], dtype=float),
                             {"long_name": "relative stiffness deviation K_j / K - 1"})
    ds = xr.Dataset(data, coords=coords, attrs=attrs)
    ds.attrs.update(status="failed" if failed else "ok", message=s["error"] if failed else s["message"],
                    failed_points=int(failed), failure_summary=s["error"] if failed else "")
    if not failed:
        ds.attrs.update(ibpa_deg=float(s["ibpa_deg"]), solver_used=s["solver_used"],
                        coupling_dropped=float(s["coupling_dropped"]), residual=float(s["residual"]),
                        amplification_factor=float(s["amplification_factor"]))
    if "engine_order" in an:
        ds.attrs["engine_order"] = int(an["engine_order"])
    return ds


def _num(x) -> str:
    v = float(x)
    return "" if math.isnan(v) else repr(v)


def write_csv(ds, path: Path) -> Path:
    """One row per blade and mode: its peak."""
    with open(path, "w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(["blade", "mode", "peak_amplitude", "peak_frequency_hz", "status", "message"])
        for j in range(ds.sizes["blade"]):
            for k in range(ds.sizes["mode"]):
                w.writerow([j, k, _num(ds.peak_amplitude.values[j, k]), _num(ds.peak_frequency_hz.values[j, k]),
                            ds.attrs.get("status", ""), ds.attrs.get("message", "")])
    return path


def summary_lines(ds):
    a = ds.attrs
    lines = [f" FORCED RESPONSE   IBPA = {a.get('ibpa_deg', float('nan')):g} DEG"
             + (f"   ENGINE ORDER = {a['engine_order']}" if "engine_order" in a else "")
             + f"   SOLVER = {str(a.get('solver_used', '')).upper()}   FREQUENCIES = {ds.sizes['frequency_hz']}", ""]
    if a.get("status") == "failed":
        return lines
    lines += ["     BLADE   MODE    PEAK |Q|      PEAK FREQUENCY [HZ]"]
    for j in range(ds.sizes["blade"]):
        for k in range(ds.sizes["mode"]):
            lines.append(f" {j:9d} {k + 1:6d} {float(ds.peak_amplitude.values[j, k]):13.5E} "
                         f"{float(ds.peak_frequency_hz.values[j, k]):13.5E}")
    z = ds.tuned_damping_ratio.values
    lines += ["", " TUNED P-K DAMPING RATIO AT THE FORCING IBPA: " + "  ".join(f"MODE {k + 1} {v:.6g}"
                                                                            for k, v in enumerate(z))]
    if math.isfinite(a.get("amplification_factor", float("nan"))):
        bound = (1 + math.sqrt(ds.sizes["blade"])) / 2
        lines.append(f" AMPLIFICATION FACTOR = {a['amplification_factor']:.6g}   (WHITEHEAD BOUND {bound:.6g})   "
                     f"RESIDUAL = {a.get('residual', float('nan')):.3g}   DROPPED COUPLING = "
                     f"{a.get('coupling_dropped', 0.0):.3g}")
    return lines + [""]


def write_plots(ds, out: Path, title: str):
    from matplotlib.figure import Figure

    if ds.attrs.get("status") == "failed":
        return []
    files = []
    f = ds.frequency_hz.values
    for k in range(ds.sizes["mode"]):
        fig = Figure(figsize=(7.0, 4.2), layout="constrained")
        ax = fig.add_subplot()
        for j in range(ds.sizes["blade"]):
            ax.plot(f, ds.amplitude.values[:, j, k], lw=1.0)
        ax.set_yscale("log")
        ax.set_xlabel("frequency [Hz]")
        ax.set_ylabel("|q| per blade")
        ax.set_title(f"{title}: forced response, mode {k + 1}")
        ax.grid(True, alpha=0.3)
        p = out / f"forced_response_mode{k + 1}.png"
        fig.savefig(p, dpi=120)
        files.append(p)
    return files
