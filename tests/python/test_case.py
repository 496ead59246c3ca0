"""Case files (turboflutter.case): round trips, validation by key path, results equal to the library
called directly on the same objects, sweeps that keep going, Monte Carlo, disk-coupled modes."""

import importlib.util
import math
import pathlib

import numpy as np
import pytest

import turboflutter as tf
import turboflutter.flutter as fl
from turboflutter.case import CaseError

ROOT = pathlib.Path(__file__).resolve().parents[2]
CASES = ROOT / "examples" / "cases"

SMALL = """
title = "small"
[rotor]
n_blades = 20
rpm = 6000.0
radius = [0.16, 0.20, 0.24]
span = 0.04
chord = 0.06
stagger_deg = [35.0, 45.0, 55.0]
pitch_axis = 0.5
[flow]
inflow_mach = 0.4
temperature = 288.15
density = 1.2
[structure]
frequency_hz = [300.0, 900.0]
modal_mass = [0.05, 2e-5]
[modes]
plunge = [[0.1, 0.5, 1.0], [0.0, 0.0, 0.0]]
pitch = [[0.0, 0.0, 0.0], [0.1, 0.5, 1.0]]
[analysis]
type = "pk"
ibpa_deg = [0.0, 18.0, -90.0, 180.0]
"""


def small_model(rpm=6000.0, mach=0.4, density=1.2, f=(300.0, 900.0)):
    """The SMALL case built by hand from the library's objects."""
    shapes = np.zeros((3, 2, 2))
    shapes[:, 0, 0] = [0.1, 0.5, 1.0]
    shapes[:, 1, 1] = [0.1, 0.5, 1.0]
    strips = fl.rotor_strips(radius=[0.16, 0.20, 0.24], span=[0.04] * 3, chord=[0.06] * 3,
                             stagger_deg=[35.0, 45.0, 55.0], n_blades=20, inflow_mach=mach, temperature=288.15,
                             density=density, rpm=rpm, mode_shapes=shapes, pitch_axis=0.5)
    m, k, _ = fl.modal_structure([0.05, 2e-5], list(f))
    return fl.BladeModel(mass=m, stiffness=k, strips=strips)


def edit(text, old, new):
    assert old in text, old
    return text.replace(old, new, 1)


def load_example(name):
    spec = importlib.util.spec_from_file_location(name, ROOT / "examples" / "python" / f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


# --- round trips --------------------------------------------------------------------------------

@pytest.mark.parametrize("path", sorted(CASES.glob("*.toml")), ids=lambda p: p.name)
def test_dumps_loads_round_trip_of_the_examples(path):
    c = tf.case.load(path)
    c2 = tf.case.loads(tf.case.dumps(c))
    assert c2 == c
    assert tf.case.dumps(c2) == tf.case.dumps(c)


def test_round_trip_keeps_every_float_bit():
    # IBPAs within rounding of nodal diameters (multiples of 18 deg), with full-precision bits
    vals = [0.1 + 0.2 - 0.3, 1e-300, 5e-324, 18.0 + 2.0**-40, 36.0 * (1.0 + 1e-12), -90.0 + 1e-13]
    text = edit(SMALL, "frequency_hz = [300.0, 900.0]", f"frequency_hz = [300.0, 900.0]\ndamping_ratio = "
                f"[{0.1 + 0.2!r}, {1.0 / 3.0!r}]")
    c = tf.case.loads(text)
    c.data["title"] = "quote \" and \\ and unicode \u00e9 \t tab"
    c.data["analysis"]["ibpa_deg"] = vals
    c2 = tf.case.loads(tf.case.dumps(c))
    assert c2 == c
    assert [x.hex() for x in c2.data["analysis"]["ibpa_deg"]] == [x.hex() for x in vals]
    assert c2.data["title"] == c.data["title"]


def test_case_from_a_rotor_blade_builds_the_same_model():
    shapes = np.zeros((3, 2, 2))
    shapes[:, 0, 0] = [0.1, 0.5, 1.0]
    shapes[:, 1, 1] = [0.1, 0.5, 1.0]
    m, k, d = fl.modal_structure([0.05, 2e-5], [300.0, 900.0], [0.01, 0.02])
    table = fl.StructuralTable([0.0, 5000.0, 9000.0], m, np.array([k, 1.1 * k, 1.3 * k]), d)
    blade = fl.RotorBlade(structure=table, radius=[0.16, 0.20, 0.24], span=[0.04] * 3, chord=0.06,
                          stagger_deg=[35.0, 45.0, 55.0], n_blades=20, inflow_mach=0.4, temperature=288.15,
                          density=1.2, rpm=6000.0, mode_shapes=shapes, pitch_axis=0.4)
    c = tf.case.Case.from_rotor(blade, analysis={"type": "pk", "ibpa_deg": [0.0, 90.0]}, title="from objects")
    assert tf.case.loads(tf.case.dumps(c)) == c
    a, b = c.model(), blade.model()
    np.testing.assert_array_equal(a.mass, b.mass)
    np.testing.assert_array_equal(a.stiffness, b.stiffness)
    np.testing.assert_array_equal(a.damping, b.damping)
    for sa, sb in zip(a.strips, b.strips):
        for attr in ("chord", "span", "gap_chord", "stagger_deg", "mach", "velocity", "density", "pitch_axis"):
            assert getattr(sa, attr) == getattr(sb, attr), attr
        np.testing.assert_array_equal(sa.mode_shape, sb.mode_shape)


# --- validation ---------------------------------------------------------------------------------

MALFORMED = [
    # (edit, key path in the message, what else the message says, line of the key in the edited text or None)
    (("frequency_hz = [300.0, 900.0]", "frequency_hz = [300.0, 900.0, 1200.0]"), "structure.frequency_hz",
     "expected 2 values (one per mode), got 3", "frequency_hz"),                                 # wrong length
    (("modal_mass = [0.05, 2e-5]", "modal_mass = [0.05, 2e-5, 1.0]"), "structure.modal_mass",
     "expected 2 values (one per mode), got 3", "modal_mass"),
    (("span = 0.04", "span = [0.04, 0.04]"), "rotor.span", "expected 3 values", "span"),
    (("n_blades = 20", "n_blades = \"twenty\""), "rotor.n_blades", "expected an integer", "n_blades"),  # wrong type
    (("radius = [0.16, 0.20, 0.24]", "radius = [0.16, \"0.20\", 0.24]"), "rotor.radius[1]",
     "expected a number, got a string", "radius"),
    (("inflow_mach = 0.4", "inflow_mach = [0.4]"), "flow.inflow_mach", "expected a number, got an array",
     "inflow_mach"),
    (("n_blades = 20", "n_blades = 0"), "rotor.n_blades", ">= 1", "n_blades"),                  # out of range
    (("pitch_axis = 0.5", "pitch_axis = 1.5"), "rotor.pitch_axis", "expected a value <= 1, got 1.5", "pitch_axis"),
    (("frequency_hz = [300.0, 900.0]", "frequency_hz = [300.0, -900.0]"), "structure.frequency_hz[1]",
     "expected a value > 0", "frequency_hz"),
    (("density = 1.2", "densty = 1.2"), "flow.densty", "did you mean 'density'", "densty"),      # misspelt key
    (("[rotor]", "[rotr]"), "rotr", "unknown key (did you mean 'rotor'?)", "[rotr]"),
    (("[analysis]", "[analysis]\nibpa = 3"), "analysis.ibpa", "unknown key", "ibpa ="),
    (("density = 1.2\n", ""), "flow.density", "missing key", "[flow]"),                         # missing key
    (("temperature = 288.15\n", ""), "flow.temperature", "exactly one of temperature", None),
    (("inflow_mach = 0.4", "inflow_mach = 1.2"), "flow.inflow_mach", "< 1", "inflow_mach"),
    (("rpm = 6000.0", "rpm = 60000.0"), "flow.inflow_mach", "station 0 (radius 0.16 m) must be < 1",
     "inflow_mach"),                                                                             # M >= 1 at a station
    (("type = \"pk\"", "type = \"flutter\""), "analysis.type", "expected one of", "type ="),
    (("pitch = [[0.0, 0.0, 0.0], [0.1, 0.5, 1.0]]", "pitch = [[0.0, 0.0, 0.0], [0.1, 0.5]]"), "modes.pitch[1]",
     "expected 3 values (one per strip)", "pitch ="),
    (("stagger_deg = [35.0, 45.0, 55.0]", "stagger_deg = [35.0, 95.0, 55.0]"), "rotor.stagger_deg[1]", "< 90",
     "stagger_deg"),
    (("chord = 0.06", "chord = 0.06\nchord = 0.07"), "", "invalid TOML", "chord = 0.07"),          # bad TOML
    (("chord = 0.06", "chord = [0.06, 0.06"), "", "invalid TOML", None),
    (("[structure]", "[structure]\nmass = [[1.0, 0.0], [0.0, 1.0]]"), "structure", "give one of", "[structure]"),
    (("type = \"pk\"\nibpa_deg = [0.0, 18.0, -90.0, 180.0]",
      "type = \"boundary\"\nparameter = \"rpm\"\nvalues = [1.0, 3.0, 2.0]"), "analysis.values",
     "expected strictly monotone", "values ="),
    (("[analysis]", "[analysis]\nsamples = 4"), "analysis.samples", "not used by analysis type \"pk\"", "samples"),
    (("ibpa_deg = [0.0, 18.0, -90.0, 180.0]", "ibpa_deg = [0.0, 30.0]"), "analysis.ibpa_deg[1]",  # not 360 n / 20
     "expected a multiple of 360/N = 18 deg", "ibpa_deg ="),
]


def line_of(text, marker):
    """1-based line of the first line of ``text`` that starts with ``marker``."""
    return next(i for i, ln in enumerate(text.splitlines(), 1) if ln.startswith(marker))


@pytest.mark.parametrize("change,path,what,line", MALFORMED, ids=[f"{i}-{m[1] or 'toml'}" for i, m in
                                                                  enumerate(MALFORMED)])
def test_malformed_case_names_the_key_path(change, path, what, line):
    bad = edit(SMALL, *change)
    with pytest.raises(CaseError) as e:
        tf.case.loads(bad, source="bad.toml")
    text = str(e.value).splitlines()[0]  # one line per problem (a misspelt key is also a missing one)
    assert len(str(e.value).splitlines()) <= 2, str(e.value)
    where = f"bad.toml:{line_of(bad, line)}" if line else "bad.toml"
    assert text.startswith(where + ":"), text
    assert f": {path}:" in text or (not path and "invalid TOML" in text), text
    assert what in text, text


def test_message_names_expected_count_and_line():
    # the example: the mode shapes give P = 2 modes, the structure gives 3 frequencies
    text = edit(SMALL, "frequency_hz = [300.0, 900.0]\nmodal_mass = [0.05, 2e-5]",
                "frequency_hz = [300.0, 900.0, 1200.0]")
    with pytest.raises(CaseError) as e:
        tf.case.loads(text, source="case.toml")
    line = text.splitlines().index("frequency_hz = [300.0, 900.0, 1200.0]") + 1
    assert str(e.value) == f"case.toml:{line}: structure.frequency_hz: expected 2 values (one per mode), got 3"
    # plunge and pitch of different mode counts
    text = edit(SMALL, "plunge = [[0.1, 0.5, 1.0], [0.0, 0.0, 0.0]]",
                "plunge = [[0.1, 0.5, 1.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]]")
    with pytest.raises(CaseError) as e:
        tf.case.loads(text, source="case.toml")
    line = text.splitlines().index("pitch = [[0.0, 0.0, 0.0], [0.1, 0.5, 1.0]]") + 1
    assert str(e.value) == f"case.toml:{line}: modes.pitch: expected 3 lists (as many as plunge), got 2"


def test_every_problem_is_reported():
    text = edit(edit(SMALL, "density = 1.2", "density = -1.0"), "n_blades = 20", "n_blades = 2.5")
    with pytest.raises(CaseError) as e:
        tf.case.loads(text)
    paths = {p.path for p in e.value.problems}
    assert {"flow.density", "rotor.n_blades"} <= paths


def test_flow_in_the_users_terms():
    # axial velocity and speed of sound: M1 = V / a with T = a^2 / (gamma R)
    a = math.sqrt(1.4 * 287.0 * 288.15)
    text = edit(edit(SMALL, "inflow_mach = 0.4", f"axial_velocity = {0.4 * a!r}"), "temperature = 288.15",
                f"speed_of_sound = {a!r}")
    c = tf.case.loads(text)
    ref = small_model()
    for s, r in zip(c.model().strips, ref.strips):
        assert s.mach == pytest.approx(r.mach, rel=1e-14)
        assert s.velocity == pytest.approx(r.velocity, rel=1e-14)
    # with a flow angle, the axial velocity is the axial component: M1 = V_ax / (a cos beta)
    text = edit(edit(SMALL, "inflow_mach = 0.4", f"axial_velocity = {0.4 * a * math.cos(math.radians(20.0))!r}"),
                "density = 1.2", "density = 1.2\nflow_angle_deg = 20.0")
    assert tf.case.loads(text).spec.inflow_mach == pytest.approx(0.4, rel=1e-14)


# --- results equal the library called directly ----------------------------------------------------

def test_pk_case_equals_pk_bit_for_bit():
    c = tf.case.loads(SMALL)
    ds = c.run(threads=2, progress=False)
    r = fl.pk(small_model(), [0.0, 18.0, -90.0, 180.0])
    np.testing.assert_array_equal(ds.growth_rate.values, r.eigenvalues.real)
    np.testing.assert_array_equal(ds.frequency_hz.values, r.frequency_hz)
    np.testing.assert_array_equal(ds.damping_ratio.values, r.damping_ratio)
    np.testing.assert_array_equal(ds.reduced_frequency.values, r.reduced_frequency)
    np.testing.assert_array_equal(ds.converged.values, r.converged)
    np.testing.assert_array_equal(ds.nodal_diameter.values, [0, 1, 15, 10])
    # log decrement and g from their definitions
    np.testing.assert_allclose(ds.log_decrement.values, -2 * np.pi * r.eigenvalues.real / r.eigenvalues.imag)
    np.testing.assert_array_equal(ds.damping_g.values, 2 * r.damping_ratio)
    assert ds.attrs["case_sha256"] == __import__("hashlib").sha256(SMALL.encode()).hexdigest()
    assert ds.attrs["turboflutter_version"] == tf.__version__
    assert (ds.status.values == "ok").all()


def test_compressor_rotor_case_equals_the_example():
    ex = load_example("06_compressor_rotor_flutter")
    c = tf.case.load(CASES / "compressor_rotor.toml")
    ds = c.run(threads=2, progress=False)
    model = ex.rotor_model()
    np.testing.assert_array_equal(c.model().mass, model.mass)
    r = fl.pk(model, ex.TABLE_6_2[:, 0].real, tol=1e-8)
    np.testing.assert_array_equal(ds.ibpa_deg.values, ex.TABLE_6_2[:, 0].real)
    np.testing.assert_array_equal(ds.growth_rate.values, r.eigenvalues.real)
    np.testing.assert_array_equal(ds.frequency_hz.values, r.frequency_hz)


BOUNDARY = edit(SMALL, "type = \"pk\"\nibpa_deg = [0.0, 18.0, -90.0, 180.0]",
                "type = \"boundary\"\nibpa_deg = [0.0, 90.0, 180.0]\nparameter = \"rpm\"\nvalues = [4000.0, 6000.0, "
                "8000.0, 10000.0]")


def test_boundary_case_equals_flutter_boundary_bit_for_bit():
    c = tf.case.loads(BOUNDARY)
    ds = c.run(progress=False)
    values = [4000.0, 6000.0, 8000.0, 10000.0]
    b = fl.flutter_boundary(lambda v: small_model(rpm=v), values, [0.0, 90.0, 180.0])
    np.testing.assert_array_equal(ds.rpm.values, values)
    np.testing.assert_array_equal(ds.growth_rate.values, b.real_part())
    np.testing.assert_array_equal(ds.frequency_hz.values, np.array([r.frequency_hz for r in b.sweep]))
    assert ds.sizes["crossing"] == len(b.crossings)
    np.testing.assert_array_equal(ds.crossing_parameter.values, [x.parameter for x in b.crossings])
    assert (ds.status.values == "ok").all()


def test_boundary_point_outside_the_structural_table_is_flagged_and_the_others_computed():
    table = ("[[structure.table]]\nrpm = 3000.0\nfrequency_hz = [300.0, 900.0]\nmodal_mass = [0.05, 2e-5]\n"
             "[[structure.table]]\nrpm = 9000.0\nfrequency_hz = [330.0, 920.0]\nmodal_mass = [0.05, 2e-5]\n")
    text = edit(BOUNDARY, "[structure]\nfrequency_hz = [300.0, 900.0]\nmodal_mass = [0.05, 2e-5]\n", table)
    c = tf.case.loads(text)
    ds = c.run(progress=False)
    assert list(ds.status.sel(rpm=10000.0).values) == ["failed"] * 3
    assert "10000" in str(ds.message.sel(rpm=10000.0).values[0])
    assert (ds.status.sel(rpm=[4000.0, 6000.0, 8000.0]).values == "ok").all()
    assert np.isnan(ds.growth_rate.sel(rpm=10000.0).values).all()
    # the valid points: flutter_boundary on them, directly
    m, k, _ = fl.modal_structure([0.05, 2e-5], [300.0, 900.0])
    m2, k2, _ = fl.modal_structure([0.05, 2e-5], [330.0, 920.0])
    shapes = np.zeros((3, 2, 2))
    shapes[:, 0, 0] = [0.1, 0.5, 1.0]
    shapes[:, 1, 1] = [0.1, 0.5, 1.0]
    blade = fl.RotorBlade(structure=fl.StructuralTable([3000.0, 9000.0], [m, m2], [k, k2]), radius=[0.16, 0.20, 0.24],
                          span=[0.04] * 3, chord=[0.06] * 3, stagger_deg=[35.0, 45.0, 55.0], n_blades=20,
                          inflow_mach=0.4, temperature=288.15, density=1.2, rpm=6000.0, mode_shapes=shapes,
                          pitch_axis=0.5)
    b = fl.flutter_boundary(blade, [4000.0, 6000.0, 8000.0], [0.0, 90.0, 180.0], parameter="rpm")
    np.testing.assert_array_equal(ds.growth_rate.sel(rpm=[4000.0, 6000.0, 8000.0]).values, b.real_part())


# torsion below bending with the pitch axis at quarter chord: two onsets and a crossing whose
# refinement stops at max_refine (a non-converged crossing)
CROSSING = edit(edit(edit(edit(BOUNDARY, "pitch_axis = 0.5", "pitch_axis = 0.25"), "frequency_hz = [300.0, 900.0]",
                          "frequency_hz = [300.0, 60.0]"), "ibpa_deg = [0.0, 90.0, 180.0]",
                     "ibpa_deg = [0.0, 54.0, 90.0, 126.0, 180.0]"),
                "values = [4000.0, 6000.0, 8000.0, 10000.0]", "start = 1000.0\nstop = 12000.0\nnum = 17")


def _same(a, b):
    assert set(a.data_vars) == set(b.data_vars)
    for k in a.data_vars:
        va, vb = a[k].values, b[k].values
        if va.dtype.kind in "fc":
            np.testing.assert_array_equal(va, vb, err_msg=k)
        else:
            assert (va == vb).all(), k


def test_boundary_in_independent_tasks_equals_flutter_boundary():
    # the boundary as it runs on a cluster (continuation chains, tracking, one refinement per
    # crossing), its tasks computed in a shuffled order, equals flutter_boundary bit for bit
    from turboflutter.case import _boundary, _run

    rng = np.random.default_rng(5)

    def shuffled(fn, args):
        out = [None] * len(args)
        for i in rng.permutation(len(args)):
            out[i] = fn(case, *args[i])
        return out

    table = ("[[structure.table]]\nrpm = 3000.0\nfrequency_hz = [300.0, 60.0]\nmodal_mass = [0.05, 2e-5]\n"
             "[[structure.table]]\nrpm = 11000.0\nfrequency_hz = [330.0, 70.0]\nmodal_mass = [0.05, 2e-5]\n")
    with_table = edit(CROSSING, "[structure]\nfrequency_hz = [300.0, 60.0]\nmodal_mass = [0.05, 2e-5]\n", table)
    for text in (CROSSING, with_table, edit(CROSSING, "num = 17", "num = 41")):
        case = tf.case.loads(text)
        tasks = _run.chunks(case)
        ds = _run.assemble(case, tasks, _boundary.run(case, tasks, shuffled), dict(threads=1))
        _same(ds, case.run(progress=False))
        ok = ds.status.values[:, 0] == "ok"
        b = fl.flutter_boundary(_spec_model(case), ds.rpm.values[ok], ds.ibpa_deg.values, parameter="rpm")
        np.testing.assert_array_equal(ds.growth_rate.values[ok], b.real_part())
        np.testing.assert_array_equal(ds.crossing_parameter.values, [x.parameter for x in b.crossings])
        np.testing.assert_array_equal(ds.crossing_frequency_hz.values, [x.frequency_hz for x in b.crossings])
        assert list(ds.crossing_message.values) == [x.message for x in b.crossings]
        if text is with_table:  # the points outside the table's 3000..11000 rpm: flagged, the others computed
            v = np.linspace(1000.0, 12000.0, 17)
            np.testing.assert_array_equal(ds.rpm.values[~ok], v[(v < 3000.0) | (v > 11000.0)])
        else:
            assert ok.all()
    first = tf.case.loads(CROSSING).run(progress=False)
    assert (first.crossing_direction.values > 0).sum() >= 2 and not first.crossing_converged.values.all()


def test_disk_coupled_boundary_in_independent_tasks_equals_the_local_run():
    # one flutter_boundary per nodal diameter locally; chains and crossings per nodal diameter as tasks
    from turboflutter.case import _boundary, _run

    nd = "".join(f"[[structure.nodal_diameter]]\nnodal_diameter = {h}\nfrequency_hz = [{300.0 + 3 * h!r}, {55.0 + h!r}]\n"
                 "modal_mass = [0.05, 2e-5]\n" for h in (0, 3, 5, 7, 10))
    text = edit(CROSSING, "[structure]\nfrequency_hz = [300.0, 60.0]\nmodal_mass = [0.05, 2e-5]\n", nd)
    text = edit(text, "ibpa_deg = [0.0, 54.0, 90.0, 126.0, 180.0]", "ibpa_deg = [0.0, 54.0, 90.0, -90.0, 126.0, 180.0]")
    case = tf.case.loads(text)
    tasks = _run.chunks(case)
    assert [c.group for c in tasks] == [0, 3, 5, 7, 10] and tasks[2].index == (2, 3)
    ds = _run.assemble(case, tasks, _boundary.run(case, tasks, lambda fn, args: [fn(case, *a) for a in args]),
                       dict(threads=1))
    local = case.run(progress=False)
    _same(ds, local)
    assert local.sizes["crossing"] > 0
    # nodal diameter 5 on its own: flutter_boundary over its two IBPAs with its structure
    five = edit(edit(CROSSING, "frequency_hz = [300.0, 60.0]", "frequency_hz = [315.0, 60.0]"),
                "ibpa_deg = [0.0, 54.0, 90.0, 126.0, 180.0]", "ibpa_deg = [90.0, -90.0]")
    np.testing.assert_array_equal(ds.growth_rate.values[:, 2:4], tf.case.loads(five).run(progress=False).growth_rate)


def _spec_model(case):
    """What the case gives flutter_boundary: a RotorBlade over its table, else a callable."""
    from turboflutter.case import _spec

    return _spec.boundary_model(case.spec)[0]


def test_boundary_over_density_and_linspace_values():
    text = edit(BOUNDARY, "parameter = \"rpm\"\nvalues = [4000.0, 6000.0, 8000.0, 10000.0]",
                "parameter = \"density\"\nstart = 0.6\nstop = 1.8\nnum = 3")
    ds = tf.case.loads(text).run(progress=False)
    np.testing.assert_array_equal(ds.density.values, np.linspace(0.6, 1.8, 3))
    b = fl.flutter_boundary(lambda v: small_model(density=v), np.linspace(0.6, 1.8, 3), [0.0, 90.0, 180.0])
    np.testing.assert_array_equal(ds.growth_rate.values, b.real_part())


# --- disk-coupled modes -------------------------------------------------------------------------

def test_disk_coupled_modes_use_each_nodal_diameters_structure():
    nd = ("[[structure.nodal_diameter]]\nnodal_diameter = 0\nfrequency_hz = [250.0, 900.0]\nmodal_mass = [0.05, 2e-5]\n"
          "[[structure.nodal_diameter]]\nnodal_diameter = 5\nfrequency_hz = [320.0, 910.0]\nmodal_mass = [0.05, 2e-5]\n"
          "[[structure.nodal_diameter]]\nnodal_diameter = 10\nfrequency_hz = [300.0, 900.0]\nmodal_mass = [0.05, 2e-5]\n")
    text = edit(SMALL, "[structure]\nfrequency_hz = [300.0, 900.0]\nmodal_mass = [0.05, 2e-5]\n", nd)
    text = edit(text, "ibpa_deg = [0.0, 18.0, -90.0, 180.0]", "ibpa_deg = [0.0, 90.0, -90.0, 180.0]")
    ds = tf.case.loads(text).run(progress=False)
    np.testing.assert_array_equal(ds.nodal_diameter.values, [0, 5, 15, 10])
    r0 = fl.pk(small_model(f=(250.0, 900.0)), [0.0])
    r5 = fl.pk(small_model(f=(320.0, 910.0)), [90.0, -90.0])  # ND 5 backward and forward
    r10 = fl.pk(small_model(), [180.0])
    np.testing.assert_array_equal(ds.growth_rate.values[0], r0.eigenvalues.real[0])
    np.testing.assert_array_equal(ds.growth_rate.values[1:3], r5.eigenvalues.real)
    np.testing.assert_array_equal(ds.growth_rate.values[3], r10.eigenvalues.real[0])
    # a missing nodal diameter is a case error
    with pytest.raises(CaseError, match="nodal diameter 4"):
        tf.case.loads(edit(text, "ibpa_deg = [0.0, 90.0, -90.0, 180.0]", "ibpa_deg = [72.0]"))


# --- Monte Carlo --------------------------------------------------------------------------------

MISTUNED = edit(SMALL, "type = \"pk\"\nibpa_deg = [0.0, 18.0, -90.0, 180.0]",
                "type = \"mistuned\"\nsamples = 3\nfrequency_std = 0.02\nseed = 7")


def test_mistuned_samples_are_seeded_and_equal_mistuned_pk():
    text = edit(MISTUNED, "n_blades = 20", "n_blades = 6")
    text = edit(text, "[analysis]", "[analysis]\naero = \"theodorsen\"")
    c = tf.case.loads(text)
    ds = c.run(progress=False)
    assert ds.sizes["sample"] == 3
    e = np.random.default_rng([7, 1]).standard_normal(6) * 0.02
    eps = (1 + e) ** 2 - 1  # frequency deviation e: K scales with (1 + e)^2
    np.testing.assert_array_equal(ds.mistuning.values[1], eps)
    shapes = np.zeros((3, 2, 2))
    shapes[:, 0, 0] = [0.1, 0.5, 1.0]
    shapes[:, 1, 1] = [0.1, 0.5, 1.0]
    strips = fl.rotor_strips(radius=[0.16, 0.20, 0.24], span=[0.04] * 3, chord=[0.06] * 3,
                             stagger_deg=[35.0, 45.0, 55.0], n_blades=6, inflow_mach=0.4, temperature=288.15,
                             density=1.2, rpm=6000.0, mode_shapes=shapes, pitch_axis=0.5)
    m, k, _ = fl.modal_structure([0.05, 2e-5], [300.0, 900.0])
    r = fl.mistuned_pk(fl.BladeModel(m, k, strips), stiffness_mistuning=eps, aero="theodorsen")
    # the case runs a Monte Carlo (tables over the samples' frequency range): equal to the tables' accuracy
    assert ds.damping_ratio.values[1] == pytest.approx(np.min(r.damping_ratio), rel=1e-9)
    np.testing.assert_allclose(ds.ibpa_content.values.sum(axis=1), 1.0, rtol=1e-12)
    ds2 = c.run(progress=False, threads=2)
    np.testing.assert_array_equal(ds.damping_ratio.values, ds2.damping_ratio.values)


def test_mistuned_without_mistuning_has_all_energy_in_one_travelling_wave():
    # a tuned rotor's roots are travelling waves: with the cascade's coupling (LINSUB) each IBPA has
    # its own roots, so the least damped root's energy lies in one wave, and it is pk's least damped
    # root at that IBPA (mistuned_pk of a tuned rotor reproduces pk at the IBPAs 360 n / N)
    text = edit(edit(MISTUNED, "n_blades = 20", "n_blades = 6"), "frequency_std = 0.02", "frequency_std = 0.0")
    text = edit(text, "samples = 3", "samples = 1")
    c = tf.case.loads(text)
    ds = c.run(progress=False)
    np.testing.assert_allclose(np.sort(ds.ibpa_content.values[0])[::-1][0], 1.0, rtol=0, atol=1e-9)
    r = fl.pk(c.model(), 60.0 * np.arange(6))
    i, k = np.unravel_index(np.argmin(r.damping_ratio), r.damping_ratio.shape)
    assert float(ds.dominant_ibpa_deg[0]) == 60.0 * i
    assert float(ds.damping_ratio[0]) == pytest.approx(r.damping_ratio[i, k], rel=1e-6)
