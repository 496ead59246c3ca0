"""Tests of turboflutter.fe: FE edge-node mode shapes -> strip plunge and pitch.

The expected values are composed here from the conventions of docs/fe-modes.md, in the other
direction than the converter: a section is placed on the unrolled cylinder from its stagger and
chord, a rigid motion (plunge h, pitch alpha about the pitch axis, chordwise and radial
translations) is turned into each node's cylindrical and then Cartesian displacement, and the
converter must give back h and alpha.
"""

import math

import numpy as np
import pytest

from turboflutter import fe


AXES = "xyz"


def _section(R_le, R_te, theta0, a0, chord, stagger_deg, rotation, flow=1.0):
    """LE and TE nodes (r, theta [rad], axial) of a section whose unrolled chord is `chord` at
    `stagger_deg` (from the flow direction, positive against the rotation)."""
    g = math.radians(stagger_deg)
    R = 0.5 * (R_le + R_te)
    th_te = theta0 - rotation * chord * math.sin(g) / R      # eta = -rotation * theta_hat
    return np.array([[R_le, theta0, a0], [R_te, th_te, a0 + flow * chord * math.cos(g)]])


def _rigid(chord, stagger_deg, rotation, h, alpha, p, chordwise=0.0, radial=0.0, flow=1.0):
    """Cylindrical displacements (ur, utheta, uaxial) of the LE and TE for plunge h of the point
    at chord fraction p, pitch alpha about it, a chordwise and a radial translation."""
    g = math.radians(stagger_deg)
    xh = np.array([math.cos(g), math.sin(g)])           # chord, (xi, eta)
    yh = np.array([-math.sin(g), math.cos(g)])          # its normal (LINSUB +y)
    out = []
    for f in (0.0, 1.0):                                # LE, TE chord fractions
        d = (h + alpha * (f - p) * chord) * yh + chordwise * xh
        out.append([radial, -rotation * d[1], flow * d[0]])  # (ur, utheta, uaxial)
    return np.array(out, dtype=np.result_type(h, alpha, chordwise, radial, float))


def _to_cartesian(cyl_pos, cyl_disp, axis="x"):
    """Cartesian positions and displacements (axis = the axial axis, right-handed)."""
    ia = AXES.index(axis)
    ip, iq = (ia + 1) % 3, (ia + 2) % 3
    r, th, a = cyl_pos[..., 0], cyl_pos[..., 1], cyl_pos[..., 2]
    pos = np.zeros(cyl_pos.shape)
    pos[..., ia], pos[..., ip], pos[..., iq] = a, r * np.cos(th), r * np.sin(th)
    ur, ut, ua = cyl_disp[..., 0], cyl_disp[..., 1], cyl_disp[..., 2]
    disp = np.zeros(cyl_disp.shape, dtype=cyl_disp.dtype)
    disp[..., ia] = ua
    disp[..., ip] = np.cos(th) * ur - np.sin(th) * ut
    disp[..., iq] = np.sin(th) * ur + np.cos(th) * ut
    return pos, disp


def _blade(radii, chord, stagger, rotation, shapes, p, axis="x", flow=1.0, theta0=0.3, te_radius_offset=0.0,
           chordwise=None, radial=None):
    """FEModes of sections at `radii` with rigid motions shapes = [(h_j, alpha_j) per section] per mode."""
    n_sec = len(radii)
    chord = np.broadcast_to(chord, (n_sec,))
    stagger = np.broadcast_to(stagger, (n_sec,))
    cyl = np.array([_section(R, R + te_radius_offset, theta0, 0.01 * j, chord[j], stagger[j], rotation, flow)
                    for j, R in enumerate(radii)])
    disp = []
    for k, (h, al) in enumerate(shapes):
        cw = np.zeros(n_sec) if chordwise is None else chordwise[k]
        rd = np.zeros(n_sec) if radial is None else radial[k]
        disp.append([_rigid(chord[j], stagger[j], rotation, h[j], al[j], p, cw[j], rd[j], flow)
                     for j in range(n_sec)])
    disp = np.array(disp)
    pos, d = _to_cartesian(cyl, disp, axis)
    return fe.FEModes(pos, d, rotation=rotation, axial_axis=axis), cyl, disp


# --------------------------------------------------------------------------- rigid motions
@pytest.mark.parametrize("axis", list(AXES))
@pytest.mark.parametrize("rotation", [1, -1])
@pytest.mark.parametrize("flow", [1.0, -1.0])
def test_rigid_translation_gives_exact_plunge(axis, rotation, flow):
    radii = [0.15, 0.2, 0.26]
    h = np.array([1e-3, -2e-3, 0.5e-3])
    m, _, _ = _blade(radii, 0.05, [30.0, 40.0, 50.0], rotation, [(h, np.zeros(3))], p=0.4, axis=axis, flow=flow,
                     chordwise=[np.array([3e-4, -1e-4, 2e-4])], radial=[np.array([1e-3, 2e-3, -1e-3])])
    s = m.to_strips(pitch_axis=0.4)
    assert m.flow_direction == flow
    np.testing.assert_allclose(s.stagger_deg, [30.0, 40.0, 50.0], rtol=0, atol=1e-12)
    np.testing.assert_allclose(s.plunge[0], h, rtol=1e-12, atol=1e-17)
    np.testing.assert_allclose(s.pitch[0], 0.0, atol=1e-15)
    np.testing.assert_allclose(s.chordwise[0], [3e-4, -1e-4, 2e-4], rtol=1e-12, atol=1e-17)
    np.testing.assert_allclose(s.radial[0], [1e-3, 2e-3, -1e-3], rtol=1e-12, atol=1e-17)
    np.testing.assert_allclose(s.section_chord, 0.05, rtol=1e-13)
    # a pure translation is the same plunge about any pitch axis
    np.testing.assert_allclose(m.to_strips(pitch_axis=0.0).plunge[0], h, rtol=1e-12, atol=1e-17)


@pytest.mark.parametrize("axis", list(AXES))
@pytest.mark.parametrize("rotation", [1, -1])
def test_rigid_rotation_gives_exact_pitch(axis, rotation):
    radii = [0.15, 0.2, 0.26]
    al = np.array([0.01, -0.02, 0.004])
    c = np.array([0.05, 0.06, 0.07])
    m, _, _ = _blade(radii, c, [20.0, -10.0, 60.0], rotation, [(np.zeros(3), al)], p=0.3, axis=axis)
    s = m.to_strips(pitch_axis=0.3)
    np.testing.assert_allclose(s.pitch[0], al, rtol=1e-12)
    np.testing.assert_allclose(s.plunge[0], 0.0, atol=1e-16)
    # about another axis the same rotation is a plunge (0.5 - 0.3) c alpha of that axis
    s2 = m.to_strips(pitch_axis=0.5)
    np.testing.assert_allclose(s2.pitch[0], al, rtol=1e-12)
    np.testing.assert_allclose(s2.plunge[0], 0.2 * c * al, rtol=1e-11, atol=1e-17)


def test_section_on_another_cylinder_converts_exactly():
    # sections at radii that are not the strip radii, one with its TE node on a different radius
    # than its LE; a motion linear in radius interpolates exactly to the strips
    radii = np.array([0.15, 0.19, 0.27])
    h0, h1, a0, a1 = 2e-3, 1e-2, 0.01, -0.03
    Rm = radii + 0.002                       # the section radius: the mean of its two nodes'
    m, _, _ = _blade(radii, 0.06, 45.0, 1, [(h0 + h1 * Rm, a0 + a1 * Rm)], p=0.5, te_radius_offset=0.004)
    np.testing.assert_allclose(m.section_radius, Rm, rtol=1e-15)
    r = np.array([0.16, 0.2, 0.22, 0.26])
    s = m.to_strips(radius=r, chord=0.06, stagger_deg=45.0, pitch_axis=0.5)
    np.testing.assert_allclose(s.plunge[0], h0 + h1 * r, rtol=1e-12)
    np.testing.assert_allclose(s.pitch[0], a0 + a1 * r, rtol=1e-12)
    # one section at a single radius far from the strip: exact with extrapolate (no variation)
    m1, _, _ = _blade([0.4], 0.06, 45.0, -1, [([1e-3], [0.02])], p=0.5)
    s1 = m1.to_strips(radius=[0.2], pitch_axis=0.5, extrapolate=True)
    assert s1.plunge[0, 0] == pytest.approx(1e-3, rel=1e-12)
    assert s1.pitch[0, 0] == pytest.approx(0.02, rel=1e-12)


def test_sign_conventions_by_hand():
    # rotation +1 about +x, flow +x: the TE lies against the rotation (theta < 0) -> stagger > 0
    c = np.array([[[0.2, 0.0, 0.0], [0.2, -0.1, 0.03]]])               # (r, theta_deg, axial)
    u = np.zeros((2, 1, 2, 3))
    u[0, 0, 1, 1] = 1e-4                                                # TE moves with the rotation
    u[1, 0, :, 1] = 1e-4                                                # the section moves with the rotation
    m = fe.FEModes(c, u, rotation=1, frame="cylindrical")
    L = math.hypot(0.03, 0.2 * math.radians(0.1))
    g = math.atan2(0.2 * math.radians(0.1), 0.03)
    assert m.section_stagger_deg[0] == pytest.approx(math.degrees(g), rel=1e-13)
    assert m.section_stagger_deg[0] > 0
    s = m.to_strips(pitch_axis=0.0)
    # TE towards -y: nose up, negative pitch alpha = -1e-4 cos(g) / L; LE fixed: no plunge
    assert s.pitch[0, 0] == pytest.approx(-1e-4 * math.cos(g) / L, rel=1e-12)
    assert s.plunge[0, 0] == pytest.approx(0.0, abs=1e-18)
    assert s.plunge[1, 0] == pytest.approx(-1e-4 * math.cos(g), rel=1e-12)
    # the other direction of rotation mirrors the stagger and the signs
    m2 = fe.FEModes(c, u, rotation=-1, frame="cylindrical")
    s2 = m2.to_strips(pitch_axis=0.0)
    assert m2.section_stagger_deg[0] == pytest.approx(-math.degrees(g), rel=1e-13)
    assert s2.plunge[1, 0] == pytest.approx(1e-4 * math.cos(g), rel=1e-12)


def test_ibpa_sign_from_harmonic_index():
    N = 24
    c = np.array([[[0.2, 0.0, 0.0], [0.2, -3.0, 0.03]]])
    u = np.ones((4, 1, 2, 3)) * 1e-3
    hi = [3, -3, 12, 27]
    for rot in (1, -1):
        m = fe.FEModes(c, u, rotation=rot, frame="cylindrical", harmonic_index=hi, n_blades=N)
        sigma = m.ibpa_deg
        np.testing.assert_array_equal(m.nodal_diameter, [3, 3, 12, 3])
        for n, sg in zip(hi, sigma):
            # library: blade m (at m s along eta = against the rotation) is sector k = -rot m and
            # leads blade 0 by m sigma; FE: sector k leads sector 0 by 2 pi k n / N
            for mb in range(1, 5):
                k = -rot * mb
                d = np.angle(np.exp(1j * (2 * np.pi * k * n / N - mb * np.deg2rad(sg))))
                assert abs(d) < 1e-12
            # forward (sigma > 0) = the crest moves with the rotation: phase w t + 2 pi k n / N = 0
            # at k = -w t N / (2 pi n), i.e. dk/dt has the sign of -n; with the rotation is +rot
            if n % (N // 2):
                assert (np.sign(-n) == rot) == (sg > 0)
        assert m.to_strips().ibpa_deg[2] == 180.0
    assert fe.FEModes(c, u, rotation=1, frame="cylindrical", harmonic_index=hi).ibpa_deg is None


# --------------------------------------------------------------------------- round trips
def _random_blade(seed, complex_=False, axis="y", rotation=-1):
    rng = np.random.default_rng(seed)
    radii = np.sort(rng.uniform(0.1, 0.3, 6))
    chord = rng.uniform(0.03, 0.08, 6)
    stagger = rng.uniform(-60, 60, 6)
    P = 3
    H = rng.normal(size=(P, 6)) * 1e-3
    A = rng.normal(size=(P, 6)) * 1e-2
    CW = rng.normal(size=(P, 6)) * 1e-4
    RD = rng.normal(size=(P, 6)) * 1e-3
    if complex_:
        H = H + 1j * rng.normal(size=(P, 6)) * 1e-3
        A = A + 1j * rng.normal(size=(P, 6)) * 1e-2
    m, _, _ = _blade(radii, chord, stagger, rotation, list(zip(H, A)), p=0.37, axis=axis, chordwise=CW, radial=RD)
    return m, radii, chord, stagger, H, A


@pytest.mark.parametrize("complex_", [False, True])
def test_round_trip_known_plunge_pitch(complex_):
    m, radii, chord, stagger, H, A = _random_blade(1, complex_)
    s = m.to_strips(radius=radii, chord=chord, stagger_deg=stagger, pitch_axis=0.37)
    assert s.is_complex == complex_
    np.testing.assert_allclose(s.plunge, H, rtol=1e-11, atol=1e-16)
    np.testing.assert_allclose(s.pitch, A, rtol=1e-11, atol=1e-15)
    ms = s.mode_shapes()
    assert ms.shape == (6, 2, 3)
    np.testing.assert_array_equal(ms[:, 0, :], s.plunge.T)
    np.testing.assert_array_equal(ms[:, 1, :], s.pitch.T)


@pytest.mark.parametrize("ext", ["csv", "npz"])
@pytest.mark.parametrize("complex_", [False, True])
def test_file_round_trip(tmp_path, ext, complex_):
    m, radii, chord, stagger, H, A = _random_blade(2, complex_, axis="z", rotation=1)
    m = fe.FEModes(m.coordinates, m.displacements, rotation=1, axial_axis="z", harmonic_index=[0, 5, -7],
                   frequency_hz=[100.0, 250.5, 900.25], n_blades=20, mode_labels=["1F", "1T", "2F"],
                   section_labels=[f"s{j}" for j in range(6)])
    path = tmp_path / f"modes.{ext}"
    fe.save_fe_modes(path, m)
    back = fe.load_fe_modes(path)
    np.testing.assert_array_equal(back.coordinates, m.coordinates)
    np.testing.assert_array_equal(back.displacements, m.displacements)
    assert back.is_complex == complex_
    assert back.mode_labels == ["1F", "1T", "2F"] and back.section_labels == m.section_labels
    np.testing.assert_array_equal(back.harmonic_index, [0, 5, -7])
    np.testing.assert_array_equal(back.frequency_hz, [100.0, 250.5, 900.25])
    assert back.n_blades == 20 and back.rotation == 1 and back.axial_axis == "z"
    s = back.to_strips(radius=radii, chord=chord, stagger_deg=stagger, pitch_axis=0.37)
    np.testing.assert_allclose(s.plunge, H, rtol=1e-11, atol=1e-16)
    np.testing.assert_allclose(s.pitch, A, rtol=1e-11, atol=1e-15)
    np.testing.assert_array_equal(s.frequency_hz, [100.0, 250.5, 900.25])
    np.testing.assert_allclose(s.ibpa_deg, [0.0, -90.0, 126.0], atol=1e-12)


def test_cylindrical_file_and_length_unit(tmp_path):
    # the same section written in cylindrical mm and in Cartesian m gives the same strips
    m, radii, chord, stagger, H, A = _random_blade(3)
    r, th, ax, ur, ut, ua = m._cylindrical()
    lines = ["# rotation = -1", "# length_unit = mm", "mode,section,edge,r,theta_deg,axial,ur,utheta,uaxial"]
    for k in range(m.n_modes):
        for j in range(m.n_sections):
            for e in range(2):
                vals = [r[j, e] * 1e3, math.degrees(th[j, e]), ax[j, e] * 1e3,
                        ur[k, j, e] * 1e3, ut[k, j, e] * 1e3, ua[k, j, e] * 1e3]
                lines.append(",".join([str(k + 1), str(j), ("LE", "TE")[e]] + [repr(float(v)) for v in vals]))
    p = tmp_path / "cyl.csv"
    p.write_text("\n".join(lines) + "\n")
    c = fe.load_fe_modes(p)
    assert c.frame == "cylindrical"
    s = c.to_strips(radius=radii, pitch_axis=0.37)
    np.testing.assert_allclose(s.plunge, H, rtol=1e-10, atol=1e-16)
    np.testing.assert_allclose(s.pitch, A, rtol=1e-10, atol=1e-15)


def test_complex_shapes_keep_their_phase():
    m, radii, chord, stagger, H, A = _random_blade(4, complex_=True)
    s = m.to_strips(radius=radii, pitch_axis=0.37)
    ph = np.exp(1j * 0.7)
    m2 = fe.FEModes(m.coordinates, m.displacements * ph, rotation=m.rotation, axial_axis=m.axial_axis)
    s2 = m2.to_strips(radius=radii, pitch_axis=0.37)
    np.testing.assert_allclose(s2.plunge, s.plunge * ph, rtol=1e-12, atol=1e-18)
    np.testing.assert_allclose(s2.pitch, s.pitch * ph, rtol=1e-12, atol=1e-17)
    # the real and the imaginary parts convert apart (a linear map)
    re_ = fe.FEModes(m.coordinates, m.displacements.real, rotation=m.rotation, axial_axis=m.axial_axis)
    im_ = fe.FEModes(m.coordinates, m.displacements.imag, rotation=m.rotation, axial_axis=m.axial_axis)
    sr, si = re_.to_strips(radius=radii, pitch_axis=0.37), im_.to_strips(radius=radii, pitch_axis=0.37)
    np.testing.assert_allclose(s.pitch, sr.pitch + 1j * si.pitch, rtol=1e-12, atol=1e-17)
    assert np.angle(s.pitch[0, 0]) == pytest.approx(np.angle(A[0, 0]), abs=1e-10)


def test_shapes_feed_rotor_strips():
    import turboflutter.flutter as fl

    m, radii, chord, stagger, H, A = _random_blade(5)
    s = m.to_strips(radius=radii, chord=chord, stagger_deg=stagger, pitch_axis=0.37)
    strips = fl.rotor_strips(radius=radii, span=np.full(6, 0.01), chord=chord, stagger_deg=stagger, n_blades=30,
                             inflow_mach=0.3, temperature=288.0, density=1.2, rpm=3000.0,
                             mode_shapes=s.mode_shapes(), pitch_axis=0.37)
    for j, st in enumerate(strips):
        np.testing.assert_allclose(st.mode_shape, np.vstack([H[:, j], A[:, j]]), rtol=1e-11, atol=1e-15)


# --------------------------------------------------------------------------- to_strips checks
def test_to_strips_checks():
    m, radii, chord, stagger, H, A = _random_blade(6)
    with pytest.raises(ValueError, match=r"radius\[0\] = 0.05 m lies outside the FE sections' radii"):
        m.to_strips(radius=[0.05])
    s = m.to_strips(radius=[radii[0] - 0.01], extrapolate=True)
    assert s.plunge.shape == (3, 1)
    with pytest.raises(ValueError, match=r"stagger_deg\[2\] = .* differs from the FE sections' stagger"):
        st = stagger.copy()
        st[2] += 8.0
        m.to_strips(radius=radii, stagger_deg=st)
    with pytest.raises(ValueError, match="check rotation"):
        m.to_strips(radius=radii[:1], stagger_deg=-stagger[0] if abs(stagger[0]) > 5 else 30.0 - 2 * stagger[0])
    with pytest.raises(ValueError, match=r"chord\[1\] = .* differs from the FE sections' chord"):
        c = chord.copy()
        c[1] *= 1.2
        m.to_strips(radius=radii, chord=c)
    # the checks can be switched off; then the plunge is normal to the given chord
    st = stagger + 8.0
    s = m.to_strips(radius=radii, stagger_deg=st, stagger_tol_deg=None, pitch_axis=0.37)
    g = np.deg2rad(st)
    t_y, t_x = s.plunge, s.chordwise
    s0 = m.to_strips(radius=radii, pitch_axis=0.37)
    g0 = np.deg2rad(stagger)
    # the same translation vector, seen in two frames
    np.testing.assert_allclose(-np.sin(g) * (np.cos(g0) * s0.chordwise - np.sin(g0) * s0.plunge)
                               + np.cos(g) * (np.sin(g0) * s0.chordwise + np.cos(g0) * s0.plunge), t_y,
                               rtol=1e-10, atol=1e-16)
    assert t_x.shape == t_y.shape
    with pytest.raises(ValueError, match=r"pitch_axis must be one value or one per strip \(6\), got 2"):
        m.to_strips(radius=radii, pitch_axis=[0.1, 0.2])
    with pytest.raises(ValueError, match=r"radius\[1\] must be finite and > 0 m"):
        m.to_strips(radius=[0.2, -1.0])


# --------------------------------------------------------------------------- malformed files
GOOD = """# rotation = +1
# n_blades = 12
mode,harmonic_index,frequency_hz,section,edge,x,y,z,ux,uy,uz
1,2,100.0,a,LE,0.0,0.2,0.0,0.0,0.0,1e-3
1,2,100.0,a,TE,0.03,0.2,-0.02,0.0,0.0,1e-3
1,2,100.0,b,LE,0.0,0.25,0.0,0.0,0.0,2e-3
1,2,100.0,b,TE,0.03,0.25,-0.02,0.0,0.0,2e-3
"""


def _write(tmp_path, text, name="m.csv"):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_good_csv_loads(tmp_path):
    m = fe.load_fe_modes(_write(tmp_path, GOOD))
    assert m.n_modes == 1 and m.n_sections == 2 and m.section_labels == ["a", "b"]
    assert m.ibpa_deg[0] == pytest.approx(-60.0)
    assert m.frequency_hz[0] == 100.0
    s = m.to_strips(radius=[0.22])
    assert s.plunge.shape == (1, 1) and np.isfinite(s.plunge).all()


@pytest.mark.parametrize("edit, pattern", [
    (lambda t: t.replace("# rotation = +1\n", ""), r"m\.csv: the direction of rotation is not given"),
    (lambda t: t.replace("+1", "2"), r"m\.csv: rotation must be \+1"),
    (lambda t: t.replace(",uz\n", ",uz,foo\n").replace("1e-3\n", "1e-3,0\n"), r"m\.csv: line 3: unknown column 'foo'"),
    (lambda t: t.replace(",edge", ",side"), r"m\.csv: line 3: unknown column 'side'|missing column 'edge'"),
    (lambda t: t.replace("0.0,0.25,0.0,0.0,0.0,2e-3", "0.0,0.25,abc,0.0,0.0,2e-3"),
     r"m\.csv: line 6: column 'z': expected a number, got 'abc'"),
    (lambda t: t.replace("0.03,0.25,-0.02,0.0,0.0,2e-3", "0.03,0.25,-0.02,0.0,nan,2e-3"),
     r"m\.csv: line 7: column 'uy': expected a finite number"),
    (lambda t: t.replace("b,TE", "b,LE"), r"m\.csv: line 7: mode '1', section 'b', edge 'LE' already given on line 6"),
    (lambda t: t.replace("b,TE", "b,XE"), r"m\.csv: line 7: column 'edge': expected LE or TE, got 'XE'"),
    (lambda t: t.replace("1,2,100.0,b,TE", "1,2,101.0,b,TE"), r"m\.csv: line 7: column 'frequency_hz': mode '1' has"),
    (lambda t: t.replace("1,2,100.0,b,TE", "1,2.5,100.0,b,TE"), r"m\.csv: line 7: column 'harmonic_index': expected an integer"),
    (lambda t: "\n".join(t.splitlines()[:-1]) + "\n", r"m\.csv: mode '1' .* has no TE row for section 'b'"),
    (lambda t: t + "1,2,100.0,c,LE,0.0,0.3,0.0,0,0,0\n1,2,100.0,c\n", r"m\.csv: line 9: expected 11 fields"),
    (lambda t: t.replace("# n_blades = 12", "# n_blade = 12"), r"m\.csv: line 2: unknown metadata key 'n_blade'"),
    (lambda t: t.replace("# n_blades = 12", "# n_blades = twelve"), r"m\.csv: n_blades must be an integer >= 1"),
    (lambda t: t.replace("0.03,0.25,-0.02", "-0.03,0.25,-0.02"),
     r"m\.csv: section 'b' \(lines 6 and 7\): its leading edge lies downstream"),
    (lambda t: t.replace("0.03,0.25,-0.02", "0.0,0.25,-0.02"),
     r"m\.csv: section 'b' \(lines 6 and 7\): .* same axial position"),
    (lambda t: t.replace("0.0,0.25,0.0,0.0", "0.0,0.0,0.0,0.0"), r"m\.csv: section 'b' .* lies on the axis"),
    (lambda t: t.replace("0.25", "0.2"), r"m\.csv: section 'a' .* and section 'b' .* are at the same radius"),
    (lambda t: t.replace("mode,", "mode,nodal_diameter,").replace("1,2,", "1,2,2,"),
     r"m\.csv: line 3: give harmonic_index or nodal_diameter, not both"),
    (lambda t: t.replace(",ux,uy,uz", ",ux,uy,uz,ux_im").replace("e-3\n", "e-3,0\n"),
     r"m\.csv: line 3: imaginary parts need all three"),
    (lambda t: t.replace("mode,", "mode,r,").replace("1,2,", "1,0.2,2,"), r"m\.csv: line 3: columns of both frames"),
    (lambda t: "# rotation = +1\n", r"m\.csv: no header row"),
    (lambda t: t.split("1,2")[0], r"m\.csv: no data rows"),
])
def test_malformed_csv(tmp_path, edit, pattern):
    p = _write(tmp_path, edit(GOOD))
    with pytest.raises(ValueError, match=pattern):
        fe.load_fe_modes(p)


def test_csv_coordinates_must_agree_between_modes(tmp_path):
    text = GOOD + "2,2,200.0,a,LE,0.0,0.2,0.0,0,0,1\n2,2,200.0,a,TE,0.031,0.2,-0.02,0,0,1\n" \
                  "2,2,200.0,b,LE,0.0,0.25,0.0,0,0,1\n2,2,200.0,b,TE,0.03,0.25,-0.02,0,0,1\n"
    with pytest.raises(ValueError, match=r"m\.csv: line 9: the coordinates of section 'a' TE differ from line 5"):
        fe.load_fe_modes(_write(tmp_path, text))


def test_rotation_argument_and_conflict(tmp_path):
    p = _write(tmp_path, GOOD.replace("# rotation = +1\n", ""))
    assert fe.load_fe_modes(p, rotation=-1).rotation == -1
    with pytest.raises(ValueError, match=r"rotation = -1 given, but the file says rotation = '\+1'"):
        fe.load_fe_modes(_write(tmp_path, GOOD, "g.csv"), rotation=-1)
    assert fe.load_fe_modes(_write(tmp_path, GOOD, "h.csv"), rotation=1).rotation == 1


def test_bad_paths(tmp_path):
    with pytest.raises(ValueError, match=r"must end in \.csv or \.npz"):
        fe.load_fe_modes(tmp_path / "m.txt")
    with pytest.raises(ValueError, match="no such file"):
        fe.load_fe_modes(tmp_path / "missing.csv")
    with pytest.raises(ValueError, match="not a readable .npz"):
        fe.load_fe_modes(_write(tmp_path, "not a zip", "bad.npz"))
    m = fe.load_fe_modes(_write(tmp_path, GOOD))
    with pytest.raises(ValueError, match=r"must end in \.csv or \.npz"):
        fe.save_fe_modes(tmp_path / "m.json", m)
    with pytest.raises(ValueError, match="modes must be a turboflutter.fe.FEModes"):
        fe.save_fe_modes(tmp_path / "m2.csv", {"a": 1})


def _npz(tmp_path, name="m.npz", **kw):
    base = dict(coordinates=np.array([[[0.0, 0.2, 0.0], [0.03, 0.2, -0.02]]]),
                displacements=np.zeros((2, 1, 2, 3)), rotation=np.array(1))
    base.update(kw)
    base = {k: v for k, v in base.items() if v is not None}
    p = tmp_path / name
    np.savez(p, **base)
    return p


def test_npz_loads_and_malformed(tmp_path):
    m = fe.load_fe_modes(_npz(tmp_path))
    assert m.n_modes == 2 and m.rotation == 1
    cases = [
        (dict(rotation=None), r"m\.npz: missing key 'rotation'"),
        (dict(coordinates=None), r"m\.npz: missing key 'coordinates'"),
        (dict(extra=np.array(1.0)), r"m\.npz: unknown key 'extra'"),
        (dict(displacements=np.zeros((2, 2, 2, 3))), r"m\.npz: displacements must have shape \(n_modes, 1, 2, 3\)"),
        (dict(coordinates=np.zeros((1, 3, 3))), r"m\.npz: coordinates must be real with shape \(n_sections, 2, 3\)"),
        (dict(displacements=np.full((2, 1, 2, 3), np.nan)), r"m\.npz: displacements\[0, 0, 0, 0\] must be finite"),
        (dict(frequency_hz=np.array([100.0])), r"m\.npz: frequency_hz must have shape \(2,\)"),
        (dict(frequency_hz=np.array([100.0, -1.0])), r"m\.npz: frequency_hz\[1\] must be finite and > 0 Hz"),
        (dict(harmonic_index=np.array([1.5, 2.0])), r"m\.npz: harmonic_index must be integers"),
        (dict(nodal_diameter=np.array([1, -2])), r"m\.npz: nodal_diameter\[1\] must be >= 0"),
        (dict(frame=np.array("polar")), r"m\.npz: frame must be 'cartesian' or 'cylindrical'"),
        (dict(axial_axis=np.array("w")), r"m\.npz: axial_axis must be one of"),
        (dict(format=np.array("other")), r"m\.npz: key 'format' must be 'turboflutter-fe-modes'"),
        (dict(version=np.array(2)), r"m\.npz: key 'version'"),
        (dict(rotation=np.array([1, -1])), r"m\.npz: key 'rotation' must be a single value"),
        (dict(mode_labels=np.array(["a", "a"])), r"m\.npz: mode_labels must be unique"),
        (dict(displacements=np.array([[[["a"] * 3] * 2]])), r"m\.npz: key 'displacements' must hold numbers"),
    ]
    for i, (kw, pattern) in enumerate(cases):
        p = _npz(tmp_path, f"m.npz", **kw)
        with pytest.raises(ValueError, match=pattern):
            fe.load_fe_modes(p)


def test_select_modes_of_one_nodal_diameter():
    c = np.array([[[0.2, 0.0, 0.0], [0.2, -3.0, 0.03]]])
    u = np.arange(4)[:, None, None, None] * np.ones((4, 1, 2, 3)) * 1e-3
    m = fe.FEModes(c, u, rotation=1, frame="cylindrical", harmonic_index=[1, 2, -1, 2], n_blades=8,
                   mode_labels=["a", "b", "c", "d"], frequency_hz=[1.0, 2.0, 3.0, 4.0])
    s = m.to_strips()
    one = s.select(s.nodal_diameter == 1)
    assert one.mode_labels == ["a", "c"] and one.n_modes == 2
    np.testing.assert_array_equal(one.plunge, s.plunge[[0, 2]])
    np.testing.assert_array_equal(one.frequency_hz, [1.0, 3.0])
    np.testing.assert_allclose(one.ibpa_deg, [-45.0, 45.0])
    assert s.select(["d"]).plunge[0, 0] == s.plunge[3, 0]
    with pytest.raises(ValueError, match="unknown mode label 'x'"):
        s.select(["x"])
    with pytest.raises(ValueError, match=r"mode indices must be in \[0, 3\]"):
        s.select([4])
