"""Forced response of tuned and mistuned blade rows to wakes and pressure waves (docs/forced.md).

A blade (:class:`turboflutter.flutter.BladeModel`, ``P`` modes, ``M`` strips) of an ``N``-blade
row is driven per strip by an incoming vorticity wave (a wake; gust velocity ``w`` [m/s] normal
to the chord at the leading edge of blade 0, ``w exp(-i lambda x/c)`` along the chord) and/or
incoming pressure waves travelling upstream or downstream (amplitude ``p`` [Pa] at the leading
edge of blade 0).  Blade ``n`` sees blade 0's excitation times ``exp(i n sigma)``.  At each
frequency the tuned rotor solves ``(K - w^2 M + i w C - A(w, sigma)) q = F`` (``A`` the p-k's
generalized aerodynamic force, ``F = sum_m span_m U_m^T [f_m; m_m]``); a mistuned rotor solves the
``N P`` coupled equations in blade coordinates with the aerodynamic influence coefficients,
optionally truncated to ``coupling_neighbours`` blades on each side and factorised sparse
(SuiteSparse UMFPACK).  Angles are in degrees in this module (``*_deg``); time factor
``exp(+i w t)``.

Examples
--------
>>> import numpy as np
>>> import turboflutter as tf
>>> s = tf.flutter.Strip(chord=0.1, span=0.5, gap_chord=0.9, stagger_deg=20.0, mach=0.3,
...                      velocity=100.0, density=1.2, mode_shape=[[1.0], [0.0]], pitch_axis=0.4)
>>> m = tf.flutter.BladeModel(mass=[[2.0]], stiffness=[[2.0 * (2 * np.pi * 150.0) ** 2]], strips=[s])
>>> r = tf.forced.response(m, np.linspace(140.0, 160.0, 5), n_blades=8, engine_order=2, vorticity=1.0)
>>> r.modal_amplitude.shape
(5, 8, 1)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import List

import numpy as np

from . import _args
from . import flutter as _fl
from ._core import forced as _c

__all__ = [
    "ForcedResponse",
    "MonteCarloResult",
    "Crossing",
    "CampbellResult",
    "response",
    "amplification_factor",
    "amplification_factor_per_mode",
    "amplification_monte_carlo",
    "resonance_crossings",
    "engine_order_ibpa_deg",
    "rotation_direction",
    "whitehead_bound",
    "sparse_available",
]

_SOLVERS = ("auto", "dense", "sparse")


def _real(x, name):
    return _args.real(x, name)


def _npts(x):
    """Collocation points: None or 0 = the default; else 1..1024."""
    return 0 if x is None else _int(x, "n_points", 0, 1024)


def _int(x, name, lo, hi=2**31 - 1):
    """An integer argument in [lo, hi] (the range stated in the caller's terms)."""
    v = _args.integer(x, name)
    if not lo <= v <= hi:
        raise ValueError(f"{name} must be in [{lo}, {hi}], got {v}")
    return v


def _model(model):
    if not isinstance(model, _fl.BladeModel):
        raise ValueError(f"model must be a turboflutter.flutter.BladeModel, got {type(model).__name__}")
    return model


def _frequencies(frequency_hz):
    try:
        f = np.asarray(frequency_hz, dtype=float)
    except (TypeError, ValueError):
        raise ValueError("frequency_hz must be real frequencies [Hz], a scalar or shape (n_f,)") from None
    if f.ndim > 1:
        raise ValueError(f"frequency_hz must be a scalar or have shape (n_f,), got shape {f.shape}")
    f = np.atleast_1d(f)
    if f.size == 0:
        raise ValueError("frequency_hz must have at least one frequency [Hz]")
    bad = np.flatnonzero(~(np.isfinite(f) & (f > 0)))
    if bad.size:
        raise ValueError(f"frequency_hz[{bad[0]}] must be finite and > 0 [Hz], got {f[bad[0]]}")
    return [float(x) for x in f]


def _wave(x, name, n_strips):
    """None -> []; a complex scalar -> the same amplitude on every strip; (M,) -> per strip."""
    if x is None:
        return []
    try:
        a = np.asarray(x, dtype=complex)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a complex scalar or have shape (M,) = ({n_strips},)") from None
    if a.ndim == 0:
        a = np.full(n_strips, complex(a))
    if a.shape != (n_strips,):
        raise ValueError(f"{name} must be a complex scalar or have shape (M,) = ({n_strips},) (one amplitude per "
                         f"strip), got shape {a.shape}")
    bad = np.flatnonzero(~np.isfinite(a))
    if bad.size:
        raise ValueError(f"{name}[{bad[0]}] must be finite, got {a[bad[0]]}")
    return [complex(v) for v in a]


def _excitation(model, vorticity, pressure_upstream, pressure_downstream):
    m = model.n_strips
    waves = (_wave(vorticity, "vorticity", m), _wave(pressure_upstream, "pressure_upstream", m),
             _wave(pressure_downstream, "pressure_downstream", m))
    if not any(waves):
        raise ValueError("no excitation: give vorticity [m/s], pressure_upstream [Pa] or pressure_downstream [Pa] "
                         "(a complex scalar or one amplitude per strip)")
    return waves


def _per_blade(x, name, n_blades):
    if x is None:
        return []
    try:
        a = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be real numbers, shape (N,) = ({n_blades},)") from None
    if a.shape != (n_blades,):
        raise ValueError(f"{name} must have shape (N,) = ({n_blades},) (one entry per blade), got shape {a.shape}")
    bad = np.flatnonzero(~(np.isfinite(a) & (a > -1)))
    if bad.size:
        raise ValueError(f"{name}[{bad[0]}] must be finite and > -1, got {a[bad[0]]}")
    return [float(v) for v in a]


def engine_order_ibpa_deg(engine_order: int, n_blades: int, rotation: int) -> float:
    """IBPA [deg] excited by engine order ``engine_order`` on an ``n_blades`` rotor.

    ``sigma = rotation * 360 EO / N`` wrapped to (-180, 180]; ``rotation`` is +1 when the rotor
    turns towards +eta (the circumferential axis along which blade n sits at n gaps from blade 0),
    -1 otherwise (see :func:`rotation_direction` and docs/forced.md).

    Parameters
    ----------
    engine_order : int
        Engine order EO >= 1 (a pattern fixed in a neighbouring stationary row).
    n_blades : int
        Blade count N >= 1.
    rotation : int
        +1 or -1.

    Returns
    -------
    float
    """
    eo = _int(engine_order, "engine_order", 1)
    n = _int(n_blades, "n_blades", 1)
    rot = _int(rotation, "rotation", -1, 1)
    if rot == 0:
        raise ValueError("rotation must be +1 or -1, got 0")
    return float(np.rad2deg(_c.engine_order_ibpa(eo, n, rot)))


def rotation_direction(model) -> int:
    """Direction of rotation implied by the strips' stagger: ``-sign(stagger)`` (+1 for zero).

    Parameters
    ----------
    model : turboflutter.flutter.BladeModel

    Returns
    -------
    int
        +1 or -1.
    """
    return int(_c.rotation_direction(_model(model)._c))


def whitehead_bound(n_blades: int) -> float:
    """Whitehead's bound of the forced-response amplification factor, ``(1 + sqrt N) / 2``.

    Parameters
    ----------
    n_blades : int
        Blade count N >= 1.

    Returns
    -------
    float
    """
    return float(_c.whitehead_bound(_int(n_blades, "n_blades", 1)))


def sparse_available() -> bool:
    """True when this build factorises sparse (SuiteSparse UMFPACK); else ``solver='auto'`` is dense.

    Returns
    -------
    bool
    """
    return bool(_c.sparse_available())


class ForcedResponse:
    """A forced-response sweep of an ``N``-blade row in ``P`` modes over ``n_f`` frequencies.

    Attributes
    ----------
    frequency_hz : ndarray, shape (n_f,)
    modal_amplitude : ndarray of complex, shape (n_f, N, P)
        Modal coordinates of every blade (blade n of a tuned rotor: blade 0's times exp(i n sigma)).
    peak_amplitude : ndarray, shape (N, P)
        Largest ``|q|`` over the sweep.
    peak_frequency_hz : ndarray, shape (N, P)
        Frequency of that largest amplitude.
    peak_phase_deg : ndarray, shape (N, P)
        Phase of ``q`` there [deg].
    force : ndarray of complex, shape (n_f, P)
        Generalized excitation force on blade 0 [N m per unit modal coordinate].
    strip_motion : ndarray of complex, shape (n_f, N, M, 2)
        Physical plunge [m] (index 0) and pitch [rad] (index 1) of every strip of every blade.
    n_blades, n_modes, n_strips : int
    ibpa_deg : float
        The forcing IBPA.
    engine_order : int or None
    mistuned : bool
    solver_used : str
        'tuned', 'dense' or 'sparse'.
    coupling_neighbours : int or None
        As used (None: all blades coupled).
    coupling_dropped : float
        Largest ``||L - L_k||_F / ||L||_F`` over the sweep (0 unless truncated).
    residual : float
        Largest relative residual ``||Z q - F|| / ||F||`` over the sweep.
    tuned_eigenvalues : ndarray of complex, shape (P,)
        p-k roots [1/s] of the tuned rotor at the forcing IBPA (the stability check; NaN if skipped).
    tuned_damping_ratio : ndarray, shape (P,)
    aero_samples : int
        Largest Chebyshev node count of an interpolated piece of the aerodynamics (0: exact solves).
    aero_interpolation_error : float
        Largest checked relative interpolation error.
    cascade_solves : int
    message : str
    """

    def __init__(self, core, model, engine_order=None):
        self._c = core
        n_f, n, p = len(core.frequency_hz), core.n_blades, core.n_modes
        self.frequency_hz = np.asarray(core.frequency_hz, dtype=float)
        self.modal_amplitude = np.asarray(core.modal_amplitude).reshape(n_f, n, p)
        self.peak_amplitude = np.asarray(core.peak_amplitude)
        self.peak_frequency_hz = np.asarray(core.peak_frequency_hz)
        self.peak_phase_deg = np.rad2deg(np.angle(np.asarray(core.peak_value)))
        self.force = np.asarray(core.force)
        shapes = np.array([s.mode_shape for s in model._c.strips])  # (M, 2, P)
        self.strip_motion = np.einsum("mkp,fnp->fnmk", shapes, self.modal_amplitude)
        self.n_blades, self.n_modes, self.n_strips = n, p, core.n_strips
        self.ibpa_deg = float(np.rad2deg(core.ibpa))
        self.engine_order = engine_order
        self.mistuned = bool(core.mistuned)
        self.solver_used = core.solver_used
        self.coupling_neighbours = None if core.coupling_neighbours < 0 else int(core.coupling_neighbours)
        self.coupling_dropped = float(core.coupling_dropped)
        self.residual = float(core.residual)
        self.tuned_eigenvalues = np.asarray(core.tuned_eigenvalues)
        self.tuned_damping_ratio = np.asarray(core.tuned_damping_ratio)
        self.aero_samples = int(core.aero_samples)
        self.aero_interpolation_error = float(core.aero_interpolation_error)
        self.cascade_solves = int(core.cascade_solves)
        self.message = core.message

    def __repr__(self) -> str:
        kind = "mistuned" if self.mistuned else "tuned"
        return (f"ForcedResponse({kind}, N={self.n_blades}, P={self.n_modes}, n_f={self.frequency_hz.size}, "
                f"ibpa_deg={self.ibpa_deg:g}, solver={self.solver_used!r})")


def _forcing_ibpa(n_blades, ibpa_deg, engine_order, rotation, model):
    if (ibpa_deg is None) == (engine_order is None):
        raise ValueError("give exactly one of ibpa_deg (the forcing IBPA [deg]) and engine_order (an integer >= 1); "
                         f"got ibpa_deg={ibpa_deg!r}, engine_order={engine_order!r}")
    if engine_order is not None:
        eo = _int(engine_order, "engine_order", 1)
        rot = rotation_direction(model) if rotation is None else rotation
        return np.deg2rad(engine_order_ibpa_deg(eo, n_blades, rot)), eo
    ib = _real(ibpa_deg, "ibpa_deg")
    step = 360.0 / n_blades
    x = ib / step
    if not np.isfinite(ib) or abs(x - round(x)) > 1e-9 * max(1.0, abs(x)):
        raise ValueError(f"ibpa_deg must be a multiple of 360/N = {step:.12g} deg for N = {n_blades} blades, "
                         f"got {ib!r}")
    return float(np.deg2rad(ib)), None


def _options(coupling_neighbours, solver, threads, n_blades):
    k = -1 if coupling_neighbours is None else _int(coupling_neighbours, "coupling_neighbours", 0)
    if not isinstance(solver, str) or solver not in _SOLVERS:
        raise ValueError(f"solver must be 'auto', 'dense' or 'sparse', got {solver!r}")
    if solver == "sparse" and not sparse_available():
        raise ValueError("solver='sparse' needs SuiteSparse (UMFPACK), which this build lacks "
                         "(turboflutter.have_suitesparse() is False); use solver='auto' or 'dense'")
    return k, solver, _int(threads, "threads", 1, 1024)


def response(model, frequency_hz, n_blades, ibpa_deg=None, engine_order=None, vorticity=None,
             pressure_upstream=None, pressure_downstream=None, stiffness_mistuning=None, coupling_neighbours=None,
             solver="auto", threads=1, *, mass_mistuning=None, damping_mistuning=None, rotation=None,
             check_stability=True, n_points=0, kernel="auto", aero_samples=None,
             interpolation_tol=1e-9) -> ForcedResponse:
    """Forced response of a tuned or mistuned blade row over a frequency sweep.

    Parameters
    ----------
    model : turboflutter.flutter.BladeModel
        The (nominal) blade: structure and strips, shared by every blade.
    frequency_hz : float or array_like, shape (n_f,)
        Forcing frequencies [Hz], each finite and > 0 (for an engine order, ``EO * rpm / 60``).
    n_blades : int
        Blade count N >= 1.
    ibpa_deg : float, optional
        Forcing IBPA [deg], a multiple of 360/N.  Give exactly one of ``ibpa_deg`` and ``engine_order``.
    engine_order : int, optional
        Engine order EO >= 1: ``ibpa_deg = rotation * 360 EO / N`` (see :func:`engine_order_ibpa_deg`).
    vorticity : complex or array_like of complex, shape (M,), optional
        Wake gust velocity [m/s] normal to the chord at each strip's leading edge (blade 0).
    pressure_upstream, pressure_downstream : complex or array_like of complex, shape (M,), optional
        Amplitudes [Pa] at the leading edge of blade 0 of pressure waves travelling upstream (from a
        downstream row) and downstream (from an upstream row).  At least one excitation is needed.
    stiffness_mistuning : array_like, shape (N,), optional
        Blade n has stiffness ``K (1 + d_n)`` (``d_n > -1``); given (even all zeros) the rotor is
        solved in blade coordinates.
    coupling_neighbours : int, optional
        Keep the aerodynamic coupling of k >= 0 neighbours on each side (None: all blades).
    solver : {'auto', 'dense', 'sparse'}
        'auto': sparse when the coupling is truncated (2k + 1 < N) and SuiteSparse is available.
    threads : int
        Worker threads (over the aerodynamic samples and the frequencies); the result does not depend on it.
    mass_mistuning, damping_mistuning : array_like, shape (N,), optional
        Blade n has ``M (1 + e_n)``, ``C (1 + e_n)``.
    rotation : int, optional
        +1 or -1 (direction of rotation for ``engine_order``); None: from the strips' stagger.
    check_stability : bool
        Verify by a p-k at the forcing IBPA that the tuned rotor is stable (ValueError otherwise).
    n_points, kernel
        Cascade-solver options (as in :func:`turboflutter.flutter.pk`).
    aero_samples : int, optional
        Chebyshev samples of the aerodynamics per piece of the band, in [4, 256] (0: exact solves at
        every frequency; None: automatic, exact up to 32 frequencies, else 16).
    interpolation_tol : float
        Checked relative error of the interpolated aerodynamics.

    Returns
    -------
    ForcedResponse

    Raises
    ------
    ValueError
        Naming the parameter: no excitation, both or neither of ``ibpa_deg`` and ``engine_order``, an IBPA
        that is not a multiple of 360/N, wrong shapes, invalid options, or a tuned rotor that is unstable
        at the forcing IBPA (its forced response is not defined).
    """
    model = _model(model)
    f = _frequencies(frequency_hz)
    n = _int(n_blades, "n_blades", 1)
    ibpa, eo = _forcing_ibpa(n, ibpa_deg, engine_order, rotation, model)
    waves = _excitation(model, vorticity, pressure_upstream, pressure_downstream)
    k, solver, threads = _options(coupling_neighbours, solver, threads, n)
    eps = [_per_blade(x, name, n) for x, name in ((stiffness_mistuning, "stiffness_mistuning"),
                                                  (mass_mistuning, "mass_mistuning"),
                                                  (damping_mistuning, "damping_mistuning"))]
    given = any(x is not None for x in (stiffness_mistuning, mass_mistuning, damping_mistuning))
    blades = _c.mistuned_blades(model._c.structure, n, *eps) if given else []
    samples = -1 if aero_samples is None else _int(aero_samples, "aero_samples", 0)
    core = _c.response(model._c, f, n, ibpa, *waves, blades, coupling_neighbours=k, solver=solver, threads=threads,
                       check_stability=_args.flag(check_stability, "check_stability"), n_points=_npts(n_points),
                       kernel=_args.text(kernel, "kernel"), aero_samples=samples,
                       interpolation_tol=_real(interpolation_tol, "interpolation_tol"))
    return ForcedResponse(core, model, eo)


def _check_pair(mistuned, tuned):
    for name, r in (("mistuned", mistuned), ("tuned", tuned)):
        if not isinstance(r, ForcedResponse):
            raise ValueError(f"{name} must be a ForcedResponse (from turboflutter.forced.response), "
                             f"got {type(r).__name__}")
    if tuned.mistuned:
        raise ValueError("tuned must be the response of the tuned rotor (no stiffness_mistuning)")


def amplification_factor(mistuned: ForcedResponse, tuned: ForcedResponse) -> float:
    """Amplification factor: the largest blade amplitude over the sweep over the tuned rotor's.

    ``max_{f, n, p} |q| / max_{f, n, p} |q_tuned|``.

    Parameters
    ----------
    mistuned, tuned : ForcedResponse
        Responses of the same blade (the tuned one without mistuning).

    Returns
    -------
    float
    """
    _check_pair(mistuned, tuned)
    return float(_c.amplification_factor(mistuned._c, tuned._c))


def amplification_factor_per_mode(mistuned: ForcedResponse, tuned: ForcedResponse) -> np.ndarray:
    """Amplification factor per mode p: ``max_{f, n} |q_p| / max_{f, n} |q_tuned,p|``.

    Parameters
    ----------
    mistuned, tuned : ForcedResponse

    Returns
    -------
    ndarray, shape (P,)
    """
    _check_pair(mistuned, tuned)
    return np.asarray(_c.amplification_factor_per_mode(mistuned._c, tuned._c))


@dataclass
class MonteCarloResult:
    """Amplification factors of random stiffness mistuning.

    Attributes
    ----------
    std_dev : ndarray, shape (n_std,)
    amplification : ndarray, shape (n_std, n_samples)
    mistuning : ndarray, shape (n_std, n_samples, N)
        The mistuning pattern of each sample.
    mean, std, max : ndarray, shape (n_std,)
    whitehead_bound : float
        ``(1 + sqrt N) / 2``.
    tuned : ForcedResponse
    solver_used : str
    residual : float
    """

    std_dev: np.ndarray
    amplification: np.ndarray
    mistuning: np.ndarray
    mean: np.ndarray
    std: np.ndarray
    max: np.ndarray
    whitehead_bound: float
    tuned: ForcedResponse
    solver_used: str
    residual: float


def amplification_monte_carlo(model, frequency_hz, n_blades, std_dev, ibpa_deg=None, engine_order=None,
                              vorticity=None, pressure_upstream=None, pressure_downstream=None, n_samples=100,
                              seed=0, distribution="normal", threads=1, coupling_neighbours=None, solver="auto", *,
                              rotation=None, check_stability=True, n_points=0, kernel="auto",
                              aero_samples=None) -> MonteCarloResult:
    """Monte Carlo of the amplification factor against the mistuning standard deviation.

    Sample j of every standard deviation scales the same seeded pattern (common random numbers);
    samples run on ``threads`` threads and the result does not depend on the thread count.

    Parameters
    ----------
    model, frequency_hz, n_blades, ibpa_deg, engine_order, vorticity, pressure_upstream, pressure_downstream
        As in :func:`response`.
    std_dev : float or array_like, shape (n_std,)
        Standard deviations of the stiffness mistuning, each in [0, 1).
    n_samples : int
        Samples per standard deviation, >= 1.
    seed : int
        Seed (>= 0).
    distribution : {'normal', 'uniform'}
    threads : int
    coupling_neighbours, solver, rotation, check_stability, n_points, kernel, aero_samples
        As in :func:`response`.

    Returns
    -------
    MonteCarloResult
    """
    model = _model(model)
    f = _frequencies(frequency_hz)
    n = _int(n_blades, "n_blades", 1)
    ibpa, eo = _forcing_ibpa(n, ibpa_deg, engine_order, rotation, model)
    waves = _excitation(model, vorticity, pressure_upstream, pressure_downstream)
    k, solver, threads = _options(coupling_neighbours, solver, threads, n)
    sd = np.atleast_1d(_args.real_array(std_dev, "std_dev", ndim=(0, 1)))
    if sd.size == 0:
        raise ValueError("std_dev must be a scalar or have shape (n_std,) with n_std >= 1, got none")
    if not isinstance(distribution, str) or distribution not in ("normal", "uniform"):
        raise ValueError(f"distribution must be 'normal' or 'uniform', got {distribution!r}")
    ns = _int(n_samples, "n_samples", 1)
    r = _c.amplification_monte_carlo(model._c, f, n, ibpa, *waves, [float(x) for x in sd], n_samples=ns,
                                     seed=_args.seed(seed), distribution=distribution,
                                     threads=threads, coupling_neighbours=k, solver=solver,
                                     check_stability=_args.flag(check_stability, "check_stability"),
                                     n_points=_npts(n_points), kernel=_args.text(kernel, "kernel"),
                                     aero_samples=-1 if aero_samples is None else _int(aero_samples, "aero_samples", 0))
    return MonteCarloResult(std_dev=np.asarray(r.std_dev), amplification=np.asarray(r.amplification),
                            mistuning=np.asarray(r.mistuning).reshape(sd.size, ns, n), mean=np.asarray(r.mean),
                            std=np.asarray(r.std), max=np.asarray(r.max), whitehead_bound=float(r.whitehead_bound),
                            tuned=ForcedResponse(r.tuned, model, eo), solver_used=r.solver_used,
                            residual=float(r.residual))


@dataclass
class Crossing:
    """A crossing of blade mode ``mode`` with the engine-order line ``engine_order`` (f = EO rpm / 60).

    Attributes
    ----------
    mode, engine_order, nodal_diameter : int
    ibpa_deg, rpm, frequency_hz : float
    converged : bool
        The p-k root at the crossing converged.
    eigenvalue : complex
        p-k root [1/s] of the mode at that speed and IBPA.
    damping_ratio : float
    has_response : bool
    peak_amplitude, peak_frequency_hz : float
        Tuned resonant response: largest ``|q|`` of modal coordinate ``mode`` over a band around
        the root's frequency, and where (NaN without an excitation).  It is the crossing mode's
        own amplitude when the structure is diagonal in the model's coordinates.
    message : str
    """

    mode: int
    engine_order: int
    nodal_diameter: int
    ibpa_deg: float
    rpm: float
    frequency_hz: float
    converged: bool
    eigenvalue: complex
    damping_ratio: float
    has_response: bool
    peak_amplitude: float
    peak_frequency_hz: float
    message: str


@dataclass
class CampbellResult:
    """Campbell diagram: blade-mode frequencies against speed, engine orders and their crossings.

    Attributes
    ----------
    rpm : ndarray, shape (n_rpm,)
    frequency_hz : ndarray, shape (n_rpm, P)
    engine_orders : list of int
    n_blades : int
    rotation : int
    crossings : list of Crossing
    """

    rpm: np.ndarray
    frequency_hz: np.ndarray
    engine_orders: List[int]
    n_blades: int
    rotation: int
    crossings: List[Crossing]


def resonance_crossings(blade, rpm, engine_orders, vorticity=None, pressure_upstream=None,
                        pressure_downstream=None, rotation=None, response_points=201, threads=1,
                        n_points=0, kernel="auto") -> CampbellResult:
    """Campbell diagram of a rotor blade with engine-order lines, crossings and resonant responses.

    Parameters
    ----------
    blade : turboflutter.flutter.RotorBlade
        Structure from its StructuralTable, flow from its rotor strips at each speed.
    rpm : array_like, shape (n_rpm,)
        Strictly increasing speeds [rev/min] (>= 2) inside the StructuralTable's range.
    engine_orders : int or sequence of int
        Engine orders, each >= 1.
    vorticity, pressure_upstream, pressure_downstream : complex or array_like, optional
        Excitation per strip (as in :func:`response`); none: crossings and damping only.
    rotation : int, optional
        +1 or -1; None: from the strips' stagger.
    response_points : int
        Frequencies of the resonant sweep at each crossing (>= 3).
    threads, n_points, kernel
        As in :func:`response`.

    Returns
    -------
    CampbellResult
    """
    if not isinstance(blade, _fl.RotorBlade):
        raise ValueError(f"blade must be a turboflutter.flutter.RotorBlade, got {type(blade).__name__}")
    r = np.atleast_1d(np.asarray(rpm, dtype=float))
    if r.ndim != 1:
        raise ValueError(f"rpm must have shape (n_rpm,), got shape {r.shape}")
    eos = [_int(e, f"engine_orders[{i}]", 1) for i, e in enumerate(np.atleast_1d(engine_orders))]
    m = len(blade._c.strips.radius)
    waves = [_wave(x, name, m) for x, name in ((vorticity, "vorticity"), (pressure_upstream, "pressure_upstream"),
                                               (pressure_downstream, "pressure_downstream"))]
    rot = 0 if rotation is None else _int(rotation, "rotation", -1, 1)
    c = _c.resonance_crossings(blade._c, [float(x) for x in r], eos, *waves, rotation=rot,
                               response_points=_int(response_points, "response_points", 3),
                               threads=_int(threads, "threads", 1, 1024),
                               n_points=_npts(n_points), kernel=_args.text(kernel, "kernel"))
    crossings = [Crossing(mode=x.mode, engine_order=x.engine_order, nodal_diameter=x.nodal_diameter,
                          ibpa_deg=float(np.rad2deg(x.ibpa)), rpm=x.rpm, frequency_hz=x.frequency_hz,
                          converged=bool(x.converged), eigenvalue=complex(x.eigenvalue),
                          damping_ratio=float(x.damping_ratio), has_response=bool(x.has_response),
                          peak_amplitude=float(x.peak_amplitude), peak_frequency_hz=float(x.peak_frequency_hz),
                          message=x.message) for x in c.crossings]
    return CampbellResult(rpm=np.asarray(c.rpm), frequency_hz=np.asarray(c.frequency_hz),
                          engine_orders=list(c.engine_orders), n_blades=int(c.n_blades), rotation=int(c.rotation),
                          crossings=crossings)
