"""turboflutter: linearized flutter analysis of turbomachine blade rows.

Cascade aerodynamics (Smith's theory as in Whitehead's LINSUB), the energy method, rotor
formulations, p-k flutter, state-space models and identification from signals, with a compiled
C++17 core.  Angles are in degrees in this Python API.

Examples
--------
>>> import turboflutter as tf
>>> r = tf.linsub(gap_chord=0.75, stagger_deg=55.0, mach=0.18, reduced_frequency=0.244,
...               ibpa_deg=72.0)
>>> r.coefficients.shape
(5, 5)
"""

from ._core import InvalidArgument, __version__, have_suitesparse
from . import cascade, energy, flutter, identification, rotor, statespace  # noqa: F401  (tf.energy.*, ...)
from . import case  # noqa: F401,E402  (case files: tf.case.load, ...; imports xarray only to run)
from .cascade import (
    CascadeResult,
    aero_matrix,
    linsub,
    linsub_cost_estimate,
    linsub_grid,
    resonance_ibpa_deg,
)
from .energy import aerodynamic_damping, work_per_cycle
from . import fe  # noqa: F401,E402  (tf.fe: FE mode shapes -> strip plunge and pitch)
from . import forced  # noqa: F401,E402  (tf.forced: forced response, mistuning amplification)

__all__ = [
    "__version__",
    "cascade",
    "case",
    "energy",
    "fe",
    "forced",
    "flutter",
    "identification",
    "rotor",
    "statespace",
    "have_suitesparse",
    "InvalidArgument",
    "CascadeResult",
    "aero_matrix",
    "linsub",
    "linsub_cost_estimate",
    "linsub_grid",
    "resonance_ibpa_deg",
    "aerodynamic_damping",
    "work_per_cycle",
]
