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

import numbers
from typing import Optional, Union

import numpy as np
from numpy.typing import ArrayLike

from . import _core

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


# --------------------------------------------------------------------------- input checking
def _mode(mode) -> str:
    if not isinstance(mode, str) or mode.lower() not in _MODE_ALIASES:
        raise ValueError(f'mode must be "plunge" or "pitch" (also "bending" or "torsion"), got {mode!r}')
    return _MODE_ALIASES[mode.lower()]


def _finite_array(name: str, value, kinds: str, dtype, what: str) -> np.ndarray:
    """``value`` as a finite array of ``dtype`` (numpy kinds ``kinds``), else ValueError naming ``name``."""
    if isinstance(value, (str, bytes)) or value is None:
        raise ValueError(f"{name} must be {what}, got {value!r}")
    try:
        a = np.asarray(value)
    except Exception as exc:
        raise ValueError(f"{name} must be {what}: {exc}") from None
    if a.dtype.kind == "b" or a.dtype.kind not in kinds:
        raise ValueError(f"{name} must be {what}, got dtype {a.dtype}")
    a = a.astype(dtype)
    bad = ~np.isfinite(a)
    if bad.any():
        raise ValueError(f"{name} must be finite, got {a[bad].flat[0]!r}")
    return a


def _real(name: str, value) -> np.ndarray:
    """``value`` as a float64 array of finite reals, else ValueError naming ``name``."""
    return _finite_array(name, value, "iuf", np.float64, "a finite real number or array")


def _complex(name: str, value) -> np.ndarray:
    return _finite_array(name, value, "iufc", np.complex128, "a finite (complex) amplitude or array")


def _check(ok, name: str, allowed: str, values: np.ndarray) -> None:
    ok = np.asarray(ok)
    if not ok.all():
        raise ValueError(f"{name} must be {allowed}, got {np.asarray(values)[~ok].flat[0]!r}")


def _flow(gap_chord, stagger_deg, mach, reduced_frequency, ibpa_deg, pitch_axis):
    s = _real("gap_chord", gap_chord)
    _check(s > 0.0, "gap_chord", "> 0 (gap-to-chord ratio s/c)", s)
    th = _real("stagger_deg", stagger_deg)
    _check(np.abs(th) < 90.0, "stagger_deg", "in (-90, 90) degrees", th)
    m = _real("mach", mach)
    _check((m >= 0.0) & (m < 1.0), "mach", "in [0, 1) (subsonic)", m)
    lam = _real("reduced_frequency", reduced_frequency)
    _check(lam >= 0.0, "reduced_frequency", ">= 0 (lambda = omega c / U)", lam)
    sig = _real("ibpa_deg", ibpa_deg)
    x = _real("pitch_axis", pitch_axis)
    return s, th, m, lam, sig, x


def _wrap_deg(sig: np.ndarray) -> np.ndarray:
    """Exact wrap to (-180, 180] degrees (sigma + 360 gives bit-identical results)."""
    w = np.mod(sig, 360.0)
    return np.where(w > 180.0, w - 360.0, w)


def _n_points(value) -> int:
    if value is None:
        return 0
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral):
        raise ValueError(f"n_points must be None or an integer >= 2, got {value!r}")
    if int(value) < 2:
        raise ValueError(f"n_points must be None or an integer >= 2, got {value!r}")
    return int(value)


def _threads(value) -> int:
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral) or not 1 <= int(value) <= 256:
        raise ValueError(f"threads must be an integer in [1, 256], got {value!r}")
    return int(value)


def _kernel(value) -> str:
    if not isinstance(value, str) or value.lower() not in ("auto", "smith", "whitehead"):
        raise ValueError(f"kernel must be one of 'auto', 'smith', 'whitehead', got {value!r}")
    return value.lower()


def _out(a: np.ndarray, shape) -> FloatOrArray:
    a = np.asarray(a, dtype=np.float64).reshape(shape)
    return float(a) if a.ndim == 0 else a


def _resonance_note(err: ValueError, s, th, m, lam) -> ValueError:
    msg = str(err)
    if "resonan" in msg.lower() and "resonance IBPAs" not in msg:
        try:
            from .cascade import resonance_ibpa_deg

            lo, hi = resonance_ibpa_deg(float(s.flat[0]), float(th.flat[0]), float(m.flat[0]), float(lam.flat[0]))
            if s.size == th.size == m.size == lam.size == 1:
                msg += f" (resonance IBPAs {lo:.10g} and {hi:.10g} degrees)"
        except Exception:  # pragma: no cover - best effort only
            pass
    return ValueError(msg)


def _sweep_args(gap_chord, stagger_deg, mach, reduced_frequency, ibpa_deg, pitch_axis, *extra):
    """Broadcast the cascade arguments (and extra arrays); flat C++ inputs and the result shape."""
    s, th, m, lam, sig, x = _flow(gap_chord, stagger_deg, mach, reduced_frequency, ibpa_deg, pitch_axis)
    try:
        arrays = np.broadcast_arrays(s, th, m, lam, sig, x, *extra)
    except ValueError as exc:
        raise ValueError(f"arguments cannot be broadcast together: {exc}") from None
    shape = arrays[0].shape
    flat = [np.ascontiguousarray(a).reshape(-1) for a in arrays]
    flat[1] = np.deg2rad(flat[1])
    flat[4] = np.deg2rad(_wrap_deg(flat[4]))
    return shape, flat, (s, th, m, lam)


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
    n_pts, kern, nthr = _n_points(n_points), _kernel(kernel), _threads(threads)
    shape, f, raw = _sweep_args(gap_chord, stagger_deg, mach, reduced_frequency, ibpa_deg, pitch_axis)
    try:
        out = _e.damping_sweep(*f, _e.parse_mode(md), n_pts, kern, nthr)
    except ValueError as err:
        raise _resonance_note(err, *raw) from None
    return _out(out, shape)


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
    n_pts, kern, nthr = _n_points(n_points), _kernel(kernel), _threads(threads)
    y = _complex("plunge", plunge)
    t = _complex("pitch", pitch)
    shape, f, raw = _sweep_args(gap_chord, stagger_deg, mach, reduced_frequency, ibpa_deg, pitch_axis, y, t)
    try:
        out = _e.work_sweep(*f[:6], f[6].astype(np.complex128), f[7].astype(np.complex128), n_pts, kern, nthr)
    except ValueError as err:
        raise _resonance_note(err, *raw) from None
    return _out(out, shape)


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
    ref = _mode(reference)
    a = _complex(ref, plunge if ref == "plunge" else pitch)
    if (a == 0).any():
        raise ValueError(f"{ref} amplitude must be non-zero for a damping normalised by the {ref} amplitude, got 0")
    cw = work_per_cycle(gap_chord, stagger_deg, mach, reduced_frequency, ibpa_deg, plunge, pitch, pitch_axis, **solver)
    return _out(-np.asarray(cw) / (np.pi * np.abs(a) ** 2), np.broadcast(np.asarray(cw), a).shape)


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
    w = _real("work", work)
    a = np.abs(_complex("amplitude", amplitude))
    if (a == 0).any():
        raise ValueError("amplitude must be finite and non-zero, got 0")
    w, a = np.broadcast_arrays(w, a)
    return _out(-w / (np.pi * a**2), w.shape)


# --------------------------------------------------------------------------- given coefficients
def _blocks(coefficients) -> tuple:
    """(..., 2, 2) or (..., 5, 5) complex array -> (batch shape, (n, 4) blocks array)."""
    try:
        c = np.asarray(coefficients)
    except Exception as exc:
        raise ValueError(f"coefficients must be a complex array of shape (..., 2, 2) or (..., 5, 5): {exc}") from None
    if c.dtype.kind not in "iufc" or c.ndim < 2 or c.shape[-2:] not in ((2, 2), (5, 5)):
        raise ValueError(
            f"coefficients must be a complex array of shape (..., 2, 2) or (..., 5, 5), got shape {c.shape}"
        )
    b = c[..., :2, :2].astype(np.complex128)
    if not np.isfinite(b).all():
        raise ValueError("coefficients must be finite (in the motion block [..., :2, :2])")
    return b.shape[:-2], b


def _coefficient_setup(coefficients, reduced_frequency, pitch_axis, coefficient_axis, *extra):
    bshape, b = _blocks(coefficients)
    lam = _real("reduced_frequency", reduced_frequency)
    _check(lam >= 0.0, "reduced_frequency", ">= 0 (lambda = omega c / U)", lam)
    x = _real("pitch_axis", pitch_axis)
    x0 = x if coefficient_axis is None else _real("coefficient_axis", coefficient_axis)
    try:
        shape = np.broadcast_shapes(bshape, lam.shape, x.shape, x0.shape, *(e.shape for e in extra))
    except ValueError as exc:
        raise ValueError(f"arguments cannot be broadcast together: {exc}") from None
    n = int(np.prod(shape, dtype=np.int64))
    blocks = np.ascontiguousarray(np.broadcast_to(b, shape + (2, 2)).reshape(n, 4))

    def flat(a, dtype=np.float64):
        return np.ascontiguousarray(np.broadcast_to(a, shape).reshape(n), dtype=dtype)

    return shape, blocks, flat(lam), flat(x), flat(x0), [flat(e, np.complex128) for e in extra]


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
    return _out(_e.damping_blocks(blocks, lam, _e.parse_mode(md), x, x0), shape)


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
    if method not in ("closed", "integrate"):
        raise ValueError(f'method must be "closed" or "integrate", got {method!r}')
    if method == "integrate":
        if isinstance(n_steps, (bool, np.bool_)) or not isinstance(n_steps, numbers.Integral) or n_steps < 3:
            raise ValueError(f"n_steps must be an integer >= 3, got {n_steps!r}")
    y = _complex("plunge", plunge)
    t = _complex("pitch", pitch)
    shape, blocks, lam, x, x0, (yf, tf_) = _coefficient_setup(
        coefficients, reduced_frequency, pitch_axis, coefficient_axis, y, t
    )
    steps = 0 if method == "closed" else int(n_steps)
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
