"""The validation table of turboflutter, computed.

Each check compares a result of the installed (or PYTHONPATH'd) package with an independent
reference: the printed output of the original LINSUB program (``tests/data/linsub_reference.json``),
a closed form coded here (Bessel functions by their power series), a table of the theory text
(``docs/validation/theory_tables.json``, each value with its section and table), an identity of the
formulation, or the package's own converged result (self-convergence).  ``docs/validation.md``
explains every row.

Run:  python docs/validation/validation_table.py [--output docs/validation/table.md]
(prints the Markdown table, or writes it to the file that docs/validation.md includes; a few seconds)

Every ``check_*`` function returns a :class:`Check` whose ``error`` is the number the table prints
(its unit is in ``measure``); ``tests/python/test_validation_table.py`` asserts each one is below a
bound chosen from the physics or the numerics.
"""

from __future__ import annotations

import json
import math
import pathlib
import sys
import time
from dataclasses import dataclass, field
from typing import Callable, Dict, List

import numpy as np
import turboflutter as tf
import turboflutter.flutter as fl
from turboflutter import rotor as _rotor  # noqa: F401  (tf.rotor)

HERE = pathlib.Path(__file__).resolve().parent
LINSUB_REFERENCE = HERE.parents[1] / "tests" / "data" / "linsub_reference.json"
THEORY_TABLES = HERE / "theory_tables.json"


@dataclass
class Check:
    """One row: what is compared, against what, and the error achieved (``error`` in ``measure``)."""

    name: str
    reference: str
    error: float
    measure: str
    detail: Dict[str, float] = field(default_factory=dict)

    def error_text(self) -> str:
        return f"{self.error:.2g} {self.measure}"


def _load(path: pathlib.Path) -> dict:
    with open(path) as f:
        return json.load(f)


def linsub_reference() -> dict:
    return _load(LINSUB_REFERENCE)


def theory_tables() -> dict:
    return _load(THEORY_TABLES)


def _cplx(x):
    if isinstance(x, dict):
        return complex(x["re"], x["im"])
    return np.array([_cplx(e) for e in x])


def _half_unit(x: float, digits: int = 5) -> float:
    """Half a unit in the last printed digit of ``x`` printed to ``digits`` significant digits."""
    if x == 0.0:
        return 0.0
    return 0.5 * 10.0 ** (math.floor(math.log10(abs(x))) - digits + 1)


def _resolution_ratio(got: np.ndarray, printed: np.ndarray) -> float:
    """max |got - printed| / (half a unit in the 5th significant digit of the largest printed entry):
    the resolution of a table printed to 5 digits at its own scale."""
    return float(np.abs(np.ravel(got) - np.ravel(printed)).max() / _half_unit(np.abs(printed).max()))


def _rounding_ratio(got: np.ndarray, printed: np.ndarray) -> float:
    """max over real and imaginary parts of |got - printed| / (half a unit of the last printed digit)."""
    worst = 0.0
    for g, p in zip(np.ravel(got), np.ravel(printed)):
        for a, b in ((g.real, p.real), (g.imag, p.imag)):
            worst = max(worst, abs(a - b) / _half_unit(b))
    return worst


# ------------------------------------------------------------------------------------------------
# closed forms (independent of the library)
# ------------------------------------------------------------------------------------------------
EULER_GAMMA = 0.57721566490153286
SERIES_MAX_ARG = 3.0  # the power series below keep double precision up to here (60 terms)


def _series_arg(x: float) -> float:
    if not 0.0 < x <= SERIES_MAX_ARG:
        raise ValueError(f"Bessel power series used for 0 < x <= {SERIES_MAX_ARG}, got {x}")
    return x


def bessel_j(n: int, x: float, terms: int = 60) -> float:
    """J_n(x) by its power series."""
    x = _series_arg(x)
    return sum((-1) ** k * (x / 2) ** (2 * k + n) / (math.factorial(k) * math.factorial(k + n)) for k in range(terms))


def bessel_y0(x: float, terms: int = 60) -> float:
    """Y_0(x) = (2/pi) [(ln(x/2) + gamma) J_0(x) + sum_k (-1)^(k+1) H_k (x/2)^(2k) / (k!)^2]."""
    x = _series_arg(x)
    s, h = 0.0, 0.0
    for k in range(1, terms):
        h += 1.0 / k
        s += (-1) ** (k + 1) * h * (x / 2) ** (2 * k) / math.factorial(k) ** 2
    return 2.0 / math.pi * ((math.log(x / 2) + EULER_GAMMA) * bessel_j(0, x) + s)


def bessel_y1(x: float, terms: int = 60) -> float:
    """Y_1(x) = (2/pi) ln(x/2) J_1(x) - 2/(pi x) - (1/pi) sum_k (-1)^k [psi(k+1) + psi(k+2)]
    (x/2)^(2k+1) / (k! (k+1)!)."""
    x = _series_arg(x)
    s, h = 0.0, 0.0
    for k in range(terms):
        psi1 = -EULER_GAMMA + h  # psi(k + 1)
        psi2 = psi1 + 1.0 / (k + 1)  # psi(k + 2)
        s += (-1) ** k * (psi1 + psi2) * (x / 2) ** (2 * k + 1) / (math.factorial(k) * math.factorial(k + 1))
        h += 1.0 / (k + 1)
    return 2.0 / math.pi * math.log(x / 2) * bessel_j(1, x) - 2.0 / (math.pi * x) - s / math.pi


def theodorsen(k: float) -> complex:
    """Theodorsen's C(k) = H1(k) / (H1(k) + i H0(k)), Hankel functions of the second kind
    H_n = J_n - i Y_n (0 < k <= 3)."""
    h0 = bessel_j(0, k) - 1j * bessel_y0(k)
    h1 = bessel_j(1, k) - 1j * bessel_y1(k)
    return h1 / (h1 + 1j * h0)


def sears(k: float) -> complex:
    """Sears' function referred to mid-chord: S = (J0 - i J1) C + i J1 (0 < k <= 3)."""
    j0, j1 = bessel_j(0, k), bessel_j(1, k)
    return (j0 - 1j * j1) * theodorsen(k) + 1j * j1


def isolated_plate(lam: float) -> np.ndarray:
    """The isolated flat plate (M = 0) in LINSUB normalisation about the leading edge: rows lift,
    moment; columns plunge velocity, pitch, vorticity gust (tests/data/README via the reference)."""
    k, pi = lam / 2.0, math.pi
    C, S = theodorsen(k), sears(k)
    return np.array([
        [-pi * C - 1j * pi * lam / 4, -pi * C * (1 + 0.75j * lam) - 1j * pi * lam / 4 + pi * lam**2 / 8,
         pi * S * np.exp(-0.5j * lam)],
        [-pi * C / 4 - 1j * pi * lam / 8, -(pi / 4) * (C * (1 + 0.75j * lam) + 0.75j * lam - 9 * lam**2 / 32),
         pi * S * np.exp(-0.5j * lam) / 4],
    ])


def xi_plunge_theodorsen(lam: float) -> float:
    """Aerodynamic damping (eq. 4.4) of pure plunge of the isolated plate: 2 pi lambda Re C(k)."""
    return 2.0 * math.pi * lam * theodorsen(lam / 2.0).real


def xi_pitch_theodorsen(lam: float, x: float) -> float:
    """Aerodynamic damping of pure pitch about x (chord fraction) of the isolated plate."""
    k, a = lam / 2.0, 2.0 * x - 1.0
    C = theodorsen(k)
    return -(math.pi / 2.0) * (-k * (0.5 - a) + 2.0 * (a + 0.5) * (C.imag + C.real * k * (0.5 - a)))


def work_eq45(c_le: np.ndarray, lam: float, ybar: float, thbar: float, x: float, n: int = 256) -> float:
    """C_w of eq. 4.5 with the motion of eq. 4.7-4.13 (LINSUB matrix about the leading edge), by the
    rectangle rule over one period (exact for this trigonometric polynomial)."""
    t = 2.0 * np.pi * np.arange(n) / n
    ey, et = ybar * np.exp(1j * t), thbar * np.exp(1j * t)
    CL = 2 * c_le[0, 0] * 1j * lam * (ey + x * et) - 2 * c_le[0, 1] * et
    CM = 2 * c_le[1, 0] * 1j * lam * (ey + x * et) - 2 * c_le[1, 1] * et
    g = CL.real * (1j * ey + 1j * x * et).real + CM.real * (-1j * et).real
    return float(g.sum() * 2.0 * np.pi / n)


# ------------------------------------------------------------------------------------------------
# cascade
# ------------------------------------------------------------------------------------------------
def _sc1() -> dict:
    t = theory_tables()["table_4_1"]
    return dict(gap_chord=t["gap_chord"], stagger_deg=t["stagger_deg"], mach=t["mach"],
                reduced_frequency=t["reduced_frequency"])


def check_sc1_matrix() -> Check:
    ref = linsub_reference()["sc1_sigma0"]
    r = tf.linsub(ref["gap_chord"], ref["stagger_deg"], ref["mach"], ref["reduced_frequency"], ref["ibpa_deg"])
    printed = np.array([_cplx(row) for row in ref["coefficients"]])
    diff = np.abs(r.coefficients - printed)
    return Check("LINSUB 5x5 matrix, SC1, sigma = 0 (25 complex entries)",
                 "original LINSUB output printed in the theory text (Fig. 3.6), 5 digits",
                 _resolution_ratio(r.coefficients, printed),
                 "x the printed resolution (max abs %.1e; per entry %.1f x its rounding)"
                 % (diff.max(), _rounding_ratio(r.coefficients, printed)),
                 {"max_abs": float(diff.max()), "max_rel": float((diff / np.abs(printed)).max())})


def check_sc1_resonance() -> Check:
    ref = linsub_reference()["sc1_sigma0"]
    lo, hi = tf.resonance_ibpa_deg(ref["gap_chord"], ref["stagger_deg"], ref["mach"], ref["reduced_frequency"])
    got = np.array([lo, hi])
    printed = np.array(ref["resonance_ibpa_deg"])
    ratio = max(abs(g - p) / _half_unit(p) for g, p in zip(got, printed))
    return Check("Acoustic resonance IBPAs, SC1", "LINSUB output (Fig. 3.6): -1.6525, 2.2277 deg",
                 ratio, "x the printed rounding (max abs %.1e deg)" % np.abs(got - printed).max())


def check_influence_row() -> Check:
    ref = linsub_reference()["sc1_influence_n4_first_row"]
    n = ref["n_blades"]
    base = dict(gap_chord=ref["gap_chord"], stagger_deg=ref["stagger_deg"], mach=ref["mach"],
                reduced_frequency=ref["reduced_frequency"], pitch_axis=ref["pitch_axis"])
    # l_n = C_M_theta about mid-chord at sigma_n = 2 pi n / N = 2 x LINSUB's moment due to pitch there
    l = np.array([2.0 * tf.linsub(ibpa_deg=360.0 * k / n, **base).coefficients[1, 1] for k in range(n)])
    row = tf.rotor.influence_coefficients(l)[0]
    printed = _cplx(ref["row"])
    return Check("Influence coefficients, SC1 torsion about mid-chord, N = 4 (first row)",
                 "LINSUB output (Fig. 2.9), 5 digits", _resolution_ratio(row, printed),
                 "x the printed resolution (max abs %.1e)" % np.abs(row - printed).max())


def check_smith_whitehead() -> Check:
    worst = 0.0
    for stagger in (-45.0, 0.0, 55.0):
        for ibpa in (-90.0, 30.0, 180.0):
            kw = dict(gap_chord=0.9, stagger_deg=stagger, mach=0.0, reduced_frequency=0.7, ibpa_deg=ibpa, n_points=16)
            a = tf.linsub(**kw, kernel="smith").coefficients
            b = tf.linsub(**kw, kernel="whitehead").coefficients
            worst = max(worst, np.abs(a - b).max() / np.abs(b).max())
    return Check("Smith's compressible kernel at M = 0 vs Whitehead's incompressible closed form",
                 "the same cascade with Whitehead's incompressible kernel (9 cascades, s/c 0.9, lambda 0.7)",
                 worst, "max |dC| / max |C|")


ISOLATED_GAP = 1.0e4  # s/c (the largest accepted): the cascade interference is O((c/s)^2) at sigma = 180 deg


def _isolated_plate_error(gap_chord: float) -> float:
    worst = 0.0
    for lam in (0.1, 0.5, 1.0, 2.0, 4.0):
        c = tf.linsub(gap_chord=gap_chord, stagger_deg=0.0, mach=0.0, reduced_frequency=lam,
                      ibpa_deg=180.0).coefficients
        worst = max(worst, np.abs(c[:2, :3] - isolated_plate(lam)).max())
    return worst


def check_isolated_plate() -> Check:
    worst = _isolated_plate_error(ISOLATED_GAP)
    coarse = _isolated_plate_error(ISOLATED_GAP / 10.0)
    return Check("Isolated flat plate (s/c = 1e4, sigma = 180 deg, M = 0): lift and moment due to plunge, "
                 "pitch and gust", "Theodorsen's C(k) and Sears' S(k) (closed forms), lambda 0.1 to 4",
                 worst, "max |dC| (%.1e at s/c = 1e3: the (c/s)^2 interference)" % coarse,
                 {"error_gap_1e3": coarse})


def check_convergence() -> Check:
    worst = 0.0
    cases = [dict(gap_chord=0.75, stagger_deg=55.0, mach=0.5, reduced_frequency=lam, ibpa_deg=72.0)
             for lam in (0.1, 1.0, 2.0)]
    cases.append(dict(gap_chord=0.361, stagger_deg=-63.7, mach=0.782, reduced_frequency=0.667, ibpa_deg=-65.25))
    for kw in cases:
        d = tf.linsub(**kw)
        fine = tf.linsub(**kw, n_points=2 * d.n_points).coefficients
        worst = max(worst, np.abs(d.coefficients - fine).max() / np.abs(fine).max())
    return Check("Convergence in n_points (default vs twice the default, 4 cascades up to M = 0.78)",
                 "self-convergence", worst, "max |dC| / max |C|")


# ------------------------------------------------------------------------------------------------
# energy method
# ------------------------------------------------------------------------------------------------
def check_energy_sc1() -> Check:
    ref = linsub_reference()["sc1_sigma0"]
    printed = np.array([_cplx(row) for row in ref["coefficients"]])[:2, :2]
    x, lam = theory_tables()["table_4_1"]["pitch_axis"], ref["reduced_frequency"]
    xi_ref = -work_eq45(printed, lam, 0.0, 1.0, x) / math.pi
    # the damping is linear in the printed entries: their rounding bounds the reference's uncertainty
    unc = 0.0
    for i in range(2):
        for j in range(2):
            for unit in (1.0, 1j):
                e = np.zeros((2, 2), complex)
                e[i, j] = unit
                part = printed[i, j].real if unit == 1.0 else printed[i, j].imag
                unc += abs(-work_eq45(e, lam, 0.0, 1.0, x) / math.pi) * _half_unit(part)
    got = tf.aerodynamic_damping(ibpa_deg=0.0, mode="pitch", pitch_axis=x, **_sc1())
    return Check("Energy method: torsional damping Xi_alpha of SC1 (Table 4.1) at sigma = 0",
                 f"eq. 4.5 applied to the printed LINSUB matrix (Xi = {xi_ref:.5f} +- {unc:.1e})",
                 abs(got - xi_ref) / unc, "x the printed rounding (abs %.1e)" % abs(got - xi_ref),
                 {"xi": float(got), "xi_reference": xi_ref})


def check_energy_isolated() -> Check:
    worst = 0.0
    for lam in (0.05, 0.244, 1.0, 2.0):
        kw = dict(gap_chord=ISOLATED_GAP, stagger_deg=0.0, mach=0.0, reduced_frequency=lam, ibpa_deg=180.0)
        worst = max(worst, abs(tf.aerodynamic_damping(mode="plunge", **kw) - xi_plunge_theodorsen(lam)))
        for x in (0.0, 0.25, 0.5):
            got = tf.aerodynamic_damping(mode="pitch", pitch_axis=x, **kw)
            worst = max(worst, abs(got - xi_pitch_theodorsen(lam, x)))
    return Check("Energy method: plunge and pitch damping of the isolated plate (s/c = 1e4)",
                 "Theodorsen's lift and moment integrated over a cycle (closed form)", worst, "max |dXi|")


# ------------------------------------------------------------------------------------------------
# rotor (Table 2.1)
# ------------------------------------------------------------------------------------------------
def table21_rotor():
    """The Table 2.1 rotor: inertia, stiffness, the travelling-wave aerodynamic stiffness l(sigma_n)
    [N m/rad] (moment about mid-chord m = rho U^2 c^2 span C[1,1] alpha at lambda = w c / U)."""
    t = theory_tables()["table_2_1"]
    n, I, K = t["n_blades"], t["inertia"], t["stiffness"]
    w = math.sqrt(K / I)
    lam = w * t["chord"] / t["velocity"]
    q = t["density"] * t["velocity"] ** 2 * t["chord"] ** 2 * t["span"]
    l = np.array([q * tf.linsub(t["gap_chord"], t["stagger_deg"], t["mach"], lam, sigma,
                                pitch_axis=t["pitch_axis"]).coefficients[1, 1] for sigma in tf.rotor.ibpa_deg(n)])
    return t, n, I, K, w, l


def _match(a, b) -> float:
    """Largest distance of a greedy nearest-neighbour matching of a to b."""
    b = list(b)
    worst = 0.0
    for x in a:
        d = [abs(x - y) for y in b]
        j = int(np.argmin(d))
        worst = max(worst, d[j])
        b.pop(j)
    return worst


def check_rotor_formulations(rotor=None) -> Check:
    t, n, I, K, w, l = rotor or table21_rotor()
    exact = 1j * np.sqrt((K - l) / I)  # one DOF per blade: the travelling waves decouple
    A = tf.rotor.influence_coefficients(l)
    blade = tf.rotor.frozen_eigenvalues(np.full(n, I), np.full(n, K), A)
    tw = tf.rotor.travelling_wave_eigenvalues(I, K, l).s
    sw = tf.rotor.standing_wave_eigenvalues(I, K, l).s
    worst = max(_match(blade, exact), _match(tw, exact), _match(sw, exact)) / np.abs(exact).max()
    return Check("Table 2.1 tuned rotor (24 blades): individual-blade, travelling- and standing-wave eigenvalues",
                 "closed form s_n = i sqrt((K - l_n) / I) per travelling wave", worst, "max |ds| / max |s|")


def check_rotor_centroid(rotor=None) -> Check:
    t, n, I, K, w, l = rotor or table21_rotor()
    A = tf.rotor.influence_coefficients(l)
    eps = tf.rotor.alternate_mistuning(n, t["alternate_stiffness_mistuning"])
    s = tf.rotor.frozen_eigenvalues(np.full(n, I), tf.rotor.mistune(K, eps), A)
    # eq. 2.76 (exact): mean s^2 = -trace(M^-1 (K_mistuned - A)) / N
    trace_err = abs(np.mean(s**2) + np.mean(K * (1 + eps) - np.diag(A)) / I) / w**2
    centroid = tf.rotor.eigenvalue_centroid(s, n)[0]
    L0 = tf.rotor.influence_blocks(l)[0]
    pred = tf.rotor.predict_centroid(I, K, L0, float(np.mean(eps)), kind="stiffness").centroid[0]
    # first order in x_i = lambda_i / w^2 - 1 (lambda_i = -s_i^2): the remainder of sqrt(1 + x) bounds
    # |exact - predicted| by w max|x|^2 / (8 (1 - max|x|)^1.5)
    x = np.abs(-s**2 / w**2 - 1.0).max()
    remainder = w * x**2 / (8.0 * (1.0 - x) ** 1.5)
    return Check("Table 2.1 rotor, alternate stiffness mistuning -10 %: eigenvalue centroid",
                 "first-order prediction from L_0 (eq. 2.85-2.86); eq. 2.76 trace identity (exact)",
                 abs(centroid - pred) / remainder, "x the second-order remainder bound (trace identity %.1e)" % trace_err,
                 {"trace_identity": float(trace_err), "centroid_error": float(abs(centroid - pred)),
                  "remainder_bound": float(remainder), "re_centroid": float(centroid.real),
                  "re_predicted": float(pred.real)})


# ------------------------------------------------------------------------------------------------
# p-k and state space (Tables 6.1, 6.2, 7.1)
# ------------------------------------------------------------------------------------------------
def table61_model(rpm=None) -> fl.BladeModel:
    """The Table 6.1 blade as a BladeModel.  The theory gives no mode shapes: like
    examples/python/06_compressor_rotor_flutter.py this assumes the first bending and torsion modes
    of a uniform clamped-free blade, the flat titanium plate's own mass (centre of mass and pitch
    axis at mid-chord), and modal stiffnesses from the reported 822 and 1882 Hz."""
    t = theory_tables()["table_6_1"]
    ns = t["n_strips"]
    dr = (t["tip_radius"] - t["hub_radius"]) / ns
    radius = t["hub_radius"] + (np.arange(ns) + 0.5) * dr
    xi = (radius - t["hub_radius"]) / (t["tip_radius"] - t["hub_radius"])
    shapes = np.zeros((ns, 2, 2))
    shapes[:, 0, 0] = fl.cantilever_bending_shape(xi)
    shapes[:, 1, 1] = fl.cantilever_torsion_shape(xi)
    strips = fl.rotor_strips(radius=radius, span=np.full(ns, dr), chord=t["chord"],
                             stagger_deg=np.linspace(t["stagger_hub_deg"], t["stagger_tip_deg"], ns),
                             n_blades=t["n_blades"], inflow_mach=t["inflow_mach"], temperature=t["temperature"],
                             density=t["density"], rpm=t["rpm"] if rpm is None else rpm,
                             flow_angle_deg=t["flow_angle_deg"], mode_shapes=shapes, pitch_axis=0.5)
    section = fl.flat_plate_section(t["material_density"], t["thickness"], t["chord"], 0.5)
    mass = fl.modal_mass(strips, [section] * ns)
    omega = 2.0 * np.pi * np.array([t["bending_hz"], t["torsion_hz"]])
    return fl.BladeModel(mass=mass, stiffness=np.diag(np.diag(mass) * omega**2), strips=strips)


def table61_pk(model=None, threads: int = 2):
    t62 = theory_tables()["table_6_2"]
    model = model or table61_model()
    return model, fl.pk(model, ibpa_deg=np.array(t62["ibpa_deg"], float), tol=1e-8, threads=threads)


def check_pk_table62(pk_run=None) -> Check:
    t62 = theory_tables()["table_6_2"]
    model, res = pk_run or table61_pk()
    if not res.all_converged:
        raise RuntimeError("p-k of the Table 6.1 rotor did not converge: " + res.message)
    ref = np.stack([_cplx(t62["bending"]), _cplx(t62["torsion"])], axis=1)
    got = res.eigenvalues
    im = np.abs(got.imag - ref.imag) / ref.imag
    dre = np.abs(got.real - ref.real)
    return Check("p-k eigenvalues of the Table 6.1 rotor, 24 IBPAs x 2 modes (assumed cantilever mode shapes)",
                 "Table 6.2 (computed with FE mode shapes the text does not give)",
                 float(im.max()), "max |d Im s| / Im s (mean |d Re s| %.0f 1/s, max %.0f 1/s)" % (dre.mean(), dre.max()),
                 {"im_rel_max": float(im.max()), "re_abs_mean": float(dre.mean()), "re_abs_max": float(dre.max()),
                  "re_scale": float(np.abs(ref.real).mean()),
                  "all_stable": float(bool((got.real < 0).all()))})


def check_statespace_pk(pk_run=None) -> Check:
    t61, t71 = theory_tables()["table_6_1"], theory_tables()["table_7_1"]
    model, res = pk_run or table61_pk()
    i0 = int(np.flatnonzero(np.array(theory_tables()["table_6_2"]["ibpa_deg"]) == 0)[0])
    pk0 = res.eigenvalues[i0]
    lam_t = max(2.0 * np.pi * t61["torsion_hz"] * s.chord / s.velocity for s in model.strips)
    fits = tf.statespace.fit_strips(model, 0.0, np.linspace(0.02, 1.25 * lam_t, 40), n_lags=t71["n_lags"])
    roots = tf.statespace.eigenvalues(tf.statespace.state_space(model, fits))
    if not roots.complete:
        raise RuntimeError("state-space eigenvalues incomplete")
    ss = roots.aeroelastic
    zeta = -pk0.real / np.abs(pk0)
    im = np.abs(ss.imag - pk0.imag) / pk0.imag
    re = np.abs(ss.real - pk0.real) / np.abs(pk0.real)
    theory = {k: np.array([_cplx(t71[k]["bending"]), _cplx(t71[k]["torsion"])]) for k in ("pk_constant_cascade", "state_space")}
    th_re = np.abs(theory["state_space"].real - theory["pk_constant_cascade"].real) / np.abs(theory["pk_constant_cascade"].real)
    return Check("State space (two Roger lags per strip, 10 strips) vs p-k, Table 6.1 rotor at IBPA 0",
                 "the p-k roots (Table 7.1 reports 0.4 % and 0.6 % in Re s between its state space and p-k)",
                 float((re / zeta).max()),
                 "x the damping ratio, max over the 2 modes of |d Re s| / (zeta |Re s|) (Re s: %.1e, Im s: %.1e "
                 "relative)" % (re.max(), im.max()),
                 {"im_rel_max": float(im.max()), "re_rel_max": float(re.max()), "zeta_min": float(zeta.min()),
                  "theory_re_rel_max": float(th_re.max()), "fit_residual_max": float(max(f.residual for f in fits))})


# ------------------------------------------------------------------------------------------------
# identification (Table 8.1)
# ------------------------------------------------------------------------------------------------
def check_identification_sc10() -> Check:
    t = theory_tables()["table_8_1"]
    c00 = tf.linsub(t["gap_chord"], t["stagger_deg"], t["inlet_mach"], t["reduced_frequency"], 0.0).coefficients[0, 0]
    w = 2.0 * np.pi * t["frequency_hz"]
    dt, amp = t["time_step"], t["plunge_amplitude_chord"]
    time_ = dt * np.arange(4000)  # 20 periods at the text's time step
    h = (amp * np.exp(1j * w * time_)).real  # plunge [chords]
    # lift f/(rho U c) = C00 h_dot (h_dot in chords x omega) plus a decaying start-up transient and a
    # steady mean, as a CFD record would carry
    lift = (c00 * 1j * w * amp * np.exp(1j * w * time_)).real + 0.66 + 3e-4 * np.exp(-time_ / 0.004) * np.cos(2.7 * w * time_)
    hdot = (1j * w * amp * np.exp(1j * w * time_)).real
    got = tf.identification.coefficient(time_, hdot, lift, w, periods=8)
    return Check("Identification: SC10 (Table 8.1) bending record at 184.56 Hz, dt 5e-5 s, 0.1 % chord",
                 "the LINSUB coefficient C00 the synthetic record was made from (transient and mean added)",
                 abs(got - c00) / abs(c00), "|dC| / |C|")


def check_identification_step() -> Check:
    # eq. 8.5-8.6: a 1 - cos ramped step into a first-order lag y' = (K q - y) / tau, whose frequency
    # response is K / (1 + i w tau); the response to the piecewise-linear-sampled input is integrated
    # exactly (exponential integrator) on a fine sub-grid
    K, tau, ramp, t0 = 1.7, 0.01, 0.001, 0.002
    t = np.arange(0.0, 0.12, tau / 200)
    fine = np.linspace(0.0, t[-1], 50 * (t.size - 1) + 1)
    qf = tf.identification.step_motion(fine, 1.0, t0, ramp)
    hstep = fine[1] - fine[0]
    decay = math.exp(-hstep / tau)
    qm = 0.5 * (qf[1:] + qf[:-1])
    y = np.empty(fine.size)
    y[0] = 0.0
    for i in range(1, fine.size):
        y[i] = K * qm[i - 1] + (y[i - 1] - K * qm[i - 1]) * decay
    q = tf.identification.step_motion(t, 1.0, t0, ramp)
    w = np.array([10.0, 100.0, 300.0])
    H = tf.identification.frequency_response(t, q, y[::50], w)
    exact = K / (1 + 1j * w * tau)
    return Check("Identification from a step (eq. 8.5-8.6), first-order lag, 3 frequencies",
                 "closed form K / (1 + i w tau)", float(np.abs(H / exact - 1).max()), "max |dH| / |H|")


# ------------------------------------------------------------------------------------------------
CHECKS: List[Callable[..., Check]] = [
    check_sc1_matrix, check_sc1_resonance, check_influence_row, check_smith_whitehead, check_isolated_plate,
    check_convergence, check_energy_sc1, check_energy_isolated, check_rotor_formulations, check_rotor_centroid,
    check_pk_table62, check_statespace_pk, check_identification_sc10, check_identification_step,
]


def run_all(threads: int = 2) -> List[Check]:
    """All checks, sharing the Table 2.1 rotor and the Table 6.1 p-k run between their rows."""
    rotor = table21_rotor()
    pk_run = table61_pk(threads=threads)
    out = []
    for fn in CHECKS:
        if fn in (check_rotor_formulations, check_rotor_centroid):
            out.append(fn(rotor))
        elif fn in (check_pk_table62, check_statespace_pk):
            out.append(fn(pk_run))
        else:
            out.append(fn())
    return out


def markdown(checks: List[Check]) -> str:
    lines = ["| check | reference | error achieved |", "|---|---|---|"]
    for c in checks:
        cells = (c.name, c.reference, c.error_text())
        lines.append("| " + " | ".join(e.replace("|", "\\|") for e in cells) + " |")
    return "\n".join(lines)


def main(argv: List[str]) -> int:
    t0 = time.perf_counter()
    checks = run_all()
    text = markdown(checks)
    if len(argv) == 2 and argv[0] == "--output":
        header = ("<!-- generated by docs/validation/validation_table.py --output docs/validation/table.md; "
                  "do not edit -->\n\n")
        pathlib.Path(argv[1]).write_text(header + text + "\n")
    elif argv:
        print("usage: validation_table.py [--output FILE]", file=sys.stderr)
        return 2
    else:
        print(text)
    print(f"\nturboflutter {tf.__version__}, {len(checks)} checks in {time.perf_counter() - t0:.1f} s", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
