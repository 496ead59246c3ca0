"""Case files with FE mode shapes (``[modes] file = "modes.csv"`` through turboflutter.fe): edge-node
displacements built from known rigid plunge and pitch give those plunge and pitch at the strips,
and the case's results equal the case with the shapes written out; several nodal diameters in
the file are disk-coupled modes; travelling-wave shapes and mismatched geometry are case errors."""

import numpy as np
import pytest

import turboflutter as tf
import turboflutter.flutter as fl
from turboflutter import fe
from turboflutter.case import CaseError

from test_case import SMALL, edit

RADIUS = np.array([0.16, 0.20, 0.24])
CHORD = 0.06
STAGGER = np.array([35.0, 45.0, 55.0])
A = 0.5  # pitch axis
PLUNGE = np.array([[0.1, 0.5, 1.0], [0.0, 0.0, 0.0]])  # (P, M) as in SMALL
PITCH = np.array([[0.0, 0.0, 0.0], [0.1, 0.5, 1.0]])


def edge_nodes(plunge, pitch, radius=RADIUS, stagger=STAGGER, chord=CHORD, a=A, scale=1.0):
    """Cylindrical (r, theta_deg, axial) coordinates of the leading and trailing edge of each
    section, and the (ur, utheta, uaxial) displacements of a rigid plunge h (normal to the chord)
    and pitch alpha (anticlockwise) about the pitch axis, rotation +1: the cascade's eta axis is
    -theta (arc length r theta), xi is axial.  A point at s along the chord from the pitch axis
    moves by (h + alpha s) n, n = (-sin g, cos g) in (xi, eta).  ``scale`` multiplies the motions
    (complex: the same phase everywhere, a standing wave)."""
    g = np.deg2rad(stagger)
    e = np.stack([np.cos(g), np.sin(g)], axis=-1)  # chord direction (xi, eta) per section
    n = np.stack([-np.sin(g), np.cos(g)], axis=-1)
    coords = np.zeros((radius.size, 2, 3))
    for j, r in enumerate(radius):
        for k, x in enumerate((0.0, chord)):  # LE, TE
            xi, eta = x * e[j]
            coords[j, k] = (r, np.rad2deg(-eta / r), xi)
    disp = np.zeros((plunge.shape[0], radius.size, 2, 3), dtype=complex if np.iscomplexobj(scale) else float)
    for m in range(plunge.shape[0]):
        for j in range(radius.size):
            for k, s in enumerate((-a * chord, (1.0 - a) * chord)):
                d = (plunge[m, j] + pitch[m, j] * s) * n[j] * scale
                disp[m, j, k] = (0.0, -d[1], d[0])  # (ur, utheta, uaxial) = (0, -eta, xi)
    return coords, disp


def fe_case(tmp_path, modes: fe.FEModes, name="modes.csv", extra=""):
    fe.save_fe_modes(tmp_path / name, modes)
    text = edit(SMALL, "plunge = [[0.1, 0.5, 1.0], [0.0, 0.0, 0.0]]\npitch = [[0.0, 0.0, 0.0], [0.1, 0.5, 1.0]]",
                f"file = \"{name}\"")
    f = tmp_path / "case.toml"
    f.write_text(edit(text, "[analysis]", "[analysis]" + extra) if extra else text)
    return f


@pytest.mark.parametrize("name", ["modes.csv", "modes.npz"])
def test_fe_file_gives_the_known_plunge_and_pitch(tmp_path, name):
    coords, disp = edge_nodes(PLUNGE, PITCH)
    f = fe_case(tmp_path, fe.FEModes(coords, disp, rotation=+1, frame="cylindrical"), name)
    case = tf.case.load(f)
    u = case.spec.shapes[None]  # (M, 2, P)
    np.testing.assert_allclose(u[:, 0, :].T, PLUNGE, rtol=0, atol=1e-15)
    np.testing.assert_allclose(u[:, 1, :].T, PITCH, rtol=0, atol=1e-14)
    # the results: those of the case with the converted shapes written out (the library called
    # on the same strips), and close to the hand-written SMALL case
    ds = case.run(progress=False)
    strips = fl.rotor_strips(radius=RADIUS, span=[0.04] * 3, chord=[CHORD] * 3, stagger_deg=STAGGER, n_blades=20,
                             inflow_mach=0.4, temperature=288.15, density=1.2, rpm=6000.0, mode_shapes=u,
                             pitch_axis=A)
    m, k, _ = fl.modal_structure([0.05, 2e-5], [300.0, 900.0])
    r = fl.pk(fl.BladeModel(mass=m, stiffness=k, strips=strips), [0.0, 18.0, -90.0, 180.0])
    np.testing.assert_array_equal(ds.growth_rate.values, r.eigenvalues.real)
    ref = tf.case.loads(SMALL).run(progress=False)
    np.testing.assert_allclose(ds.growth_rate.values, ref.growth_rate.values, rtol=1e-9)


def test_a_standing_wave_with_a_complex_factor_is_turned_real(tmp_path):
    coords, disp = edge_nodes(PLUNGE, PITCH, scale=np.exp(0.7j))
    f = fe_case(tmp_path, fe.FEModes(coords, disp, rotation=+1, frame="cylindrical"))
    u = tf.case.load(f).spec.shapes[None]
    np.testing.assert_allclose(u[:, 0, :].T, PLUNGE, atol=1e-14)
    np.testing.assert_allclose(u[:, 1, :].T, PITCH, atol=1e-13)


def test_a_travelling_wave_shape_is_a_case_error(tmp_path):
    coords, disp = edge_nodes(PLUNGE, PITCH)
    disp = disp.astype(complex)
    disp[0, 1] *= 1j  # the phase of mode 1 varies along the span
    f = fe_case(tmp_path, fe.FEModes(coords, disp, rotation=+1, frame="cylindrical"))
    with pytest.raises(CaseError, match=r"case.toml:\d+: modes.file: modes.csv: mode '1' is a travelling wave"):
        tf.case.load(f)


def test_fe_file_with_nodal_diameters_gives_disk_coupled_modes(tmp_path):
    # nodal diameter 0: the shapes; nodal diameter 5: the same shapes with a disk participation
    # (tip plunge doubled, pitch halved)
    p5, a5 = PLUNGE * np.array([1.0, 1.5, 2.0]), PITCH * 0.5
    c0, d0 = edge_nodes(PLUNGE, PITCH)
    _, d5 = edge_nodes(p5, a5)
    modes = fe.FEModes(c0, np.concatenate([d0, d5]), rotation=+1, frame="cylindrical",
                       nodal_diameter=[0, 0, 5, 5], frequency_hz=[300.0, 900.0, 310.0, 905.0], n_blades=20)
    f = fe_case(tmp_path, modes)
    text = edit(f.read_text(), "ibpa_deg = [0.0, 18.0, -90.0, 180.0]", "ibpa_deg = [0.0, 90.0, -90.0]")
    f.write_text(text)
    case = tf.case.load(f)
    assert case.spec.disk_coupled and sorted(case.spec.shapes) == [0, 5]
    ds = case.run(progress=False)

    def model(plunge, pitch):
        shapes = np.stack([plunge.T, pitch.T], axis=1)
        strips = fl.rotor_strips(radius=RADIUS, span=[0.04] * 3, chord=[CHORD] * 3, stagger_deg=STAGGER,
                                 n_blades=20, inflow_mach=0.4, temperature=288.15, density=1.2, rpm=6000.0,
                                 mode_shapes=shapes, pitch_axis=A)
        m, k, _ = fl.modal_structure([0.05, 2e-5], [300.0, 900.0])
        return fl.BladeModel(mass=m, stiffness=k, strips=strips)

    r0 = fl.pk(model(PLUNGE, PITCH), [0.0])
    r5 = fl.pk(model(p5, a5), [90.0, -90.0])
    np.testing.assert_allclose(ds.growth_rate.values[0], r0.eigenvalues.real[0], rtol=1e-9)
    np.testing.assert_allclose(ds.growth_rate.values[1:], r5.eigenvalues.real, rtol=1e-9)
    # an IBPA whose nodal diameter the file does not have
    f.write_text(edit(text, "ibpa_deg = [0.0, 90.0, -90.0]", "ibpa_deg = [0.0, 18.0]"))
    with pytest.raises(CaseError, match="modes.nodal_diameter: no entry for nodal diameter 1"):
        tf.case.load(f)


def test_fe_geometry_that_does_not_match_the_case_is_named(tmp_path):
    coords, disp = edge_nodes(PLUNGE, PITCH, stagger=STAGGER + 10.0)  # FE sections 10 deg more staggered
    f = fe_case(tmp_path, fe.FEModes(coords, disp, rotation=+1, frame="cylindrical"))
    with pytest.raises(CaseError, match=r"modes.file: .*stagger_deg\[0\] = 35 deg differs from the FE sections"):
        tf.case.load(f)
    f.write_text(edit(f.read_text(), 'file = "modes.csv"', 'file = "missing.csv"'))
    with pytest.raises(CaseError, match=r"modes.file: .*missing.csv: no such file"):
        tf.case.load(f)


def test_a_pickled_case_does_not_need_its_files(tmp_path):
    # what a Dask worker receives: the case with its validated arrays, not the FE file's name only
    import pickle

    coords, disp = edge_nodes(PLUNGE, PITCH)
    f = fe_case(tmp_path, fe.FEModes(coords, disp, rotation=+1, frame="cylindrical"))
    case = tf.case.load(f)
    blob = pickle.dumps(case)
    (tmp_path / "modes.csv").unlink()
    with pytest.raises(CaseError, match="modes.file"):
        tf.case.load(f)
    copy = pickle.loads(blob)
    assert copy == case and copy.sha256 == case.sha256 and copy.text == case.text
    np.testing.assert_array_equal(copy.spec.shapes[None], case.spec.shapes[None])
    a, b = copy.run(progress=False), case.run(progress=False)
    np.testing.assert_array_equal(a.growth_rate.values, b.growth_rate.values)
    assert a.attrs == b.attrs
