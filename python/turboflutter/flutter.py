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

from typing import Callable, List, Optional, Sequence, Union

import numpy as np

from . import _args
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
    "MistunedMonteCarloResult",
    "mistuned_monte_carlo",
    "rotor_aero_matrix",
    "frequency_to_stiffness_mistuning",
]


def _ibpa_rad(ibpa_deg):
    """IBPAs [deg], a scalar or a sequence, as a list of radians (C++ checks each is finite)."""
    if ibpa_deg is None:
        raise _args.ArgumentTypeError("ibpa_deg must be given (IBPAs in degrees), got None")
    return list(_args.angle_array(ibpa_deg, "ibpa_deg", ndim=(0, 1)).ravel())


def _matrix(x, name):
    """A real matrix (a scalar is 1 x 1; C++ checks the shape against P)."""
    a = np.atleast_2d(_args.real_array(x, name, what="a real (P, P) matrix"))
    if a.ndim != 2:
        raise _args.ArgumentTypeError(f"{name} must be a (P, P) matrix, got shape {a.shape}")
    return a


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
        c.chord = _args.real(chord, "strip.chord")
        c.span = _args.real(span, "strip.span")
        if gap_chord is None:
            if radius is None or n_blades is None:
                raise _args.ArgumentTypeError("strip.gap_chord must be given, or radius and n_blades (s = 2 pi r / N)")
            gap_chord = _c.gap_chord_from_radius(_args.real(radius, "strip.radius"),
                                                 _args.integer(n_blades, "strip.n_blades"), c.chord)
        c.gap_chord = _args.real(gap_chord, "strip.gap_chord")
        c.stagger = _args.angle(stagger_deg, "strip.stagger_deg")
        c.mach = _args.real(mach, "strip.mach")
        c.velocity = _args.real(velocity, "strip.velocity")
        c.density = _args.real(density, "strip.density")
        c.pitch_axis = _args.real(pitch_axis, "strip.pitch_axis")
        c.mode_shape = _matrix(mode_shape, "strip.mode_shape")
        c.radius = _args.optional_real(radius, "strip.radius", 0.0)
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
        core_strips = [x._c for x in _args.instances(strips, "strips", Strip)]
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
        rpm = _args.real_array(rpm, "rpm", ndim=(0, 1)).reshape(-1)
        n = rpm.size

        def per_speed(a, name):
            a = _args.real_array(a, name, what="a real (P, P) or (n, P, P) array")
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
        s = self._c.at(_args.real(rpm, "rpm"))
        return (np.array(s.mass), np.array(s.stiffness), np.array(s.damping) if s.damping.size else None)


def _rotor_params(radius, span, chord, stagger_deg, n_blades, inflow_mach, temperature, density, rpm,
                  mode_shapes, flow_angle_deg=0.0, pitch_axis=0.5, gamma=1.4, gas_constant=287.0):
    p = _c.RotorStripsParams()
    vector = lambda x, name: list(_args.real_array(x, name, ndim=(0, 1)).reshape(-1))  # noqa: E731
    p.radius = vector(radius, "radius")
    p.span = vector(span, "span")
    p.chord = vector(chord, "chord")
    p.stagger = list(_args.angle_array(stagger_deg, "stagger_deg", ndim=(0, 1)).reshape(-1))
    p.n_blades = _args.integer(n_blades, "n_blades")
    p.inflow_mach = _args.real(inflow_mach, "inflow_mach")
    p.flow_angle = _args.angle(flow_angle_deg, "flow_angle_deg")
    p.temperature = _args.real(temperature, "temperature")
    p.density = _args.real(density, "density")
    p.rpm = _args.real(rpm, "rpm")
    p.pitch_axis = _args.real(pitch_axis, "pitch_axis")
    p.gamma = _args.real(gamma, "gamma")
    p.gas_constant = _args.real(gas_constant, "gas_constant")
    u = _args.real_array(mode_shapes, "mode_shapes", what="a real (M, 2, P) array")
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
        _args.instance(structure, "structure", StructuralTable)
        self._c = _c.RotorBlade(_rotor_params(**rotor_kwargs), structure._c)

    def model(self, rpm: Optional[float] = None) -> BladeModel:
        """BladeModel at the nominal operating point, or at ``rpm`` if given."""
        c = self._c
        if rpm is not None:
            c = _c.RotorBlade(self._c.strips, self._c.structure)
            p = c.strips
            p.rpm = _args.real(rpm, "rpm")
            c.strips = p
        return BladeModel._from_core(c.model())


#: p-k result (bound C++ class, read-only; attributes in its docstring).
PkResult = _c.PkResult


AeroSpec = Union[None, str, Callable[[int, float, float], np.ndarray]]


def pk(model: BladeModel, ibpa_deg, tol: float = 1e-8, max_iter: int = 50, threads: int = 1,
       secant: bool = True, track: bool = True, selection: str = "frequency", aero: AeroSpec = None,
       n_points: Optional[int] = None, kernel: str = "auto", start_frequency_hz=None, scan: str = "resonance",
       scan_width: float = 0.03) -> PkResult:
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
        Cascade-solver options (collocation points, None = default; 'auto' | 'smith' | 'whitehead').
    start_frequency_hz : None or array_like, shape (n_ibpa, P)
        Starting frequencies [Hz] of branch k (the k-th root by frequency, or by MAC with
        ``selection='mac'``) at each IBPA instead of the rule above, e.g. the roots of a
        neighbouring operating point; NaN entries keep the rule.  Branches are not tracked
        columns: take the starts from a result computed with ``track=False``, or place each
        root of a tracked result by its ``start_mode``.  A start at which the iteration fails
        before ``max_iter`` (a root went real, an aerodynamic error) is run again from the
        structural root; one that uses up ``max_iter`` is reported as not converged.  The
        convergence test is unchanged.
    scan : {'resonance', 'always', 'off'}
        Fixed-point scan of the converged branches: the residual ``Im s(w) - w`` of the branch
        is sampled over ``w (1 -/+ scan_width)`` around its root (finer near each strip's
        acoustic resonances) and every sign change refined.  A branch with several fixed points
        returns the least stable one and lists all (``multiplicity``, ``fixed_points``,
        ``non_unique``; docs/flutter.md, "Non-unique p-k roots").  'resonance' scans the branches
        with an acoustic resonance of some strip inside the bracket, 'always' every branch.
    scan_width : float
        Relative half-width of the scan bracket, in (0, 0.5).

    Returns
    -------
    PkResult

    Raises
    ------
    ValueError
        For invalid input.  A root that does not converge is reported in ``converged`` and
        ``messages``, never silently: its eigenvalue and other per-root values are NaN.
    """
    _args.instance(model, "model", BladeModel)
    ib = _ibpa_rad(ibpa_deg)
    start = None
    if start_frequency_hz is not None:
        f0 = _args.real_array(start_frequency_hz, "start_frequency_hz")
        shape = (len(ib), model.n_modes)
        if f0.shape != shape:
            raise ValueError(f"start_frequency_hz must have shape (n_ibpa, P) = {shape}, got {f0.shape}")
        start = 2.0 * np.pi * f0  # NaN stays NaN (the default start); C++ checks the rest
    return _c.pk(model._c, ib, tol=_args.real(tol, "tol"), max_iter=_args.integer(max_iter, "max_iter"),
                 threads=_args.integer(threads, "threads"), secant=_args.flag(secant, "secant"),
                 track=_args.flag(track, "track"), selection=_args.text(selection, "selection"),
                 aero=_args.aero(aero), n_points=_args.n_points(n_points), kernel=_args.text(kernel, "kernel"),
                 start_frequency=start, scan=_args.text(scan, "scan"), scan_width=_args.real(scan_width, "scan_width"))


#: A zero crossing of ``Re s`` (bound C++ class, read-only).
Crossing = _c.Crossing

#: Sweep result of :func:`flutter_boundary` (bound C++ class, read-only).
BoundaryResult = _c.BoundaryResult


def flutter_boundary(model, values, ibpa_deg, parameter: Optional[str] = None, tol: float = 1e-8,
                     max_iter: int = 50, xtol: float = 1e-6, max_refine: int = 60, threads: int = 1,
                     selection: str = "frequency", aero: AeroSpec = None, n_points: Optional[int] = None,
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

    Notes
    -----
    The sweep keeps going: every model is built before the p-k work; a value where the model is
    invalid (the message names the value, the strip and the field; also when a callable
    ``model`` raises ValueError), or whose p-k fails, is flagged in ``point_failed`` with its
    ``point_messages`` and the other values are computed.  A crossing is bracketed between the
    nearest converged roots of a mode on either side of failed or unconverged points.  Ctrl-C
    stops the work promptly (KeyboardInterrupt).

    Raises
    ------
    ValueError
        Invalid values (more than 100000 of them), IBPAs, options or parameter name; a model that is
        invalid at every value; models with different numbers of modes; a callable ``model`` that
        returns something that is not a BladeModel.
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
        raise _args.ArgumentTypeError("model must be a BladeModel, a RotorBlade or a callable(value) -> BladeModel, "
                                      f"got {type(model).__name__}")
    vals = list(_args.real_array(values, "values", ndim=(0, 1)).reshape(-1))
    return _c.flutter_boundary(core_model, _args.text(parameter, "parameter"), vals, _ibpa_rad(ibpa_deg),
                               tol=_args.real(tol, "tol"), max_iter=_args.integer(max_iter, "max_iter"), secant=True,
                               selection=_args.text(selection, "selection"), xtol=_args.real(xtol, "xtol"),
                               max_refine=_args.integer(max_refine, "max_refine"),
                               threads=_args.integer(threads, "threads"), aero=_args.aero(aero),
                               n_points=_args.n_points(n_points), kernel=_args.text(kernel, "kernel"))


#: Mistuned p-k result (bound C++ class, read-only).
MistunedPkResult = _c.MistunedPkResult

for _cls in (PkResult, Crossing, BoundaryResult, MistunedPkResult):
    _cls.__module__ = __name__  # the public home of the bound result classes


def mistuned_pk(model: BladeModel, n_blades: Optional[int] = None, stiffness_mistuning=None, blades=None,
                tol: float = 1e-8, max_iter: int = 50, threads: int = 1, aero: AeroSpec = None,
                n_points: Optional[int] = None, kernel: str = "auto", frequency_mistuning=None,
                blade_frequency_hz=None, frequency_mode: int = 0, scan: str = "resonance",
                scan_width: float = 0.03) -> MistunedPkResult:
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
    tol, max_iter, threads, aero, n_points, kernel, scan, scan_width
        As in :func:`pk` (the scan follows each branch's eigenvalue by continuation).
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
        Not exactly one of the five rotor descriptions, mistuning ``<= -1`` or non-finite, an
        invalid blade structure (the message names ``blades[j]``), or invalid options.
    """
    _args.instance(model, "model", BladeModel)
    given = sum(x is not None for x in (n_blades, stiffness_mistuning, blades, frequency_mistuning,
                                         blade_frequency_hz))
    if given != 1:
        raise ValueError("give exactly one of n_blades, stiffness_mistuning, blades, frequency_mistuning, "
                         "blade_frequency_hz")
    if blade_frequency_hz is not None:
        frequency_mistuning = _c.measured_frequency_mistuning(
            model._c, list(_args.real_array(blade_frequency_hz, "blade_frequency_hz", ndim=(0, 1)).reshape(-1)),
            _args.integer(frequency_mode, "frequency_mode"))
    if frequency_mistuning is not None:
        delta = _args.real_array(frequency_mistuning, "frequency_mistuning", ndim=(0, 1)).reshape(-1)
        bad = np.flatnonzero(~(np.isfinite(delta) & (delta > -1)))
        if bad.size:
            raise ValueError(f"frequency_mistuning[{bad[0]}] must be finite and > -1, got {delta[bad[0]]}")
        stiffness_mistuning = (1.0 + delta) ** 2 - 1.0
    m0, k0 = model.mass, model.stiffness
    d0 = model.damping if model._c.structure.damping.size else np.zeros((0, 0))
    if n_blades is not None:
        n = _args.integer(n_blades, "n_blades")
        if n < 1:
            raise ValueError(f"n_blades must be >= 1, got {n}")
        structs = [(m0, k0, d0)] * n
    elif stiffness_mistuning is not None:
        eps = _args.real_array(stiffness_mistuning, "stiffness_mistuning", ndim=(0, 1)).reshape(-1)
        bad = np.flatnonzero(~(np.isfinite(eps) & (eps > -1)))
        if bad.size:
            raise ValueError(f"stiffness_mistuning[{bad[0]}] must be finite and > -1, got {eps[bad[0]]}")
        structs = [(m0, (1 + e) * k0, d0) for e in eps]
    else:
        if isinstance(blades, (str, bytes)) or not hasattr(blades, "__iter__"):
            raise _args.ArgumentTypeError(f"blades must be a sequence of (mass, stiffness[, damping]) tuples, "
                                          f"got {type(blades).__name__}")
        structs = []
        for j, b in enumerate(blades):
            if isinstance(b, (str, bytes)) or not hasattr(b, "__len__") or len(b) not in (2, 3):
                raise _args.ArgumentTypeError(f"blades[{j}] must be a (mass, stiffness[, damping]) tuple")
            structs.append(tuple(_matrix(x, f"blades[{j}]") for x in b) + ((np.zeros((0, 0)),) if len(b) == 2 else ()))
    core = []
    for j, (m, k, d) in enumerate(structs):
        try:
            core.append(_c.StructuralModel(m, k, d))
        except ValueError as e:
            raise ValueError(f"blades[{j}]: {e}") from None
    return _c.mistuned_pk(core, model._c.strips, tol=_args.real(tol, "tol"),
                          max_iter=_args.integer(max_iter, "max_iter"), threads=_args.integer(threads, "threads"),
                          aero=_args.aero(aero), n_points=_args.n_points(n_points), kernel=_args.text(kernel, "kernel"),
                          scan=_args.text(scan, "scan"), scan_width=_args.real(scan_width, "scan_width"))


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
    d = np.zeros((0, 0)) if damping is None else _matrix(damping, "damping")
    return _c.structural_roots(_c.StructuralModel(_matrix(mass, "mass"), _matrix(stiffness, "stiffness"), d))


def generalized_aero_force(model: BladeModel, omega: float, ibpa_deg: float, aero: AeroSpec = None,
                           n_points: Optional[int] = None, kernel: str = "auto") -> np.ndarray:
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
    _args.instance(model, "model", BladeModel)
    return _c.generalized_aero_force(model._c, _args.real(omega, "omega"), _args.angle(ibpa_deg, "ibpa_deg"),
                                     aero=_args.aero(aero), n_points=_args.n_points(n_points),
                                     kernel=_args.text(kernel, "kernel"))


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
    vector = lambda x, name: _args.real_array(x, name, ndim=(0, 1)).reshape(-1)  # noqa: E731
    z = np.zeros(0) if damping_ratio is None else vector(damping_ratio, "damping_ratio")
    s = _c.modal_structure(vector(modal_mass, "modal_mass"), vector(frequency_hz, "frequency_hz"), z)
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
    s = _c.flat_plate_section(_args.real(material_density, "material_density"), _args.real(thickness, "thickness"),
                              _args.real(chord, "chord"), _args.real(pitch_axis, "pitch_axis"))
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
    core_strips = [s._c for s in _args.instances(strips, "strips", Strip)]
    if isinstance(sections, (str, bytes)) or not hasattr(sections, "__iter__"):
        raise _args.ArgumentTypeError(f"sections must be a sequence of (m', S', I') tuples, got {type(sections).__name__}")
    secs = []
    for j, s in enumerate(sections):
        v = _args.real_array(s, f"sections[{j}]", shape=(3,))
        secs.append(_c.SectionInertia(*map(float, v)))
    return np.array(_c.modal_mass(core_strips, secs))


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
    return _c.cantilever_bending_shape(_args.real_array(xi, "xi"))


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
    return _c.cantilever_torsion_shape(_args.real_array(xi, "xi"))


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
    return _c.theodorsen_function(_args.real(k, "k"))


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
    return np.array(_c.theodorsen_coefficients(_args.real(reduced_frequency, "reduced_frequency"),
                                                _args.real(pitch_axis, "pitch_axis")))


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
    return _c.gap_chord_from_radius(_args.real(radius, "radius"), _args.integer(n_blades, "n_blades"),
                                    _args.real(chord, "chord"))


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
    return _c.mac(_args.complex_array(a, "a", ndim=1), _args.complex_array(b, "b", ndim=1))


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
    return np.array(_c.mac_matrix(_args.complex_array(reference, "reference", ndim=2),
                                  _args.complex_array(candidates, "candidates", ndim=2)))


def track_sweep(results: Sequence[PkResult]) -> List[PkResult]:
    """Relabel a sequence of PkResults (same IBPAs and P) so that mode k follows its eigenvector.

    For every IBPA, mode k at point j+1 is the root that best matches mode k at point j
    (one-to-one MAC assignment, mass-weighted with each result's ``mass_factor`` when it has
    one).  Returns new PkResult objects; the inputs are not modified.

    Raises
    ------
    TypeError
        ``results`` is not a sequence of PkResult.
    ValueError
        The results do not share the same IBPAs and number of modes.
    """
    return _c.track_sweep(_args.instances(results, "results", PkResult))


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

    Raises
    ------
    ValueError
        ``delta <= -1`` or not finite.
    """
    return _c.frequency_to_stiffness_mistuning(_args.real(delta, "delta"))


def rotor_aero_matrix(model: BladeModel, n_blades: int, omega: float, aero: AeroSpec = None,
                      n_points: Optional[int] = None, kernel: str = "auto", threads: int = 1) -> np.ndarray:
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
    _args.instance(model, "model", BladeModel)
    return _c.rotor_aero_matrix(model._c, _args.integer(n_blades, "n_blades"), _args.real(omega, "omega"),
                                aero=_args.aero(aero), n_points=_args.n_points(n_points),
                                kernel=_args.text(kernel, "kernel"), threads=_args.integer(threads, "threads"))


#: Mistuned Monte Carlo result (bound C++ class, read-only).
MistunedMonteCarloResult = _c.MistunedMonteCarloResult
MistunedMonteCarloResult.__module__ = __name__


def mistuned_monte_carlo(model: BladeModel, n_blades: int, frequency_std: Optional[float] = None,
                         stiffness_std: Optional[float] = None, samples: int = 100, seed: int = 0, threads: int = 1,
                         stiffness_mistuning=None, keep_roots: bool = False, tol: float = 1e-8, max_iter: int = 50,
                         aero: AeroSpec = None, n_points: Optional[int] = None, kernel: str = "auto",
                         scan: str = "resonance", scan_width: float = 0.03) -> MistunedMonteCarloResult:
    """Monte Carlo of the mistuned p-k: the least stable root of random mistuned rotors.

    Sample s gives blade j the stiffness ``K_j = (1 + delta_j)**2 (1 + eps_j) K`` with
    ``delta ~ N(0, frequency_std)`` (blade-alone frequency factor ``1 + delta_j``) and
    ``eps ~ N(0, stiffness_std)``, drawn from seeds depending only on ``seed`` and s, so the samples
    do not depend on ``threads``.  The tuned reference p-k and the aerodynamic tables are computed
    once and shared by the samples (docs/flutter.md, "Mistuned rotors").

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
        Seed of the draws, in [0, 2**64).
    threads : int
        Worker threads over the samples.
    stiffness_mistuning : array_like, shape (S, N), optional
        Explicit patterns ``eps`` instead of draws (row s: sample s, entries > -1); ``samples``,
        the standard deviations and ``seed`` are then not used.
    keep_roots : bool
        Keep every sample's :class:`MistunedPkResult` (``result.roots``).
    tol, max_iter, aero, n_points, kernel, scan, scan_width
        As in :func:`pk`.

    Returns
    -------
    MistunedMonteCarloResult
        Per sample: ``least_damping_ratio``, ``mode`` (the mode family of that root),
        ``ibpa_content`` (S, N) (energy fraction per travelling wave, IBPA ``360 n / N`` deg),
        ``eigenvalue``, ``eigenvector`` (S, N*P, blade-major), ``stiffness_mistuning`` (the
        applied ``K_j / K - 1``), ``converged``, ``messages``; ``tuned_least_damping_ratio`` and
        ``tuned_mode``; ``roots`` when kept.

    Raises
    ------
    ValueError
        A standard deviation out of range, ``n_blades < 2``, a pattern entry ``<= -1`` or a
        pattern of the wrong shape, or invalid options (the message names the parameter).
    """
    _args.instance(model, "model", BladeModel)
    pattern = np.zeros((0, 0))
    if stiffness_mistuning is not None:
        pattern = np.atleast_2d(_args.real_array(stiffness_mistuning, "stiffness_mistuning", ndim=(1, 2),
                                                 what="an (S, N) array of stiffness deviations"))
    return _c.mistuned_monte_carlo(
        model._c, _args.integer(n_blades, "n_blades"),
        frequency_std=_args.optional_real(frequency_std, "frequency_std", 0.0),
        stiffness_std=_args.optional_real(stiffness_std, "stiffness_std", 0.0),
        samples=_args.integer(samples, "samples"), seed=_args.seed(seed), threads=_args.integer(threads, "threads"),
        keep_roots=_args.flag(keep_roots, "keep_roots"), stiffness_mistuning=pattern, tol=_args.real(tol, "tol"),
        max_iter=_args.integer(max_iter, "max_iter"), aero=_args.aero(aero), n_points=_args.n_points(n_points),
        kernel=_args.text(kernel, "kernel"), scan=_args.text(scan, "scan"),
        scan_width=_args.real(scan_width, "scan_width"))
