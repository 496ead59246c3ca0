"""State-space aeroelastic models (theory chapter 7).

Each strip's non-dimensional aerodynamic transfer matrix

    H(lambda) = [[i lambda C00, C01], [i lambda C10, C11]]   (C: the LINSUB 2 x 2 block)

is fitted with Roger's rational functions,

    H(lambda) ~ D0 + D1 (i lambda) + D2 (i lambda)^2 + sum_j A_j / (p_j + i lambda),

where ``i lambda = s c / V`` is the non-dimensional Laplace variable (time factor ``exp(s t)``) and
each lag ``p_j > 0`` an aerodynamic state.  The blade's modal structure plus these fits is a
linear state-space system ``z' = A z`` (eq. 7.3-7.8) whose eigenvalues need no iteration and whose
free response is ``exp(A t) z0``.  The real-coefficient fit suits IBPA 0 and 180 deg (where
``H(-lambda) = conj H(lambda)``); elsewhere the fit's ``residual`` tells how well it holds.

Examples
--------
>>> import numpy as np, turboflutter as tf
>>> lam = np.linspace(0.0, 2.0, 41)
>>> H = [np.array([[1.0 + 0.5j * l]]) for l in lam]          # an exactly polynomial H
>>> fit = tf.statespace.roger_fit(lam, H, n_lags=0)
>>> print(round(float(fit.D1[0, 0]), 12))
0.5
"""

from __future__ import annotations

from typing import List, Optional, Sequence

import numpy as np

from . import _args, _core
from .flutter import AeroSpec, BladeModel

_c = _core.statespace

RogerFit = _c.RogerFit
StateSpaceModel = _c.StateSpaceModel

__all__ = ["RogerFit", "StateSpaceModel", "StateSpaceRoots", "roger_fit", "fit_strips", "state_space",
           "eigenvalues", "free_response", "strip_transfer"]


def _samples(samples) -> List[np.ndarray]:
    if samples is None or isinstance(samples, (str, bytes)) or not hasattr(samples, "__iter__"):
        raise _args.ArgumentTypeError(f"samples must be a sequence of (nh, nh) complex matrices, "
                                      f"got {type(samples).__name__}")
    return [np.atleast_2d(_args.complex_array(h, f"samples[{k}]", ndim=(0, 1, 2))) for k, h in enumerate(samples)]


def _lags(lags) -> List[float]:
    return [] if lags is None else list(_args.real_array(lags, "lags", ndim=(0, 1)).reshape(-1))


def _frequencies(reduced_frequency) -> np.ndarray:
    return _args.real_array(reduced_frequency, "reduced_frequency", ndim=(0, 1)).reshape(-1)


def roger_fit(reduced_frequency, samples, n_lags: int = 2, lags: Optional[Sequence[float]] = None,
              fit_lags: bool = True, zero_weight: float = 10.0, tol: float = 1e-10,
              max_iter: int = 200) -> RogerFit:
    """Roger fit of sampled transfer matrices (eq. 7.2, 7.9-7.13).

    Parameters
    ----------
    reduced_frequency : array_like, shape (n,)
        Distinct reduced frequencies ``lambda_k >= 0``.
    samples : sequence of array_like, each (nh, nh), or array_like (n, nh, nh)
        ``H(lambda_k)``, complex.
    n_lags : int
        Number of aerodynamic lags, in [0, 12].
    lags : sequence of float, optional
        Starting lags (> 0); default: spread geometrically over the sampled frequencies.
    fit_lags : bool
        Optimise the lags (Levenberg-Marquardt on log p, the coefficients re-solved by linear least
        squares at every step); False keeps the given lags.
    zero_weight : float
        Weight, in [1, 1e6], of the real part of a ``lambda = 0`` sample (forces the static value).
    tol, max_iter
        Stop when an accepted step lowers the residual by less than ``tol`` (relative); at most
        ``max_iter`` steps.

    Returns
    -------
    RogerFit
        ``D0, D1, D2`` (nh x nh real), ``A`` (list of nh x nh), ``lags`` (increasing),
        ``residual`` (rms relative error on the samples), ``max_error``, ``iterations``,
        ``converged``, ``message`` and ``evaluate(lambda)``.

    Raises
    ------
    ValueError
        For invalid input (the message names the parameter and the allowed range).
    """
    return _c.roger_fit(_frequencies(reduced_frequency), _samples(samples), n_lags=_args.integer(n_lags, "n_lags"),
                        lags=_lags(lags), fit_lags=_args.flag(fit_lags, "fit_lags"),
                        zero_weight=_args.real(zero_weight, "zero_weight"), tol=_args.real(tol, "tol"),
                        max_iter=_args.integer(max_iter, "max_iter"))


def strip_transfer(linsub_block, reduced_frequency: float) -> np.ndarray:
    """``H = [[i lambda C00, C01], [i lambda C10, C11]]`` from a LINSUB 2 x 2 block.

    Parameters
    ----------
    linsub_block : array_like of complex, shape (2, 2)
        The lift and moment rows, plunge-velocity and pitch columns of the LINSUB coefficients.
    reduced_frequency : float
        ``lambda = w c / V`` of the block.

    Returns
    -------
    ndarray of complex, shape (2, 2)
    """
    return np.asarray(_c.strip_transfer(_args.complex_array(linsub_block, "linsub_block", shape=(2, 2)),
                                        _args.real(reduced_frequency, "reduced_frequency")))


def fit_strips(model: BladeModel, ibpa_deg: float, reduced_frequency, n_lags: int = 2,
               lags: Optional[Sequence[float]] = None, fit_lags: bool = True, zero_weight: float = 10.0,
               tol: float = 1e-10, max_iter: int = 200, aero: AeroSpec = None, n_points: Optional[int] = None,
               kernel: str = "auto") -> List[RogerFit]:
    """Roger fits of every strip's ``H_m`` at one IBPA.

    Parameters
    ----------
    model : turboflutter.flutter.BladeModel
    ibpa_deg : float
        Inter-blade phase angle [deg] (0 or 180 for an exact real-coefficient model).
    reduced_frequency : array_like
        Sample frequencies ``lambda >= 0`` (``lambda = 0`` is invalid at IBPA 0: the actuator-disc
        limit).
    n_lags, lags, fit_lags, zero_weight, tol, max_iter
        As in :func:`roger_fit`.
    aero, n_points, kernel
        Aerodynamic provider as in :func:`turboflutter.flutter.pk` (default: the cascade solver).

    Returns
    -------
    list of RogerFit
        One per strip, in the model's order.
    """
    _args.instance(model, "model", BladeModel)
    return list(_c.fit_strips(model._c, _args.angle(ibpa_deg, "ibpa_deg"), _frequencies(reduced_frequency),
                              n_lags=_args.integer(n_lags, "n_lags"), lags=_lags(lags),
                              fit_lags=_args.flag(fit_lags, "fit_lags"), zero_weight=_args.real(zero_weight, "zero_weight"),
                              tol=_args.real(tol, "tol"), max_iter=_args.integer(max_iter, "max_iter"),
                              aero=_args.aero(aero), n_points=_args.n_points(n_points), kernel=_args.text(kernel, "kernel")))


def state_space(model: BladeModel, fits: Sequence[RogerFit]) -> StateSpaceModel:
    """The state-space model ``z' = A z`` of eq. 7.8, state ``[q; q'; aerodynamic states]``.

    Parameters
    ----------
    model : turboflutter.flutter.BladeModel
    fits : sequence of RogerFit
        One 2 x 2 fit per strip (:func:`fit_strips`).

    Returns
    -------
    StateSpaceModel
        ``A``, ``M_ae``, ``C_ae``, ``K_ae``, ``n_modes``, ``n_aero_states``, ``n_states``.
    """
    _args.instance(model, "model", BladeModel)
    return _c.state_space(model._c, _args.instances(fits, "fits", RogerFit))


#: Eigenvalues of a state-space model (bound C++ class, read-only).
StateSpaceRoots = _c.StateSpaceRoots
StateSpaceRoots.__module__ = __name__


def eigenvalues(model: StateSpaceModel) -> StateSpaceRoots:
    """Eigenvalues of the state matrix; the ``P`` aeroelastic roots assigned one-to-one to the
    structural modes (MAC of the modal part weighted by closeness to the structural root).

    Parameters
    ----------
    model : StateSpaceModel
        From :func:`state_space`.

    Returns
    -------
    StateSpaceRoots
        ``eigenvalues`` (all), ``aeroelastic`` (P, by structural mode), their ``damping_ratio`` and
        ``frequency_hz``, ``modal_vectors``, ``complete`` and ``message``.
    """
    return _c.state_space_roots(_args.instance(model, "model", StateSpaceModel))


def free_response(model: StateSpaceModel, z0, times) -> np.ndarray:
    """Modal coordinates ``q(t) = [I 0 0] exp(A t) z0``, shape ``(P, len(times))``.

    Parameters
    ----------
    model : StateSpaceModel
        From :func:`state_space`.
    z0 : array_like, shape (n_states,)
        Initial state ``[q; q'; aerodynamic states]``.
    times : array_like
        Times [s], finite and >= 0.

    Returns
    -------
    ndarray of float, shape (P, len(times))
    """
    return np.asarray(_c.free_response(_args.instance(model, "model", StateSpaceModel),
                                       _args.real_array(z0, "z0", ndim=(0, 1)).reshape(-1),
                                       _args.real_array(times, "times", ndim=(0, 1)).reshape(-1)))
