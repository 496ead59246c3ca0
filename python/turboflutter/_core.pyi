"""Type stubs for the compiled extension turboflutter._core (radians; see turboflutter.cascade)."""

from enum import Enum
from types import ModuleType
from typing import List, Tuple

import numpy as np
import numpy.typing as npt

__version__: str
__modules__: List[str]

def have_suitesparse() -> bool: ...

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
        def __init__(self) -> None: ...
        def validate(self) -> None: ...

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
        def truncation_error(self) -> float: ...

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
    def state_space_roots(model: "_StatespaceModule.StateSpaceModel") -> dict: ...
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
