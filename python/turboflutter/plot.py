"""Plots (matplotlib, pure Python): the energy method's damping curves and the p-k flutter plots.

- aerodynamic damping of a cascade: :func:`damping_vs_ibpa`, :func:`damping_vs_frequency`,
  :func:`damping_curve`, :func:`frequency_curve` (``Xi > 0`` stable, see
  :mod:`turboflutter.energy`);
- p-k flutter results (:class:`turboflutter.flutter.PkResult`): :func:`damping_ratio_vs_ibpa`
  (Fig. 6.3 style), :func:`root_locus` (Fig. 6.4) and :func:`stability_map` (parameter x IBPA);
  a root is stable when ``Re s < 0``, i.e. when its damping ratio ``-Re s / |s|`` is positive;
- forced response (:mod:`turboflutter.forced`): :func:`forced_response` (amplitude against
  frequency per blade), :func:`amplification_histogram` (with Whitehead's bound) and
  :func:`campbell_diagram` (engine-order lines and their crossings).

Every IBPA given is drawn: the IBPA plots wrap the angles to the plotted range (``ibpa_range``
``"symmetric"``: (-180, 180], or ``"positive"``: [0, 360)) or draw them against the nodal
diameter (``xaxis="nodal_diameter"`` with ``n_blades``); roots that failed (NaN) are marked on
the axis and counted in the legend, unconverged roots drawn as open markers.  The acoustic
resonance IBPAs are marked (given, or computed per strip of a blade model).

Every function returns the :class:`matplotlib.figure.Figure` and, given ``path``, also writes it
as a PNG.  Figures are created without pyplot (no GUI backend, safe on a headless machine); pass
``ax`` to draw into an existing axes instead.
"""

from __future__ import annotations

import os
from typing import List, Optional, Sequence, Tuple, Union

import numpy as np
from numpy.typing import ArrayLike

__all__ = [
    "IBPA_RANGES",
    "wrap_ibpa_deg",
    "damping_vs_ibpa",
    "damping_vs_frequency",
    "damping_curve",
    "frequency_curve",
    "damping_ratio_vs_ibpa",
    "root_locus",
    "stability_map",
    "forced_response",
    "amplification_histogram",
    "campbell_diagram",
]

_STABLE = "#2ca02c"
_UNSTABLE = "#d62728"
_RESONANCE = "#7f7f7f"
_FAILED = "#444444"
_COLORS = ["#1f77b4", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf"]

#: Values of ``ibpa_range``: "symmetric" wraps to (-180, 180], "positive" to [0, 360).
IBPA_RANGES = ("symmetric", "positive")


def wrap_ibpa_deg(ibpa_deg: ArrayLike, ibpa_range: str = "symmetric") -> np.ndarray:
    """Wrap IBPAs [deg] to (-180, 180] (``"symmetric"``) or [0, 360) (``"positive"``).

    Parameters
    ----------
    ibpa_deg : array_like
        Inter-blade phase angles [deg].
    ibpa_range : {"symmetric", "positive"}, optional
        The range wrapped to.

    Returns
    -------
    ndarray of float
        The angles wrapped, same shape.
    """
    x = np.asarray(ibpa_deg, dtype=np.float64)
    if ibpa_range == "symmetric":
        return 180.0 - np.mod(180.0 - x, 360.0)
    if ibpa_range == "positive":
        return np.mod(x, 360.0)
    raise ValueError(f"ibpa_range must be one of {', '.join(map(repr, IBPA_RANGES))}, got {ibpa_range!r}")


class _IbpaAxis:
    """Maps IBPAs [deg] to the plotted coordinate: wrapped degrees, or the (signed) nodal diameter."""

    def __init__(self, ibpa_range: Optional[str], xaxis: str = "ibpa", n_blades: Optional[int] = None,
                 name: str = "xaxis"):
        if ibpa_range is not None and ibpa_range not in IBPA_RANGES:
            raise ValueError(f"ibpa_range must be one of {', '.join(map(repr, IBPA_RANGES))}, got {ibpa_range!r}")
        if xaxis not in ("ibpa", "nodal_diameter"):
            raise ValueError(f"{name} must be 'ibpa' or 'nodal_diameter', got {xaxis!r}")
        if xaxis == "nodal_diameter":
            if isinstance(n_blades, (bool, np.bool_)) or not isinstance(n_blades, (int, np.integer)) or n_blades < 1:
                raise ValueError(f"n_blades must be an integer >= 1 for {name}='nodal_diameter', got {n_blades!r}")
            if ibpa_range is None:
                ibpa_range = "symmetric"
        self.range, self.xaxis, self.n_blades = ibpa_range, xaxis, n_blades

    def __call__(self, ibpa_deg) -> np.ndarray:
        x = np.asarray(ibpa_deg, dtype=np.float64)
        if self.range is not None:
            x = wrap_ibpa_deg(x, self.range)
        if self.xaxis == "nodal_diameter":
            x = x * self.n_blades / 360.0
        return x

    def limits(self, x: np.ndarray) -> Tuple[float, float]:
        if self.range is None:
            return float(np.min(x)), float(np.max(x))
        lo, hi = (-180.0, 180.0) if self.range == "symmetric" else (0.0, 360.0)
        if self.xaxis == "nodal_diameter":
            return lo * self.n_blades / 360.0, hi * self.n_blades / 360.0
        return lo, hi

    def ticks(self, ax, x: np.ndarray) -> None:
        lo, hi = self.limits(x)
        ax.set_xlim(lo, hi)
        if self.xaxis == "nodal_diameter":
            n = self.n_blades
            step = max(1, int(np.ceil((hi - lo) / 16.0)))
            ax.set_xticks(np.arange(np.ceil(lo), np.floor(hi) + 1e-9, step))
            return
        span = hi - lo
        if span >= 180.0:
            step = 45.0 if span <= 400.0 else 90.0
            ax.set_xticks(np.arange(np.ceil(lo / step) * step, hi + 1e-9, step))

    @property
    def label(self) -> str:
        if self.xaxis == "nodal_diameter":
            return f"nodal diameter (IBPA x N / 360, N = {self.n_blades}; > 0 forward)"
        return "inter-blade phase angle $\\sigma$ [deg]"


def _mark_resonances(ax, axis: "_IbpaAxis", values, x: np.ndarray, color=_RESONANCE, label="acoustic resonance",
                     lw=1.0, alpha=1.0) -> int:
    """Vertical dashed lines at resonance IBPAs [deg] (wrapped; at +-360 too when inside an
    unwrapped range).  Returns the number of lines drawn."""
    lo, hi = axis.limits(x)
    drawn = 0
    for r in values:
        r = float(r)
        if not np.isfinite(r):
            continue
        cands = [axis(r)] if axis.range is not None else [r - 360.0, r, r + 360.0]
        for rr in cands:
            if lo - 1e-9 <= rr <= hi + 1e-9:
                ax.axvline(rr, color=color, ls="--", lw=lw, alpha=alpha, zorder=2,
                           label=label if drawn == 0 else None)
                drawn += 1
    return drawn


def _periodic_spline(x: np.ndarray, y: np.ndarray, period: float, t: np.ndarray) -> np.ndarray:
    """Periodic cubic spline through (x, y), x strictly increasing within one period, at t.

    The second derivatives solve the cyclic system
    h[i-1] m[i-1] + 2 (h[i-1] + h[i]) m[i] + h[i] m[i+1] = 6 (d[i] - d[i-1]), d[i] = (y[i+1] - y[i]) / h[i],
    indices modulo n; dense solve, O(n^3) for the n <= a few hundred IBPAs of a plot."""
    x = np.asarray(x, dtype=np.float64)
    y = np.asarray(y, dtype=np.float64)
    n = x.size
    h = np.diff(np.append(x, x[0] + period))
    d = (np.roll(y, -1) - y) / h
    a = np.zeros((n, n))
    i = np.arange(n)
    a[i, (i - 1) % n] += h[(i - 1) % n]
    a[i, i] += 2.0 * (h[(i - 1) % n] + h)
    a[i, (i + 1) % n] += h
    m = np.linalg.solve(a, 6.0 * (d - np.roll(d, 1)))
    u = x[0] + np.mod(np.asarray(t, dtype=np.float64) - x[0], period)
    k = np.clip(np.searchsorted(x, u, side="right") - 1, 0, n - 1)
    hk, s0, s1 = h[k], u - x[k], x[k] + h[k] - u
    m0, m1 = m[k], m[(k + 1) % n]
    y0, y1 = y[k], y[(k + 1) % n]
    return (m0 * s1 ** 3 + m1 * s0 ** 3) / (6.0 * hk) + (y0 / hk - m0 * hk / 6.0) * s1 + (y1 / hk - m1 * hk / 6.0) * s0


def _mark_failed(ax, x: np.ndarray, color, label) -> None:
    """Mark x positions of failed (NaN) points on the bottom of the axes."""
    if x.size:
        from matplotlib.transforms import blended_transform_factory

        tr = blended_transform_factory(ax.transData, ax.transAxes)
        ax.plot(x, np.full(x.size, 0.03), "x", color=color, ms=7, mew=1.6, transform=tr, clip_on=False,
                zorder=5, label=label)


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
    ibpa_range: Optional[str] = None,
    xaxis: str = "ibpa",
    n_blades: Optional[int] = None,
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
    ibpa_range : {None, "symmetric", "positive"}, optional
        None: the IBPAs as given (the axis spans them); ``"symmetric"``: wrapped to (-180, 180];
        ``"positive"``: wrapped to [0, 360).
    xaxis : {"ibpa", "nodal_diameter"}, optional
        Draw against the IBPA, or against the nodal diameter ``IBPA N / 360`` (needs ``n_blades``;
        signed, positive = forward travelling).
    n_blades : int, optional
        Blade count N for ``xaxis="nodal_diameter"``.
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
        Points whose damping is not finite are marked with crosses on the IBPA axis.

    Raises
    ------
    ValueError
        For mismatched shapes, an unknown ``ibpa_range``/``xaxis`` or a directory as ``path``.

    Examples
    --------
    >>> import numpy as np
    >>> from turboflutter import plot
    >>> s = np.linspace(-180, 180, 73)
    >>> fig = plot.damping_vs_ibpa(s, 0.2 + np.sin(np.deg2rad(s)), resonance_ibpa_deg=(-60.0, 120.0))
    """
    x, y, labels = _curves(ibpa_deg, damping, label)
    axis = _IbpaAxis(ibpa_range, xaxis, n_blades)
    x = axis(x)
    if resonance_ibpa_deg is None and None not in (gap_chord, stagger_deg, mach, reduced_frequency):
        from .cascade import resonance_ibpa_deg as _res

        resonance_ibpa_deg = _res(gap_chord, stagger_deg, mach, reduced_frequency)
    fig, ax = _figure(ax, figsize)
    _shade(ax, y)
    order = np.argsort(x, kind="stable")
    for k in range(y.shape[1]):
        line, = ax.plot(x[order], y[order, k], lw=1.6, label=labels[k], zorder=3,
                        marker="o" if x.size <= 72 else None, ms=3)
        _fill_unstable(ax, x[order], y[order, k])
        bad = ~np.isfinite(y[:, k])
        if bad.any():
            _mark_failed(ax, x[bad], line.get_color(), f"{labels[k] + ': ' if labels[k] else ''}"
                                                       f"not finite ({int(bad.sum())})")
    if resonance_ibpa_deg is not None:
        _mark_resonances(ax, axis, resonance_ibpa_deg, x)
    axis.ticks(ax, x)
    return _finish(fig, ax, path, title, axis.label, ylabel, dpi)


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
        As in :func:`damping_vs_ibpa`.
    **kwargs
        Passed on to :func:`damping_vs_ibpa`.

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
        As in :func:`damping_vs_frequency`.
    **kwargs
        Passed on to :func:`damping_vs_frequency`.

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


# --------------------------------------------------------------------------- p-k flutter plots
def _labels(mode_labels, p):
    if mode_labels is None:
        return [f"mode {k}" for k in range(p)]
    mode_labels = list(mode_labels)
    if len(mode_labels) != p:
        raise ValueError(f"mode_labels must give one label per mode ({p}), got {len(mode_labels)}")
    return mode_labels


def _save(fig, path, dpi=120):
    if path is not None:
        path = os.fspath(path)
        if os.path.isdir(path):
            raise ValueError(f"path must be a file name for the PNG, got the directory {path!r}")
        fig.savefig(path, dpi=dpi, format="png")
    return fig


def _reference_arrays(reference, p):
    ib = np.asarray(reference["ibpa_deg"], dtype=float).ravel()
    ev = np.asarray(reference["eigenvalues"], dtype=complex)
    if ev.ndim == 1:
        ev = ev[:, None]
    if ev.shape[0] != ib.size or ev.shape[1] > p:
        raise ValueError(f"reference eigenvalues must have shape ({ib.size}, <= {p}), got {ev.shape}")
    return ib, ev


def _pk_arrays(result):
    """IBPAs (n,), damping ratios (n, P), eigenvalues (n, P) or None, converged (n, P) of a
    PkResult (or any object with these attributes, e.g. an xarray selection with dims
    (ibpa_deg, mode))."""
    ib = np.asarray(result.ibpa_deg, dtype=float).reshape(-1)
    zeta = np.asarray(result.damping_ratio, dtype=float)
    if zeta.ndim == 1:
        zeta = zeta[:, None]
    if zeta.ndim != 2 or zeta.shape[0] != ib.size:
        raise ValueError(f"result.damping_ratio must have shape ({ib.size}, n_modes), got {zeta.shape}")
    ev = getattr(result, "eigenvalues", None)
    ev = None if ev is None else np.asarray(ev, dtype=complex).reshape(zeta.shape)
    conv = getattr(result, "converged", None)
    conv = np.ones(zeta.shape, dtype=bool) if conv is None else np.asarray(conv, dtype=bool).reshape(zeta.shape)
    return ib, zeta, ev, conv


def _strip_resonances(strips, result, p) -> List[List[float]]:
    """Per mode, the acoustic-resonance IBPAs [deg] of every strip at the mode's reduced frequency
    (median over the IBPAs of the root's per-strip reduced frequency)."""
    from .cascade import resonance_ibpa_deg as _res

    strips = list(getattr(strips, "strips", strips))
    lam = np.asarray(getattr(result, "reduced_frequency"), dtype=float)
    if lam.ndim != 3 or lam.shape[1] != p or lam.shape[2] != len(strips):
        raise ValueError(f"result.reduced_frequency must have shape (n_ibpa, {p}, {len(strips)}) for these "
                         f"{len(strips)} strips, got {lam.shape}")
    out = []
    for k in range(p):
        vals = []
        for m, st in enumerate(strips):
            col = lam[:, k, m]
            col = col[np.isfinite(col)]
            if col.size:
                vals.extend(_res(st.gap_chord, st.stagger_deg, st.mach, float(np.median(col))))
        out.append(vals)
    return out


def damping_ratio_vs_ibpa(result, ax=None, path: Optional[str] = None, mode_labels: Optional[Sequence[str]] = None,
                          reference: Optional[dict] = None, reference_label: str = "reference",
                          spline: bool = True, figsize=(7.0, 4.2), *, ibpa_range: str = "symmetric",
                          xaxis: str = "ibpa", n_blades: Optional[int] = None, strips=None,
                          resonance_ibpa_deg: Optional[Sequence[float]] = None, title: Optional[str] = None):
    """Damping ratio against IBPA (or nodal diameter), one marker series per mode (Fig. 6.3 style).

    Every IBPA of ``result`` is drawn, wrapped to ``ibpa_range``: converged roots as filled
    markers, unconverged ones open, failed ones (NaN) as crosses on the axis (counted in the
    legend).

    Parameters
    ----------
    result : turboflutter.flutter.PkResult
        Or any object with ``ibpa_deg`` (n,), ``damping_ratio`` (n, P) and optionally
        ``converged``, ``eigenvalues``, ``reduced_frequency`` (n, P, M).
    ax : matplotlib.axes.Axes, optional
        Draw into these axes (default: a new figure).
    path : str, optional
        Also write the figure there as a PNG.
    mode_labels : sequence of str, optional
        One legend label per mode (default ``"mode k"``).
    reference : dict, optional
        ``{"ibpa_deg": (n,), "eigenvalues": (n, P') complex}`` drawn as open squares.
    reference_label : str
        Legend label of ``reference``.
    spline : bool
        Add a periodic cubic spline through the converged points (as Fig. 6.3), if scipy is
        present, the IBPAs distinct and at least 4.
    figsize : tuple of float
        Size of a new figure [in].
    ibpa_range : {"symmetric", "positive"}, optional
        Axis (-180, 180] or [0, 360); the IBPAs are wrapped to it.
    xaxis : {"ibpa", "nodal_diameter"}, optional
        Against the IBPA, or the signed nodal diameter ``IBPA N / 360`` (needs ``n_blades``).
    n_blades : int, optional
        Blade count N (for ``xaxis="nodal_diameter"``).
    strips : BladeModel or sequence of Strip, optional
        Mark each strip's two acoustic-resonance IBPAs at each mode's reduced frequency (thin
        dashed lines in the mode's colour).
    resonance_ibpa_deg : sequence of float, optional
        Further resonance IBPAs to mark (grey dashed lines).
    title : str, optional
        Axes title.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    ValueError
        For wrong label counts, shapes, ``ibpa_range``/``xaxis`` values or a missing ``n_blades``.
    """
    axis = _IbpaAxis(ibpa_range, xaxis, n_blades)
    ib, zeta, _, conv = _pk_arrays(result)
    p = zeta.shape[1]
    labels = _labels(mode_labels, p)
    res_by_mode = _strip_resonances(strips, result, p) if strips is not None else None
    fig, ax = _figure(ax, figsize)
    x = axis(ib)
    order = np.argsort(x, kind="stable")
    x, zeta, conv = x[order], zeta[order], conv[order]
    for k in range(p):
        col = _COLORS[k % len(_COLORS)]
        z = 100.0 * zeta[:, k]
        ok = np.isfinite(z)
        good, loose = ok & conv[:, k], ok & ~conv[:, k]
        ax.plot(x[good], z[good], "o", color=col, ms=4, label=f"{labels[k]} (p-k)")
        if loose.any():
            ax.plot(x[loose], z[loose], "o", mfc="none", color=col, ms=6,
                    label=f"{labels[k]}: not converged ({int(loose.sum())})")
        if (~ok).any():
            _mark_failed(ax, x[~ok], col, f"{labels[k]}: failed ({int((~ok).sum())})")
        if spline and good.sum() >= 4:
            xs, ys = x[good], zeta[good, k]
            period = 360.0 if axis.xaxis == "ibpa" else float(axis.n_blades)
            if np.all(np.diff(xs) > 0) and xs[-1] - xs[0] < period:
                lo, hi = axis.limits(x)
                grid = np.linspace(lo, hi, 400)
                ax.plot(grid, 100.0 * _periodic_spline(xs, ys, period, grid), "-", color=col, lw=1)
            else:  # points spanning a period or more (or repeated): straight segments
                ax.plot(xs, 100.0 * ys, "-", color=col, lw=1)
        if res_by_mode is not None:
            _mark_resonances(ax, axis, res_by_mode[k], x, color=col, lw=0.8, alpha=0.6,
                             label=f"{labels[k]}: acoustic resonances of the strips")
    if resonance_ibpa_deg is not None:
        _mark_resonances(ax, axis, resonance_ibpa_deg, x)
    if reference is not None:
        rib, rev = _reference_arrays(reference, p)
        rx = axis(rib)
        for k in range(rev.shape[1]):
            z = -rev[:, k].real / np.abs(rev[:, k])
            ax.plot(rx, 100.0 * z, "s", mfc="none", color=_COLORS[k % len(_COLORS)], ms=5,
                    label=f"{labels[k]} ({reference_label})")
    ax.axhline(0.0, color="k", lw=0.8)
    lo, hi = ax.get_ylim()
    ax.axhspan(min(lo, 0.0), 0.0, color=_UNSTABLE, alpha=0.07, lw=0)
    ax.set_ylim(lo, hi)
    axis.ticks(ax, x)
    ax.set_xlabel(axis.label.replace("inter-blade phase angle $\\sigma$", "IBPA"))
    ax.set_ylabel("damping ratio  -Re s/|s|  [%]")
    if title:
        ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    return _save(fig, path)


def root_locus(result, ax=None, path: Optional[str] = None, mode_labels: Optional[Sequence[str]] = None,
               reference: Optional[dict] = None, reference_label: str = "reference", annotate_every: int = 0,
               separate_modes: bool = False, figsize=None, *, ibpa_range: str = "symmetric"):
    """Eigenvalues in the complex plane, one marker series per mode (Fig. 6.4 style).

    The points are joined in the order of the IBPAs wrapped to ``ibpa_range``; unconverged roots
    are open markers; failed roots (NaN) cannot be drawn and are counted in the legend.

    Parameters
    ----------
    result : turboflutter.flutter.PkResult
        Or any object with ``ibpa_deg`` (n,), ``eigenvalues`` (n, P) and optionally ``converged``.
    ax : matplotlib.axes.Axes, optional
        Draw into these axes (default: a new figure).
    path : str, optional
        Also write the figure there as a PNG.
    mode_labels : sequence of str, optional
        One legend label per mode (default ``"mode k"``).
    reference : dict, optional
        ``{"ibpa_deg": (n,), "eigenvalues": (n, P') complex}`` drawn as open markers.
    reference_label : str
        Legend label of ``reference``.
    annotate_every : int
        Label every n-th computed point with its (wrapped) IBPA (0 = none).
    separate_modes : bool
        One panel per mode (as Figs. 6.5-6.6); ignored when ``ax`` is given.
    figsize : tuple of float, optional
        Size of a new figure [in].
    ibpa_range : {"symmetric", "positive"}, optional

    Returns
    -------
    matplotlib.figure.Figure
    """
    axis = _IbpaAxis(ibpa_range)
    ib, zeta, ev, conv = _pk_arrays(result)
    if ev is None:
        raise ValueError("result must have eigenvalues (n_ibpa, n_modes) for a root locus")
    p = ev.shape[1]
    if separate_modes and ax is None:
        from matplotlib.figure import Figure

        fig = Figure(figsize=figsize or (5.0 * p, 4.5), layout="constrained")
        axes = [fig.add_subplot(1, p, k + 1) for k in range(p)]
    else:
        fig, ax = _figure(ax, figsize or (7.0, 5.0))
        axes = [ax] * p
    x = axis(ib)
    order = np.argsort(x, kind="stable")
    labels = _labels(mode_labels, p)
    for k in range(p):
        ax = axes[k]
        col = _COLORS[k % len(_COLORS)]
        e, c = ev[order, k], conv[order, k]
        ok = np.isfinite(e)
        nbad = int((~ok).sum())
        ax.plot(e[ok].real, e[ok].imag, "o-", color=col, ms=4, lw=0.6,
                label=f"{labels[k]} (p-k)" + (f"; {nbad} failed, not drawn" if nbad else ""))
        loose = ok & ~c
        if loose.any():
            ax.plot(e[loose].real, e[loose].imag, "o", mfc="white", color=col, ms=6,
                    label=f"{labels[k]}: not converged ({int(loose.sum())})")
        if annotate_every:
            for j in range(0, e.size, annotate_every):
                if ok[j]:
                    ax.annotate(f"{x[order][j]:g}", (e[j].real, e[j].imag), fontsize=6, xytext=(3, 3),
                                textcoords="offset points")
    if reference is not None:
        rib, rev = _reference_arrays(reference, p)
        o = np.argsort(axis(rib), kind="stable")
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
                  parameter_label: str = "rpm", crossings=None, figsize=(7.0, 4.5), *,
                  ibpa_range: str = "symmetric", yaxis: str = "ibpa", n_blades: Optional[int] = None):
    """Smallest damping ratio over the modes (or of one mode) on a parameter x IBPA grid.

    Every IBPA is drawn, wrapped to ``ibpa_range``; cells without a finite damping ratio (a failed
    root or sweep point) are marked with grey crosses (counted in the legend).

    Parameters
    ----------
    parameter : array_like, shape (n,)
        Swept values (e.g. ``BoundaryResult.parameter``).
    results : sequence of PkResult, length n
        p-k results at each value (e.g. ``BoundaryResult.sweep``), all at the same IBPAs.
    ax : matplotlib.axes.Axes, optional
        Draw into these axes (default: a new figure).
    path : str, optional
        Also write the figure there as a PNG.
    mode : int, optional
        Plot this mode only (default: the least damped mode at each point).
    parameter_label : str
        Axis label of the parameter.
    crossings : sequence of Crossing, optional
        Marked as crosses (e.g. ``BoundaryResult.crossings``).
    figsize : tuple of float, optional
        Size of a new figure [in].
    ibpa_range : {"symmetric", "positive"}, optional
    yaxis : {"ibpa", "nodal_diameter"}, optional
        Against the IBPA, or the signed nodal diameter ``IBPA N / 360`` (needs ``n_blades``).
    n_blades : int, optional
        Blade count N (for ``yaxis="nodal_diameter"``).

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    ValueError
        For a length mismatch, results at different IBPAs, or ``mode`` out of range.
    """
    from matplotlib.colors import TwoSlopeNorm

    axis = _IbpaAxis(ibpa_range, yaxis, n_blades, name="yaxis")
    fig, ax = _figure(ax, figsize)
    x = np.asarray(parameter, dtype=float).ravel()
    if len(results) != x.size:
        raise ValueError(f"results must have one PkResult per parameter value ({x.size}), got {len(results)}")
    ib = np.asarray(results[0].ibpa_deg, dtype=float)
    for i, r in enumerate(results):
        if not np.array_equal(np.asarray(r.ibpa_deg, dtype=float), ib):
            raise ValueError(f"results[{i}] has other IBPAs than results[0] (a stability map needs one IBPA grid)")
    y = axis(ib)
    order = np.argsort(y, kind="stable")
    z = np.array([np.asarray(r.damping_ratio, dtype=float) for r in results])  # (n, n_ibpa, P)
    if mode is not None and not (0 <= int(mode) < z.shape[2]):
        raise ValueError(f"mode must be in [0, {z.shape[2] - 1}], got {mode!r}")
    z = z[:, order, :]
    if mode is None:
        allnan = np.all(~np.isfinite(z), axis=2)
        zz = np.where(allnan, np.nan, np.nanmin(np.where(np.isfinite(z), z, np.inf), axis=2))
        # a point where some mode failed is not known to be stable: NaN there too
        zz = np.where(np.any(~np.isfinite(z), axis=2), np.nan, zz)
    else:
        zz = z[:, :, int(mode)]
    zz = 100.0 * zz
    yy = y[order]
    finite = zz[np.isfinite(zz)]
    vmax = max(float(finite.max()) if finite.size else 1.0, 1e-3)
    vmin = min(float(finite.min()) if finite.size else -1.0, -0.25 * vmax)
    ym, zm = yy, zz
    if axis.range is not None and yy.size >= 2:
        # a wrapped axis is periodic: the first and last IBPAs' cells continue past the range's ends
        period = 360.0 if axis.xaxis == "ibpa" else float(axis.n_blades)
        ym = np.concatenate([[yy[-1] - period], yy, [yy[0] + period]])
        zm = np.concatenate([zz[:, -1:], zz, zz[:, :1]], axis=1)
    mesh = ax.pcolormesh(x, ym, zm.T, shading="nearest", cmap="RdYlGn",
                         norm=TwoSlopeNorm(vmin=vmin, vcenter=0.0, vmax=vmax))
    if x.size >= 2 and ym.size >= 2 and finite.size:
        ax.contour(x, ym, zm.T, levels=[0.0], colors="k", linewidths=1.2)
    bad = np.argwhere(~np.isfinite(zz))
    if bad.size:
        ax.plot(x[bad[:, 0]], yy[bad[:, 1]], "x", color=_FAILED, ms=6, label=f"failed ({len(bad)})")
    if crossings:
        first = True
        for c in crossings:
            if c.direction > 0:
                ax.plot(c.parameter, axis(c.ibpa_deg), "kx", ms=6, mew=2, label="flutter onset" if first else None)
                first = False
    if bad.size or crossings:
        ax.legend(fontsize=8, loc="best")
    fig.colorbar(mesh, ax=ax, label="damping ratio [%]" + ("" if mode is None else f" (mode {mode})"))
    ax.set_xlabel(parameter_label)
    ax.set_ylabel("IBPA [deg]" if axis.xaxis == "ibpa" else axis.label)
    lo, hi = axis.limits(yy)
    ax.set_ylim(min(lo, float(yy.min())), max(hi, float(yy.max())))
    return _save(fig, path)


def forced_response(result, ax=None, path: Optional[str] = None, mode: int = 0, blades: Optional[Sequence[int]] = None,
                    tuned=None, figsize=(7.0, 4.5)):
    """Modal amplitude ``|q|`` of one mode against frequency, one curve per blade.

    Parameters
    ----------
    result : turboflutter.forced.ForcedResponse
        A tuned or mistuned sweep.
    ax : matplotlib.axes.Axes, optional
        Draw into these axes (default: a new figure).
    path : str, optional
        Also write the figure there as a PNG.
    mode : int
        The mode drawn.
    blades : sequence of int, optional
        Blades drawn (default: every blade; a tuned rotor's blades coincide).
    tuned : turboflutter.forced.ForcedResponse, optional
        The tuned rotor's response, drawn dashed for reference.
    figsize : tuple of float, optional
        Size of a new figure [in].

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    ValueError
        For ``mode`` or a blade out of range.
    """
    q = np.asarray(result.modal_amplitude)
    f = np.asarray(result.frequency_hz, dtype=float)
    n, p = q.shape[1], q.shape[2]
    if not (0 <= int(mode) < p):
        raise ValueError(f"mode must be in [0, {p - 1}], got {mode!r}")
    idx = list(range(n)) if blades is None else [int(b) for b in blades]
    for b in idx:
        if not 0 <= b < n:
            raise ValueError(f"blades: blade {b} is out of range [0, {n - 1}]")
    fig, ax = _figure(ax, figsize)
    import matplotlib

    cmap = matplotlib.colormaps["viridis"]
    for i, b in enumerate(idx):
        color = cmap(i / max(len(idx) - 1, 1))
        ax.plot(f, np.abs(q[:, b, int(mode)]), lw=1.0, color=color,
                label=f"blade {b}" if len(idx) <= 8 or i in (0, len(idx) - 1) else None)
    if tuned is not None:
        ax.plot(np.asarray(tuned.frequency_hz), np.abs(np.asarray(tuned.modal_amplitude)[:, 0, int(mode)]), "k--",
                lw=1.5, label="tuned")
    ax.set_yscale("log")
    kind = "mistuned" if getattr(result, "mistuned", False) else "tuned"
    return _finish(fig, ax, path, f"forced response, mode {mode} ({kind}, IBPA {result.ibpa_deg:g} deg)",
                   "frequency [Hz]", "|q| (modal amplitude)", 120)


def amplification_histogram(amplification, n_blades: int, ax=None, path: Optional[str] = None, bins: int = 20,
                            labels: Optional[Sequence[str]] = None, figsize=(7.0, 4.5)):
    """Histogram of forced-response amplification factors with Whitehead's bound ``(1 + sqrt N)/2``.

    Parameters
    ----------
    amplification : array_like, shape (n_samples,) or (n_std, n_samples)
        Amplification factors (e.g. ``MonteCarloResult.amplification``), one histogram per row.
    n_blades : int
        Blade count N (for the bound).
    ax : matplotlib.axes.Axes, optional
        Draw into these axes (default: a new figure).
    path : str, optional
        Also write the figure there as a PNG.
    bins : int
        Bins (>= 1) over the range of the samples; the axis extends to the bound.
    labels : sequence of str, optional
        One label per row (e.g. the standard deviations).
    figsize : tuple of float, optional
        Size of a new figure [in].

    Returns
    -------
    matplotlib.figure.Figure
    """
    a = np.atleast_2d(np.asarray(amplification, dtype=float))
    if a.ndim != 2:
        raise ValueError(f"amplification must have shape (n_samples,) or (n_std, n_samples), got {np.shape(amplification)}")
    if isinstance(n_blades, (bool, np.bool_)) or not isinstance(n_blades, (int, np.integer)) or n_blades < 1:
        raise ValueError(f"n_blades must be an integer >= 1, got {n_blades!r}")
    if isinstance(bins, (bool, np.bool_)) or not isinstance(bins, (int, np.integer)) or bins < 1:
        raise ValueError(f"bins must be an integer >= 1, got {bins!r}")
    if labels is None:
        labels = [None] * a.shape[0] if a.shape[0] == 1 else [f"set {i}" for i in range(a.shape[0])]
    labels = list(labels)
    if len(labels) != a.shape[0]:
        raise ValueError(f"labels must give one label per row ({a.shape[0]}), got {len(labels)}")
    bound = (1.0 + np.sqrt(n_blades)) / 2.0
    fig, ax = _figure(ax, figsize)
    finite = a[np.isfinite(a)]
    # bins over the samples' range (not out to the bound, which would lump small spreads into one bin)
    lo = min(1.0, float(finite.min())) if finite.size else 1.0
    top = float(finite.max()) if finite.size else bound
    edges = np.linspace(lo, max(top, lo + 1e-3), int(bins) + 1)
    for i, row in enumerate(a):
        ax.hist(row[np.isfinite(row)], bins=edges, alpha=0.55, color=_COLORS[i % len(_COLORS)], label=labels[i])
    ax.axvline(bound, color=_UNSTABLE, lw=1.5, ls="--", label=f"Whitehead bound {bound:.3f}")
    ax.axvline(1.0, color="k", lw=0.8)
    ax.set_xlim(lo - 0.02 * (max(bound, top) - lo), max(bound, top) + 0.02 * (max(bound, top) - lo))
    return _finish(fig, ax, path, f"amplification factor, N = {n_blades}", "amplification factor", "samples", 120)


def campbell_diagram(campbell, ax=None, path: Optional[str] = None, mode_labels: Optional[Sequence[str]] = None,
                     figsize=(7.0, 4.5)):
    """Campbell diagram: blade-mode frequencies against speed, engine-order lines and crossings.

    Parameters
    ----------
    campbell : turboflutter.forced.CampbellResult
        From :func:`turboflutter.forced.resonance_crossings`; crossings are marked (filled when
        the p-k root there converged) and labelled with their damping ratio.
    ax : matplotlib.axes.Axes, optional
        Draw into these axes (default: a new figure).
    path : str, optional
        Also write the figure there as a PNG.
    mode_labels : sequence of str, optional
        One legend label per mode (default ``"mode k"``).
    figsize : tuple of float, optional
        Size of a new figure [in].

    Returns
    -------
    matplotlib.figure.Figure
    """
    rpm = np.asarray(campbell.rpm, dtype=float)
    fr = np.asarray(campbell.frequency_hz, dtype=float)
    labels = _labels(mode_labels, fr.shape[1])
    fig, ax = _figure(ax, figsize)
    for k in range(fr.shape[1]):
        ax.plot(rpm, fr[:, k], color=_COLORS[k % len(_COLORS)], lw=2, label=labels[k])
    top = float(np.nanmax(fr)) * 1.15
    for eo in campbell.engine_orders:
        line = eo * rpm / 60.0
        ax.plot(rpm, line, color=_RESONANCE, lw=0.8, ls="--")
        j = int(np.searchsorted(line, top)) - 1 if line[-1] > top else rpm.size - 1
        ax.annotate(f"EO {eo}", (rpm[max(j, 0)], line[max(j, 0)]), fontsize=7, color=_RESONANCE)
    first = True
    for c in campbell.crossings:
        ax.plot(c.rpm, c.frequency_hz, "o", ms=7, mfc="k" if c.converged else "none", mec="k",
                label="crossing" if first else None)
        first = False
        if np.isfinite(c.damping_ratio):
            ax.annotate(f"ND {c.nodal_diameter}, zeta {100 * c.damping_ratio:.2f}%", (c.rpm, c.frequency_hz),
                        xytext=(4, -10), textcoords="offset points", fontsize=7)
    ax.set_ylim(0.0, top)
    return _finish(fig, ax, path, f"Campbell diagram, N = {campbell.n_blades}", "speed [rpm]", "frequency [Hz]", 120)
