"""Identification of aerodynamic responses from sampled signals (theory chapter 8).

For CFD or test records: the amplitude and phase of a periodic load at the motion's frequency
(eq. 8.1-8.3), the work per cycle and hence the aerodynamic damping, and the frequency response
of a load to a transient (step) motion (eq. 8.5-8.6).  Time factor ``exp(+i w t)``: a harmonic
signal is ``y(t) = Re(Y exp(i w t))``; ``omega`` in rad/s, times in s.

Examples
--------
>>> import numpy as np, turboflutter as tf
>>> w = 100.0
>>> t = np.linspace(0.0, 10 * 2 * np.pi / w, 2001)
>>> y = 0.5 + 0.2 * np.cos(w * t) + 0.1 * np.sin(w * t)
>>> fit = tf.identification.harmonic_fit(t, y, w)
>>> complex(round(fit.amplitude.real, 9), round(fit.amplitude.imag, 9))
(0.2-0.1j)
"""

from __future__ import annotations

import numpy as np

from . import _args, _core

_c = _core.identification

HarmonicFit = _c.HarmonicFit

__all__ = ["HarmonicFit", "harmonic_fit", "work_per_cycle", "frequency_response", "step_motion", "coefficient"]


def _vec(x, name: str) -> np.ndarray:
    return _args.real_array(x, name, ndim=(0, 1)).reshape(-1)


def harmonic_fit(t, y, omega: float, periods: int = 0, n_harmonics: int = 3) -> HarmonicFit:
    """Mean, fundamental and harmonics of a periodic signal over its last whole periods.

    Parameters
    ----------
    t, y : array_like
        Strictly increasing sample times [s] and the signal.
    omega : float
        Angular frequency of the motion [rad/s], > 0.
    periods : int
        Whole periods fitted, ending at the last sample (0: every whole period of the record);
        leave the transient out.
    n_harmonics : int
        Harmonics fitted besides the mean (1: the fundamental only), in [1, 50].

    Returns
    -------
    HarmonicFit
        ``amplitude`` (complex Y of the fundamental), ``mean``, ``harmonics`` (Y_2, Y_3, ...),
        ``distortion`` (largest harmonic / fundamental), ``residual`` (rms misfit relative),
        ``periods``, ``samples``.
    """
    return _c.harmonic_fit(_vec(t, "t"), _vec(y, "y"), _args.real(omega, "omega"), _args.integer(periods, "periods"),
                           _args.integer(n_harmonics, "n_harmonics"))


def coefficient(t, motion, load, omega: float, periods: int = 0, n_harmonics: int = 3) -> complex:
    """Complex ratio of the load to the motion at the fundamental, ``Y_load / Y_motion``.

    E.g. a lift coefficient per unit plunge from a CFD record.

    Parameters
    ----------
    t, motion, load : array_like
        Strictly increasing sample times [s], the motion and the load.
    omega : float
        Angular frequency of the motion [rad/s], > 0.
    periods, n_harmonics : int
        As in :func:`harmonic_fit` (the same for both signals).

    Returns
    -------
    complex
        The fundamental of the load divided by that of the motion.

    Raises
    ------
    ValueError
        When the motion has no component at ``omega``.
    """
    m = harmonic_fit(t, motion, omega, periods, n_harmonics)
    if m.amplitude == 0:
        raise ValueError("motion has no component at omega")
    return complex(harmonic_fit(t, load, omega, periods, n_harmonics).amplitude / m.amplitude)


def work_per_cycle(t, q, y, omega: float, periods: int = 0) -> float:
    """Work of the load ``y`` on the motion ``q`` per period, ``(1/periods) * integral y dq``.

    Parameters
    ----------
    t, q, y : array_like
        Strictly increasing sample times [s], the motion and the load.
    omega : float
        Angular frequency of the motion [rad/s], > 0.
    periods : int
        Whole periods integrated, ending at the last sample (0: every whole period of the record).

    Returns
    -------
    float
        The work per period (positive: energy fed into the motion; ``pi |Q|^2 Im C`` for harmonic
        signals ``q = Re(Q exp(i w t))``, ``y = Re(C Q exp(i w t))``).
    """
    return float(_c.work_per_cycle(_vec(t, "t"), _vec(q, "q"), _vec(y, "y"), _args.real(omega, "omega"),
                                   _args.integer(periods, "periods")))


def frequency_response(t, q, y, omega) -> np.ndarray:
    """Transfer function ``H(w) = F{y'}(w) / F{q'}(w)`` from transient signals (eq. 8.5).

    Parameters
    ----------
    t, q, y : array_like
        Sample times, the motion (a step, e.g. :func:`step_motion`) and the load, both at rest at
        ``t[0]`` and settled at the end of the record.
    omega : array_like
        Angular frequencies [rad/s], > 0, where the motion's spectrum does not vanish (a ramp
        shorter than ``1 / max(omega)``).

    Returns
    -------
    ndarray of complex, shape (len(omega),)
    """
    return np.asarray(_c.frequency_response(_vec(t, "t"), _vec(q, "q"), _vec(y, "y"), _vec(omega, "omega")))


def step_motion(t, amplitude: float, t0: float, tau: float) -> np.ndarray:
    """The step of eq. 8.6: a cosine ramp from 0 to ``amplitude`` over ``[t0, t0 + tau]``.

    Parameters
    ----------
    t : array_like
        Times [s].
    amplitude : float
        Final value of the step.
    t0, tau : float
        Start [s] and duration [s], > 0, of the ramp.

    Returns
    -------
    ndarray of float, shape (len(t),)
    """
    a, t0, tau = _args.real(amplitude, "amplitude"), _args.real(t0, "t0"), _args.real(tau, "tau")
    return np.array([_c.step_motion(x, a, t0, tau) for x in _vec(t, "t").tolist()])
