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
import numbers
import os
from dataclasses import dataclass
from typing import Optional, Tuple

import numpy as np
from numpy.typing import ArrayLike

from . import _core

__all__ = [
    "CascadeResult",
    "linsub",
    "linsub_grid",
    "aero_matrix",
    "resonance_ibpa_deg",
    "KERNELS",
]

_c = _core.cascade

#: Names accepted by the ``kernel`` argument.
KERNELS = ("auto", "smith", "whitehead")

# --------------------------------------------------------------------------- input checking
def _real(name: str, value) -> float:
    """``value`` as a finite float, else ValueError naming ``name``."""
    if isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be a finite real number, got {value!r}")
    if isinstance(value, np.ndarray) and value.ndim == 0 and value.dtype.kind in "iuf":
        value = value[()]
    if not isinstance(value, numbers.Real):
        raise ValueError(f"{name} must be a finite real number, got {type(value).__name__} {value!r}")
    x = float(value)
    if not math.isfinite(x):
        raise ValueError(f"{name} must be a finite real number, got {x!r}")
    return x


def _check(ok: bool, name: str, allowed: str, value) -> None:
    if not ok:
        raise ValueError(f"{name} must be {allowed}, got {value!r}")


def _flow(gap_chord, stagger_deg, mach) -> Tuple[float, float, float]:
    s = _real("gap_chord", gap_chord)
    _check(s > 0.0, "gap_chord", "> 0 (gap-to-chord ratio s/c)", s)
    th = _real("stagger_deg", stagger_deg)
    _check(abs(th) < 90.0, "stagger_deg", "in (-90, 90) degrees", th)
    m = _real("mach", mach)
    _check(0.0 <= m < 1.0, "mach", "in [0, 1) (subsonic)", m)
    return s, th, m


def _frequency(value, name: str = "reduced_frequency") -> float:
    lam = _real(name, value)
    _check(lam >= 0.0, name, ">= 0 (lambda = omega c / U)", lam)
    return lam


def _n_points(value) -> int:
    """C++ convention: 0 selects the converged default."""
    if value is None:
        return 0
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral):
        if isinstance(value, numbers.Real) and math.isfinite(float(value)) and float(value).is_integer():
            value = int(value)
        else:
            raise ValueError(f"n_points must be None or an integer >= 2, got {value!r}")
    n = int(value)
    _check(n >= 2, "n_points", "None or an integer >= 2", n)
    return n


def _kernel(value):
    if not isinstance(value, str) or value.lower() not in KERNELS:
        raise ValueError(f"kernel must be one of {', '.join(repr(k) for k in KERNELS)}, got {value!r}")
    return _c.parse_kernel(value.lower())


def _wrap_deg(sigma_deg: float) -> float:
    """Exact wrap to (-180, 180] in degrees."""
    w = math.remainder(sigma_deg, 360.0)
    return 180.0 if w == -180.0 else w


def _params(gap_chord, stagger_deg, mach, reduced_frequency, ibpa_deg, n_points, pitch_axis, kernel,
            grid_base=False):
    """CascadeParams from the user-facing arguments; only a grid's base (``grid_base``) leaves
    the reduced frequency and IBPA unset (the grid fills them in)."""
    s, th, m = _flow(gap_chord, stagger_deg, mach)
    p = _c.CascadeParams()
    p.gap_chord = s
    p.stagger = math.radians(th)
    p.mach = m
    if not grid_base:
        for name, v in (("reduced_frequency", reduced_frequency), ("ibpa_deg", ibpa_deg)):
            if v is None:
                raise ValueError(f"{name} must be given (a finite real number), got None")
    p.reduced_frequency = 0.0 if reduced_frequency is None else _frequency(reduced_frequency)
    p.ibpa = 0.0 if ibpa_deg is None else math.radians(_wrap_deg(_real("ibpa_deg", ibpa_deg)))
    p.n_points = _n_points(n_points)
    p.pitch_axis = _real("pitch_axis", pitch_axis)
    p.kernel = _kernel(kernel)
    return p


def _reraise_with_degrees(err: ValueError, gap_chord, stagger_deg, mach, reduced_frequency):
    """Add the resonance IBPAs in degrees to a resonance error of the core."""
    msg = str(err)
    if "resonan" in msg.lower() and "deg" not in msg:
        try:
            lo, hi = resonance_ibpa_deg(gap_chord, stagger_deg, mach, reduced_frequency)
            msg = f"{msg} (ibpa_deg at an acoustic resonance; resonance IBPAs {lo:.10g} and {hi:.10g} degrees)"
        except ValueError:
            pass
    return ValueError(msg)


def _real_array(name: str, value) -> Tuple[np.ndarray, Tuple[int, ...]]:
    """A scalar or 1-D array of finite reals as a 1-D float64 array, and its original shape."""
    if isinstance(value, (str, bytes)):
        raise ValueError(f"{name} must be a real scalar or a 1-D array of finite reals, got {value!r}")
    try:
        a = np.asarray(value)
    except Exception as exc:  # ragged sequences and the like
        raise ValueError(f"{name} must be a real scalar or a 1-D array of finite reals: {exc}") from None
    if a.dtype.kind not in "iuf":
        raise ValueError(f"{name} must be a real scalar or a 1-D array of finite reals, got dtype {a.dtype}")
    if a.ndim > 1:
        raise ValueError(f"{name} must be a real scalar or a 1-D array, got an array of shape {a.shape}")
    shape = a.shape
    a = np.ascontiguousarray(a, dtype=np.float64).reshape(-1)
    bad = np.flatnonzero(~np.isfinite(a))
    if bad.size:
        raise ValueError(f"{name} must be finite, got {a[bad[0]]!r} at index {int(bad[0])}")
    return a, shape


# --------------------------------------------------------------------------- results
@dataclass(frozen=True)
class CascadeResult:
    """Result of one cascade solve (:func:`linsub`).

    Attributes
    ----------
    coefficients : numpy.ndarray
        complex128 array of shape (5, 5), LINSUB's coefficient matrix (see the module docstring
        for the order of rows and columns and their normalisation).
    waves_propagate : bool
        True when the r = 0 acoustic waves propagate (IBPA between the two resonances); else rows
        and columns 3-4 of `coefficients` are exactly zero.
    resonance_ibpa_deg : tuple of float
        The two acoustic-resonance IBPAs (lower, upper) in degrees.
    n_points : int
        Number of collocation points used.
    kernel : str
        Kernel actually used: ``"smith"`` or ``"whitehead"``.
    series_terms : int
        Kernel series terms evaluated (all matrix entries together).
    """

    coefficients: np.ndarray
    waves_propagate: bool
    resonance_ibpa_deg: Tuple[float, float]
    n_points: int
    kernel: str
    series_terms: int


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
    p = _params(gap_chord, stagger_deg, mach, reduced_frequency, ibpa_deg, n_points, pitch_axis, kernel)
    p.series_tol = _real("series_tol", series_tol)
    try:
        res = _c.linsub(p)
    except ValueError as err:
        raise _reraise_with_degrees(err, gap_chord, stagger_deg, mach, reduced_frequency) from None
    return CascadeResult(
        coefficients=np.array(res.coefficients, dtype=np.complex128, order="C"),
        waves_propagate=bool(res.waves_propagate),
        resonance_ibpa_deg=(math.degrees(res.resonance_ibpa_lower), math.degrees(res.resonance_ibpa_upper)),
        n_points=int(res.n_points),
        kernel=_c.kernel_name(res.kernel_used),
        series_terms=int(res.series_terms),
    )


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
    base = _params(gap_chord, stagger_deg, mach, None, None, n_points, pitch_axis, kernel, grid_base=True)
    lam, lam_shape = _real_array("reduced_frequency", reduced_frequency)
    bad = np.flatnonzero(lam < 0.0)
    if bad.size:
        raise ValueError(f"reduced_frequency must be >= 0, got {lam[bad[0]]!r} at index {int(bad[0])}")
    sig, sig_shape = _real_array("ibpa_deg", ibpa_deg)
    sig_rad = [math.radians(_wrap_deg(float(x))) for x in sig]
    if threads is None:
        nthreads = max(1, min(os.cpu_count() or 1, 64))
    else:
        if isinstance(threads, (bool, np.bool_)) or not isinstance(threads, numbers.Integral):
            raise ValueError(f"threads must be None or an integer in [1, 256], got {threads!r}")
        nthreads = int(threads)
        _check(1 <= nthreads <= 256, "threads", "None or an integer in [1, 256]", nthreads)
    if lam.size == 0 or sig.size == 0:
        out = np.zeros((sig.size, lam.size, 5, 5), dtype=np.complex128)
    else:
        try:
            out = _c.linsub_grid(base, sig_rad, lam.tolist(), nthreads)
        except ValueError as err:
            raise ValueError(f"linsub_grid: {err}") from None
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
    try:
        h = _c.aero_matrix(p)
    except ValueError as err:
        raise _reraise_with_degrees(err, gap_chord, stagger_deg, mach, reduced_frequency) from None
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
    s, th, m = _flow(gap_chord, stagger_deg, mach)
    lam = _frequency(reduced_frequency)
    lo, hi = _c.resonance_ibpa(s, math.radians(th), m, lam)
    return (math.degrees(lo), math.degrees(hi))
