"""Plots (matplotlib, pure Python): the assumed-mode energy method, and the p-k flutter plots.

The p-k plots :func:`damping_ratio_vs_ibpa` (Fig. 6.3 style), :func:`root_locus` (Fig. 6.4) and
:func:`stability_map` (rpm x IBPA) are defined in :mod:`turboflutter.plot_flutter` and available
here as well.

Every function returns the :class:`matplotlib.figure.Figure` and, given ``path``, also writes it
as a PNG.  Figures are created without pyplot (no GUI backend, safe on a headless machine); pass
``ax`` to draw into an existing axes instead.

Sign convention (see :mod:`turboflutter.energy`): aerodynamic damping ``Xi > 0`` is stable, so
the upper half of the plot is shaded as stable and the lower half as unstable.
"""

from __future__ import annotations

import os
from typing import Optional, Sequence, Tuple, Union

import numpy as np
from numpy.typing import ArrayLike

__all__ = [
    "damping_vs_ibpa",
    "damping_vs_frequency",
    "damping_curve",
    "frequency_curve",
    "damping_ratio_vs_ibpa",
    "root_locus",
    "stability_map",
]

_STABLE = "#2ca02c"
_UNSTABLE = "#d62728"
_RESONANCE = "#7f7f7f"


def _figure(ax, figsize):
    if ax is not None:
        return ax.figure, ax
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize, layout="constrained")
    return fig, fig.add_subplot()


def _curves(x: ArrayLike, y: ArrayLike, labels) -> Tuple[np.ndarray, np.ndarray, list]:
    x = np.asarray(x, dtype=np.float64).reshape(-1)
    y = np.asarray(y, dtype=np.float64)
    if y.ndim == 1:
        y = y[:, None]
    if y.ndim != 2 or y.shape[0] != x.size:
        raise ValueError(f"damping must have shape ({x.size},) or ({x.size}, n_curves), got {np.shape(y)}")
    if labels is None:
        labels = [None] * y.shape[1]
    elif isinstance(labels, str):
        labels = [labels]
    labels = list(labels)
    if len(labels) != y.shape[1]:
        raise ValueError(f"label must give one label per curve ({y.shape[1]}), got {len(labels)}")
    return x, y, labels


def _shade(ax, y: np.ndarray) -> None:
    """Shade Xi > 0 as stable and Xi < 0 as unstable, with y-limits that include 0."""
    finite = y[np.isfinite(y)]
    lo = min(0.0, float(finite.min())) if finite.size else -1.0
    hi = max(0.0, float(finite.max())) if finite.size else 1.0
    pad = 0.08 * (hi - lo if hi > lo else 1.0)
    lo, hi = lo - pad, hi + pad
    ax.axhspan(0.0, hi, color=_STABLE, alpha=0.10, lw=0, zorder=0, label="stable ($\\Xi > 0$)")
    ax.axhspan(lo, 0.0, color=_UNSTABLE, alpha=0.10, lw=0, zorder=0, label="unstable ($\\Xi < 0$)")
    ax.axhline(0.0, color="k", lw=0.8, zorder=1)
    ax.set_ylim(lo, hi)


def _fill_unstable(ax, x: np.ndarray, yk: np.ndarray) -> None:
    ax.fill_between(x, yk, 0.0, where=yk < 0.0, interpolate=True, color=_UNSTABLE, alpha=0.25, lw=0, zorder=2)


def _finish(fig, ax, path, title, xlabel, ylabel, dpi):
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8, framealpha=0.85)
    if path is not None:
        path = os.fspath(path)
        if os.path.isdir(path):
            raise ValueError(f"path must be a file name for the PNG, got the directory {path!r}")
        fig.savefig(path, dpi=dpi, format="png")
    return fig


def damping_vs_ibpa(
    ibpa_deg: ArrayLike,
    damping: ArrayLike,
    *,
    resonance_ibpa_deg: Optional[Sequence[float]] = None,
    gap_chord: Optional[float] = None,
    stagger_deg: Optional[float] = None,
    mach: Optional[float] = None,
    reduced_frequency: Optional[float] = None,
    label: Union[None, str, Sequence[str]] = None,
    title: Optional[str] = None,
    ylabel: str = r"aerodynamic damping $\Xi$",
    ax=None,
    path: Union[None, str, os.PathLike] = None,
    figsize: Tuple[float, float] = (7.0, 4.2),
    dpi: int = 120,
):
    """Plot aerodynamic damping against inter-blade phase angle.

    The half-planes ``Xi > 0`` (stable) and ``Xi < 0`` (unstable) are shaded and the IBPA
    ranges where a curve is unstable are filled; the acoustic-resonance IBPAs are marked by
    dashed vertical lines (between them the acoustic waves propagate).

    Parameters
    ----------
    ibpa_deg : array_like
        IBPAs in degrees, shape (n,).
    damping : array_like
        Damping values, shape (n,) or (n, n_curves).
    resonance_ibpa_deg : sequence of float, optional
        Resonance IBPAs to mark (degrees), e.g. ``tf.resonance_ibpa_deg(...)`` or
        ``tf.linsub(...).resonance_ibpa_deg``.
    gap_chord, stagger_deg, mach, reduced_frequency : float, optional
        When all four are given and ``resonance_ibpa_deg`` is not, the resonances are computed
        with :func:`turboflutter.resonance_ibpa_deg`.
    label : str or sequence of str, optional
        Legend label(s), one per curve.
    title, ylabel : str, optional
        Axes title and y label.
    ax : matplotlib.axes.Axes, optional
        Draw into these axes (their figure is returned); by default a new Figure is made.
    path : str or path-like, optional
        Write the figure to this PNG file.
    figsize : tuple of float, optional
        Size of a new figure, inches.
    dpi : int, optional
        Resolution of the PNG.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    ValueError
        For mismatched shapes or a directory as ``path``.

    Examples
    --------
    >>> import numpy as np
    >>> from turboflutter import plot
    >>> s = np.linspace(-180, 180, 73)
    >>> fig = plot.damping_vs_ibpa(s, 0.2 + np.sin(np.deg2rad(s)), resonance_ibpa_deg=(-60.0, 120.0))
    """
    x, y, labels = _curves(ibpa_deg, damping, label)
    if resonance_ibpa_deg is None and None not in (gap_chord, stagger_deg, mach, reduced_frequency):
        from .cascade import resonance_ibpa_deg as _res

        resonance_ibpa_deg = _res(gap_chord, stagger_deg, mach, reduced_frequency)
    fig, ax = _figure(ax, figsize)
    _shade(ax, y)
    order = np.argsort(x, kind="stable")
    for k in range(y.shape[1]):
        ax.plot(x[order], y[order, k], lw=1.6, label=labels[k], zorder=3)
        _fill_unstable(ax, x[order], y[order, k])
    if resonance_ibpa_deg is not None:
        res = [float(r) for r in resonance_ibpa_deg]
        first = True
        for r in res:
            # mark the resonance at its wrapped value, and at +-360 if that is inside the plotted range
            for rr in (r - 360.0, r, r + 360.0):
                if x.min() - 1e-9 <= rr <= x.max() + 1e-9:
                    ax.axvline(rr, color=_RESONANCE, ls="--", lw=1.0, zorder=2,
                               label="acoustic resonance" if first else None)
                    first = False
    ax.set_xlim(float(x.min()), float(x.max()))
    span = float(x.max() - x.min())
    if span >= 180.0:
        step = 45.0 if span <= 400.0 else 90.0
        ax.set_xticks(np.arange(np.ceil(x.min() / step) * step, x.max() + 1e-9, step))
    return _finish(fig, ax, path, title, "inter-blade phase angle $\\sigma$ [deg]", ylabel, dpi)


def damping_vs_frequency(
    reduced_frequency: ArrayLike,
    damping: ArrayLike,
    *,
    label: Union[None, str, Sequence[str]] = None,
    title: Optional[str] = None,
    ylabel: str = r"aerodynamic damping $\Xi$",
    ax=None,
    path: Union[None, str, os.PathLike] = None,
    figsize: Tuple[float, float] = (7.0, 4.2),
    dpi: int = 120,
):
    """Plot aerodynamic damping against reduced frequency, stable/unstable regions shaded.

    Parameters
    ----------
    reduced_frequency : array_like
        Reduced frequencies lambda = omega c / U, shape (n,).
    damping : array_like
        Damping values, shape (n,) or (n, n_curves).
    label, title, ylabel, ax, path, figsize, dpi
        As in :func:`damping_vs_ibpa`.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    ValueError
        For mismatched shapes or a directory as ``path``.
    """
    x, y, labels = _curves(reduced_frequency, damping, label)
    fig, ax = _figure(ax, figsize)
    _shade(ax, y)
    order = np.argsort(x, kind="stable")
    for k in range(y.shape[1]):
        ax.plot(x[order], y[order, k], lw=1.6, label=labels[k], zorder=3)
        _fill_unstable(ax, x[order], y[order, k])
    ax.set_xlim(float(x.min()), float(x.max()))
    return _finish(fig, ax, path, title, "reduced frequency $\\lambda = \\omega c / U$", ylabel, dpi)


def _avoid_resonance(ibpa_deg: np.ndarray, res: Tuple[float, float], tol: float = 1e-7) -> np.ndarray:
    """Nudge grid IBPAs that fall exactly on an acoustic resonance (where the solver refuses)."""
    s = ibpa_deg.copy()
    for r in res:
        wrapped = np.mod(s - r + 180.0, 360.0) - 180.0
        s = np.where(np.abs(wrapped) < tol, s + 2.0 * tol, s)
    return s


def damping_curve(
    gap_chord: float,
    stagger_deg: float,
    mach: float,
    reduced_frequency: float,
    mode: str = "pitch",
    pitch_axis: float = 0.5,
    *,
    ibpa_deg: Optional[ArrayLike] = None,
    n: int = 361,
    threads: int = 1,
    title: Optional[str] = None,
    label: Optional[str] = None,
    ax=None,
    path: Union[None, str, os.PathLike] = None,
    **kwargs,
):
    """Compute and plot the damping curve of a cascade over IBPA.

    Parameters
    ----------
    gap_chord, stagger_deg, mach, reduced_frequency : float
        Cascade and flow (see :func:`turboflutter.aerodynamic_damping`).
    mode : {"pitch", "plunge"}, optional
        Pure mode.
    pitch_axis : float, optional
        Torsion axis, chord fraction from the leading edge.
    ibpa_deg : array_like, optional
        IBPAs in degrees; default ``n`` points from -180 to 180.  Points exactly at an acoustic
        resonance are moved by 2e-7 degrees.
    n : int, optional
        Number of IBPAs of the default grid.
    threads : int, optional
        Worker threads of the solver.
    title, label, ax, path
        As in :func:`damping_vs_ibpa`; ``**kwargs`` are passed on to it.

    Returns
    -------
    matplotlib.figure.Figure
    """
    from .cascade import resonance_ibpa_deg as _res
    from .energy import aerodynamic_damping

    res = _res(gap_chord, stagger_deg, mach, reduced_frequency)
    s = np.linspace(-180.0, 180.0, int(n)) if ibpa_deg is None else np.asarray(ibpa_deg, dtype=np.float64)
    s = _avoid_resonance(s, res)
    xi = aerodynamic_damping(gap_chord, stagger_deg, mach, reduced_frequency, s, mode=mode,
                             pitch_axis=pitch_axis, threads=threads)
    if title is None:
        title = (f"{mode}: s/c = {gap_chord:g}, stagger = {stagger_deg:g} deg, M = {mach:g}, "
                 f"$\\lambda$ = {reduced_frequency:g}" + (f", x = {pitch_axis:g}" if mode != "plunge" else ""))
    return damping_vs_ibpa(s, xi, resonance_ibpa_deg=res, label=label, title=title, ax=ax, path=path, **kwargs)


def frequency_curve(
    gap_chord: float,
    stagger_deg: float,
    mach: float,
    ibpa_deg: float,
    mode: str = "pitch",
    pitch_axis: float = 0.5,
    *,
    reduced_frequency: Optional[ArrayLike] = None,
    threads: int = 1,
    title: Optional[str] = None,
    label: Optional[str] = None,
    ax=None,
    path: Union[None, str, os.PathLike] = None,
    **kwargs,
):
    """Compute and plot the damping of a cascade over reduced frequency at a fixed IBPA.

    Parameters
    ----------
    gap_chord, stagger_deg, mach, ibpa_deg : float
        Cascade, flow and inter-blade phase angle (degrees).
    mode, pitch_axis, threads
        As in :func:`damping_curve`.
    reduced_frequency : array_like, optional
        Reduced frequencies; default 60 points from 0.05 to 1.5.
    title, label, ax, path
        As in :func:`damping_vs_frequency`; ``**kwargs`` are passed on to it.

    Returns
    -------
    matplotlib.figure.Figure
    """
    from .energy import aerodynamic_damping

    lam = np.linspace(0.05, 1.5, 60) if reduced_frequency is None else np.asarray(reduced_frequency, dtype=np.float64)
    xi = aerodynamic_damping(gap_chord, stagger_deg, mach, lam, ibpa_deg, mode=mode, pitch_axis=pitch_axis,
                             threads=threads)
    if title is None:
        title = (f"{mode}: s/c = {gap_chord:g}, stagger = {stagger_deg:g} deg, M = {mach:g}, "
                 f"$\\sigma$ = {ibpa_deg:g} deg" + (f", x = {pitch_axis:g}" if mode != "plunge" else ""))
    return damping_vs_frequency(lam, xi, label=label, title=title, ax=ax, path=path, **kwargs)


# the p-k flutter plots (turboflutter.plot_flutter), also under turboflutter.plot
from .plot_flutter import damping_ratio_vs_ibpa, root_locus, stability_map  # noqa: E402
