"""Type stubs for the compiled extension turboflutter._core (radians; the public, degree-based API is
in the pure-Python modules turboflutter.cascade, .energy, .rotor, .flutter, .statespace, .identification)."""

from enum import Enum
from types import ModuleType
from typing import Any, List, Optional, Tuple, overload

import numpy as np
import numpy.typing as npt

__version__: str
__modules__: List[str]

def have_suitesparse() -> bool: ...

class InvalidArgument(ValueError):
    """turboflutter::InvalidArgument: the parameter (in the Python API's name and units: an angle
    as ``<name>_deg`` in degrees, an angular frequency as ``<name>_hz`` in Hz), the requirement
    and the offending value (None for a free-text message)."""
    parameter: str
    requirement: str
    value: Any

class _CascadeModule(ModuleType):
    """turboflutter._core.cascade (bound from include/turboflutter/cascade/linsub.hpp)."""

    class Kernel(Enum):
        auto = 0
        smith = 1
        whitehead = 2

    class CascadeParams:
        gap_chord: float
        stagger: float
        mach: float
        reduced_frequency: float
        ibpa: float
        n_points: int
        pitch_axis: float
        kernel: "_CascadeModule.Kernel"
        series_tol: float
        allow_slow: bool
        def __init__(self) -> None: ...
        def validate(self) -> None: ...

    kSolveTimeBound: float
    @staticmethod
    def linsub_cost_estimate(params: "_CascadeModule.CascadeParams") -> float: ...

    class CascadeResult:
        @property
        def coefficients(self) -> npt.NDArray[np.complex128]: ...
        @property
        def waves_propagate(self) -> bool: ...
        @property
        def resonance_ibpa_lower(self) -> float: ...
        @property
        def resonance_ibpa_upper(self) -> float: ...
        @property
        def n_points(self) -> int: ...
        @property
        def kernel_used(self) -> "_CascadeModule.Kernel": ...
        @property
        def series_terms(self) -> int: ...
        @property
        def resonance_ibpa_deg(self) -> Tuple[float, float]: ...
        @property
        def kernel(self) -> str: ...

    @staticmethod
    def parse_kernel(name: str) -> "_CascadeModule.Kernel": ...
    @staticmethod
    def kernel_name(kernel: "_CascadeModule.Kernel") -> str: ...
    @staticmethod
    def default_n_points(reduced_frequency: float, mach: float = 0.0) -> int: ...
    @staticmethod
    def default_n_points_for(params: "_CascadeModule.CascadeParams") -> int: ...
    @staticmethod
    def wrap_ibpa(sigma: float) -> float: ...
    @staticmethod
    def resonance_ibpa(gap_chord: float, stagger: float, mach: float, reduced_frequency: float) -> Tuple[float, float]: ...
    @staticmethod
    def linsub(params: "_CascadeModule.CascadeParams") -> "_CascadeModule.CascadeResult": ...
    @staticmethod
    def aero_matrix(params: "_CascadeModule.CascadeParams") -> npt.NDArray[np.complex128]: ...
    @staticmethod
    def linsub_grid(
        base: "_CascadeModule.CascadeParams", ibpa: List[float], reduced_frequency: List[float], threads: int = 1
    ) -> npt.NDArray[np.complex128]: ...

cascade: _CascadeModule


class _EnergyModule(ModuleType):
    """turboflutter._core.energy (radians; see turboflutter.energy for the public API)."""

    class Mode(Enum):
        plunge = 0
        pitch = 1

    class Motion:
        """Harmonic motion, Standard-Configuration convention: plunge y [chords] of the pitch axis along +y, torsion theta [rad] nose up (alpha = -theta)."""
        @overload
        def __init__(self) -> None: ...
        @overload
        def __init__(self, plunge: complex = 0j, pitch: complex = 0j, pitch_axis: float = 0.5) -> None: ...
        def validate(self) -> None: ...
        pitch: complex
        pitch_axis: float
        plunge: complex

    @staticmethod
    def aerodynamic_damping(coefficients: npt.NDArray[np.complex128], reduced_frequency: float, mode: '_EnergyModule.Mode', pitch_axis: float, coefficient_axis: float) -> float: ...

    @staticmethod
    def damping_blocks(blocks: npt.NDArray[np.complex128], reduced_frequency: npt.NDArray[np.float64], mode: '_EnergyModule.Mode', pitch_axis: npt.NDArray[np.float64], coefficient_axis: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]: ...

    @staticmethod
    def damping_from_work(work: float, amplitude: float) -> float: ...

    @staticmethod
    def damping_grid(base: '_CascadeModule.CascadeParams', ibpa: npt.NDArray[np.float64], reduced_frequency: npt.NDArray[np.float64], mode: '_EnergyModule.Mode', threads: int = 1) -> npt.NDArray[np.float64]: ...

    @staticmethod
    def damping_sweep(gap_chord: npt.NDArray[np.float64], stagger: npt.NDArray[np.float64], mach: npt.NDArray[np.float64], reduced_frequency: npt.NDArray[np.float64], ibpa: npt.NDArray[np.float64], pitch_axis: npt.NDArray[np.float64], mode: '_EnergyModule.Mode', n_points: int = 0, kernel: str = 'auto', threads: int = 1) -> npt.NDArray[np.float64]: ...

    @staticmethod
    def mode_name(mode: '_EnergyModule.Mode') -> str: ...

    @staticmethod
    def parse_mode(name: str) -> '_EnergyModule.Mode': ...

    @staticmethod
    def work_matrix(coefficients: npt.NDArray[np.complex128], reduced_frequency: float, pitch_axis: float, coefficient_axis: float) -> npt.NDArray[np.complex128]: ...

    @staticmethod
    def work_matrix_blocks(blocks: npt.NDArray[np.complex128], reduced_frequency: npt.NDArray[np.float64], pitch_axis: npt.NDArray[np.float64], coefficient_axis: npt.NDArray[np.float64]) -> npt.NDArray[np.complex128]: ...

    @staticmethod
    def work_per_cycle(coefficients: npt.NDArray[np.complex128], reduced_frequency: float, motion: '_EnergyModule.Motion', coefficient_axis: float) -> float: ...

    @staticmethod
    def work_per_cycle_blocks(blocks: npt.NDArray[np.complex128], reduced_frequency: npt.NDArray[np.float64], plunge: npt.NDArray[np.complex128], pitch: npt.NDArray[np.complex128], pitch_axis: npt.NDArray[np.float64], coefficient_axis: npt.NDArray[np.float64], n_steps: int = 0) -> npt.NDArray[np.float64]: ...

    @staticmethod
    def work_per_cycle_integrated(coefficients: npt.NDArray[np.complex128], reduced_frequency: float, motion: '_EnergyModule.Motion', coefficient_axis: float, n_steps: int = 64) -> float: ...

    @staticmethod
    def work_sweep(gap_chord: npt.NDArray[np.float64], stagger: npt.NDArray[np.float64], mach: npt.NDArray[np.float64], reduced_frequency: npt.NDArray[np.float64], ibpa: npt.NDArray[np.float64], pitch_axis: npt.NDArray[np.float64], plunge: npt.NDArray[np.complex128], pitch: npt.NDArray[np.complex128], n_points: int = 0, kernel: str = 'auto', threads: int = 1) -> npt.NDArray[np.float64]: ...


energy: _EnergyModule


class _FlutterModule(ModuleType):
    """turboflutter._core.flutter (radians; see turboflutter.flutter for the public API)."""

    class StructuralModel:
        """Modal M, K, C (P x P); empty damping means C = 0."""
        def __init__(self, mass: npt.ArrayLike, stiffness: npt.ArrayLike, damping: npt.ArrayLike = ...) -> None: ...
        def validate(self) -> None: ...
        damping: npt.NDArray[np.float64]
        mass: npt.NDArray[np.float64]
        @property
        def n_modes(self) -> int: ...
        stiffness: npt.NDArray[np.float64]

    class MistunedMonteCarloResult:
        """Per-sample least stable root of the mistuned p-k (read-only)."""
        @property
        def least_damping_ratio(self) -> npt.NDArray[np.float64]: ...
        @property
        def mode(self) -> npt.NDArray[np.int32]: ...
        @property
        def ibpa_content(self) -> npt.NDArray[np.float64]: ...
        @property
        def eigenvalue(self) -> npt.NDArray[np.complex128]: ...
        @property
        def eigenvector(self) -> npt.NDArray[np.complex128]: ...
        @property
        def stiffness_mistuning(self) -> npt.NDArray[np.float64]: ...
        @property
        def converged(self) -> List[bool]: ...
        @property
        def messages(self) -> List[str]: ...
        @property
        def roots(self) -> List['_FlutterModule.MistunedPkResult']: ...
        @property
        def tuned_least_damping_ratio(self) -> float: ...
        @property
        def tuned_mode(self) -> int: ...
        @property
        def threads_used(self) -> int: ...

    class StructuralTable:
        """Structural models tabulated against rpm."""
        def __init__(self, rpm: List[float], models: List['_FlutterModule.StructuralModel']) -> None: ...
        def at(self, rpm: float) -> '_FlutterModule.StructuralModel': ...
        models: List['_FlutterModule.StructuralModel']
        rpm: List[float]

    class Strip:
        """One spanwise station (radians; see flutter/strip.hpp)."""
        def __init__(self) -> None: ...
        def validate(self, index: int = ..., n_modes: int = ...) -> None: ...
        chord: float
        density: float
        gap_chord: float
        incidence: float
        mach: float
        mode_shape: npt.NDArray[np.float64]
        pitch_axis: float
        radius: float
        span: float
        stagger: float
        velocity: float

    class BladeModel:
        """Structure plus strips."""
        structure: '_FlutterModule.StructuralModel'
        def __init__(self, structure: '_FlutterModule.StructuralModel', strips: List['_FlutterModule.Strip']) -> None: ...
        def validate(self) -> None: ...
        @property
        def n_modes(self) -> int: ...
        @property
        def n_strips(self) -> int: ...
        strips: List['_FlutterModule.Strip']

    class SectionInertia:
        def __init__(self, mass_per_length: float, static_moment: float, inertia: float) -> None: ...
        inertia: float
        mass_per_length: float
        static_moment: float

    class RotorStripsParams:
        """Rotor operating point for eq. 6.3-6.6 (radians)."""
        def __init__(self) -> None: ...
        def validate(self) -> None: ...
        chord: List[float]
        density: float
        flow_angle: float
        gamma: float
        gas_constant: float
        inflow_mach: float
        mode_shapes: List[npt.NDArray[np.float64]]
        n_blades: int
        pitch_axis: float
        radius: List[float]
        rpm: float
        span: List[float]
        stagger: List[float]
        temperature: float

    class RotorBlade:
        """Rotor strips parameters plus a structural table."""
        strips: '_FlutterModule.RotorStripsParams'
        structure: '_FlutterModule.StructuralTable'
        def __init__(self, strips: '_FlutterModule.RotorStripsParams', structure: '_FlutterModule.StructuralTable') -> None: ...
        def model(self) -> '_FlutterModule.BladeModel': ...

    class PkResult:
        """p-k roots over n_ibpa IBPAs and P modes (read-only; arrays are new copies)."""
        @property
        def ibpa(self) -> npt.NDArray[np.float64]: ...
        @property
        def ibpa_deg(self) -> npt.NDArray[np.float64]: ...
        @property
        def n_ibpa(self) -> int: ...
        @property
        def n_modes(self) -> int: ...
        @property
        def n_strips(self) -> int: ...
        @property
        def eigenvalues(self) -> npt.NDArray[np.complex128]: ...
        @property
        def damping_ratio(self) -> npt.NDArray[np.float64]: ...
        @property
        def frequency_hz(self) -> npt.NDArray[np.float64]: ...
        @property
        def reduced_frequency(self) -> npt.NDArray[np.float64]: ...
        @property
        def eigenvectors(self) -> npt.NDArray[np.complex128]: ...
        @property
        def converged(self) -> npt.NDArray[np.bool_]: ...
        @property
        def iterations(self) -> npt.NDArray[np.int32]: ...
        @property
        def residual(self) -> npt.NDArray[np.float64]: ...
        @property
        def start_mode(self) -> npt.NDArray[np.int32]: ...
        @property
        def messages(self) -> List[List[str]]: ...
        @property
        def all_converged(self) -> bool: ...
        @property
        def message(self) -> str: ...
        @property
        def mass_factor(self) -> Optional[npt.NDArray[np.float64]]: ...
        @property
        def multiplicity(self) -> npt.NDArray[np.int32]: ...
        @property
        def scanned(self) -> npt.NDArray[np.bool_]: ...
        @property
        def fixed_points(self) -> List[List[npt.NDArray[np.complex128]]]: ...
        @property
        def non_unique(self) -> bool: ...

    class Crossing:
        """A zero crossing of Re s (read-only)."""
        @property
        def parameter(self) -> float: ...
        @property
        def ibpa(self) -> float: ...
        @property
        def ibpa_deg(self) -> float: ...
        @property
        def ibpa_index(self) -> int: ...
        @property
        def mode(self) -> int: ...
        @property
        def eigenvalue(self) -> complex: ...
        @property
        def frequency_hz(self) -> float: ...
        @property
        def direction(self) -> int: ...
        @property
        def bracket(self) -> Tuple[float, float]: ...
        @property
        def iterations(self) -> int: ...
        @property
        def converged(self) -> bool: ...
        @property
        def message(self) -> str: ...

    class BoundaryResult:
        """Sweep result of flutter_boundary (read-only)."""
        @property
        def parameter(self) -> npt.NDArray[np.float64]: ...
        @property
        def sweep(self) -> List['_FlutterModule.PkResult']: ...
        @property
        def crossings(self) -> List['_FlutterModule.Crossing']: ...
        @property
        def critical_parameter(self) -> float: ...
        @property
        def critical_converged(self) -> bool: ...
        @property
        def converged(self) -> bool: ...
        @property
        def message(self) -> str: ...
        @property
        def point_failed(self) -> npt.NDArray[np.bool_]: ...
        @property
        def point_messages(self) -> List[str]: ...
        def real_part(self) -> npt.NDArray[np.float64]: ...

    class MistunedPkResult:
        """Mistuned p-k roots, N*P by frequency (read-only)."""
        @property
        def n_blades(self) -> int: ...
        @property
        def n_modes(self) -> int: ...
        @property
        def n_strips(self) -> int: ...
        @property
        def eigenvalues(self) -> npt.NDArray[np.complex128]: ...
        @property
        def damping_ratio(self) -> npt.NDArray[np.float64]: ...
        @property
        def frequency_hz(self) -> npt.NDArray[np.float64]: ...
        @property
        def reduced_frequency(self) -> npt.NDArray[np.float64]: ...
        @property
        def eigenvectors(self) -> npt.NDArray[np.complex128]: ...
        @property
        def converged(self) -> npt.NDArray[np.bool_]: ...
        @property
        def iterations(self) -> npt.NDArray[np.int32]: ...
        @property
        def residual(self) -> npt.NDArray[np.float64]: ...
        @property
        def messages(self) -> List[str]: ...
        @property
        def all_converged(self) -> bool: ...
        @property
        def message(self) -> str: ...
        @property
        def wave(self) -> npt.NDArray[np.int32]: ...
        @property
        def start_mode(self) -> npt.NDArray[np.int32]: ...
        @property
        def ibpa_content(self) -> npt.NDArray[np.float64]: ...
        @property
        def least_stable(self) -> int: ...
        @property
        def multiplicity(self) -> npt.NDArray[np.int32]: ...
        @property
        def scanned(self) -> npt.NDArray[np.bool_]: ...
        @property
        def fixed_points(self) -> List[npt.NDArray[np.complex128]]: ...
        @property
        def non_unique(self) -> bool: ...
        @property
        def tuned(self) -> '_FlutterModule.PkResult': ...
        @property
        def collisions(self) -> int: ...
        @property
        def continuation_steps(self) -> int: ...

    @staticmethod
    def track_sweep(results: List['_FlutterModule.PkResult']) -> List['_FlutterModule.PkResult']: ...

    @staticmethod
    def assign_max(score: npt.NDArray[np.float64]) -> List[int]: ...

    @staticmethod
    def cantilever_bending_shape(xi: npt.ArrayLike) -> Any: ...

    @staticmethod
    def cantilever_torsion_shape(xi: npt.ArrayLike) -> Any: ...

    @staticmethod
    def flat_plate_section(material_density: float, thickness: float, chord: float, pitch_axis: float) -> '_FlutterModule.SectionInertia': ...

    @staticmethod
    def flutter_boundary(model: Any, parameter: str, values: List[float], ibpa: List[float], tol: float = 1e-08, max_iter: int = 50, secant: bool = True, selection: str = 'frequency', xtol: float = 1e-06, max_refine: int = 60, threads: int = 1, aero: Any = None, n_points: int = 0, kernel: str = 'auto') -> '_FlutterModule.BoundaryResult': ...

    @staticmethod
    def gap_chord_from_radius(radius: float, n_blades: int, chord: float) -> float: ...

    @staticmethod
    def generalized_aero_force(model: '_FlutterModule.BladeModel', omega: float, ibpa: float, aero: Any = None, n_points: int = 0, kernel: str = 'auto') -> npt.NDArray[np.complex128]: ...

    @staticmethod
    def mac(a: npt.NDArray[np.complex128], b: npt.NDArray[np.complex128]) -> float: ...

    @staticmethod
    def mac_matrix(reference: npt.NDArray[np.complex128], candidates: npt.NDArray[np.complex128]) -> npt.NDArray[np.float64]: ...

    @staticmethod
    def mistuned_pk(blades: List['_FlutterModule.StructuralModel'], strips: List['_FlutterModule.Strip'], tol: float = 1e-08, max_iter: int = 50, threads: int = 1, secant: bool = True, aero: Any = None, n_points: int = 0, kernel: str = 'auto', scan: str = 'resonance', scan_width: float = 0.03) -> '_FlutterModule.MistunedPkResult': ...

    @staticmethod
    def mistuned_monte_carlo(model: '_FlutterModule.BladeModel', n_blades: int, frequency_std: float = 0.0, stiffness_std: float = 0.0, samples: int = 100, seed: int = 0, threads: int = 1, keep_roots: bool = False, stiffness_mistuning: npt.NDArray[np.float64] = ..., tol: float = 1e-08, max_iter: int = 50, secant: bool = True, aero: Any = None, n_points: int = 0, kernel: str = 'auto', scan: str = 'resonance', scan_width: float = 0.03) -> '_FlutterModule.MistunedMonteCarloResult': ...

    @staticmethod
    def rotor_aero_matrix(model: '_FlutterModule.BladeModel', n_blades: int, omega: float, aero: Any = None, n_points: int = 0, kernel: str = 'auto', threads: int = 1) -> npt.NDArray[np.complex128]: ...

    @staticmethod
    def frequency_to_stiffness_mistuning(delta: float) -> float: ...

    @staticmethod
    def measured_frequency_mistuning(model: '_FlutterModule.BladeModel', blade_frequency_hz: List[float], frequency_mode: int = 0) -> List[float]: ...

    @staticmethod
    def modal_mass(strips: List['_FlutterModule.Strip'], sections: List['_FlutterModule.SectionInertia']) -> npt.NDArray[np.float64]: ...

    @staticmethod
    def modal_structure(modal_mass: npt.NDArray[np.float64], frequency_hz: npt.NDArray[np.float64], damping_ratio: npt.NDArray[np.float64] = ...) -> '_FlutterModule.StructuralModel': ...

    @staticmethod
    def pk(model: '_FlutterModule.BladeModel', ibpa: List[float], tol: float = 1e-08, max_iter: int = 50, threads: int = 1, secant: bool = True, track: bool = True, selection: str = 'frequency', aero: Any = None, n_points: int = 0, kernel: str = 'auto', start_frequency: Any = None, scan: str = 'resonance', scan_width: float = 0.03) -> '_FlutterModule.PkResult': ...

    @staticmethod
    def rotor_strips(params: '_FlutterModule.RotorStripsParams') -> List['_FlutterModule.Strip']: ...

    @staticmethod
    def sectional_velocity(inflow_velocity: float, flow_angle: float, omega: float, radius: float) -> float: ...

    @staticmethod
    def strip_force_matrix(strip: '_FlutterModule.Strip', linsub_block: npt.ArrayLike, reduced_frequency: float) -> npt.NDArray[np.complex128]: ...

    @staticmethod
    def structural_roots(structure: '_FlutterModule.StructuralModel') -> Tuple[npt.NDArray[np.complex128], npt.NDArray[np.complex128]]: ...

    @staticmethod
    def theodorsen_coefficients(reduced_frequency: float, pitch_axis: float) -> npt.NDArray[np.complex128]: ...

    @staticmethod
    def theodorsen_function(k: float) -> complex: ...


flutter: _FlutterModule


class _RotorModule(ModuleType):
    """turboflutter._core.rotor (radians; see turboflutter.rotor for the public API)."""

    class FrozenResult:
        @property
        def blade_vectors(self) -> npt.NDArray[np.complex128]: ...
        @property
        def converged(self) -> bool: ...
        @property
        def dofs(self) -> int: ...
        @property
        def message(self) -> str: ...
        @property
        def n_blades(self) -> int: ...
        @property
        def s(self) -> npt.NDArray[np.complex128]: ...
        @property
        def standing_vectors(self) -> npt.NDArray[np.complex128]: ...
        @property
        def travelling_vectors(self) -> npt.NDArray[np.complex128]: ...

    class WaveRoots:
        @property
        def converged(self) -> bool: ...
        @property
        def message(self) -> str: ...
        @property
        def s(self) -> npt.NDArray[np.complex128]: ...
        @property
        def wave(self) -> npt.NDArray[np.int32]: ...

    class MistuningKind(Enum):
        mass = 0
        stiffness = 1

    class Distribution(Enum):
        normal = 0
        uniform = 1

    class CentroidPrediction:
        @property
        def centroid(self) -> npt.NDArray[np.complex128]: ...
        @property
        def self_term(self) -> npt.NDArray[np.complex128]: ...
        @property
        def shift(self) -> npt.NDArray[np.complex128]: ...
        @property
        def tuned_frequency(self) -> npt.NDArray[np.float64]: ...

    class MonteCarloParams:
        distribution: '_RotorModule.Distribution'
        kind: '_RotorModule.MistuningKind'
        def __init__(self) -> None: ...
        def validate(self) -> None: ...
        aero_stiffness: npt.NDArray[np.complex128]
        damping_blade: npt.NDArray[np.float64]
        mass_blade: npt.NDArray[np.float64]
        n_blades: int
        n_samples: int
        seed: int
        std_dev: float
        stiffness_blade: npt.NDArray[np.float64]
        threads: int

    class MonteCarloResult:
        @property
        def converged(self) -> bool: ...
        @property
        def least_stable(self) -> npt.NDArray[np.complex128]: ...
        @property
        def max_real(self) -> npt.NDArray[np.float64]: ...
        @property
        def mean_max_real(self) -> float: ...
        @property
        def message(self) -> str: ...
        @property
        def mistuning(self) -> npt.NDArray[np.float64]: ...
        @property
        def std_max_real(self) -> float: ...
        @property
        def threads_used(self) -> int: ...
        @property
        def tuned_least_stable(self) -> complex: ...
        @property
        def unstable_fraction(self) -> float: ...

    @staticmethod
    def alternate_mistuning(n_blades: int, amplitude: float, zero_mean: bool = False) -> npt.NDArray[np.float64]: ...

    @staticmethod
    def blade_from_standing(q: npt.NDArray[np.complex128], n_blades: int) -> npt.NDArray[np.complex128]: ...

    @staticmethod
    def blade_from_travelling(q: npt.NDArray[np.complex128], n_blades: int) -> npt.NDArray[np.complex128]: ...

    @staticmethod
    def circulant_deviation(L: npt.NDArray[np.complex128], n_blades: int) -> float: ...

    @staticmethod
    def circulant_from_blocks(blocks: npt.NDArray[np.complex128]) -> npt.NDArray[np.complex128]: ...

    @staticmethod
    def eigensolver_backend() -> str: ...

    @staticmethod
    def eigenvalue_centroid(s: npt.NDArray[np.complex128], n_blades: int) -> npt.NDArray[np.complex128]: ...

    @staticmethod
    def fourier_matrix(n_blades: int, dofs: int = 1) -> npt.NDArray[np.complex128]: ...

    @staticmethod
    def frozen_eigenvalues(mass: npt.NDArray[np.float64], stiffness: npt.NDArray[np.float64], aero_stiffness: npt.NDArray[np.complex128], damping: npt.NDArray[np.float64], n_blades: int = 0, compute_vectors: bool = False) -> '_RotorModule.FrozenResult': ...

    @staticmethod
    def ibpa_values(n_blades: int) -> npt.NDArray[np.float64]: ...

    @staticmethod
    def influence_blocks(l: npt.NDArray[np.complex128]) -> npt.NDArray[np.complex128]: ...

    @staticmethod
    def influence_coefficients(l: npt.NDArray[np.complex128]) -> npt.NDArray[np.complex128]: ...

    @staticmethod
    def mistune(blade: npt.NDArray[np.float64], eps: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]: ...

    @staticmethod
    def monte_carlo(params: '_RotorModule.MonteCarloParams') -> '_RotorModule.MonteCarloResult': ...

    @staticmethod
    def parse_distribution(name: str) -> '_RotorModule.Distribution': ...

    @staticmethod
    def parse_mistuning_kind(name: str) -> '_RotorModule.MistuningKind': ...

    @staticmethod
    def permutation_matrix(n_blades: int, n_stations: int, dofs_per_station: int = 1) -> npt.NDArray[np.float64]: ...

    @staticmethod
    def predict_centroid(mass_blade: npt.NDArray[np.float64], stiffness_blade: npt.NDArray[np.float64], aero_self: npt.NDArray[np.complex128], mean_mistuning: float, kind: '_RotorModule.MistuningKind' = ...) -> '_RotorModule.CentroidPrediction': ...

    @staticmethod
    def random_mistuning(n_blades: int, std_dev: float, seed: int, distribution: '_RotorModule.Distribution' = ...) -> npt.NDArray[np.float64]: ...

    @staticmethod
    def sample_seed(seed: int, sample: int) -> int: ...

    @staticmethod
    def standing_from_blade(q: npt.NDArray[np.complex128], n_blades: int) -> npt.NDArray[np.complex128]: ...

    @staticmethod
    def standing_from_travelling(q: npt.NDArray[np.complex128], n_blades: int) -> npt.NDArray[np.complex128]: ...

    @staticmethod
    def standing_wave_columns(n_blades: int) -> List[Tuple[int, bool]]: ...

    @staticmethod
    def standing_wave_eigenvalues(mass_blade: npt.NDArray[np.float64], stiffness_blade: npt.NDArray[np.float64], aero_coefficients: npt.NDArray[np.complex128], damping_blade: npt.NDArray[np.float64]) -> '_RotorModule.WaveRoots': ...

    @staticmethod
    def standing_wave_matrix(n_blades: int, dofs: int = 1) -> npt.NDArray[np.float64]: ...

    @staticmethod
    def standing_wave_scale(n_blades: int, dofs: int = 1) -> npt.NDArray[np.float64]: ...

    @staticmethod
    def travelling_from_blade(q: npt.NDArray[np.complex128], n_blades: int) -> npt.NDArray[np.complex128]: ...

    @staticmethod
    def travelling_from_standing(q: npt.NDArray[np.complex128], n_blades: int) -> npt.NDArray[np.complex128]: ...

    @staticmethod
    def travelling_wave_coefficients(L: npt.NDArray[np.complex128], n_blades: int) -> npt.NDArray[np.complex128]: ...

    @staticmethod
    def travelling_wave_eigenvalues(mass_blade: npt.NDArray[np.float64], stiffness_blade: npt.NDArray[np.float64], aero_coefficients: npt.NDArray[np.complex128], damping_blade: npt.NDArray[np.float64]) -> '_RotorModule.WaveRoots': ...


rotor: _RotorModule



class _StatespaceModule(ModuleType):
    """turboflutter._core.statespace (radians; see turboflutter.statespace for the public API)."""

    class RogerFit:
        D0: npt.NDArray[np.float64]
        D1: npt.NDArray[np.float64]
        D2: npt.NDArray[np.float64]
        A: List[npt.NDArray[np.float64]]
        lags: npt.NDArray[np.float64]
        residual: float
        max_error: float
        iterations: int
        converged: bool
        message: str
        size: int
        def evaluate(self, reduced_frequency: float) -> npt.NDArray[np.complex128]: ...

    class StateSpaceModel:
        A: npt.NDArray[np.float64]
        M_ae: npt.NDArray[np.float64]
        C_ae: npt.NDArray[np.float64]
        K_ae: npt.NDArray[np.float64]
        n_modes: int
        n_aero_states: int
        n_states: int
        structural_eigenvalues: npt.NDArray[np.complex128]

    class StateSpaceRoots:
        """Eigenvalues of a state-space model (read-only)."""
        @property
        def eigenvalues(self) -> npt.NDArray[np.complex128]: ...
        @property
        def aeroelastic(self) -> npt.NDArray[np.complex128]: ...
        @property
        def damping_ratio(self) -> npt.NDArray[np.float64]: ...
        @property
        def frequency_hz(self) -> npt.NDArray[np.float64]: ...
        @property
        def modal_vectors(self) -> npt.NDArray[np.complex128]: ...
        @property
        def complete(self) -> bool: ...
        @property
        def message(self) -> str: ...

    @staticmethod
    def roger_fit(reduced_frequency: npt.ArrayLike, samples: List[npt.ArrayLike], n_lags: int = 2,
                  lags: List[float] = ..., fit_lags: bool = True, zero_weight: float = 10.0, tol: float = 1e-10,
                  max_iter: int = 200) -> "_StatespaceModule.RogerFit": ...
    @staticmethod
    def strip_transfer(linsub_block: npt.ArrayLike, reduced_frequency: float) -> npt.NDArray[np.complex128]: ...
    @staticmethod
    def fit_strips(model: object, ibpa: float, reduced_frequency: npt.ArrayLike, n_lags: int = 2,
                   lags: List[float] = ..., fit_lags: bool = True, zero_weight: float = 10.0, tol: float = 1e-10,
                   max_iter: int = 200, aero: object = None, n_points: int = 0,
                   kernel: str = "auto") -> List["_StatespaceModule.RogerFit"]: ...
    @staticmethod
    def state_space(model: object, fits: List["_StatespaceModule.RogerFit"]) -> "_StatespaceModule.StateSpaceModel": ...
    @staticmethod
    def state_space_roots(model: "_StatespaceModule.StateSpaceModel") -> "_StatespaceModule.StateSpaceRoots": ...
    @staticmethod
    def free_response(model: "_StatespaceModule.StateSpaceModel", z0: npt.ArrayLike,
                      times: npt.ArrayLike) -> npt.NDArray[np.float64]: ...


statespace: _StatespaceModule


class _IdentificationModule(ModuleType):
    """turboflutter._core.identification (see turboflutter.identification for the public API)."""

    class HarmonicFit:
        amplitude: complex
        mean: float
        harmonics: List[complex]
        distortion: float
        residual: float
        periods: int
        samples: int

    @staticmethod
    def harmonic_fit(t: npt.ArrayLike, y: npt.ArrayLike, omega: float, periods: int = 0,
                     n_harmonics: int = 3) -> "_IdentificationModule.HarmonicFit": ...
    @staticmethod
    def frequency_response(t: npt.ArrayLike, q: npt.ArrayLike, y: npt.ArrayLike,
                           omega: npt.ArrayLike) -> npt.NDArray[np.complex128]: ...
    @staticmethod
    def work_per_cycle(t: npt.ArrayLike, q: npt.ArrayLike, y: npt.ArrayLike, omega: float, periods: int = 0) -> float: ...
    @staticmethod
    def step_motion(t: float, amplitude: float, t0: float, tau: float) -> float: ...


identification: _IdentificationModule


class _ForcedModule(ModuleType):
    """turboflutter._core.forced (see turboflutter.forced for the public API; radians)."""

    class ForcedResult:
        frequency_hz: List[float]
        n_blades: int
        n_modes: int
        n_strips: int
        ibpa: float
        mistuned: bool
        modal_amplitude: npt.NDArray[np.complex128]
        force: npt.NDArray[np.complex128]
        peak_amplitude: npt.NDArray[np.float64]
        peak_frequency_hz: npt.NDArray[np.float64]
        peak_value: npt.NDArray[np.complex128]
        solver_used: str
        coupling_neighbours: int
        coupling_dropped: float
        residual: float
        aero_samples: int
        aero_interpolation_error: float
        cascade_solves: int
        tuned_eigenvalues: npt.NDArray[np.complex128]
        tuned_damping_ratio: npt.NDArray[np.float64]
        message: str

    class MonteCarloResult:
        std_dev: List[float]
        n_samples: int
        n_blades: int
        amplification: npt.NDArray[np.float64]
        mistuning: npt.NDArray[np.float64]
        mean: npt.NDArray[np.float64]
        std: npt.NDArray[np.float64]
        max: npt.NDArray[np.float64]
        whitehead_bound: float
        tuned: "_ForcedModule.ForcedResult"
        solver_used: str
        residual: float

    class Crossing:
        mode: int
        engine_order: int
        nodal_diameter: int
        ibpa: float
        rpm: float
        frequency_hz: float
        converged: bool
        eigenvalue: complex
        damping_ratio: float
        has_response: bool
        peak_amplitude: float
        peak_frequency_hz: float
        message: str

    class CampbellResult:
        rpm: List[float]
        frequency_hz: npt.NDArray[np.float64]
        engine_orders: List[int]
        n_blades: int
        rotation: int
        crossings: List["_ForcedModule.Crossing"]

    @staticmethod
    def response(model: Any, frequency_hz: List[float], n_blades: int, ibpa: float, vorticity: List[complex],
                 pressure_upstream: List[complex], pressure_downstream: List[complex], blades: List[Any],
                 coupling_neighbours: int = -1, solver: str = "auto", threads: int = 1, check_stability: bool = True,
                 n_points: int = 0, kernel: str = "auto", aero_samples: int = -1,
                 interpolation_tol: float = 1e-9) -> "_ForcedModule.ForcedResult": ...
    @staticmethod
    def engine_order_ibpa(engine_order: int, n_blades: int, rotation: int) -> float: ...
    @staticmethod
    def rotation_direction(model: Any) -> int: ...
    @staticmethod
    def sparse_available() -> bool: ...
    @staticmethod
    def whitehead_bound(n_blades: int) -> float: ...
    @staticmethod
    def amplification_factor(mistuned: "_ForcedModule.ForcedResult", tuned: "_ForcedModule.ForcedResult") -> float: ...
    @staticmethod
    def amplification_factor_per_mode(mistuned: "_ForcedModule.ForcedResult",
                                      tuned: "_ForcedModule.ForcedResult") -> npt.NDArray[np.float64]: ...
    @staticmethod
    def mistuned_blades(tuned: Any, n_blades: int, stiffness_eps: List[float], mass_eps: List[float] = ...,
                        damping_eps: List[float] = ...) -> List[Any]: ...
    @staticmethod
    def amplification_monte_carlo(model: Any, frequency_hz: List[float], n_blades: int, ibpa: float,
                                  vorticity: List[complex], pressure_upstream: List[complex],
                                  pressure_downstream: List[complex], std_dev: List[float], n_samples: int = 100,
                                  seed: int = 0, distribution: str = "normal", threads: int = 1,
                                  coupling_neighbours: int = -1, solver: str = "auto", check_stability: bool = True,
                                  n_points: int = 0, kernel: str = "auto", aero_samples: int = -1,
                                  interpolation_tol: float = 1e-9) -> "_ForcedModule.MonteCarloResult": ...
    @staticmethod
    def resonance_crossings(blade: Any, rpm: List[float], engine_orders: List[int], vorticity: List[complex],
                            pressure_upstream: List[complex], pressure_downstream: List[complex], rotation: int = 0,
                            response_points: int = 201, min_band: float = 0.005, threads: int = 1,
                            n_points: int = 0, kernel: str = "auto") -> "_ForcedModule.CampbellResult": ...


forced: _ForcedModule
