"""p-k flutter eigenvalues of turbomachine blade rows (chapter 6 of the theory).

A blade is described in ``P`` modal coordinates ``q`` by its modal mass, stiffness and (optional)
damping matrices and by ``M`` aerodynamic strips.  Each strip carries a ``(2, P)`` mode-shape
block ``U_m``: row 0 plunge ``h`` [m] normal to the chord, row 1 pitch ``alpha`` [rad] positive
anticlockwise (trailing edge towards +y, as in LINSUB) about the strip's pitch axis.  The
generalized aerodynamic force is ``sum_m span_m U_m^T Q_m U_m`` with

``Q_m = rho V^2 [[i lambda C00, c C01], [i lambda c C10, c^2 C11]]``

built from the LINSUB coefficients ``C`` (time factor ``exp(+i w t)``, lambda = w c / V).
Eigenvalues ``s`` have ``Im s > 0``; a root is stable when ``Re s < 0``; the damping ratio is
``-Re s / |s|``.  Angles are in degrees in this module (``*_deg``).

Examples
--------
>>> import numpy as np
>>> import turboflutter.flutter as fl
>>> s = fl.Strip(chord=0.1, span=1.0, gap_chord=1e4, stagger_deg=0.0, mach=0.0, velocity=30.0,
...              density=1.2, mode_shape=np.eye(2), pitch_axis=0.4)
>>> m = fl.BladeModel(mass=np.diag([1.0, 0.002]), stiffness=np.diag([4e3, 30.0]), strips=[s])
>>> r = fl.pk(m, ibpa_deg=[180.0], aero="theodorsen")
>>> bool(r.converged.all())
True
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, List, Optional, Sequence, Union

import numpy as np

from ._core import flutter as _c

__all__ = [
    "Strip",
    "BladeModel",
    "StructuralTable",
    "RotorBlade",
    "PkResult",
    "Crossing",
    "BoundaryResult",
    "pk",
    "rotor_strips",
    "flutter_boundary",
    "structural_roots",
    "generalized_aero_force",
    "modal_structure",
    "modal_mass",
    "flat_plate_section",
    "cantilever_bending_shape",
    "cantilever_torsion_shape",
    "theodorsen_function",
    "theodorsen_coefficients",
    "gap_chord_from_radius",
    "MistunedPkResult",
    "mistuned_pk",
    "mac",
    "mac_matrix",
    "track_sweep",
    "mistuned_monte_carlo",
    "rotor_aero_matrix",
    "frequency_to_stiffness_mistuning",
]


def _deg2rad(x):
    return np.deg2rad(np.asarray(x, dtype=float))


def _real(x, name):
    """A real scalar as float, with a ValueError naming the field (None, text, bool, arrays, or a
    complex value with a non-zero imaginary part)."""
    bad = ValueError(f"{name} must be a real number, got {x!r}")
    if x is None or isinstance(x, (str, bytes, bool, np.bool_)):
        raise bad
    try:
        a = np.asarray(x)
    except Exception:
        raise bad from None
    if a.ndim != 0 or a.dtype.kind not in "iufc":
        raise bad
    if a.dtype.kind == "c":
        if a.imag != 0:
            raise bad
        a = a.real
    return float(a)


def _int(x, name, lo, hi=2**31 - 1):
    """An integer option in [lo, hi] (a float is accepted only when it is integral)."""
    v = _real(x, name)
    if not (np.isfinite(v) and v == int(v)):
        raise ValueError(f"{name} must be an integer, got {x!r}")
    if not lo <= int(v) <= hi:
        raise ValueError(f"{name} must be in [{lo}, {hi}], got {int(v)}")
    return int(v)


def _numeric(x, name, what):
    """np.asarray(x) as float64 when it holds real numbers (complex ones with zero imaginary
    parts), else a ValueError naming the field."""
    try:
        a = np.asarray(x)
    except Exception:
        raise ValueError(f"{name} must be {what}, got {type(x).__name__}") from None
    if a.dtype.kind == "c":
        if np.any(np.imag(a) != 0):
            raise ValueError(f"{name} must be real, got complex entries")
        a = np.real(a)
    elif a.dtype.kind not in "iuf":
        raise ValueError(f"{name} must be {what}, got {x!r}" if a.ndim == 0 else
                         f"{name} must be {what}, got an array of dtype {a.dtype}")
    return np.asarray(a, dtype=float)


def _matrix(x, name):
    """A real (P, P)-shaped float array (ValueError for None, text, complex entries or more than 2
    dimensions)."""
    a = np.atleast_2d(_numeric(x, name, "a real (P, P) matrix"))
    if a.ndim != 2:
        raise ValueError(f"{name} must be a (P, P) matrix, got shape {a.shape}")
    return a


def _ibpa_rad(ibpa_deg):
    """IBPAs [deg] -> 1-D radians, each finite (ValueError naming the entry)."""
    if ibpa_deg is None:
        raise ValueError("ibpa_deg must be given (IBPAs in degrees)")
    a = np.atleast_1d(_numeric(ibpa_deg, "ibpa_deg", "real numbers [deg]")).ravel()
    bad = np.flatnonzero(~np.isfinite(a))
    if bad.size:
        raise ValueError(f"ibpa_deg[{bad[0]}] must be finite [deg], got {a[bad[0]]}")
    return np.deg2rad(a)


class Strip:
    """One spanwise station of a blade.

    Parameters
    ----------
    chord : float
        Chord ``c`` [m], > 0.
    span : float
        Strip width ``Delta r`` [m], > 0.
    stagger_deg : float
        Stagger [deg] passed to LINSUB, ``|stagger| < 90``.
    mach : float
        Relative Mach number, ``0 <= M < 1``.
    velocity : float
        Relative velocity ``V`` [m/s], > 0.
    density : float
        Density [kg/m^3], > 0.
    mode_shape : array_like, shape (2, P)
        Row 0 plunge ``h`` [m] normal to the chord, row 1 pitch ``alpha`` [rad] anticlockwise about
        the pitch axis, per unit modal coordinate.
    gap_chord : float, optional
        Gap-to-chord ratio ``s/c``; alternatively give ``radius`` and ``n_blades``
        (``s = 2 pi r / N``).
    pitch_axis : float
        Pitch and moment axis, chord fraction from the leading edge (default 0.5).
    radius : float, optional
        Station radius [m] (informational unless used for ``gap_chord``).
    n_blades : int, optional
        Number of blades (with ``radius``, gives ``gap_chord``).

    Raises
    ------
    ValueError
        Naming the field and its allowed range (``strip.<field>``; inside a BladeModel the message
        names ``strips[<index>].<field>``).
    """

    def __init__(self, chord, span, stagger_deg, mach, velocity, density, mode_shape, gap_chord=None,
                 pitch_axis=0.5, radius=None, n_blades=None):
        c = _c.Strip()
        c.chord = _real(chord, "strip.chord")
        c.span = _real(span, "strip.span")
        if gap_chord is None:
            if radius is None or n_blades is None:
                raise ValueError("strip.gap_chord must be given, or radius and n_blades (s = 2 pi r / N)")
            gap_chord = _c.gap_chord_from_radius(_real(radius, "strip.radius"), _int(n_blades, "strip.n_blades", 1),
                                                 c.chord)
        c.gap_chord = _real(gap_chord, "strip.gap_chord")
        st = _real(stagger_deg, "strip.stagger_deg")
        if np.isfinite(st) and not abs(st) < 90.0:
            raise ValueError(f"strip.stagger_deg must be in (-90, 90) deg, got {st}")
        c.stagger = float(np.deg2rad(st))
        c.mach = _real(mach, "strip.mach")
        c.velocity = _real(velocity, "strip.velocity")
        c.density = _real(density, "strip.density")
        c.pitch_axis = _real(pitch_axis, "strip.pitch_axis")
        u = _matrix(mode_shape, "strip.mode_shape")
        if u.shape[0] != 2:
            raise ValueError(f"strip.mode_shape must have shape (2, P), got {np.shape(mode_shape)}")
        c.mode_shape = u
        c.radius = 0.0 if radius is None else _real(radius, "strip.radius")
        c.validate(-1, -1)
        self._c = c

    @classmethod
    def _from_core(cls, c) -> "Strip":
        s = cls.__new__(cls)
        s._c = c
        return s

    chord = property(lambda self: self._c.chord, doc="chord [m]")
    span = property(lambda self: self._c.span, doc="strip width [m]")
    gap_chord = property(lambda self: self._c.gap_chord, doc="gap-to-chord ratio")
    stagger_deg = property(lambda self: float(np.rad2deg(self._c.stagger)), doc="stagger [deg]")
    mach = property(lambda self: self._c.mach, doc="relative Mach number")
    velocity = property(lambda self: self._c.velocity, doc="relative velocity [m/s]")
    density = property(lambda self: self._c.density, doc="density [kg/m^3]")
    pitch_axis = property(lambda self: self._c.pitch_axis, doc="pitch axis (chord fraction)")
    mode_shape = property(lambda self: np.array(self._c.mode_shape), doc="(2, P) mode-shape block")
    radius = property(lambda self: self._c.radius, doc="radius [m] (0 = unknown)")
    incidence_deg = property(lambda self: float(np.rad2deg(self._c.incidence)),
                             doc="steady angle of attack of eq. 6.6 [deg] (NaN = unknown)")

    def __repr__(self) -> str:
        return (f"Strip(chord={self.chord:g}, span={self.span:g}, gap_chord={self.gap_chord:g}, "
                f"stagger_deg={self.stagger_deg:g}, mach={self.mach:g}, velocity={self.velocity:g}, "
                f"density={self.density:g}, pitch_axis={self.pitch_axis:g}, P={self._c.mode_shape.shape[1]})")


class BladeModel:
    """A blade: modal structural matrices plus aerodynamic strips.

    Parameters
    ----------
    mass, stiffness : array_like, shape (P, P)
        Modal mass (symmetric positive definite) and stiffness (symmetric) matrices.
    strips : sequence of Strip
        At least one strip; each ``mode_shape`` must be ``(2, P)``.
    damping : array_like, shape (P, P), optional
        Structural damping matrix (any real matrix; None = undamped).

    Raises
    ------
    ValueError
        For mismatched shapes, a non-symmetric or non-positive-definite mass, or an invalid strip
        (the message names ``strips[<index>].<field>``).
    """

    def __init__(self, mass, stiffness, strips: Sequence[Strip], damping=None):
        m = _matrix(mass, "mass")
        k = _matrix(stiffness, "stiffness")
        d = np.zeros((0, 0)) if damping is None else _matrix(damping, "damping")
        if strips is None or isinstance(strips, (str, bytes, Strip)) or not hasattr(strips, "__iter__"):
            raise ValueError(f"strips must be a sequence of turboflutter.flutter.Strip, got {type(strips).__name__}")
        core_strips = []
        for i, s in enumerate(strips):
            if not isinstance(s, Strip):
                raise ValueError(f"strips[{i}] must be a turboflutter.flutter.Strip, got {type(s).__name__}")
            core_strips.append(s._c)
        self._c = _build_blade(m, k, d, core_strips)

    @classmethod
    def _from_core(cls, c) -> "BladeModel":
        b = cls.__new__(cls)
        b._c = c
        return b

    mass = property(lambda self: np.array(self._c.structure.mass))
    stiffness = property(lambda self: np.array(self._c.structure.stiffness))
    damping = property(lambda self: (np.array(self._c.structure.damping) if self._c.structure.damping.size
                                     else np.zeros_like(self.mass)))
    strips = property(lambda self: [Strip._from_core(s) for s in self._c.strips])
    n_modes = property(lambda self: self._c.n_modes)
    n_strips = property(lambda self: self._c.n_strips)

    def __repr__(self) -> str:
        return f"BladeModel(P={self.n_modes}, M={self.n_strips})"


def _build_blade(m, k, d, core_strips):
    # the StructuralModel constructor validates M, K, C; BladeModel validates the strips
    s = _c.StructuralModel(m, k, d)
    return _c.BladeModel(s, core_strips)


class StructuralTable:
    """Structural matrices tabulated against rotational speed (a Campbell diagram).

    Interpolated entry by entry with a natural cubic spline in ``rpm**2`` (exact for
    ``K = K0 + Omega^2 K1``); no extrapolation.

    Parameters
    ----------
    rpm : array_like, shape (n,)
        Strictly increasing speeds [rev/min], >= 0.
    mass, stiffness : array_like, shape (n, P, P) or (P, P)
        Matrices at each speed (a single (P, P) matrix is used at every speed).
    damping : array_like, shape (n, P, P) or (P, P), optional
    """

    def __init__(self, rpm, mass, stiffness, damping=None):
        rpm = np.atleast_1d(np.asarray(rpm, dtype=float))
        n = rpm.size

        def per_speed(a, name):
            a = np.asarray(a, dtype=float)
            if a.ndim == 2:
                return [a] * n
            if a.ndim != 3 or a.shape[0] != n:
                raise ValueError(f"{name} must have shape (P, P) or ({n}, P, P), got {a.shape}")
            return list(a)

        ms, ks = per_speed(mass, "mass"), per_speed(stiffness, "stiffness")
        ds = per_speed(damping, "damping") if damping is not None else [np.zeros((0, 0))] * n
        models = [_c.StructuralModel(m, k, d) for m, k, d in zip(ms, ks, ds)]
        self._c = _c.StructuralTable(list(rpm), models)

    @property
    def rpm(self) -> np.ndarray:
        return np.array(self._c.rpm)

    def at(self, rpm: float):
        """Interpolated ``(mass, stiffness, damping)`` at ``rpm`` (damping None if not tabulated)."""
        s = self._c.at(float(rpm))
        return (np.array(s.mass), np.array(s.stiffness), np.array(s.damping) if s.damping.size else None)


def _rotor_params(radius, span, chord, stagger_deg, n_blades, inflow_mach, temperature, density, rpm,
                  mode_shapes, flow_angle_deg=0.0, pitch_axis=0.5, gamma=1.4, gas_constant=287.0):
    p = _c.RotorStripsParams()
    p.radius = list(np.atleast_1d(np.asarray(radius, dtype=float)))
    p.span = list(np.atleast_1d(np.asarray(span, dtype=float)))
    p.chord = list(np.atleast_1d(np.asarray(chord, dtype=float)))
    p.stagger = list(np.atleast_1d(_deg2rad(stagger_deg)))
    p.n_blades = int(n_blades)
    p.inflow_mach = float(inflow_mach)
    p.flow_angle = float(np.deg2rad(flow_angle_deg))
    p.temperature = float(temperature)
    p.density = float(density)
    p.rpm = float(rpm)
    p.pitch_axis = float(pitch_axis)
    p.gamma = float(gamma)
    p.gas_constant = float(gas_constant)
    u = np.asarray(mode_shapes, dtype=float)
    if u.ndim != 3 or u.shape[1] != 2:
        raise ValueError(f"mode_shapes must have shape (M, 2, P), got {u.shape}")
    p.mode_shapes = [np.array(b) for b in u]
    p.validate()
    return p


def rotor_strips(radius, span, chord, stagger_deg, n_blades, inflow_mach, temperature, density, rpm,
                 mode_shapes, flow_angle_deg=0.0, pitch_axis=0.5, gamma=1.4,
                 gas_constant=287.0) -> List[Strip]:
    """Strips of a rotor blade row at an operating point (eq. 6.3-6.6).

    ``a = sqrt(gamma R T)``, ``V_in = M1 a``,
    ``V_m = sqrt(V_in^2 + (Omega z_m)^2 - 2 V_in Omega z_m sin(beta_1))``, ``M_m = V_m / a``,
    ``s_m = 2 pi z_m / N``; the steady angle of attack of eq. 6.6 is stored as ``incidence_deg``
    (the flat-plate theory uses the blade stagger and does not use it).

    Parameters
    ----------
    radius, span : array_like, shape (M,)
        Station radii and strip widths [m].
    chord, stagger_deg : float or array_like, shape (M,)
        Chords [m] and blade staggers [deg].
    n_blades : int
        Blade count N.
    inflow_mach : float
        Absolute (axial for ``flow_angle_deg = 0``) inflow Mach number.
    temperature, density : float
        Static temperature [K] and density [kg/m^3].
    rpm : float
        Rotational speed [rev/min].
    mode_shapes : array_like, shape (M, 2, P)
        Mode-shape blocks per station.
    flow_angle_deg : float
        Absolute inflow angle beta_1 [deg], positive in the direction of rotation.
    pitch_axis, gamma, gas_constant : float
        Pitch axis (chord fraction), ratio of specific heats, gas constant [J/(kg K)].

    Returns
    -------
    list of Strip

    Raises
    ------
    ValueError
        For invalid input or a station with ``M_m >= 1`` (the message names the station).
    """
    p = _rotor_params(radius, span, chord, stagger_deg, n_blades, inflow_mach, temperature, density, rpm,
                      mode_shapes, flow_angle_deg, pitch_axis, gamma, gas_constant)
    return [Strip._from_core(s) for s in _c.rotor_strips(p)]


class RotorBlade:
    """A rotor blade whose strips and structure follow the operating point (for rpm sweeps).

    Parameters are those of :func:`rotor_strips` (the nominal operating point) plus ``structure``,
    a :class:`StructuralTable` (the matrices at the operating rpm are interpolated from it).
    """

    def __init__(self, structure: StructuralTable, **rotor_kwargs):
        if not isinstance(structure, StructuralTable):
            raise ValueError("structure must be a turboflutter.flutter.StructuralTable")
        self._c = _c.RotorBlade(_rotor_params(**rotor_kwargs), structure._c)

    def model(self, rpm: Optional[float] = None) -> BladeModel:
        """BladeModel at the nominal operating point, or at ``rpm`` if given."""
        c = self._c
        if rpm is not None:
            c = _c.RotorBlade(self._c.strips, self._c.structure)
            p = c.strips
            p.rpm = float(rpm)
            c.strips = p
        return BladeModel._from_core(c.model())


@dataclass
class PkResult:
    """p-k roots over ``n_ibpa`` IBPAs and ``P`` modes.

    Attributes
    ----------
    ibpa_deg : ndarray, shape (n_ibpa,)
        IBPAs in the order requested.
    eigenvalues : ndarray of complex, shape (n_ibpa, P)
        ``s`` [1/s], ``Im s > 0`` (NaN where a root failed; see ``converged``/``messages``).
    damping_ratio, frequency_hz : ndarray, shape (n_ibpa, P)
        ``-Re s / |s|`` and ``Im s / (2 pi)``.
    reduced_frequency : ndarray, shape (n_ibpa, P, M)
        Per-strip ``lambda_m = w c_m / V_m`` at each root.
    eigenvectors : ndarray of complex, shape (n_ibpa, P, P)
        ``eigenvectors[i, k]`` is the modal vector of root ``k`` (unit norm, largest entry real).
    converged, iterations, residual : ndarray, shape (n_ibpa, P)
        Per-root status, eigen-solves and relative frequency residual.
    start_mode : ndarray of int, shape (n_ibpa, P)
        Structural mode each root's branch started from (columns are MAC-tracked modes).
    messages : list of list of str
        Per-root messages (empty when converged).
    all_converged : bool
    message : str
        Summary of the non-converged roots.
    mass_factor : ndarray, shape (P, P), optional
        Upper Cholesky factor ``L^T`` of the modal mass ``M = L L^T``: mode tracking compares
        eigenvectors by the mass-weighted MAC (the plain MAC of ``L^T a`` and ``L^T b``), which
        does not depend on how the modal coordinates are scaled.  None: the plain MAC.
    """

    ibpa_deg: np.ndarray
    eigenvalues: np.ndarray
    damping_ratio: np.ndarray
    frequency_hz: np.ndarray
    reduced_frequency: np.ndarray
    eigenvectors: np.ndarray
    converged: np.ndarray
    iterations: np.ndarray
    residual: np.ndarray
    start_mode: np.ndarray
    messages: list
    all_converged: bool
    message: str
    mass_factor: Optional[np.ndarray] = None

    @classmethod
    def _from_dict(cls, d) -> "PkResult":
        return cls(ibpa_deg=np.rad2deg(np.asarray(d["ibpa"], dtype=float)), eigenvalues=d["eigenvalues"],
                   damping_ratio=d["damping_ratio"], frequency_hz=d["frequency_hz"],
                   reduced_frequency=d["reduced_frequency"], eigenvectors=d["eigenvectors"],
                   converged=d["converged_roots"], iterations=d["iterations_roots"], residual=d["residuals"],
                   start_mode=d["start_mode"], messages=d["messages"], all_converged=bool(d["converged"]),
                   message=d["message"], mass_factor=np.asarray(d["mass_factor"]) if "mass_factor" in d else None)


AeroSpec = Union[None, str, Callable[[int, float, float], np.ndarray]]


def _aero_arg(aero: AeroSpec):
    if aero is None or isinstance(aero, str):
        return aero
    if not callable(aero):
        raise ValueError("aero must be None, 'linsub', 'theodorsen', 'none' or a callable")

    def rad_wrapper(index, lam, sigma):  # the user's callable sees degrees
        return np.asarray(aero(index, lam, float(np.rad2deg(sigma))), dtype=complex)

    return rad_wrapper


def pk(model: BladeModel, ibpa_deg, tol: float = 1e-8, max_iter: int = 50, threads: int = 1,
       secant: bool = True, track: bool = True, selection: str = "frequency", aero: AeroSpec = None,
       n_points: int = 0, kernel: str = "auto", start_frequency_hz=None) -> PkResult:
    """p-k flutter eigenvalues for every requested IBPA and mode (eq. 6.7-6.12).

    For each IBPA and mode the frequency ``w`` is iterated (each strip at its own
    ``lambda_m = w c_m / V_m``) until ``|Im s - w| <= tol w``.  Every 4th of the distinct IBPAs,
    sorted by their value wrapped to [-180, 180] deg, starts from the structural roots; the others
    start, in up to two more passes, from the converged frequencies of the same branch at the nearest
    IBPAs solved before on either side (linear interpolation), so the roots do not depend on the
    order of ``ibpa_deg`` or on ``threads`` and a repeated IBPA gets identical roots.

    Parameters
    ----------
    model : BladeModel
    ibpa_deg : float or array_like
        Inter-blade phase angles [deg] (blade m leads blade 0 by m sigma).
    tol : float
        Relative frequency tolerance, in (0, 1).
    max_iter : int
        Eigen-solves per root, >= 1.
    threads : int
        Worker threads over the (IBPA, mode) pairs of each pass (a Python ``aero`` callable
        serialises on the GIL).
    secant : bool
        Secant acceleration of the fixed-point iteration.
    track : bool
        Relabel modes along the sorted IBPAs by MAC with a one-to-one assignment.
    selection : {'frequency', 'mac'}
        How each branch picks its root of the state matrix: k-th by frequency (NASTRAN PK) or by
        one-to-one MAC with the structural modes.
    aero : None, 'linsub', 'theodorsen', 'none' or callable
        Aerodynamic provider: the cascade solver (default), the isolated flat plate, no
        aerodynamics, or ``f(strip_index, reduced_frequency, ibpa_deg) -> (2, 2) complex`` LINSUB
        block about the strip's pitch axis.  The cascade solver sums its kernel series to a
        relative 1e-7 (coefficients within about 1e-7 of the full summation, below the frequency
        tolerance's effect on the roots), and the first
        eigen-solve of a root started from the structural root or from its neighbours uses a
        coarser solve (half the collocation points, 1e-6) that only steers the iteration: the
        convergence test always uses the full provider.
    n_points, kernel
        Cascade-solver options (collocation points, 0 = default; 'auto' | 'smith' | 'whitehead').
    start_frequency_hz : None or array_like, shape (n_ibpa, P)
        Starting frequencies [Hz] of branch k (the k-th root by frequency, or by MAC with
        ``selection='mac'``) at each IBPA instead of the rule above, e.g. the roots of a
        neighbouring operating point; NaN entries keep the rule.  Branches are not tracked
        columns: take the starts from a result computed with ``track=False``, or place each
        root of a tracked result by its ``start_mode``.  A start at which the iteration fails
        before ``max_iter`` (a root went real, an aerodynamic error) is run again from the
        structural root; one that uses up ``max_iter`` is reported as not converged.  The
        convergence test is unchanged.

    Returns
    -------
    PkResult

    Raises
    ------
    ValueError
        For invalid input.  A root that does not converge is reported in ``converged`` and
        ``messages``, never silently.
    """
    if not isinstance(model, BladeModel):
        raise ValueError("model must be a turboflutter.flutter.BladeModel")
    ib = _ibpa_rad(ibpa_deg)
    start = None
    if start_frequency_hz is not None:
        f0 = np.asarray(start_frequency_hz, dtype=float)
        shape = (ib.size, model.n_modes)
        if f0.shape != shape:
            raise ValueError(f"start_frequency_hz must have shape (n_ibpa, P) = {shape}, got {f0.shape}")
        bad = ~(np.isnan(f0) | (np.isfinite(f0) & (f0 > 0)))
        if bad.any():
            i, k = np.argwhere(bad)[0]
            raise ValueError(f"start_frequency_hz[{i}, {k}] must be > 0 and finite [Hz], or NaN for the "
                             f"default start, got {f0[i, k]}")
        start = 2.0 * np.pi * f0
    d = _c.pk(model._c, list(ib), tol=_real(tol, "tol"), max_iter=_int(max_iter, "max_iter", 1),
              threads=_int(threads, "threads", 1, 1024), secant=bool(secant), track=bool(track), selection=selection,
              aero=_aero_arg(aero), n_points=_int(n_points, "n_points", 0, 1024), kernel=kernel, start_frequency=start)
    return PkResult._from_dict(d)


@dataclass
class Crossing:
    """A zero crossing of ``Re s`` (flutter onset when ``direction == +1``)."""

    parameter: float
    ibpa_deg: float
    mode: int
    eigenvalue: complex
    frequency_hz: float
    direction: int
    bracket: tuple
    iterations: int
    converged: bool
    message: str


@dataclass
class BoundaryResult:
    """Sweep result: tracked p-k results and every zero crossing of ``Re s``.

    Attributes
    ----------
    parameter : ndarray
        Swept values.
    sweep : list of PkResult
        One per value (modes tracked along the sweep by MAC).
    crossings : list of Crossing
        Sorted by parameter.
    critical_parameter : float
        Lowest value at which a root becomes unstable (NaN if none).
    converged : bool
    message : str
    """

    parameter: np.ndarray
    sweep: List[PkResult]
    crossings: List[Crossing]
    critical_parameter: float
    converged: bool
    message: str

    def real_part(self) -> np.ndarray:
        """``Re s`` as an array of shape (n_values, n_ibpa, P)."""
        return np.array([r.eigenvalues.real for r in self.sweep])


def flutter_boundary(model, values, ibpa_deg, parameter: Optional[str] = None, tol: float = 1e-8,
                     max_iter: int = 50, xtol: float = 1e-6, max_refine: int = 60, threads: int = 1,
                     selection: str = "frequency", aero: AeroSpec = None, n_points: int = 0,
                     kernel: str = "auto") -> BoundaryResult:
    """Locate every zero crossing of ``Re s`` over a swept parameter.

    p-k is solved at every value for every IBPA, with continuation along the sweep (chains of
    min(8, n // 8) consecutive values, at least 1; in a chain each value starts its roots from the
    extrapolation of the earlier values' roots; the layout depends on the number of values only,
    so the results do not depend on ``threads``); modes are tracked along the sweep by MAC; each
    sign change of ``Re s`` is bracketed and refined (Illinois regula falsi, bisection fallback)
    until the bracket is ``<= xtol`` times its initial width.

    Parameters
    ----------
    model : BladeModel, RotorBlade or callable
        What is rebuilt at each value: a BladeModel with ``parameter`` 'velocity_scale' (V and M
        scaled together) or 'density_scale'; a RotorBlade with 'rpm', 'inflow_mach' or 'density';
        or ``f(value) -> BladeModel`` (``parameter`` ignored).
    values : array_like
        Strictly monotone sweep values (>= 2).
    ibpa_deg : float or array_like
        IBPAs [deg].
    parameter : str, optional
        See ``model``.
    tol, max_iter, selection, aero, n_points, kernel
        As in :func:`pk`.
    xtol : float
        Relative bracket tolerance, in (0, 1).
    max_refine : int
        p-k solves per crossing.
    threads : int
        Worker threads over the chains of sweep values and over the crossings.

    Returns
    -------
    BoundaryResult

    Raises
    ------
    ValueError
        Invalid values, IBPAs, options or parameter name; a model that is invalid at some value
        (the message names the value, the strip and the field), also when a callable ``model``
        builds it or raises ValueError itself, or returns something that is not a BladeModel.
    RuntimeError
        Any other exception raised by a callable ``model``.
    """
    if isinstance(model, (BladeModel, RotorBlade)):
        if parameter is None:
            raise ValueError("parameter must be given for a BladeModel ('velocity_scale', 'density_scale') "
                             "or a RotorBlade ('rpm', 'inflow_mach', 'density')")
        core_model = model._c
    elif callable(model):
        user = model

        def core_model(value):
            b = user(value)
            if not isinstance(b, BladeModel):
                raise ValueError("the model callable must return a turboflutter.flutter.BladeModel")
            return b._c

        parameter = parameter or "callback"
    else:
        raise ValueError("model must be a BladeModel, a RotorBlade or a callable(value) -> BladeModel")
    vals = np.atleast_1d(np.asarray(values, dtype=float)).ravel()
    ib = _ibpa_rad(ibpa_deg)
    d = _c.flutter_boundary(core_model, parameter, list(vals), list(ib), tol=_real(tol, "tol"),
                            max_iter=_int(max_iter, "max_iter", 1), secant=True, selection=selection,
                            xtol=_real(xtol, "xtol"), max_refine=_int(max_refine, "max_refine", 1),
                            threads=_int(threads, "threads", 1, 1024), aero=_aero_arg(aero),
                            n_points=_int(n_points, "n_points", 0, 1024), kernel=kernel)
    crossings = [Crossing(parameter=c["parameter"], ibpa_deg=float(np.rad2deg(c["ibpa"])), mode=c["mode"],
                          eigenvalue=c["eigenvalue"], frequency_hz=c["frequency_hz"], direction=c["direction"],
                          bracket=(c["bracket_low"], c["bracket_high"]), iterations=c["iterations"],
                          converged=c["converged"], message=c["message"]) for c in d["crossings"]]
    return BoundaryResult(parameter=np.asarray(d["parameter"]), sweep=[PkResult._from_dict(s) for s in d["sweep"]],
                          crossings=crossings, critical_parameter=float(d["critical_parameter"]),
                          converged=bool(d["converged"]), message=d["message"])


@dataclass
class MistunedPkResult:
    """p-k roots of a rotor in individual-blade coordinates (``N*P`` roots by frequency).

    Attributes
    ----------
    eigenvalues, damping_ratio, frequency_hz, converged, iterations, residual : ndarray, shape (N*P,)
    reduced_frequency : ndarray, shape (N*P, M)
    eigenvectors : ndarray of complex, shape (N*P, N*P)
        ``eigenvectors[r]`` is root r's vector, blade-major (entry ``j*P + p``: mode p of blade j).
    messages : list of str
    all_converged : bool
    message : str
    """

    eigenvalues: np.ndarray
    damping_ratio: np.ndarray
    frequency_hz: np.ndarray
    reduced_frequency: np.ndarray
    eigenvectors: np.ndarray
    converged: np.ndarray
    iterations: np.ndarray
    residual: np.ndarray
    messages: list
    all_converged: bool
    message: str


def mistuned_pk(model: BladeModel, n_blades: Optional[int] = None, stiffness_mistuning=None, blades=None,
                tol: float = 1e-8, max_iter: int = 50, threads: int = 1, aero: AeroSpec = None, n_points: int = 0,
                kernel: str = "auto", frequency_mistuning=None, blade_frequency_hz=None,
                frequency_mode: int = 0) -> MistunedPkResult:
    """p-k of a (mistuned) rotor in individual-blade coordinates; each root iterates its own frequency.

    The blades share ``model``'s strips and mode shapes.  IBPAs are ``sigma_n = 360 n / N`` deg
    with blade j leading blade 0 by ``j sigma_n``.  The aerodynamic stiffness and damping in blade
    coordinates are the influence-coefficient matrices of ``Re A_n`` and ``Im A_n / w``, so a tuned
    rotor reproduces :func:`pk` at those IBPAs exactly.

    Parameters
    ----------
    model : BladeModel
        The nominal blade: its strips (shared by every blade) and its structure.
    n_blades : int, optional
        Tuned rotor of ``N = n_blades`` copies of ``model``'s structure.
    stiffness_mistuning : array_like, shape (N,), optional
        Blade j has ``K_j = (1 + eps_j) K`` (``eps_j > -1``), the nominal mass and damping.
    blades : sequence of tuples, optional
        N ``(mass, stiffness)`` or ``(mass, stiffness, damping)`` tuples, each (P, P).
        Give exactly one of ``n_blades``, ``stiffness_mistuning``, ``blades``,
        ``frequency_mistuning`` and ``blade_frequency_hz``.
    tol, max_iter, threads, aero, n_points, kernel
        As in :func:`pk`.
    frequency_mistuning : array_like, shape (N,), optional
        Every blade-alone frequency of blade j is ``(1 + delta_j)`` times the nominal one
        (``delta_j > -1``): ``K_j = (1 + delta_j)**2 K`` (see
        :func:`frequency_to_stiffness_mistuning`).
    blade_frequency_hz : array_like, shape (N,), optional
        Measured blade-alone frequencies [Hz] of structural mode ``frequency_mode`` (e.g. from a
        ping test), one per blade: ``delta_j = f_j / f_nominal - 1``, then as ``frequency_mistuning``.
    frequency_mode : int
        The nominal blade's structural mode (0-based, by frequency) that ``blade_frequency_hz`` measures.

    Returns
    -------
    MistunedPkResult
        ``N*P`` roots ordered by frequency, each with its own convergence status.

    Raises
    ------
    ValueError
        Not exactly one of the three rotor descriptions, mistuning ``<= -1`` or non-finite, an
        invalid blade structure (the message names ``blades[j]``), or invalid options.
    """
    if not isinstance(model, BladeModel):
        raise ValueError("model must be a turboflutter.flutter.BladeModel")
    given = sum(x is not None for x in (n_blades, stiffness_mistuning, blades, frequency_mistuning,
                                         blade_frequency_hz))
    if given != 1:
        raise ValueError("give exactly one of n_blades, stiffness_mistuning, blades, frequency_mistuning, "
                         "blade_frequency_hz")
    if blade_frequency_hz is not None:
        f = np.atleast_1d(_numeric(blade_frequency_hz, "blade_frequency_hz", "a sequence of frequencies [Hz]"))
        if np.any(~np.isfinite(f)) or np.any(f <= 0):
            raise ValueError("blade_frequency_hz must be finite and > 0 [Hz]")
        mode = _int(frequency_mode, "frequency_mode", 0, model.n_modes - 1)
        f0 = structural_roots(model.mass, model.stiffness, model.damping if model._c.structure.damping.size
                              else None)[0][mode].imag / (2 * np.pi)
        frequency_mistuning = f / f0 - 1.0
    if frequency_mistuning is not None:
        delta = np.atleast_1d(_numeric(frequency_mistuning, "frequency_mistuning", "a sequence of numbers"))
        if np.any(~np.isfinite(delta)) or np.any(delta <= -1):
            raise ValueError("frequency_mistuning must be finite and > -1")
        stiffness_mistuning = (1.0 + delta) ** 2 - 1.0
    m0, k0 = model.mass, model.stiffness
    d0 = model.damping if model._c.structure.damping.size else np.zeros((0, 0))
    if n_blades is not None:
        if int(n_blades) < 1:
            raise ValueError(f"n_blades must be >= 1, got {n_blades}")
        structs = [(m0, k0, d0)] * int(n_blades)
    elif stiffness_mistuning is not None:
        eps = np.atleast_1d(np.asarray(stiffness_mistuning, dtype=float))
        if np.any(~np.isfinite(eps)) or np.any(eps <= -1):
            raise ValueError("stiffness_mistuning must be finite and > -1")
        structs = [(m0, (1 + e) * k0, d0) for e in eps]
    else:
        structs = [tuple(b) + ((np.zeros((0, 0)),) if len(b) == 2 else ()) for b in blades]
    core = []
    for j, (m, k, d) in enumerate(structs):
        try:
            core.append(_c.StructuralModel(np.atleast_2d(m), np.atleast_2d(k), np.atleast_2d(d)))
        except ValueError as e:
            raise ValueError(f"blades[{j}]: {e}") from None
    d = _c.mistuned_pk(core, model._c.strips, tol=_real(tol, "tol"), max_iter=_int(max_iter, "max_iter", 1),
                       threads=_int(threads, "threads", 1, 1024), aero=_aero_arg(aero),
                       n_points=_int(n_points, "n_points", 0, 1024), kernel=kernel)
    return MistunedPkResult(eigenvalues=d["eigenvalues"][0], damping_ratio=d["damping_ratio"][0],
                            frequency_hz=d["frequency_hz"][0], reduced_frequency=d["reduced_frequency"][0],
                            eigenvectors=d["eigenvectors"][0], converged=d["converged_roots"][0],
                            iterations=d["iterations_roots"][0], residual=d["residuals"][0],
                            messages=list(d["messages"][0]), all_converged=bool(d["converged"]),
                            message=d["message"])


def structural_roots(mass, stiffness, damping=None):
    """Aerodynamics-off roots of a modal structure, by increasing frequency.

    Parameters
    ----------
    mass, stiffness : array_like, shape (P, P)
        Symmetric modal mass (positive definite) and stiffness.
    damping : array_like, shape (P, P), optional
        Structural damping (None: undamped).

    Returns
    -------
    eigenvalues : ndarray of complex, shape (P,)
        ``s`` [1/s] with ``Im s > 0``.
    vectors : ndarray of complex, shape (P, P)
        Modal vectors as columns (unit norm, largest entry real).

    Raises
    ------
    ValueError
        Invalid matrices, or fewer than P oscillatory roots (e.g. an indefinite stiffness).
    """
    d = np.zeros((0, 0)) if damping is None else damping
    return _c.structural_roots(_c.StructuralModel(np.atleast_2d(mass), np.atleast_2d(stiffness), np.atleast_2d(d)))


def generalized_aero_force(model: BladeModel, omega: float, ibpa_deg: float, aero: AeroSpec = None,
                           n_points: int = 0, kernel: str = "auto") -> np.ndarray:
    """Generalized aerodynamic force matrix ``A(w) = sum_m span_m U_m^T Q_m U_m``.

    Each strip's force matrix ``Q_m`` is evaluated at its own ``lambda_m = w c_m / V_m``; the p-k
    splits ``A`` into aerodynamic stiffness ``Re A`` and damping ``Im A / w``.

    Parameters
    ----------
    model : BladeModel
    omega : float
        Angular frequency ``w`` [rad/s], > 0.
    ibpa_deg : float
        Inter-blade phase angle [deg].
    aero, n_points, kernel
        As in :func:`pk`.

    Returns
    -------
    ndarray of complex, shape (P, P)
        Modal forces [N m per unit modal coordinate] for harmonic motion ``exp(i w t)``.
    """
    return _c.generalized_aero_force(model._c, float(omega), float(np.deg2rad(ibpa_deg)), aero=_aero_arg(aero),
                                     n_points=n_points, kernel=kernel)


def modal_structure(modal_mass, frequency_hz, damping_ratio=None):
    """Diagonal modal matrices from modal masses, natural frequencies and damping ratios.

    Parameters
    ----------
    modal_mass : array_like, shape (P,)
        Modal masses, > 0.
    frequency_hz : array_like, shape (P,)
        Natural frequencies [Hz], > 0.
    damping_ratio : array_like, shape (P,), optional
        Structural damping ratios (None: undamped).

    Returns
    -------
    mass, stiffness : ndarray, shape (P, P)
        ``diag(m)`` and ``diag(m (2 pi f)^2)``.
    damping : ndarray, shape (P, P) or None
        ``diag(2 zeta m 2 pi f)``, or None without damping ratios.
    """
    z = np.zeros(0) if damping_ratio is None else np.atleast_1d(np.asarray(damping_ratio, dtype=float))
    s = _c.modal_structure(np.atleast_1d(np.asarray(modal_mass, dtype=float)),
                           np.atleast_1d(np.asarray(frequency_hz, dtype=float)), z)
    return np.array(s.mass), np.array(s.stiffness), (np.array(s.damping) if s.damping.size else None)


def flat_plate_section(material_density, thickness, chord, pitch_axis):
    """Section inertia of a thin uniform plate about the pitch axis (see :func:`modal_mass`).

    Parameters
    ----------
    material_density : float
        [kg/m^3], > 0.
    thickness, chord : float
        [m], > 0.
    pitch_axis : float
        Chord fraction from the leading edge.

    Returns
    -------
    tuple of float
        ``(m', S', I')``: mass per unit span [kg/m], static moment about the pitch axis
        (positive when the centre of mass lies aft of it) [kg], and moment of inertia about it
        [kg m] - per unit span.
    """
    s = _c.flat_plate_section(material_density, thickness, chord, pitch_axis)
    return s.mass_per_length, s.static_moment, s.inertia


def modal_mass(strips: Sequence[Strip], sections) -> np.ndarray:
    """Modal mass matrix of a blade from its strips' section inertias.

    Parameters
    ----------
    strips : sequence of Strip
        The strips (their ``span`` and ``mode_shape``).
    sections : sequence of tuple
        Per strip ``(m', S', I')`` as returned by :func:`flat_plate_section`.

    Returns
    -------
    ndarray, shape (P, P)
        ``sum_m span_m U_m^T [[m', S'], [S', I']]_m U_m`` (symmetric).
    """
    secs = [_c.SectionInertia(*map(float, s)) for s in sections]
    return np.array(_c.modal_mass([s._c for s in strips], secs))


def cantilever_bending_shape(xi):
    """First bending mode of a uniform clamped-free beam.

    Parameters
    ----------
    xi : array_like
        Spanwise position from the root, ``r / L`` in [0, 1].

    Returns
    -------
    ndarray
        The Euler-Bernoulli mode shape (``beta L = 1.8751``), normalised to 1 at the tip.
    """
    return _c.cantilever_bending_shape(np.asarray(xi, dtype=float))


def cantilever_torsion_shape(xi):
    """First torsion mode of a uniform clamped-free shaft.

    Parameters
    ----------
    xi : array_like
        Spanwise position from the root, ``r / L`` in [0, 1].

    Returns
    -------
    ndarray
        ``sin(pi xi / 2)`` (1 at the tip).
    """
    return _c.cantilever_torsion_shape(np.asarray(xi, dtype=float))


def theodorsen_function(k: float) -> complex:
    """Theodorsen's function.

    Parameters
    ----------
    k : float
        Reduced frequency on the semi-chord, ``k = w b / U = lambda / 2``, > 0.

    Returns
    -------
    complex
        ``C(k) = H1(k) / (H1(k) + i H0(k))`` with Hankel functions of the second kind
        (time factor ``exp(+i w t)``).
    """
    return _c.theodorsen_function(float(k))


def theodorsen_coefficients(reduced_frequency: float, pitch_axis: float) -> np.ndarray:
    """LINSUB 2x2 coefficient block of the isolated incompressible flat plate (Theodorsen).

    Parameters
    ----------
    reduced_frequency : float
        ``lambda = w c / V``, > 0.
    pitch_axis : float
        Pitch and moment axis, chord fraction from the leading edge.

    Returns
    -------
    ndarray of complex, shape (2, 2)
        Lift and moment due to plunge velocity and pitch in LINSUB's normalisation - the limit of
        the cascade solver for large gap and M -> 0, used by ``aero='theodorsen'``.
    """
    return np.array(_c.theodorsen_coefficients(float(reduced_frequency), float(pitch_axis)))


def gap_chord_from_radius(radius: float, n_blades: int, chord: float) -> float:
    """Gap-to-chord ratio of a blade row at a radius.

    Parameters
    ----------
    radius : float
        [m], > 0.
    n_blades : int
        Number of blades, >= 1.
    chord : float
        [m], > 0.

    Returns
    -------
    float
        ``s / c = 2 pi r / (N c)``.
    """
    return _c.gap_chord_from_radius(float(radius), int(n_blades), float(chord))


def mac(a, b) -> float:
    """Modal assurance criterion of two vectors.

    Parameters
    ----------
    a, b : array_like, shape (n,)
        Real or complex vectors of equal length.

    Returns
    -------
    float
        ``|a^H b|^2 / ((a^H a)(b^H b))`` in [0, 1] (0 if either vector is zero or non-finite).
        For the mass-weighted MAC pass ``L^T a`` and ``L^T b`` (``PkResult.mass_factor``).
    """
    return _c.mac(np.asarray(a, dtype=complex), np.asarray(b, dtype=complex))


def mac_matrix(reference, candidates) -> np.ndarray:
    """MAC matrix between two sets of vectors.

    Parameters
    ----------
    reference, candidates : array_like, shape (n, p) and (n, q)
        Vectors as columns.

    Returns
    -------
    ndarray, shape (p, q)
        Entry ``(i, j) = mac(reference[:, i], candidates[:, j])``.
    """
    return np.array(_c.mac_matrix(np.asarray(reference, dtype=complex), np.asarray(candidates, dtype=complex)))


def track_sweep(results: Sequence[PkResult]) -> List[PkResult]:
    """Relabel a sequence of PkResults (same IBPAs and P) so that mode k follows its eigenvector.

    For every IBPA, mode k at point j+1 is the root that best matches mode k at point j
    (one-to-one MAC assignment, mass-weighted with each result's ``mass_factor`` when it has
    one).  Returns new PkResult objects; the inputs are not modified.
    """
    def weighted(r, v):  # v: (P, P) columns = modal vectors
        w = getattr(r, "mass_factor", None)
        return v if w is None or np.shape(w) != (v.shape[0], v.shape[0]) else np.asarray(w) @ v

    out = []
    prev = None
    for r in results:
        n, p = r.eigenvalues.shape
        perm = np.tile(np.arange(p), (n, 1))
        if prev is not None:
            for i in range(n):
                score = mac_matrix(weighted(prev, prev.eigenvectors[i].T), weighted(r, r.eigenvectors[i].T))
                perm[i] = _c.assign_max(np.nan_to_num(score))
        take = lambda a: np.take_along_axis(a, perm.reshape(perm.shape + (1,) * (a.ndim - 2)), axis=1)  # noqa: E731
        new = PkResult(ibpa_deg=r.ibpa_deg, eigenvalues=take(r.eigenvalues), damping_ratio=take(r.damping_ratio),
                       frequency_hz=take(r.frequency_hz), reduced_frequency=take(r.reduced_frequency),
                       eigenvectors=take(r.eigenvectors), converged=take(r.converged), iterations=take(r.iterations),
                       residual=take(r.residual), start_mode=take(r.start_mode),
                       messages=[[r.messages[i][perm[i, k]] for k in range(p)] for i in range(n)],
                       all_converged=r.all_converged, message=r.message,
                       mass_factor=getattr(r, "mass_factor", None))
        out.append(new)
        prev = new
    return out


def frequency_to_stiffness_mistuning(delta: float) -> float:
    """Stiffness mistuning that scales every natural frequency of a blade by ``1 + delta``.

    Parameters
    ----------
    delta : float
        Relative blade-alone frequency deviation, ``> -1``.

    Returns
    -------
    float
        ``eps = (1 + delta)**2 - 1`` (``K_j = (1 + eps) K``, mass unchanged).
    """
    return _c.frequency_to_stiffness_mistuning(_real(delta, "delta"))


def rotor_aero_matrix(model: BladeModel, n_blades: int, omega: float, aero: AeroSpec = None, n_points: int = 0,
                      kernel: str = "auto", threads: int = 1) -> np.ndarray:
    """Whole-rotor aerodynamic matrix in blade coordinates at a frozen frequency.

    ``L = E diag(A_n(omega)) E^*`` with ``A_n`` the generalized aerodynamic force of :func:`pk` at
    IBPA ``360 n / N`` deg: the load on blade j's modes for unit motion of blade l's modes
    (blade-major, entry ``j*P + p``), the ``aero_stiffness`` of
    :func:`turboflutter.rotor.monte_carlo` for a rotor of these blades.

    Parameters
    ----------
    model : BladeModel
        The blade (strips and mode shapes; the structure is not used).
    n_blades : int
        Number of blades N >= 1.
    omega : float
        Angular frequency [rad/s], > 0.
    aero, n_points, kernel
        As in :func:`pk`.
    threads : int
        Worker threads over the N travelling waves.

    Returns
    -------
    ndarray of complex, shape (N*P, N*P)

    Raises
    ------
    ValueError
        Invalid ``n_blades``, ``omega`` or options.
    """
    if not isinstance(model, BladeModel):
        raise ValueError("model must be a turboflutter.flutter.BladeModel")
    return _c.rotor_aero_matrix(model._c, _int(n_blades, "n_blades", 1), _real(omega, "omega"), aero=_aero_arg(aero),
                                n_points=_int(n_points, "n_points", 0, 1024), kernel=kernel,
                                threads=_int(threads, "threads", 1, 1024))


def mistuned_monte_carlo(model: BladeModel, n_blades: int, frequency_std: Optional[float] = None,
                         stiffness_std: Optional[float] = None, samples: int = 100, seed: int = 0, threads: int = 1,
                         stiffness_mistuning=None, keep_roots: bool = False, tol: float = 1e-8, max_iter: int = 50,
                         aero: AeroSpec = None, n_points: int = 0, kernel: str = "auto"):
    """Monte Carlo of the mistuned p-k: the least stable root of random mistuned rotors.

    Sample s gives blade j the stiffness ``K_j = (1 + delta_j)**2 (1 + eps_j) K`` with
    ``delta ~ N(0, frequency_std)`` (blade-alone frequency factor ``1 + delta_j``) and
    ``eps ~ N(0, stiffness_std)``, drawn from seeds depending only on ``seed`` and s, so the samples
    do not depend on ``threads``.  The tuned reference p-k and the aerodynamic tables are computed
    once and shared by the samples (docs/mistuning.md).

    Parameters
    ----------
    model : BladeModel
        The nominal blade.
    n_blades : int
        Number of blades N >= 2.
    frequency_std : float, optional
        Standard deviation of ``delta`` in [0, 0.2] (None: 0).
    stiffness_std : float, optional
        Standard deviation of ``eps`` in [0, 0.4] (None: 0).
    samples : int
        Number of rotors >= 1.
    seed : int
        Seed of the draws (>= 0).
    threads : int
        Worker threads over the samples.
    stiffness_mistuning : array_like, shape (S, N), optional
        Explicit patterns ``eps`` instead of draws (row s: sample s); ``samples``, the standard
        deviations and ``seed`` are then not used.
    keep_roots : bool
        Keep every sample's roots (``result.roots``).
    tol, max_iter, aero, n_points, kernel
        As in :func:`pk`.

    Returns
    -------
    turboflutter._core.flutter.MistunedMonteCarloResult
        Per sample: ``least_damping_ratio``, ``mode`` (the mode family of that root),
        ``ibpa_content`` (S, N) (energy fraction per travelling wave, IBPA ``360 n / N`` deg),
        ``eigenvalue``, ``eigenvector`` (S, N*P, blade-major), ``stiffness_mistuning`` (the applied ``K_j / K - 1``), ``converged``,
        ``messages``; ``tuned_least_damping_ratio`` and ``tuned_mode``; ``roots`` when kept.

    Raises
    ------
    ValueError
        A standard deviation out of range, ``n_blades < 2``, a pattern entry ``<= -1`` or of the
        wrong shape, or invalid options (the message names the parameter).
    """
    if not isinstance(model, BladeModel):
        raise ValueError("model must be a turboflutter.flutter.BladeModel")
    pattern = np.zeros((0, 0))
    if stiffness_mistuning is not None:
        pattern = np.atleast_2d(_numeric(stiffness_mistuning, "stiffness_mistuning", "an (S, N) array"))
        if pattern.ndim != 2 or pattern.shape[1] != int(n_blades):
            raise ValueError(f"stiffness_mistuning must have shape (samples, n_blades = {n_blades}), "
                             f"got {pattern.shape}")
    return _c.mistuned_monte_carlo(
        model._c, _int(n_blades, "n_blades", 2), frequency_std=0.0 if frequency_std is None else
        _real(frequency_std, "frequency_std"), stiffness_std=0.0 if stiffness_std is None else
        _real(stiffness_std, "stiffness_std"), samples=_int(samples, "samples", 1),
        seed=_int(seed, "seed", 0, 2**63 - 1), threads=_int(threads, "threads", 1, 1024), keep_roots=bool(keep_roots),
        stiffness_mistuning=pattern, tol=_real(tol, "tol"), max_iter=_int(max_iter, "max_iter", 1),
        aero=_aero_arg(aero), n_points=_int(n_points, "n_points", 0, 1024), kernel=kernel)
