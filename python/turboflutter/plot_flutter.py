"""Plots of p-k flutter results (matplotlib, pure Python).

Every function returns the :class:`matplotlib.figure.Figure` and, given ``path``, also writes it
as a PNG.  Figures are created without pyplot (safe on a headless machine); pass ``ax`` to draw
into an existing axes instead.

Sign convention (see :mod:`turboflutter.flutter`): eigenvalues ``s`` with ``Im s > 0``; a root is
stable when ``Re s < 0``, i.e. when its damping ratio ``-Re s / |s|`` is positive.
"""

from __future__ import annotations

from typing import Optional, Sequence

import numpy as np

__all__ = ["damping_ratio_vs_ibpa", "root_locus", "stability_map"]

_STABLE = "#2ca02c"
_UNSTABLE = "#d62728"
_COLORS = ["#1f77b4", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf"]


def _figure(ax, figsize):
    if ax is not None:
        return ax.figure, ax
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize, layout="constrained")
    return fig, fig.add_subplot()


def _labels(mode_labels, p):
    if mode_labels is None:
        return [f"mode {k}" for k in range(p)]
    mode_labels = list(mode_labels)
    if len(mode_labels) != p:
        raise ValueError(f"mode_labels must give one label per mode ({p}), got {len(mode_labels)}")
    return mode_labels


def _save(fig, path):
    if path is not None:
        fig.savefig(path, dpi=120)
    return fig


def _reference_arrays(reference, p):
    ib = np.asarray(reference["ibpa_deg"], dtype=float).ravel()
    ev = np.asarray(reference["eigenvalues"], dtype=complex)
    if ev.ndim == 1:
        ev = ev[:, None]
    if ev.shape[0] != ib.size or ev.shape[1] > p:
        raise ValueError(f"reference eigenvalues must have shape ({ib.size}, <= {p}), got {ev.shape}")
    return ib, ev


def damping_ratio_vs_ibpa(result, ax=None, path: Optional[str] = None, mode_labels: Optional[Sequence[str]] = None,
                          reference: Optional[dict] = None, reference_label: str = "reference",
                          spline: bool = True, figsize=(7.0, 4.2)):
    """Damping ratio against IBPA, one curve per mode (Fig. 6.3 style).

    Parameters
    ----------
    result : turboflutter.flutter.PkResult
    ax : matplotlib axes, optional
    path : str, optional
        Write a PNG there.
    mode_labels : sequence of str, optional
    reference : dict, optional
        ``{"ibpa_deg": (n,), "eigenvalues": (n, P') complex}`` drawn as open markers.
    reference_label : str
    spline : bool
        Add a periodic cubic spline through the computed points (as Fig. 6.3), if scipy is present.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fig, ax = _figure(ax, figsize)
    ib = np.asarray(result.ibpa_deg, dtype=float)
    order = np.argsort(ib)
    zeta = np.asarray(result.damping_ratio)[order]
    ib = ib[order]
    p = zeta.shape[1]
    labels = _labels(mode_labels, p)
    for k in range(p):
        col = _COLORS[k % len(_COLORS)]
        ax.plot(ib, 100.0 * zeta[:, k], "o", color=col, ms=4, label=f"{labels[k]} (p-k)")
        if spline and ib.size >= 4:
            try:
                from scipy.interpolate import CubicSpline

                x = np.append(ib, ib[0] + 360.0)
                y = np.append(zeta[:, k], zeta[0, k])
                if np.all(np.isfinite(y)) and np.all(np.diff(x) > 0):
                    cs = CubicSpline(x, y, bc_type="periodic")
                    xx = np.linspace(x[0], x[-1], 400)
                    ax.plot(xx, 100.0 * cs(xx), "-", color=col, lw=1)
            except ImportError:  # pragma: no cover
                ax.plot(ib, 100.0 * zeta[:, k], "-", color=col, lw=1)
    if reference is not None:
        rib, rev = _reference_arrays(reference, p)
        for k in range(rev.shape[1]):
            z = -rev[:, k].real / np.abs(rev[:, k])
            ax.plot(rib, 100.0 * z, "s", mfc="none", color=_COLORS[k % len(_COLORS)], ms=5,
                    label=f"{labels[k]} ({reference_label})")
    ax.axhline(0.0, color="k", lw=0.8)
    lo, hi = ax.get_ylim()
    ax.axhspan(min(lo, 0.0), 0.0, color=_UNSTABLE, alpha=0.07, lw=0)
    ax.set_xlim(-180, 180)
    ax.set_xticks(np.arange(-180, 181, 45))
    ax.set_xlabel("IBPA [deg]")
    ax.set_ylabel("damping ratio  -Re s/|s|  [%]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return _save(fig, path)


def root_locus(result, ax=None, path: Optional[str] = None, mode_labels: Optional[Sequence[str]] = None,
               reference: Optional[dict] = None, reference_label: str = "reference", annotate_every: int = 0,
               separate_modes: bool = False, figsize=None):
    """Eigenvalues in the complex plane, one marker series per mode (Fig. 6.4 style).

    Parameters
    ----------
    result : turboflutter.flutter.PkResult
    reference : dict, optional
        ``{"ibpa_deg": (n,), "eigenvalues": (n, P') complex}`` drawn as open markers.
    annotate_every : int
        Label every n-th computed point with its IBPA (0 = none).
    separate_modes : bool
        One panel per mode (as Figs. 6.5-6.6); ignored when ``ax`` is given.

    Returns
    -------
    matplotlib.figure.Figure
    """
    ev = np.asarray(result.eigenvalues)
    p = ev.shape[1]
    if separate_modes and ax is None:
        from matplotlib.figure import Figure

        fig = Figure(figsize=figsize or (5.0 * p, 4.5), layout="constrained")
        axes = [fig.add_subplot(1, p, k + 1) for k in range(p)]
    else:
        fig, ax = _figure(ax, figsize or (7.0, 5.0))
        axes = [ax] * p
    ib = np.asarray(result.ibpa_deg, dtype=float)
    order = np.argsort(ib)
    labels = _labels(mode_labels, p)
    for k in range(p):
        ax = axes[k]
        col = _COLORS[k % len(_COLORS)]
        e = ev[order, k]
        ax.plot(e.real, e.imag, "o-", color=col, ms=4, lw=0.6, label=f"{labels[k]} (p-k)")
        if annotate_every:
            for j in range(0, e.size, annotate_every):
                ax.annotate(f"{ib[order][j]:g}", (e[j].real, e[j].imag), fontsize=6, xytext=(3, 3),
                            textcoords="offset points")
    if reference is not None:
        rib, rev = _reference_arrays(reference, p)
        o = np.argsort(rib)
        for k in range(rev.shape[1]):
            axes[k].plot(rev[o, k].real, rev[o, k].imag, "s--", mfc="none", color=_COLORS[k % len(_COLORS)], ms=5,
                         lw=0.5, label=f"{labels[k]} ({reference_label})")
    for ax in dict.fromkeys(axes):
        lo, hi = ax.get_xlim()
        ax.axvline(0.0, color="k", lw=0.8)
        ax.set_xlim(lo, max(hi, 0.05 * abs(lo)))
        ax.axvspan(0.0, max(hi, 0.05 * abs(lo)), color=_UNSTABLE, alpha=0.07, lw=0)
        ax.set_xlabel("Re s [1/s]")
        ax.set_ylabel("Im s [rad/s]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    return _save(fig, path)


def stability_map(parameter, results, ax=None, path: Optional[str] = None, mode: Optional[int] = None,
                  parameter_label: str = "rpm", crossings=None, figsize=(7.0, 4.5)):
    """Smallest damping ratio over the modes (or of one mode) on a parameter x IBPA grid.

    Parameters
    ----------
    parameter : array_like, shape (n,)
        Swept values (e.g. ``BoundaryResult.parameter``).
    results : sequence of PkResult, length n
        p-k results at each value (e.g. ``BoundaryResult.sweep``), same IBPAs.
    mode : int, optional
        Plot this mode only (default: the least damped mode at each point).
    crossings : sequence of Crossing, optional
        Marked as crosses (e.g. ``BoundaryResult.crossings``).

    Returns
    -------
    matplotlib.figure.Figure
    """
    from matplotlib.colors import TwoSlopeNorm

    fig, ax = _figure(ax, figsize)
    x = np.asarray(parameter, dtype=float).ravel()
    if len(results) != x.size:
        raise ValueError(f"results must have one PkResult per parameter value ({x.size}), got {len(results)}")
    ib = np.asarray(results[0].ibpa_deg, dtype=float)
    order = np.argsort(ib)
    z = np.array([np.asarray(r.damping_ratio) for r in results])  # (n, n_ibpa, P)
    z = z[:, order, :]
    zz = np.nanmin(z, axis=2) if mode is None else z[:, :, mode]
    zz = 100.0 * zz
    finite = zz[np.isfinite(zz)]
    vmax = max(float(finite.max()) if finite.size else 1.0, 1e-3)
    vmin = min(float(finite.min()) if finite.size else -1.0, -0.25 * vmax)
    mesh = ax.pcolormesh(x, ib[order], zz.T, shading="nearest", cmap="RdYlGn",
                         norm=TwoSlopeNorm(vmin=vmin, vcenter=0.0, vmax=vmax))
    if x.size >= 2 and ib.size >= 2:
        ax.contour(x, ib[order], zz.T, levels=[0.0], colors="k", linewidths=1.2)
    if crossings:
        for c in crossings:
            if c.direction > 0:
                ax.plot(c.parameter, c.ibpa_deg, "kx", ms=6)
    fig.colorbar(mesh, ax=ax, label="damping ratio [%]" + ("" if mode is None else f" (mode {mode})"))
    ax.set_xlabel(parameter_label)
    ax.set_ylabel("IBPA [deg]")
    return _save(fig, path)
