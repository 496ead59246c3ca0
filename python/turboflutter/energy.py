"""Assumed-mode energy method: aerodynamic work per cycle and aerodynamic damping.

For a blade section vibrating harmonically in an assumed mode at its structural frequency, the
work done by the unsteady aerodynamic loads over one cycle tells whether the flow feeds energy
into the vibration (theory chapter 4, eq. 4.1-4.14).  The public API of the compiled core in
``turboflutter._core.energy``; every function broadcasts its numeric arguments like numpy.

Conventions
-----------
- Angles (stagger, inter-blade phase angle) are in **degrees** here (names ending in ``_deg``);
  mode amplitudes are in chords (plunge) and **radians** (pitch).
- Time factor ``exp(+i w t)``; reduced frequency ``lambda = w c / U`` on the full chord; IBPA as
  in :func:`turboflutter.linsub` (blade ``m`` leads blade 0 by ``m * sigma``).
- Motion in the Standard-Configuration convention (eq. 4.7-4.9):
  ``y(t) = c Re(plunge exp(i w t))`` is the bending displacement of the pitch axis normal to the
  chord (LINSUB's +y), ``theta(t) = Re(pitch exp(i w t))`` the torsion about ``pitch_axis``
  (chord fraction from the leading edge), positive **nose up** (LINSUB's ``alpha = -theta``).
  Complex amplitudes carry the phases: ``pitch = theta_bar * exp(1j * phi)``.
- Work per cycle ``W = (1/2) rho U**2 c**2 C_w`` per unit span, done **by the flow on the blade**:
  ``C_w > 0`` feeds the vibration.  Aerodynamic damping ``Xi = -C_w / (pi a**2)`` with ``a`` the
  plunge amplitude (chords) or the pitch amplitude (radians): ``Xi > 0`` is **stable**.
- Coefficient matrices (for the ``*_from_coefficients`` functions) are LINSUB-normalised: column
  0 per plunge velocity ``h_dot / U``, column 1 per anticlockwise pitch ``alpha``; lift per
  ``rho U c``, moment per ``rho U c**2`` about ``coefficient_axis``.  A (..., 5, 5) LINSUB array
  may be passed: only its motion block ``[..., :2, :2]`` is used.

Closed forms (matrix referred to the pitch axis): ``Xi_plunge = -2 lambda Re C[0, 0]`` and
``Xi_pitch = -2 Im C[1, 1]``.  ``C_w`` can also be obtained by direct time integration of the
real signals (``method="integrate"``), an independent route.
"""

from __future__ import annotations

from typing import Optional, Union

import numpy as np
from numpy.typing import ArrayLike

from . import _args, _core

__all__ = [
    "MODES",
    "aerodynamic_damping",
    "work_per_cycle",
    "mode_damping",
    "damping_from_work",
    "damping_from_coefficients",
    "work_per_cycle_from_coefficients",
    "work_matrix",
]

_e = _core.energy

#: Accepted values of ``mode`` (``"bending"`` and ``"torsion"`` are aliases).
MODES = ("plunge", "pitch")
_MODE_ALIASES = {"plunge": "plunge", "pitch": "pitch", "bending": "plunge", "torsion": "pitch"}

FloatOrArray = Union[float, np.ndarray]


# --------------------------------------------------------------------------- conversion
def _mode(mode):
    """``mode`` as the C++ enum (C++ checks the name; case-insensitive)."""
    return _e.parse_mode(_args.text(mode, "mode").lower())


def _wrap_deg(sig: np.ndarray) -> np.ndarray:
    """Exact wrap to (-180, 180] degrees (sigma + 360 gives bit-identical results; NaN and
    infinities pass to C++, which refuses them)."""
    with np.errstate(invalid="ignore"):  # np.mod of an infinity: the value is not used
        w = np.mod(sig, 360.0)
    return np.where(np.isfinite(sig), np.where(w > 180.0, w - 360.0, w), sig)


def _out(a: np.ndarray, shape) -> FloatOrArray:
    a = np.asarray(a, dtype=np.float64).reshape(shape)
    return float(a) if a.ndim == 0 else a


def _solver(n_points, kernel, threads):
    return _args.n_points(n_points), _args.text(kernel, "kernel").lower(), _args.integer(threads, "threads")


def _sweep_args(gap_chord, stagger_deg, mach, reduced_frequency, ibpa_deg, pitch_axis, **extra):
    """The cascade arguments (and complex ``extra`` arrays) converted and broadcast: the result
    shape and the flat arrays for C++ (stagger and IBPA in radians)."""
    named = [("gap_chord", _args.real_array(gap_chord, "gap_chord")),
             ("stagger_deg", _args.real_array(stagger_deg, "stagger_deg")),
             ("mach", _args.real_array(mach, "mach")),
             ("reduced_frequency", _args.real_array(reduced_frequency, "reduced_frequency")),
             ("ibpa_deg", _args.real_array(ibpa_deg, "ibpa_deg")),
             ("pitch_axis", _args.real_array(pitch_axis, "pitch_axis"))]
    named += [(k, _args.complex_array(v, k)) for k, v in extra.items()]
    shape, flat = _args.broadcast(named)
    flat[1] = np.deg2rad(flat[1])
    flat[4] = np.deg2rad(_wrap_deg(flat[4]))
    return shape, flat


# --------------------------------------------------------------------------- cascade API
def aerodynamic_damping(
    gap_chord: ArrayLike,
    stagger_deg: ArrayLike,
    mach: ArrayLike,
    reduced_frequency: ArrayLike,
    ibpa_deg: ArrayLike,
    mode: str = "pitch",
    pitch_axis: ArrayLike = 0.5,
    *,
    n_points: Optional[int] = None,
    kernel: str = "auto",
    threads: int = 1,
) -> FloatOrArray:
    """Aerodynamic damping of a pure plunge or pitch mode of a flat-plate cascade.

    ``Xi = -C_w / (pi a**2)`` (eq. 4.4), positive for stable motion; independent of the
    amplitude ``a`` (linear theory).  Closed form from the cascade coefficient matrix about the
    pitch axis: ``Xi_plunge = -2 lambda Re C[0, 0]``, ``Xi_pitch = -2 Im C[1, 1]``.

    Parameters
    ----------
    gap_chord : float or array_like
        Gap-to-chord ratio s/c, > 0.
    stagger_deg : float or array_like
        Stagger angle in degrees, in (-90, 90).
    mach : float or array_like
        Mach number, 0 <= M < 1.
    reduced_frequency : float or array_like
        Reduced frequency lambda = omega c / U on the full chord, >= 0.
    ibpa_deg : float or array_like
        Inter-blade phase angle in degrees (any finite value; sigma + 360 is the same).
    mode : {"pitch", "plunge"}, optional
        Pure torsion about ``pitch_axis`` (normalised by the pitch amplitude in radians) or pure
        bending (normalised by the plunge amplitude in chords; ``pitch_axis`` is then irrelevant).
    pitch_axis : float or array_like, optional
        Torsion axis, chord fraction from the leading edge (default mid-chord).
    n_points : int or None, optional
        Collocation points of the cascade solver (>= 2); None selects its converged default.
    kernel : {"auto", "smith", "whitehead"}, optional
        Kernel of the cascade solver (see :func:`turboflutter.linsub`).
    threads : int, optional
        Worker threads (1 to 256) for arrays of points; the result does not depend on it.

    Returns
    -------
    float or numpy.ndarray
        The damping, a float for scalar inputs, else an array of the broadcast shape.

    Raises
    ------
    ValueError
        For an unknown ``mode``, an input out of range or not finite, arguments that do not
        broadcast, an IBPA exactly at an acoustic resonance, or ``reduced_frequency`` and
        ``ibpa_deg`` both zero.  The message names the parameter and the allowed range.

    Examples
    --------
    >>> import numpy as np, turboflutter as tf
    >>> xi = tf.aerodynamic_damping(0.75, 55.0, 0.18, 0.244, np.arange(-180, 180, 10.0) + 5.0,
    ...                             mode="pitch", pitch_axis=0.5)
    >>> xi.shape
    (36,)
    """
    md = _mode(mode)
    n_pts, kern, nthr = _solver(n_points, kernel, threads)
    shape, f = _sweep_args(gap_chord, stagger_deg, mach, reduced_frequency, ibpa_deg, pitch_axis)
    return _out(_e.damping_sweep(*f, md, n_pts, kern, nthr), shape)


def work_per_cycle(
    gap_chord: ArrayLike,
    stagger_deg: ArrayLike,
    mach: ArrayLike,
    reduced_frequency: ArrayLike,
    ibpa_deg: ArrayLike,
    plunge: ArrayLike = 0.0,
    pitch: ArrayLike = 0.0,
    pitch_axis: ArrayLike = 0.5,
    *,
    n_points: Optional[int] = None,
    kernel: str = "auto",
    threads: int = 1,
) -> FloatOrArray:
    """Aerodynamic work-per-cycle coefficient ``C_w`` of a combined plunge-pitch mode.

    ``W = (1/2) rho U**2 c**2 C_w`` per unit span is the work done by the flow on the blade over
    one cycle (eq. 4.2-4.5); ``C_w > 0`` feeds energy into the vibration.  ``C_w`` is a quadratic
    form in the amplitudes.

    Parameters
    ----------
    gap_chord, stagger_deg, mach, reduced_frequency, ibpa_deg : float or array_like
        As in :func:`aerodynamic_damping`.
    plunge : complex or array_like, optional
        Complex bending amplitude ``y_bar * exp(1j * phi_y)`` of the pitch axis, in chords, along
        LINSUB's +y (normal to the chord).
    pitch : complex or array_like, optional
        Complex torsion amplitude ``theta_bar * exp(1j * phi_theta)`` in **radians**, nose up
        (LINSUB's ``alpha = -theta``), about ``pitch_axis``.
    pitch_axis : float or array_like, optional
        Torsion axis, chord fraction from the leading edge (default mid-chord).
    n_points, kernel, threads
        As in :func:`aerodynamic_damping`.

    Returns
    -------
    float or numpy.ndarray
        ``C_w``, a float for scalar inputs, else an array of the broadcast shape.

    Raises
    ------
    ValueError
        As :func:`aerodynamic_damping`, and for non-finite amplitudes.

    Examples
    --------
    >>> import numpy as np, turboflutter as tf
    >>> cw = tf.work_per_cycle(0.75, 55.0, 0.18, 0.244, 45.0, plunge=0.01,
    ...                        pitch=0.02 * np.exp(1j * np.deg2rad([0.0, 90.0])), pitch_axis=0.5)
    >>> cw.shape
    (2,)
    """
    n_pts, kern, nthr = _solver(n_points, kernel, threads)
    shape, f = _sweep_args(gap_chord, stagger_deg, mach, reduced_frequency, ibpa_deg, pitch_axis,
                           plunge=plunge, pitch=pitch)
    return _out(_e.work_sweep(*f, n_pts, kern, nthr), shape)


def mode_damping(
    gap_chord: ArrayLike,
    stagger_deg: ArrayLike,
    mach: ArrayLike,
    reduced_frequency: ArrayLike,
    ibpa_deg: ArrayLike,
    plunge: ArrayLike = 0.0,
    pitch: ArrayLike = 0.0,
    pitch_axis: ArrayLike = 0.5,
    reference: str = "pitch",
    **solver,
) -> FloatOrArray:
    """Damping of a combined mode, normalised by one of its amplitudes.

    ``Xi = -C_w / (pi |a|**2)`` with ``a = pitch`` (radians, ``reference="pitch"``) or
    ``a = plunge`` (chords, ``reference="plunge"``).

    Parameters
    ----------
    gap_chord, stagger_deg, mach, reduced_frequency, ibpa_deg, plunge, pitch, pitch_axis
        As in :func:`work_per_cycle`.
    reference : {"pitch", "plunge"}, optional
        Which amplitude normalises the work.
    **solver
        ``n_points``, ``kernel``, ``threads`` as in :func:`aerodynamic_damping`.

    Returns
    -------
    float or numpy.ndarray

    Raises
    ------
    ValueError
        As :func:`work_per_cycle`, for an unknown ``reference`` and where the reference
        amplitude is zero.
    """
    ref = _e.mode_name(_mode(reference))
    a = _args.complex_array(plunge if ref == "plunge" else pitch, ref)
    if (a == 0).any():
        raise ValueError(f"{ref} amplitude must be non-zero for a damping normalised by the {ref} amplitude, got 0")
    cw = work_per_cycle(gap_chord, stagger_deg, mach, reduced_frequency, ibpa_deg, plunge, pitch, pitch_axis, **solver)
    return damping_from_work(cw, np.abs(a))


def damping_from_work(work: ArrayLike, amplitude: ArrayLike) -> FloatOrArray:
    """``Xi = -work / (pi amplitude**2)`` (eq. 4.4), e.g. for CFD work per cycle.

    Parameters
    ----------
    work : float or array_like
        Work-per-cycle coefficient ``C_w``.
    amplitude : float, complex or array_like
        Amplitude of the reference motion (chords or radians); only its modulus is used.

    Returns
    -------
    float or numpy.ndarray

    Raises
    ------
    ValueError
        For non-finite values or a zero amplitude.
    """
    shape, (w, a) = _args.broadcast([("work", _args.real_array(work, "work")),
                                     ("amplitude", np.abs(_args.complex_array(amplitude, "amplitude")))])
    return _out([_e.damping_from_work(wi, ai) for wi, ai in zip(w.tolist(), a.tolist())], shape)


# --------------------------------------------------------------------------- given coefficients
def _blocks(coefficients) -> tuple:
    """(..., 2, 2) or (..., 5, 5) complex array -> (batch shape, (n, 4) blocks array)."""
    what = "a complex array of shape (..., 2, 2) or (..., 5, 5)"
    c = _args.complex_array(coefficients, "coefficients", what=what)
    if c.ndim < 2 or c.shape[-2:] not in ((2, 2), (5, 5)):
        raise ValueError(f"coefficients must be {what}, got shape {c.shape}")
    b = c[..., :2, :2]
    return b.shape[:-2], b


def _coefficient_setup(coefficients, reduced_frequency, pitch_axis, coefficient_axis, *extra):
    bshape, b = _blocks(coefficients)
    lam = _args.real_array(reduced_frequency, "reduced_frequency")
    x = _args.real_array(pitch_axis, "pitch_axis")
    x0 = x if coefficient_axis is None else _args.real_array(coefficient_axis, "coefficient_axis")
    named = [("coefficients", np.empty(bshape)), ("reduced_frequency", lam), ("pitch_axis", x),
             ("coefficient_axis", x0)] + [(k, e) for k, e in extra]
    shape, _ = _args.broadcast(named)
    n = int(np.prod(shape, dtype=np.int64))
    blocks = np.ascontiguousarray(np.broadcast_to(b, shape + (2, 2)).reshape(n, 4))

    def flat(a, dtype=np.float64):
        return np.ascontiguousarray(np.broadcast_to(a, shape).reshape(n), dtype=dtype)

    return shape, blocks, flat(lam), flat(x), flat(x0), [flat(e, np.complex128) for _, e in extra]


def damping_from_coefficients(
    coefficients: ArrayLike,
    reduced_frequency: ArrayLike,
    mode: str = "pitch",
    pitch_axis: ArrayLike = 0.5,
    coefficient_axis: Optional[ArrayLike] = None,
) -> FloatOrArray:
    """Pure-mode damping from given LINSUB-normalised coefficient matrices (closed form).

    Parameters
    ----------
    coefficients : array_like
        Complex array of shape (..., 2, 2) or (..., 5, 5) (LINSUB order and normalisation, see
        the module docstring), e.g. ``tf.linsub(...).coefficients`` or CFD coefficients.
    reduced_frequency : float or array_like
        Reduced frequency lambda of each matrix, >= 0.
    mode : {"pitch", "plunge"}, optional
        Pure torsion about ``pitch_axis`` or pure bending.
    pitch_axis : float or array_like, optional
        Torsion axis, chord fraction from the leading edge.
    coefficient_axis : float or array_like or None, optional
        Axis to which the matrices' pitch column and moment row refer (LINSUB's original program:
        0, the leading edge).  None: the matrices refer to ``pitch_axis``.

    Returns
    -------
    float or numpy.ndarray
        Damping, of the broadcast batch shape.

    Raises
    ------
    ValueError
        For a wrong shape, non-finite entries, an unknown ``mode`` or an input out of range.

    Examples
    --------
    >>> import numpy as np, turboflutter as tf
    >>> c = np.array([[-3.0 - 0.5j, -3.2 - 1.0j], [-0.8 - 0.2j, -0.7 - 0.6j]])
    >>> round(tf.energy.damping_from_coefficients(c, 0.5, "pitch"), 6)
    1.2
    """
    md = _mode(mode)
    shape, blocks, lam, x, x0, _ = _coefficient_setup(coefficients, reduced_frequency, pitch_axis, coefficient_axis)
    return _out(_e.damping_blocks(blocks, lam, md, x, x0), shape)


def work_per_cycle_from_coefficients(
    coefficients: ArrayLike,
    reduced_frequency: ArrayLike,
    plunge: ArrayLike = 0.0,
    pitch: ArrayLike = 0.0,
    pitch_axis: ArrayLike = 0.5,
    coefficient_axis: Optional[ArrayLike] = None,
    method: str = "closed",
    n_steps: int = 64,
) -> FloatOrArray:
    """Work-per-cycle coefficient ``C_w`` from given LINSUB-normalised coefficient matrices.

    Parameters
    ----------
    coefficients, reduced_frequency, pitch_axis, coefficient_axis
        As in :func:`damping_from_coefficients`.
    plunge, pitch : complex or array_like, optional
        Complex amplitudes as in :func:`work_per_cycle` (chords, radians nose up).
    method : {"closed", "integrate"}, optional
        ``"closed"``: the quadratic form of the coefficient matrix; ``"integrate"``: direct
        numerical integration of ``F(t) x_dot(t)`` over one cycle of the real signals (lift and
        moment transferred to the pitch axis) on ``n_steps`` instants.
    n_steps : int, optional
        Instants of the periodic rectangle rule for ``method="integrate"`` (>= 3; exact to
        rounding for any value >= 3, since the integrand is a trigonometric polynomial of degree 2).

    Returns
    -------
    float or numpy.ndarray

    Raises
    ------
    ValueError
        For a wrong shape, non-finite entries or amplitudes, an unknown ``method``, ``n_steps < 3``.
    """
    if _args.text(method, "method") not in ("closed", "integrate"):
        raise ValueError(f'method must be "closed" or "integrate", got {method!r}')
    steps = 0 if method == "closed" else _args.integer(n_steps, "n_steps")
    if method == "integrate" and steps == 0:  # 0 is the binding's "closed form"
        raise ValueError("n_steps must be >= 3, got 0")
    y = _args.complex_array(plunge, "plunge")
    t = _args.complex_array(pitch, "pitch")
    shape, blocks, lam, x, x0, (yf, tf_) = _coefficient_setup(
        coefficients, reduced_frequency, pitch_axis, coefficient_axis, ("plunge", y), ("pitch", t)
    )
    return _out(_e.work_per_cycle_blocks(blocks, lam, yf, tf_, x, x0, steps), shape)


def work_matrix(
    coefficients: ArrayLike,
    reduced_frequency: ArrayLike,
    pitch_axis: ArrayLike = 0.5,
    coefficient_axis: Optional[ArrayLike] = None,
) -> np.ndarray:
    """Hermitian work matrix ``A``: ``C_w = pi q^H A q`` with ``q = (plunge, pitch)``.

    The pure-mode dampings are ``-A[0, 0]`` (plunge) and ``-A[1, 1]`` (pitch); the eigenvector of
    the largest eigenvalue of ``A`` is the least damped combined mode (unit norm).

    Parameters
    ----------
    coefficients, reduced_frequency, pitch_axis, coefficient_axis
        As in :func:`damping_from_coefficients`.

    Returns
    -------
    numpy.ndarray
        complex128 array of shape (..., 2, 2).
    """
    shape, blocks, lam, x, x0, _ = _coefficient_setup(coefficients, reduced_frequency, pitch_axis, coefficient_axis)
    return np.asarray(_e.work_matrix_blocks(blocks, lam, x, x0)).reshape(shape + (2, 2))
