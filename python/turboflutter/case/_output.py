"""Output files of a run: results.nc (netCDF4 through h5netcdf), summary.csv (one row per root, or
per sample for a Monte Carlo), flutter_summary.txt (per point and mode in the manner of a Nastran
FLUTTER SUMMARY) and the plots as PNG.  Everything is written from the Dataset alone."""

from __future__ import annotations

import csv
import math
from pathlib import Path
from types import SimpleNamespace
from typing import List

import numpy as np

from . import _forced


def write_all(ds, out: Path, plots: bool = True, strips=None) -> List[Path]:
    """Write every output file of a run into ``out`` (created); ``strips`` (a BladeModel or its
    strips, optional) marks the strips' acoustic-resonance IBPAs on the damping plot."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    files = [write_netcdf(ds, out / "results.nc"), write_csv(ds, out / "summary.csv"),
             write_summary(ds, out / "flutter_summary.txt")]
    if plots:
        files += write_plots(ds, out, strips=strips)
    return files


def write_netcdf(ds, path: Path) -> Path:
    ds.to_netcdf(path, engine="h5netcdf")
    return path


def _sweep_dim(ds):
    return next((d for d in ("rpm", "inflow_mach", "density") if d in ds.dims), None)


def _points(ds):
    """(label, selection dict) per point of a pk or boundary result."""
    par = _sweep_dim(ds)
    if par is None:
        return [(None, {})]
    return [((par, float(v)), {par: j}) for j, v in enumerate(ds[par].values)]


def write_csv(ds, path: Path) -> Path:
    if ds.attrs.get("analysis") == "forced":
        return _forced.write_csv(ds, path)
    with open(path, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        if ds.attrs.get("analysis") == "mistuned":
            w.writerow(["sample", "damping_ratio", "damping_g", "log_decrement", "growth_rate", "frequency_hz", "mode",
                        "dominant_ibpa_deg", "dominant_nodal_diameter", "converged", "status", "message"])
            n = ds.sizes["blade"]
            for i in range(ds.sizes["sample"]):
                r = ds.isel(sample=i)
                dom = float(r.dominant_ibpa_deg)
                w.writerow([i, _num(r.damping_ratio), _num(r.damping_g), _num(r.log_decrement), _num(r.growth_rate),
                            _num(r.frequency_hz), int(r["mode"]), _num(dom),
                            "" if not math.isfinite(dom) else int(round(dom * n / 360.0)) % n, bool(r.converged),
                            str(r.status.values), str(r.message.values)])
            return path
        par = _sweep_dim(ds)
        head = ([par] if par else []) + ["ibpa_deg", "nodal_diameter", "mode", "frequency_hz", "growth_rate",
                                         "damping_ratio", "damping_g", "log_decrement", "eigenvalue_real",
                                         "eigenvalue_imag", "converged", "status", "message"]
        w.writerow(head)
        a = _arrays(ds)
        ib, nd = ds.ibpa_deg.values, ds.nodal_diameter.values
        for j, (label, _) in enumerate(_points(ds)):
            for i in range(ib.size):
                for k in range(ds.sizes["mode"]):
                    at = (j, i, k) if par else (i, k)
                    st = (j, i) if par else (i,)
                    g, f = a["growth_rate"][at], a["frequency_hz"][at]
                    msg = str(a["message"][st]) or str(a["root_message"][at])
                    w.writerow(([label[1]] if label else []) + [
                        float(ib[i]), int(nd[i]), k, _num(f), _num(g), _num(a["damping_ratio"][at]),
                        _num(a["damping_g"][at]), _num(a["log_decrement"][at]), _num(g), _num(2.0 * math.pi * f),
                        bool(a["converged"][at]), str(a["status"][st]), msg])
    return path


def _arrays(ds) -> dict:
    return {k: ds[k].values for k in ("growth_rate", "frequency_hz", "damping_ratio", "damping_g", "log_decrement",
                                      "converged", "root_message", "status", "message")}


def _num(x) -> str:
    v = float(x)
    return "" if math.isnan(v) else repr(v)


def _e(x) -> str:
    v = float(x)
    return f"{'NaN':>13s}" if math.isnan(v) else f"{v:13.5E}"


def write_summary(ds, path: Path) -> Path:
    a = ds.attrs
    lines = [" " * 40 + "FLUTTER  SUMMARY", "",
             f" CASE = {a.get('case_file', '')}   {a.get('title', '')}".rstrip(),
             f" TURBOFLUTTER {a.get('turboflutter_version', '')}   CASE SHA-256 = {a.get('case_sha256', '')}",
             f" ANALYSIS = {str(a.get('analysis', '')).upper()}   N = {a.get('n_blades')} BLADES   "
             f"RPM = {a.get('rpm', float('nan')):g}   OPTIONS = {a.get('options', '')}", ""]
    if a.get("analysis") == "mistuned":
        lines += _mistuned_summary(ds)
    elif a.get("analysis") == "forced":
        lines += _forced.summary_lines(ds)
    else:
        a = _arrays(ds)
        ib, nd = ds.ibpa_deg.values, ds.nodal_diameter.values
        par = _sweep_dim(ds)
        for j, (label, _) in enumerate(_points(ds)):
            pt = {k: (v[j] if par else v) for k, v in a.items()}
            z = pt["damping_ratio"]
            least = np.unravel_index(np.nanargmin(z), z.shape) if np.isfinite(z).any() else None
            where = f"   {label[0].upper()} = {label[1]:g}" if label else ""
            for k in range(ds.sizes["mode"]):
                lines += [f" POINT = {j + 1:5d}{where}   MODE = {k + 1:4d}", "",
                          "      IBPA    NODAL     FREQUENCY       DAMPING          LOG             COMPLEX EIGENVALUE"
                          "          CONVERGED",
                          "     [DEG]    DIAM.        [HZ]      G = 2 ZETA     DECREMENT          REAL          IMAG"]
                for i in range(ib.size):
                    mark = "*" if least is not None and least == (i, k) else " "
                    conv = "FAILED" if pt["status"][i] == "failed" else ("YES" if pt["converged"][i, k] else "NO")
                    lines.append(f" {mark}{float(ib[i]):9.3f} {int(nd[i]):7d} "
                                 f"{_e(pt['frequency_hz'][i, k])} {_e(pt['damping_g'][i, k])} "
                                 f"{_e(pt['log_decrement'][i, k])} {_e(pt['growth_rate'][i, k])} "
                                 f"{_e(2 * math.pi * pt['frequency_hz'][i, k])}   {conv}")
                lines.append("")
            if least is not None:
                i, k = least
                g = pt["growth_rate"][i, k]
                lines += [f" * LEAST STABLE ROOT{where}: MODE {k + 1}, IBPA {float(ib[i]):g} DEG "
                          f"(NODAL DIAMETER {int(nd[i])}), {float(pt['frequency_hz'][i, k]):.6g} HZ, "
                          f"ZETA = {float(z[i, k]):.6g} ({'UNSTABLE' if g > 0 else 'STABLE'})", ""]
        if "crossing" in ds.dims:
            par = _sweep_dim(ds)
            lines += [f" ZERO CROSSINGS OF THE GROWTH RATE OVER {par.upper()}", ""]
            if ds.sizes["crossing"] == 0:
                lines.append("   none")
            for c in range(ds.sizes["crossing"]):
                x = ds.isel(crossing=c)
                lines.append(f"   {par.upper()} = {float(x.crossing_parameter):.8g}   IBPA = {float(x.crossing_ibpa_deg):g} "
                             f"DEG (ND {int(x.crossing_nodal_diameter)})   MODE {int(x.crossing_mode) + 1}   "
                             f"{float(x.crossing_frequency_hz):.6g} HZ   "
                             f"{'FLUTTER ONSET' if int(x.crossing_direction) > 0 else 'RESTABILISING'}"
                             f"{'' if bool(x.crossing_converged) else '   NOT CONVERGED'}")
            lines += ["", f" CRITICAL {par.upper()} = {a.get('critical_parameter', float('nan')):g}", ""]
    if a.get("failure_summary"):
        lines += [" FAILED POINTS", ""] + ["   " + x for x in a["failure_summary"].splitlines()] + [""]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def _mistuned_summary(ds):
    n = ds.sizes["blade"]
    z = ds.damping_ratio.values
    least = int(np.nanargmin(z)) if np.isfinite(z).any() else -1
    lines = ["    SAMPLE    LEAST ZETA    G = 2 ZETA     DECREMENT     FREQUENCY  MODE   DOMINANT IBPA  ND   STATUS",
             "                                                           [HZ]              [DEG]"]
    for i in range(ds.sizes["sample"]):
        r = ds.isel(sample=i)
        dom = float(r.dominant_ibpa_deg)
        nd = "" if not math.isfinite(dom) else str(int(round(dom * n / 360.0)) % n)
        lines.append(f" {'*' if i == least else ' '}{i:8d} {_e(r.damping_ratio)} {_e(r.damping_g)} {_e(r.log_decrement)} "
                     f"{_e(r.frequency_hz)} {int(r['mode']) + 1:5d} {dom:12.3f} {nd:>5s}   {str(r.status.values).upper()}")
    if least >= 0:
        zz = z[np.isfinite(z)]
        lines += ["", f" * LEAST STABLE SAMPLE {least}: ZETA = {z[least]:.6g}; over {zz.size} samples: "
                      f"mean {zz.mean():.6g}, std {zz.std():.6g}, min {zz.min():.6g}, max {zz.max():.6g}", ""]
    return lines


def _pk_like(pt):
    ev = pt.growth_rate.values + 2j * math.pi * pt.frequency_hz.values
    return SimpleNamespace(ibpa_deg=pt.ibpa_deg.values, eigenvalues=ev, damping_ratio=pt.damping_ratio.values,
                           frequency_hz=pt.frequency_hz.values, converged=pt.converged.values,
                           reduced_frequency=pt.reduced_frequency.values)


def write_plots(ds, out: Path, strips=None) -> List[Path]:
    files = []
    title = ds.attrs.get("title") or ds.attrs.get("case_file", "")
    if ds.attrs.get("analysis") == "forced":
        return _forced.write_plots(ds, out, title)
    if ds.attrs.get("analysis") == "mistuned":
        from matplotlib.figure import Figure

        fig = Figure(figsize=(7.0, 4.2), layout="constrained")
        ax = fig.add_subplot()
        z = ds.damping_ratio.values
        ax.hist(z[np.isfinite(z)], bins=max(5, min(40, int(np.sqrt(max(1, np.isfinite(z).sum()))) * 2)),
                color="#1f77b4")
        ax.axvline(0.0, color="#d62728", lw=1)
        ax.set_xlabel("least damping ratio of the rotor")
        ax.set_ylabel("samples")
        ax.set_title(f"{title}: mistuning Monte Carlo")
        p = out / "mistuned_damping_histogram.png"
        fig.savefig(p, dpi=120)
        return [p]
    from .. import plot as plot_flutter

    par = _sweep_dim(ds)
    if par is None:
        r = _pk_like(ds)
        fig = plot_flutter.damping_ratio_vs_ibpa(r, strips=strips, title=f"{title}: damping ratio vs IBPA")
        files.append(out / "damping_vs_ibpa.png")
        fig.savefig(files[-1], dpi=120)
        fig = plot_flutter.root_locus(r)
        fig.axes[0].set_title(f"{title}: eigenvalues")
        files.append(out / "root_locus.png")
        fig.savefig(files[-1], dpi=120)
        return files
    ok = [j for j in range(ds.sizes[par]) if not (ds.status.isel({par: j}).values == "failed").all()]
    if len(ok) >= 2:
        results = [_pk_like(ds.isel({par: j})) for j in ok]
        crossings = [SimpleNamespace(parameter=float(x.crossing_parameter), ibpa_deg=float(x.crossing_ibpa_deg),
                                     mode=int(x.crossing_mode), direction=int(x.crossing_direction),
                                     frequency_hz=float(x.crossing_frequency_hz), converged=bool(x.crossing_converged))
                     for x in (ds.isel(crossing=c) for c in range(ds.sizes["crossing"]))]
        p = out / "stability_map.png"
        fig = plot_flutter.stability_map(ds[par].values[ok], results, crossings=crossings, parameter_label=par)
        fig.savefig(p, dpi=120)
        files.append(p)
    return files
