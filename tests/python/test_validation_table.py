"""The validation table (docs/validation/validation_table.py): every row's error below a bound.

The bounds come from the physics or the numerics, not from the achieved figures:
- printed reference data (LINSUB output, 5 significant digits): within half a unit in the 5th
  digit of the table's largest entry (ratio <= 1), the resolution of the printed table (the original
  program's own series truncation, about 4e-5, is within it: tests/data/README.md); the energy
  method's damping within the propagated rounding of the four printed entries it uses;
- closed forms and identities evaluated in floating point: 1e-10 (a few hundred ulps of the
  condition of a 5 x 5 to 48 x 48 eigen or linear solve);
- the isolated plate at s/c = 1e4 (the largest gap accepted): the neighbours' interference, which
  falls like (c/s)^2 at sigma = 180 deg (about 2e-5 at s/c = 1e3, tests/data/README.md), so 1e-6
  at s/c = 1e4; the error must fall by at least 50 from s/c = 1e3 to 1e4 (second order);
- the eigenvalue centroid: the Taylor remainder of sqrt(1 + x) (ratio <= 1);
- state space vs p-k: p-k evaluates the aerodynamics at s = i w, the state space at the root, so
  they differ at first order in the damping ratio zeta (Re s to 0.6 zeta, Im s to 1e-3);
- Table 6.2: computed there with FE mode shapes the text does not give (the rotor here assumes
  cantilever modes), so only what survives a change of mode shape is asserted: the frequencies
  (modal stiffnesses from the same 822 / 1882 Hz) to 5 %, Re s to the magnitude of Re s, and
  stability at every IBPA as in Table 6.2;
- identification: the fit's leakage of a decayed transient (1e-6) and the trapezoidal Fourier
  integral of the sampled step (2e-4 at w tau = 3 on 200 samples per tau).
"""

import importlib.util
import json
import pathlib
import sys

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "docs" / "validation" / "validation_table.py"


@pytest.fixture(scope="module")
def vt():
    spec = importlib.util.spec_from_file_location("validation_table", SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = mod  # its dataclass resolves annotations through sys.modules
    try:
        spec.loader.exec_module(mod)
        yield mod
    finally:
        sys.modules.pop(spec.name, None)


@pytest.fixture(scope="module")
def pk_run(vt):
    return vt.table61_pk(threads=2)


@pytest.fixture(scope="module")
def rotor(vt):
    return vt.table21_rotor()


def test_reference_files_are_in_the_repository(vt):
    assert vt.LINSUB_REFERENCE == ROOT / "tests" / "data" / "linsub_reference.json"
    assert vt.THEORY_TABLES.parent == ROOT / "docs" / "validation"
    tables = json.loads(vt.THEORY_TABLES.read_text())
    for key, value in tables.items():
        if isinstance(value, dict):
            assert "section" in value["source"] and "Table" in value["source"], key
    assert len(tables["table_6_2"]["ibpa_deg"]) == len(tables["table_6_2"]["bending"]) == 24


def test_rounding_helper(vt):
    assert vt._half_unit(-1.1855) == pytest.approx(5e-5)
    assert vt._half_unit(0.0143) == pytest.approx(5e-7)
    assert vt._half_unit(11104.0) == pytest.approx(0.5)


def test_closed_forms_are_consistent(vt):
    # the Bessel series satisfy the Wronskian J1 Y0 - J0 Y1 = 2 / (pi x)
    for x in (0.01, 0.3, 1.0, 2.0, 3.0):
        w = vt.bessel_j(1, x) * vt.bessel_y0(x) - vt.bessel_j(0, x) * vt.bessel_y1(x)
        assert w == pytest.approx(2.0 / (np.pi * x), rel=1e-13)
    # Theodorsen's C = F + i G against its tabulated values (4 digits; e.g. Bisplinghoff, Ashley and
    # Halfman, Aeroelasticity, 1955) and C -> 1 as k -> 0; Sears' S -> 1 as k -> 0
    for k, f, g in ((0.1, 0.8319, -0.1723), (0.5, 0.5979, -0.1507), (1.0, 0.5394, -0.1003)):
        c = vt.theodorsen(k)
        assert abs(c.real - f) <= 5e-5 and abs(c.imag - g) <= 5e-5
    assert abs(vt.theodorsen(1e-6) - 1) < 1e-4
    assert abs(vt.sears(1e-6) - 1) < 1e-4  # 1 - C and 1 - S are O(k ln k)
    with pytest.raises(ValueError, match="x <= 3"):
        vt.theodorsen(3.5)
    # the damping formulas agree with eq. 4.5 applied to the closed-form matrix
    for lam in (0.1, 1.3):
        c = vt.isolated_plate(lam)[:, :2]
        assert -vt.work_eq45(c, lam, 1.0, 0.0, 0.0) / np.pi == pytest.approx(vt.xi_plunge_theodorsen(lam), rel=1e-12)
        for x in (0.0, 0.4):
            assert -vt.work_eq45(c, lam, 0.0, 1.0, x) / np.pi == pytest.approx(vt.xi_pitch_theodorsen(lam, x), rel=1e-12)


def test_sc1_matrix_within_printed_digits(vt):
    c = vt.check_sc1_matrix()
    assert c.error <= 1.0, c.error_text()


def test_sc1_resonance_within_printed_digits(vt):
    c = vt.check_sc1_resonance()
    assert c.error <= 1.0, c.error_text()


def test_influence_row_within_printed_digits(vt):
    c = vt.check_influence_row()
    assert c.error <= 1.0, c.error_text()


def test_smith_equals_whitehead_at_m0(vt):
    assert vt.check_smith_whitehead().error < 1e-10


def test_isolated_plate_theodorsen_sears(vt):
    c = vt.check_isolated_plate()
    assert c.error < 1e-6
    assert c.detail["error_gap_1e3"] > 50.0 * c.error  # the interference is O((c/s)^2)


def test_self_convergence(vt):
    assert vt.check_convergence().error < 1e-8


def test_energy_sc1_within_printed_digits(vt):
    c = vt.check_energy_sc1()
    assert c.error <= 1.0, c.error_text()


def test_energy_isolated_plate(vt):
    assert vt.check_energy_isolated().error < 1e-6


def test_rotor_formulations(vt, rotor):
    assert vt.check_rotor_formulations(rotor).error < 1e-10


def test_rotor_centroid(vt, rotor):
    c = vt.check_rotor_centroid(rotor)
    assert c.detail["trace_identity"] < 1e-10
    assert c.error <= 1.0, c.error_text()
    # eq. 2.86: mistuning does not move the real part of the centroid to first order
    assert c.detail["re_centroid"] == pytest.approx(c.detail["re_predicted"], abs=c.detail["remainder_bound"])


def test_pk_against_table_62(vt, pk_run):
    c = vt.check_pk_table62(pk_run)
    assert c.detail["im_rel_max"] < 0.05
    assert c.detail["re_abs_mean"] < c.detail["re_scale"]
    assert c.detail["all_stable"] == 1.0


def test_state_space_against_pk(vt, pk_run):
    c = vt.check_statespace_pk(pk_run)
    assert c.detail["im_rel_max"] < 1e-3
    assert c.error < 0.6  # |d Re s| < 0.6 zeta |Re s| for both modes
    assert c.detail["fit_residual_max"] < 1e-2


def test_identification_sc10(vt):
    assert vt.check_identification_sc10().error < 1e-6


def test_identification_step(vt):
    assert vt.check_identification_step().error < 2e-4


def test_markdown_has_one_row_per_check(vt):
    rows = [vt.Check("a", "b", 1.5e-3, "x"), vt.Check("c", "d", 2.0, "max |dC|")]
    text = vt.markdown(rows)
    assert text.splitlines()[0] == "| check | reference | error achieved |"
    assert text.splitlines()[2] == "| a | b | 0.0015 x |"
    assert text.splitlines()[3] == "| c | d | 2 max \\|dC\\| |"  # a bar inside a cell is escaped


def test_committed_table_is_the_scripts_output(vt):
    # docs/validation/table.md is generated by the script: its rows are the checks, in order
    committed = (ROOT / "docs" / "validation" / "table.md").read_text().splitlines()
    rows = [line for line in committed if line.startswith("| ")][1:]
    fresh = vt.markdown(vt.run_all()).splitlines()[2:]
    assert len(rows) == len(fresh) == len(vt.CHECKS)
    # the check and reference columns are the script's; the errors may differ in the last digit
    # from one machine's floating point to another's
    for got, want in zip(rows, fresh):
        assert got.split(" | ")[:2] == want.split(" | ")[:2]
