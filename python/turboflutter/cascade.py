"""Unsteady aerodynamics of a flat-plate cascade in subsonic flow (Smith's theory, LINSUB).

The public API of the compiled solver in ``turboflutter._core.cascade``.  Angles are in
**degrees** here (converted to radians for the C++ core); lengths are in chords, velocities in
the free-stream speed ``U`` and pressures in ``rho U**2``.

Conventions (those of LINSUB and the AGARD manual; see ``docs/conventions.md``):

- time factor ``exp(+i w t)``; reduced frequency ``lambda = w c / U`` on the full chord;
- inter-blade phase angle ``sigma``: blade ``m`` leads blade 0 by ``m * sigma``;
- plunge ``h`` normal to the chord, pitch ``alpha`` positive anticlockwise (trailing edge
  towards +y, nose down) about ``pitch_axis``; lift along +y; moment anticlockwise.

The 5x5 coefficient matrix (LINSUB order):

- columns: 0 plunge velocity, 1 pitch, 2 incoming vorticity wave, 3 incoming pressure wave
  travelling upstream, 4 incoming pressure wave travelling downstream;
- rows: 0 lift, 1 moment, 2 shed vorticity, 3 outgoing pressure wave travelling upstream,
  4 outgoing pressure wave travelling downstream.

Rows and columns 3-4 are exactly zero where the acoustic waves are cut off
(``waves_propagate`` is False).
"""

from __future__ import annotations

import math
import os
from typing import Optional, Tuple

import numpy as np
from numpy.typing import ArrayLike

from . import _args, _core

__all__ = [
    "CascadeResult",
    "linsub",
    "linsub_grid",
    "linsub_cost_estimate",
    "aero_matrix",
    "resonance_ibpa_deg",
    "KERNELS",
]

_c = _core.cascade

#: Names accepted by the ``kernel`` argument.
KERNELS = ("auto", "smith", "whitehead")

# --------------------------------------------------------------------------- conversion
def _wrap_deg(sigma_deg: float) -> float:
    """Exact wrap to (-180, 180] in degrees (sigma + 360 gives bit-identical results); NaN and
    infinities pass unchanged (C++ refuses them)."""
    if not math.isfinite(sigma_deg):
        return sigma_deg
    w = math.remainder(sigma_deg, 360.0)
    return 180.0 if w == -180.0 else w


def _ibpa(ibpa_deg, name: str = "ibpa_deg") -> float:
    """An IBPA [deg] as radians, wrapped exactly in degrees first."""
    if ibpa_deg is None:
        raise _args.ArgumentTypeError(f"{name} must be given (a real number), got None")
    return math.radians(_wrap_deg(_args.real(ibpa_deg, name)))


def _params(gap_chord, stagger_deg, mach, reduced_frequency, ibpa_deg, n_points, pitch_axis, kernel,
            grid_base=False, allow_slow=False):
    """CascadeParams from the user-facing arguments (converted only; CascadeParams::validate and
    the solver check them); a grid's base (``grid_base``) leaves the reduced frequency and IBPA
    unset (the grid fills them in)."""
    p = _c.CascadeParams()
    p.gap_chord = _args.real(gap_chord, "gap_chord")
    p.stagger = _args.angle(stagger_deg, "stagger_deg")
    p.mach = _args.real(mach, "mach")
    if not grid_base:
        if reduced_frequency is None:
            raise _args.ArgumentTypeError("reduced_frequency must be given (a real number), got None")
        p.reduced_frequency = _args.real(reduced_frequency, "reduced_frequency")
        p.ibpa = _ibpa(ibpa_deg)
    p.n_points = _args.n_points(n_points)
    p.pitch_axis = _args.real(pitch_axis, "pitch_axis")
    p.kernel = _c.parse_kernel(_args.text(kernel, "kernel").lower())
    p.allow_slow = _args.flag(allow_slow, "allow_slow")
    return p


# --------------------------------------------------------------------------- results
#: Result of :func:`linsub` (bound C++ class, read-only; attributes in its docstring).
CascadeResult = _c.CascadeResult
CascadeResult.__module__ = __name__


# --------------------------------------------------------------------------- API
def linsub(
    gap_chord: float,
    stagger_deg: float,
    mach: float,
    reduced_frequency: float,
    ibpa_deg: float,
    n_points: Optional[int] = None,
    pitch_axis: float = 0.0,
    kernel: str = "auto",
    series_tol: float = 1e-13,
    allow_slow: bool = False,
) -> CascadeResult:
    """Unsteady coefficients of a subsonic flat-plate cascade (LINSUB's 5x5 matrix).

    Parameters
    ----------
    gap_chord : float
        Gap-to-chord ratio s/c, > 0.
    stagger_deg : float
        Stagger angle in degrees, in (-90, 90).
    mach : float
        Inlet Mach number, 0 <= M < 1.
    reduced_frequency : float
        Reduced frequency lambda = omega c / U (full chord), >= 0.  ``0`` is the steady cascade
        (needs a non-zero IBPA).
    ibpa_deg : float
        Inter-blade phase angle in degrees, any finite value (wrapped to (-180, 180]).
    n_points : int or None, optional
        Number of collocation points (>= 2).  None (default) selects the converged default:
        ceil(9 + 1.25 lambda / (1 - M^2)), raised for tight cascades whose neighbouring blades
        come close to the chord (``_core.cascade.default_n_points_for``); it aims at 1e-11
        relative error.  Outside its calibrated range (mach <= 0.95, reduced_frequency <= 25 with
        reduced_frequency * mach <= 15, neighbouring blades' images >= 0.034 chords from the chord
        line) the default is verified by a second solve with 1.25 times the points (0.8 times near
        the 1024-point cap) and a ValueError naming ``n_points`` is raised when the two differ by
        more than 1e-8 or more than 1024 points would be needed.
    pitch_axis : float, optional
        Pitch and moment axis as a chord fraction from the leading edge (LINSUB: 0), in [-1e4, 1e4].
    kernel : {"auto", "smith", "whitehead"}, optional
        Kernel function: Smith's compressible series, Whitehead's incompressible closed form
        (M = 0 only), or "auto" (Smith, except M = 0 and IBPA = 0, where Whitehead's is used).
    series_tol : float, optional
        Relative summation target of Smith's kernel series, in [1e-13, 1e-6].  The default sums
        the collocation entries to about 1e-12; a looser value is faster, the coefficients staying
        within about ``series_tol`` of the default (1e-7, the p-k's: a third fewer operations).
    allow_slow : bool, optional
        Solve even when the solve is estimated to take longer than 1 s on the reference machine
        (Mach number near 1 with a high reduced frequency, wide gaps or many collocation points;
        see :func:`linsub_cost_estimate`).  False (default) refuses such a solve up front with a
        ValueError naming ``allow_slow``, the estimate and what to change.

    Returns
    -------
    CascadeResult
        ``coefficients`` (complex128, (5, 5)), ``waves_propagate``, ``resonance_ibpa_deg``,
        ``n_points``, ``kernel``, ``series_terms``.

    Raises
    ------
    ValueError
        For an input out of range, NaN or infinite, of the wrong type, ``n_points < 2``, an unknown
        kernel, an IBPA exactly at an acoustic resonance, or reduced frequency and IBPA both zero
        (actuator-disc limit).  The message names the parameter and the allowed range.

    Examples
    --------
    >>> import turboflutter as tf
    >>> r = tf.linsub(gap_chord=0.75, stagger_deg=55.0, mach=0.18, reduced_frequency=0.244,
    ...               ibpa_deg=72.0)
    >>> r.coefficients.shape, r.coefficients.dtype
    ((5, 5), dtype('complex128'))
    """
    p = _params(gap_chord, stagger_deg, mach, reduced_frequency, ibpa_deg, n_points, pitch_axis, kernel,
                allow_slow=allow_slow)
    p.series_tol = _args.real(series_tol, "series_tol")
    res = _c.linsub(p)
    return res


def linsub_grid(
    gap_chord: float,
    stagger_deg: float,
    mach: float,
    reduced_frequency: ArrayLike,
    ibpa_deg: ArrayLike,
    n_points: Optional[int] = None,
    pitch_axis: float = 0.0,
    kernel: str = "auto",
    threads: Optional[int] = None,
    allow_slow: bool = False,
) -> np.ndarray:
    """LINSUB coefficient matrices over an IBPA x reduced-frequency grid, multi-threaded.

    The solves run in C++ worker threads with the GIL released; the result does not depend on
    the number of threads.

    Parameters
    ----------
    gap_chord, stagger_deg, mach : float
        As in :func:`linsub`.
    reduced_frequency : float or array_like
        Scalar or 1-D array of reduced frequencies (each >= 0).
    ibpa_deg : float or array_like
        Scalar or 1-D array of inter-blade phase angles in degrees.
    n_points : int or None, optional
        Collocation points (>= 2); None selects the converged default for each frequency.
    pitch_axis : float, optional
        Pitch and moment axis, chord fraction from the leading edge, in [-1e4, 1e4].
    kernel : {"auto", "smith", "whitehead"}, optional
        As in :func:`linsub`.
    threads : int or None, optional
        Number of worker threads (1 to 256); None uses every available core (at most 64).
    allow_slow : bool, optional
        As in :func:`linsub`, for every grid point (checked before any work).

    Returns
    -------
    numpy.ndarray
        complex128 array of shape ``(len(ibpa_deg), len(reduced_frequency), 5, 5)``; a scalar
        argument contributes no axis (so scalar IBPA and 1-D frequencies give ``(n_lambda, 5, 5)``).
        ``out[i, j]`` equals ``linsub(..., reduced_frequency[j], ibpa_deg[i]).coefficients``.

    Raises
    ------
    ValueError
        As :func:`linsub`, for any grid point; also for arrays of more than one dimension or
        ``threads < 1``.

    Examples
    --------
    >>> import numpy as np, turboflutter as tf
    >>> c = tf.linsub_grid(0.75, 55.0, 0.18, reduced_frequency=[0.1, 0.244],
    ...                    ibpa_deg=np.arange(-180.0, 180.0, 45.0)[1:], n_points=20, threads=2)
    >>> c.shape
    (7, 2, 5, 5)
    """
    base = _params(gap_chord, stagger_deg, mach, None, None, n_points, pitch_axis, kernel, grid_base=True,
                   allow_slow=allow_slow)
    lam = _args.real_array(reduced_frequency, "reduced_frequency", ndim=(0, 1))
    sig = _args.real_array(ibpa_deg, "ibpa_deg", ndim=(0, 1))
    lam_shape, sig_shape = lam.shape, sig.shape
    sig_rad = [math.radians(_wrap_deg(float(x))) for x in sig.reshape(-1)]
    nthreads = max(1, min(os.cpu_count() or 1, 64)) if threads is None else _args.integer(threads, "threads")
    out = _c.linsub_grid(base, sig_rad, lam.reshape(-1).tolist(), nthreads)
    return out.reshape(sig_shape + lam_shape + (5, 5))


def aero_matrix(
    gap_chord: float,
    stagger_deg: float,
    mach: float,
    reduced_frequency: float,
    ibpa_deg: float,
    pitch_axis: float = 0.5,
    n_points: Optional[int] = None,
    kernel: str = "auto",
) -> np.ndarray:
    """Conventional aerodynamic matrix ``H_am`` (eq. 4.14) of a cascade.

    ``[[C_L_y, C_L_theta], [C_M_y, C_M_theta]]`` with the pitch ``theta`` positive pitch-up
    (clockwise) about ``pitch_axis``, the plunge ``y`` a displacement in chords, lift per
    ``rho U**2 c / 2`` and moment per ``rho U**2 c**2 / 2``.

    Parameters
    ----------
    gap_chord, stagger_deg, mach, reduced_frequency, ibpa_deg : float
        As in :func:`linsub`.
    pitch_axis : float, optional
        Pitch and moment axis, chord fraction from the leading edge (default mid-chord).
    n_points : int or None, optional
        Collocation points (>= 2); None selects the converged default.
    kernel : {"auto", "smith", "whitehead"}, optional
        As in :func:`linsub`.

    Returns
    -------
    numpy.ndarray
        complex128 array of shape (2, 2).

    Raises
    ------
    ValueError
        As :func:`linsub`.
    """
    p = _params(gap_chord, stagger_deg, mach, reduced_frequency, ibpa_deg, n_points, pitch_axis, kernel)
    h = _c.aero_matrix(p)
    return np.array(h, dtype=np.complex128, order="C")


def resonance_ibpa_deg(gap_chord: float, stagger_deg: float, mach: float, reduced_frequency: float) -> Tuple[float, float]:
    """The two acoustic-resonance inter-blade phase angles (eq. 3.36), in degrees.

    Between them (``lower < ibpa < upper``, after wrapping) the r = 0 pressure waves propagate.

    Parameters
    ----------
    gap_chord, stagger_deg, mach, reduced_frequency : float
        As in :func:`linsub`.

    Returns
    -------
    tuple of float
        ``(lower, upper)`` in degrees; both 0 at zero frequency or zero Mach number.

    Raises
    ------
    ValueError
        For an input out of range, NaN, infinite or of the wrong type.
    """
    lo, hi = _c.resonance_ibpa(_args.real(gap_chord, "gap_chord"), _args.angle(stagger_deg, "stagger_deg"),
                               _args.real(mach, "mach"), _args.real(reduced_frequency, "reduced_frequency"))
    return (math.degrees(lo), math.degrees(hi))


def linsub_cost_estimate(
    gap_chord: float,
    stagger_deg: float,
    mach: float,
    reduced_frequency: float,
    ibpa_deg: float = 90.0,
    n_points: Optional[int] = None,
    kernel: str = "auto",
    series_tol: float = 1e-13,
) -> float:
    """Estimated wall time of one :func:`linsub` solve, in seconds on the reference machine.

    An upper envelope of measured times on one core of an AMD EPYC 2-vCPU shared VM, from the
    collocation points and the window of exact acoustic harmonics (which grows like
    ``mach * reduced_frequency * gap_chord / (1 - mach**2)``).  :func:`linsub` refuses a solve
    estimated above 1 s unless ``allow_slow=True`` (docs: robustness-cascade).

    Parameters
    ----------
    gap_chord, stagger_deg, mach, reduced_frequency, ibpa_deg, n_points, kernel, series_tol
        As in :func:`linsub` (the IBPA does not change the estimate).

    Returns
    -------
    float
        Estimated seconds.

    Raises
    ------
    ValueError
        As :func:`linsub` for invalid inputs (the time bound excepted).
    """
    p = _params(gap_chord, stagger_deg, mach, reduced_frequency, ibpa_deg, n_points, 0.0, kernel, allow_slow=True)
    p.series_tol = _args.real(series_tol, "series_tol")
    p.validate()
    return float(_c.linsub_cost_estimate(p))
