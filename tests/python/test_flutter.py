"""Tests of turboflutter.flutter (p-k flutter eigenvalues) with independently computed expectations."""

import itertools

import numpy as np
import pytest
from scipy import linalg, optimize, special

import turboflutter as tf
import turboflutter.flutter as fl


# --------------------------------------------------------------------------------------------
# Classical typical section, written here in Theodorsen's notation (h down, alpha nose up about
# the elastic axis at a*b aft of mid-chord), independent of the library.
# --------------------------------------------------------------------------------------------
B, A, XA, R2, MU, SIG, WA, RHO = 0.5, -0.2, 0.1, 0.24, 20.0, 0.4, 60.0, 1.225
MASS = MU * np.pi * RHO * B * B


def theodorsen(k):
    h0, h1 = special.hankel2(0, k), special.hankel2(1, k)
    return h1 / (h1 + 1j * h0)


def section_matrix(k):
    """Z / w^2 - K Y for unit harmonic h, alpha at U = w b / k (w = 1)."""
    w, U, C = 1.0, B / k, theodorsen(k)
    cols = []
    for h, al in ((1.0, 0.0), (0.0, 1.0)):
        hd, hdd, ad, add = 1j * w * h, -w * w * h, 1j * w * al, -w * w * al
        circ = hd + U * al + B * (0.5 - A) * ad
        L = np.pi * RHO * B * B * (hdd + U * ad - B * A * add) + 2 * np.pi * RHO * U * B * C * circ
        Mea = (np.pi * RHO * B * B * (B * A * hdd - U * B * (0.5 - A) * ad - B * B * (1 / 8 + A * A) * add)
               + 2 * np.pi * RHO * U * B * B * (A + 0.5) * C * circ)
        cols.append([L, -Mea])
    aero = np.array(cols).T
    S, I = MASS * XA * B, MASS * R2 * B * B
    return -np.array([[MASS, S], [S, I]]) + aero


def classical_flutter():
    I = MASS * R2 * B * B
    kh, ka = MASS * (SIG * WA) ** 2, I * WA * WA

    def roots(k):
        Bm = section_matrix(k)
        y = np.roots([kh * ka, kh * Bm[1, 1] + ka * Bm[0, 0], np.linalg.det(Bm)])
        return y[np.argsort(-y.real)]

    ks = np.linspace(3.0, 0.05, 3000)
    im = np.array([roots(k).imag for k in ks])
    for j in range(2):
        idx = np.where(np.sign(im[:-1, j]) != np.sign(im[1:, j]))[0]
        idx = [i for i in idx if roots(ks[i])[j].real > 0]
        if idx:
            i = idx[0]
            k = optimize.brentq(lambda kk: roots(kk)[j].imag, ks[i + 1], ks[i], xtol=1e-14)
            w = 1 / np.sqrt(roots(k)[j].real)
            return w * B / k, w
    raise AssertionError("no flutter point found")


def section_model(U, gap_chord=1e4, mach=0.0):
    S, I = MASS * XA * B, MASS * R2 * B * B
    s = fl.Strip(chord=2 * B, span=1.0, gap_chord=gap_chord, stagger_deg=0.0, mach=mach, velocity=U, density=RHO,
                 mode_shape=np.eye(2), pitch_axis=0.5 * (1 + A))
    return fl.BladeModel(mass=[[MASS, S], [S, I]], stiffness=np.diag([MASS * (SIG * WA) ** 2, I * WA * WA]),
                         strips=[s])


@pytest.fixture(scope="module")
def flutter_point():
    return classical_flutter()


def test_typical_section_theodorsen_flutter_speed(flutter_point):
    U_f, w_f = flutter_point
    b = fl.flutter_boundary(section_model(U_f), [0.6, 0.9, 1.02], ibpa_deg=180.0, parameter="velocity_scale",
                            aero="theodorsen", xtol=1e-10)
    assert b.converged, b.message
    c = [x for x in b.crossings if x.direction == 1][0]
    assert c.parameter == pytest.approx(1.0, rel=1e-6)
    assert c.eigenvalue.imag == pytest.approx(w_f, rel=1e-6)
    assert b.critical_parameter == pytest.approx(1.0, rel=1e-6)


def test_typical_section_with_cascade_solver_large_gap(flutter_point):
    """LINSUB at s/c = 1000, M = 0, sigma = 180 deg is the isolated plate to O((c/s)^2)."""
    U_f, w_f = flutter_point
    for f in (0.95, 1.02):  # above ~1.05 U_F the plunge branch of this section becomes non-oscillatory
        r_lin = fl.pk(section_model(f * U_f, gap_chord=1000.0), ibpa_deg=180.0)
        r_th = fl.pk(section_model(f * U_f), ibpa_deg=180.0, aero="theodorsen")
        assert r_lin.all_converged and r_th.all_converged
        np.testing.assert_allclose(r_lin.eigenvalues, r_th.eigenvalues, rtol=2e-5)
        n_unstable = int((r_lin.eigenvalues.real > 0).sum())
        assert n_unstable == (0 if f < 1 else 1)


def test_aero_off_roots_are_structural():
    rng = np.random.default_rng(3)
    Q = linalg.qr(rng.normal(size=(3, 3)))[0]
    M = Q.T @ np.diag([1.0, 2.0, 0.5]) @ Q
    K = Q.T @ np.diag([1e4, 5e4, 9e4]) @ Q
    C = 0.01 * K / 100.0
    M, K = 0.5 * (M + M.T), 0.5 * (K + K.T)
    s = fl.Strip(chord=0.1, span=0.2, gap_chord=1.0, stagger_deg=30, mach=0.5, velocity=100, density=1.2,
                 mode_shape=rng.normal(size=(2, 3)))
    r = fl.pk(fl.BladeModel(mass=M, stiffness=K, damping=C, strips=[s]), ibpa_deg=[-90, 0, 45], aero="none")
    # independent: generalized eigenproblem of the first-order form
    Z, I3 = np.zeros((3, 3)), np.eye(3)
    ev = linalg.eigvals(np.block([[Z, I3], [-K, -C]]), np.block([[I3, Z], [Z, M]]))
    ev = np.sort_complex(ev[ev.imag > 0])
    ev = ev[np.argsort(ev.imag)]
    for i in range(3):
        np.testing.assert_allclose(r.eigenvalues[i], ev, rtol=1e-10)
    assert (r.iterations == 1).all()


def two_mode_model(order=None):
    strips = []
    for j in range(4):
        strips.append(fl.Strip(chord=0.05 + 0.005 * j, span=0.01, gap_chord=0.9 + 0.05 * j, stagger_deg=40 + 2 * j,
                               mach=0.5 + 0.03 * j, velocity=170 + 10 * j, density=1.0,
                               mode_shape=[[0.1 + 0.3 * j, 0.01 * j], [0.02 * j, 0.2 + 0.25 * j]], pitch_axis=0.45))
    if order is not None:
        strips = [strips[i] for i in order]
    M = np.array([[0.02, 0.001], [0.001, 0.004]])
    K = np.diag([0.02 * (2 * np.pi * 400) ** 2, 0.004 * (2 * np.pi * 1100) ** 2])
    return fl.BladeModel(mass=M, stiffness=K, strips=strips)


def synthetic(index, lam, sigma_deg):
    """Cheap IBPA-dependent provider (Theodorsen times a smooth IBPA factor)."""
    f = 1.0 + 0.3 * np.exp(1j * np.deg2rad(sigma_deg))
    return fl.theodorsen_coefficients(lam, 0.45) * f


def test_invariance_to_ibpa_and_strip_order():
    ib = np.array([-150.0, -60.0, 0.0, 30.0, 120.0])
    r1 = fl.pk(two_mode_model(), ibpa_deg=ib, aero=synthetic)
    perm = [2, 0, 3, 1]
    r2 = fl.pk(two_mode_model(order=perm), ibpa_deg=ib[::-1], aero=synthetic, threads=2)
    assert r1.all_converged and r2.all_converged
    np.testing.assert_allclose(r1.eigenvalues, r2.eigenvalues[::-1], rtol=1e-10)
    np.testing.assert_allclose(r1.reduced_frequency[:, :, perm], r2.reduced_frequency[::-1], rtol=1e-9)


def test_callback_matches_builtin_and_result_shapes():
    m = two_mode_model()
    r1 = fl.pk(m, ibpa_deg=[0.0, 90.0], aero="theodorsen")
    r2 = fl.pk(m, ibpa_deg=[0.0, 90.0], aero=lambda i, lam, s: fl.theodorsen_coefficients(lam, 0.45))
    np.testing.assert_allclose(r1.eigenvalues, r2.eigenvalues, rtol=1e-12)
    assert r1.eigenvalues.shape == (2, 2) and r1.eigenvalues.dtype == complex
    assert r1.reduced_frequency.shape == (2, 2, 4)
    assert r1.eigenvectors.shape == (2, 2, 2)
    assert r1.converged.dtype == bool and r1.iterations.shape == (2, 2)
    assert (r1.eigenvalues.imag > 0).all()
    np.testing.assert_allclose(r1.damping_ratio, -r1.eigenvalues.real / np.abs(r1.eigenvalues))
    np.testing.assert_allclose(r1.frequency_hz, r1.eigenvalues.imag / (2 * np.pi))
    # per-strip lambda = Im(s) c / V to the iteration tolerance
    c = np.array([s.chord for s in m.strips])
    v = np.array([s.velocity for s in m.strips])
    np.testing.assert_allclose(r1.reduced_frequency, r1.eigenvalues.imag[:, :, None] * c / v, rtol=1e-7)


def test_generalized_force_formula():
    """A = sum span U^T Q U with f = rho V c (C00 h_dot + C01 V alpha), m = rho V c^2 (...)."""
    m = two_mode_model()
    w, sig = 2 * np.pi * 500.0, 30.0
    A = fl.generalized_aero_force(m, w, sig, aero=synthetic)
    ref = np.zeros((2, 2), complex)
    for j, s in enumerate(m.strips):
        lam = w * s.chord / s.velocity
        C = synthetic(j, lam, sig)
        U = s.mode_shape
        for p in range(2):
            h, al = U[:, p]
            f = s.density * s.velocity * s.chord * (C[0, 0] * 1j * w * h + C[0, 1] * s.velocity * al)
            mo = s.density * s.velocity * s.chord ** 2 * (C[1, 0] * 1j * w * h + C[1, 1] * s.velocity * al)
            ref[:, p] += s.span * (U[0, :] * f + U[1, :] * mo)
    np.testing.assert_allclose(A, ref, rtol=1e-12)


def test_start_frequencies_at_the_roots_converge_at_once():
    m = two_mode_model()
    ib = np.array([-120.0, 0.0, 45.0, 170.0])
    ref = fl.pk(m, ibpa_deg=ib, aero=synthetic, track=False)
    assert ref.all_converged
    # started at its own converged frequencies every root converges in one eigen-solve
    r = fl.pk(m, ibpa_deg=ib, aero=synthetic, track=False, start_frequency_hz=ref.frequency_hz)
    assert r.all_converged
    assert (r.iterations == 1).all()
    np.testing.assert_allclose(r.eigenvalues, ref.eigenvalues, rtol=1e-8)
    # NaN keeps the default start: identical to no start at all
    r2 = fl.pk(m, ibpa_deg=ib, aero=synthetic, track=False, start_frequency_hz=np.full((4, 2), np.nan))
    np.testing.assert_array_equal(r2.eigenvalues, ref.eigenvalues)
    with pytest.raises(ValueError, match=r"start_frequency_hz must have shape \(n_ibpa, P\) = \(4, 2\)"):
        fl.pk(m, ibpa_deg=ib, aero=synthetic, start_frequency_hz=np.ones((3, 2)))
    with pytest.raises(ValueError, match=r"start_frequency_hz\[1, 0\] must be > 0 .*got -1$"):
        fl.pk(m, ibpa_deg=ib, aero=synthetic, start_frequency_hz=[[np.nan] * 2, [-1.0, np.nan], [np.nan] * 2, [np.nan] * 2])
    with pytest.raises(ValueError, match="must have shape"):
        fl.pk(m, ibpa_deg=ib, aero=synthetic, start_frequency_hz=np.ones(8))
    # the C++ check behind it (radians per second)
    with pytest.raises(ValueError, match="start_frequency must have shape"):
        fl._c.pk(m._c, list(np.deg2rad(ib)), aero=None, start_frequency=np.ones((3, 2)))


def test_non_convergence_is_reported():
    r = fl.pk(two_mode_model(), ibpa_deg=[0.0], aero=synthetic, max_iter=1)
    assert not r.all_converged
    assert not r.converged.any()
    assert "not converged" in r.messages[0][0]


@pytest.mark.parametrize("field,value,match", [
    ("mach", 1.0, "mach"), ("velocity", 0.0, "velocity"), ("velocity", -5.0, "velocity"),
    ("density", np.nan, "density"), ("chord", np.inf, "chord"), ("span", 0.0, "span"),
])
def test_invalid_strip_names_field(field, value, match):
    kw = dict(chord=0.1, span=0.1, gap_chord=1.0, stagger_deg=10, mach=0.5, velocity=100, density=1.2,
              mode_shape=np.eye(2))
    kw[field] = value
    with pytest.raises(ValueError, match=f"strip.{match}"):
        fl.Strip(**kw)


def test_invalid_model_names_strip_and_field():
    good = fl.Strip(chord=0.1, span=0.1, gap_chord=1.0, stagger_deg=10, mach=0.5, velocity=100, density=1.2,
                    mode_shape=np.eye(2))
    bad = fl.Strip(chord=0.1, span=0.1, gap_chord=1.0, stagger_deg=10, mach=0.5, velocity=100, density=1.2,
                   mode_shape=np.ones((2, 3)))
    with pytest.raises(ValueError, match=r"strips\[1\]\.mode_shape must be 2 x P = 2 x 2"):
        fl.BladeModel(mass=np.eye(2), stiffness=np.eye(2), strips=[good, bad])
    with pytest.raises(ValueError, match="mass must be symmetric"):
        fl.BladeModel(mass=[[1, 0.5], [0, 1]], stiffness=np.eye(2), strips=[good])
    with pytest.raises(ValueError, match="mass must be positive definite"):
        fl.BladeModel(mass=[[1, 0], [0, -1]], stiffness=np.eye(2), strips=[good])
    with pytest.raises(ValueError, match="stiffness must be P x P"):
        fl.BladeModel(mass=np.eye(2), stiffness=np.eye(3), strips=[good])
    with pytest.raises(ValueError, match="tol"):
        fl.pk(fl.BladeModel(mass=np.eye(2), stiffness=np.eye(2), strips=[good]), 0.0, tol=2.0)


def test_rotor_strips_velocity_triangle():
    """Eq. 6.5 equals |absolute velocity - blade velocity| of the velocity triangle."""
    radius = np.array([0.09, 0.1, 0.11])
    beta = 12.0
    strips = fl.rotor_strips(radius=radius, span=[0.01] * 3, chord=0.03, stagger_deg=[40, 45, 50], n_blades=20,
                             inflow_mach=0.45, temperature=290.0, density=1.1, rpm=15000, flow_angle_deg=beta,
                             mode_shapes=np.ones((3, 2, 1)))
    a = np.sqrt(1.4 * 287.0 * 290.0)
    v_in = 0.45 * a
    om = 15000 * 2 * np.pi / 60
    for s, r, g in zip(strips, radius, [40, 45, 50]):
        rel = np.array([v_in * np.cos(np.deg2rad(beta)), v_in * np.sin(np.deg2rad(beta)) - om * r])
        assert s.velocity == pytest.approx(np.linalg.norm(rel), rel=1e-12)
        assert s.mach == pytest.approx(np.linalg.norm(rel) / a, rel=1e-12)
        assert s.gap_chord == pytest.approx(2 * np.pi * r / 20 / 0.03, rel=1e-12)
        phi = np.degrees(np.arctan2(-rel[1], rel[0]))  # relative flow angle from the axis
        assert s.incidence_deg == pytest.approx(phi - g, abs=1e-10)
    with pytest.raises(ValueError, match="station 2"):
        fl.rotor_strips(radius=radius, span=[0.01] * 3, chord=0.03, stagger_deg=45, n_blades=20, inflow_mach=0.6,
                        temperature=290.0, density=1.1, rpm=24500, mode_shapes=np.ones((3, 2, 1)))


def test_structural_table_interpolation():
    K0, K1 = np.diag([1e3, 4e3]), np.diag([2e-5, 1e-6])
    t = fl.StructuralTable(rpm=[0, 8000, 16000], mass=np.eye(2),
                           stiffness=[K0 + r * r * K1 for r in (0, 8000, 16000)])
    m, k, d = t.at(12345.0)
    np.testing.assert_allclose(k, K0 + 12345.0 ** 2 * K1, rtol=1e-12)
    assert d is None
    with pytest.raises(ValueError, match="rpm"):
        t.at(17000)


def test_tracking_keeps_curves_continuous_through_a_frequency_crossing():
    """Two aerodynamically uncoupled modes (each moves its own strip): mode 0's frequency is swept
    through mode 1's; sorting by frequency would swap the labels, MAC tracking must not."""
    def build(f0):
        s0 = fl.Strip(chord=0.1, span=0.1, gap_chord=1.0, stagger_deg=0, mach=0.3, velocity=100, density=0.5,
                      mode_shape=[[1.0, 0.0], [0.0, 0.0]], pitch_axis=0.5)
        s1 = fl.Strip(chord=0.1, span=0.1, gap_chord=1.0, stagger_deg=0, mach=0.3, velocity=100, density=0.5,
                      mode_shape=[[0.0, 0.0], [0.0, 1.0]], pitch_axis=0.5)
        M = np.diag([1.0, 0.01])
        K = np.diag([(2 * np.pi * f0) ** 2, 0.01 * (2 * np.pi * 100.0) ** 2])
        return fl.BladeModel(mass=M, stiffness=K, strips=[s0, s1])

    values = np.linspace(60.0, 140.0, 17)
    b = fl.flutter_boundary(build, values, ibpa_deg=[0.0], aero="theodorsen")
    f = np.array([r.frequency_hz[0] for r in b.sweep])  # (n, 2)
    v = np.array([np.abs(r.eigenvectors[0]) for r in b.sweep])  # (n, 2, 2)
    assert f[0, 0] < f[0, 1] and f[-1, 0] > f[-1, 1]  # the frequencies do cross
    assert np.all(np.diff(f[:, 0]) > 0)  # tracked mode 0 rises monotonically through mode 1
    assert np.all(np.abs(np.diff(f[:, 1])) < 2.0)  # mode 1 stays near 100 Hz
    assert np.all(v[:, 0, 0] > 0.999) and np.all(v[:, 1, 1] > 0.999)  # eigenvectors keep their identity


def test_mac_and_assignment():
    rng = np.random.default_rng(0)
    for n in (2, 3, 4):
        S = rng.random((n, n))
        best = max(itertools.permutations(range(n)), key=lambda p: sum(S[i, p[i]] for i in range(n)))
        from turboflutter._core import flutter as core
        perm = core.assign_max(S)
        assert sum(S[i, perm[i]] for i in range(n)) == pytest.approx(sum(S[i, best[i]] for i in range(n)))
    a = rng.normal(size=3) + 1j * rng.normal(size=3)
    assert fl.mac(a, (2 - 1j) * a) == pytest.approx(1.0)
    assert fl.mac([1, 0], [0, 1]) == 0.0


def test_plots(tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    from turboflutter import plot

    r = fl.pk(two_mode_model(), ibpa_deg=np.arange(-180, 180, 45.0), aero=synthetic)
    fig = plot.damping_ratio_vs_ibpa(r, path=tmp_path / "d.png", mode_labels=["b", "t"],
                                     reference={"ibpa_deg": [0.0], "eigenvalues": [[-1 + 2500j, -2 + 7000j]]})
    assert (tmp_path / "d.png").stat().st_size > 0 and fig.axes
    plot.root_locus(r, path=tmp_path / "r.png", separate_modes=True)
    b = fl.flutter_boundary(two_mode_model(), [0.8, 1.0, 1.2], ibpa_deg=np.arange(-180, 180, 90.0),
                            parameter="density_scale", aero=synthetic)
    plot.stability_map(b.parameter, b.sweep, path=tmp_path / "m.png", parameter_label="density scale")
    assert (tmp_path / "r.png").exists() and (tmp_path / "m.png").exists()
    with pytest.raises(ValueError, match="mode_labels"):
        plot.damping_ratio_vs_ibpa(r, mode_labels=["only one"])


def test_mistuned_tuned_equals_per_ibpa():
    m = two_mode_model()
    n = 4
    r = fl.pk(m, ibpa_deg=360.0 * np.arange(n) / n, aero=synthetic)
    t = fl.mistuned_pk(m, n_blades=n, aero=synthetic, threads=2)
    assert t.all_converged, t.message
    exp = np.sort_complex(r.eigenvalues.ravel())
    got = np.sort_complex(t.eigenvalues)
    exp, got = exp[np.argsort(exp.imag)], got[np.argsort(got.imag)]
    np.testing.assert_allclose(got, exp, rtol=1e-8)
    mt = fl.mistuned_pk(m, stiffness_mistuning=[0.02, -0.02, 0.03, -0.03], aero=synthetic)
    assert mt.all_converged and mt.eigenvalues.shape == (8,) and mt.eigenvectors.shape == (8, 8)
    with pytest.raises(ValueError, match="exactly one"):
        fl.mistuned_pk(m, n_blades=3, stiffness_mistuning=[0.1])


def rotor_blade_with_table():
    """A two-strip RotorBlade whose structure is a table over 10000-20000 rpm with stiffness
    K0 + rpm^2 K1; returns (blade, K0, K1, the rotor_strips arguments at 15000 rpm)."""
    rpm = [10000.0, 20000.0]
    K0, K1 = np.diag([1e3, 8e3]), np.diag([1e-5, 2e-5])
    table = fl.StructuralTable(rpm=rpm, mass=np.diag([0.01, 0.001]), stiffness=[K0 + r * r * K1 for r in rpm])
    kw = dict(radius=[0.1, 0.12], span=[0.02, 0.02], chord=0.03, stagger_deg=45.0, n_blades=20, inflow_mach=0.4,
              temperature=290.0, density=1.2, rpm=15000.0, mode_shapes=np.tile(np.eye(2), (2, 1, 1)))
    return fl.RotorBlade(structure=table, **kw), K0, K1, kw


def test_rotor_blade_follows_rpm_and_boundary_callback(flutter_point):
    blade, K0, K1, kw = rotor_blade_with_table()
    m = blade.model(rpm=17000.0)
    np.testing.assert_allclose(m.stiffness, K0 + 17000.0 ** 2 * K1, rtol=1e-12)
    ref = fl.rotor_strips(**{**kw, "rpm": 17000.0})
    assert [s.mach for s in m.strips] == pytest.approx([s.mach for s in ref], rel=1e-14)
    b = fl.flutter_boundary(blade, [11000.0, 15000.0, 19000.0], ibpa_deg=[0.0, 90.0], parameter="rpm",
                            aero=synthetic, threads=2)
    assert len(b.sweep) == 3 and b.sweep[0].eigenvalues.shape == (2, 2)
    with pytest.raises(ValueError, match="parameter"):
        fl.flutter_boundary(blade, [11000.0, 15000.0], ibpa_deg=0.0, parameter="velocity_scale", aero=synthetic)
    # user callback: the typical section rebuilt at each speed
    U_f, w_f = flutter_point
    cb = fl.flutter_boundary(lambda u: section_model(u), [0.6 * U_f, 0.9 * U_f, 1.02 * U_f], ibpa_deg=180.0,
                             aero="theodorsen", xtol=1e-10)
    assert cb.critical_parameter == pytest.approx(U_f, rel=1e-6)


def test_tracking_does_not_depend_on_the_modal_scaling():
    # bending fixed at 800 Hz, torsion swept through it: the torsion coordinate scaled by g
    # describes the same physics for every g, so the tracked curves must be the same (the
    # mass-weighted MAC; the plain MAC of the modal vectors swaps the modes at the crossing for
    # g = 1e-3 and 1e5)
    def run(g):
        def mk(ft):
            m = np.diag([1.0, 1e-4 * g * g])
            k = np.diag([(2 * np.pi * 800) ** 2, 1e-4 * g * g * (2 * np.pi * ft) ** 2])
            s = fl.Strip(chord=0.03, span=0.02, gap_chord=0.9, stagger_deg=45, mach=0.6, velocity=200, density=1.0,
                         mode_shape=np.diag([1.0, g]), pitch_axis=0.5)
            return fl.BladeModel(mass=m, stiffness=k, strips=[s])

        values = np.linspace(705.0, 895.0, 12)
        b = fl.flutter_boundary(mk, values, [0.0])
        return values, np.array([r.frequency_hz[0] for r in b.sweep])  # (12, P)

    values, f1 = run(1.0)
    # mode 0 started as the torsion mode (705 Hz < 800 Hz) and follows it through the crossing
    assert np.all(np.abs(f1[:, 0] - values) < 0.02 * values)
    assert np.all(np.abs(f1[:, 1] - 800.0) < 16.0)
    for g in (1e-3, 1e5):
        _, fg = run(g)
        np.testing.assert_allclose(fg, f1, rtol=1e-9)


def test_beyond_the_flutter_speed_the_unstable_root_is_found_when_the_other_pair_is_real(flutter_point):
    # at 1.3 U_F the plunge branch of this section is non-oscillatory (a real pair): the
    # oscillatory (unstable) root must still be found, the branch without a root reported
    U_f, _ = flutter_point
    m = section_model(1.3 * U_f)
    # independent plain p-k fixed point (numpy eigenvalues of the textbook state matrix)
    M, K = np.asarray(m._c.structure.mass), np.asarray(m._c.structure.stiffness)
    Mi = np.linalg.inv(M)
    w = WA
    for _ in range(200):
        a = fl.generalized_aero_force(m, w, 180.0, aero="theodorsen")
        S = np.block([[np.zeros((2, 2)), np.eye(2)], [-Mi @ (K - a.real), Mi @ (a.imag / w)]])
        e = np.linalg.eigvals(S)
        osc = e[e.imag > 1e-9 * abs(e)]
        best = osc[np.argmax(osc.real)]  # the flutter branch
        if abs(best.imag - w) <= 1e-12 * w:
            break
        w = best.imag
    expected = best
    assert osc.size == 1  # at the converged frequency the other pair is real
    assert expected.real > 0  # beyond the flutter point
    for selection in ("frequency", "mac"):
        r = fl.pk(m, ibpa_deg=180.0, aero="theodorsen", selection=selection)
        ok = np.flatnonzero(r.converged[0])
        assert ok.size == 1, r.message
        assert r.eigenvalues[0, ok[0]] == pytest.approx(expected, rel=1e-7)
        other = 1 - ok[0]
        assert not r.converged[0, other] and "oscillatory" in r.messages[0][other]
        assert not r.all_converged


def test_invalid_python_arguments_raise_value_error_naming_the_field():
    kw = dict(chord=0.1, span=0.1, gap_chord=1.0, stagger_deg=10, mach=0.5, velocity=100, density=1.2,
              mode_shape=np.eye(2))
    for field, value, match in [("chord", None, "strip.chord"), ("stagger_deg", 90.0, r"strip.stagger_deg .*\(-90, 90\)"),
                                ("mode_shape", np.eye(2) * (1 + 1j), "strip.mode_shape must be real"),
                                ("density", "dense", "strip.density")]:
        bad = dict(kw, **{field: value})
        with pytest.raises(ValueError, match=match):
            fl.Strip(**bad)
    good = fl.Strip(**kw)
    with pytest.raises(ValueError, match="strips must be a sequence"):
        fl.BladeModel(mass=np.eye(2), stiffness=np.eye(2), strips=None)
    with pytest.raises(ValueError, match=r"mass must be a \(P, P\) matrix"):
        fl.BladeModel(mass=np.ones((2, 2, 2)), stiffness=np.eye(2), strips=[good])
    with pytest.raises(ValueError, match=r"mass must be a real \(P, P\) matrix"):
        fl.BladeModel(mass=None, stiffness=np.eye(2), strips=[good])
    m = two_mode_model()
    for kwargs, match in [(dict(tol=np.array(1e-6 + 1j)), "tol must be a real number"),
                          (dict(tol="1e-6"), "tol must be a real number"),
                          (dict(max_iter=np.True_), "max_iter must be an integer"),
                          (dict(ibpa_deg=np.array([0.0 + 5j])), "ibpa_deg must be real"),
                          (dict(ibpa_deg="30"), "ibpa_deg must be real numbers"),
                          (dict(max_iter=2.7), "max_iter must be an integer"),
                          (dict(max_iter=2**40), r"max_iter must be an integer in \[-2\*\*31, 2\*\*31 - 1\]"),
                          (dict(threads=0), r"threads must be in \[1, 1024\]"),
                          (dict(ibpa_deg=[0.0, np.nan]), r"ibpa_deg\[1\] must be finite, got nan"),
                          (dict(ibpa_deg=None), "ibpa_deg must be given")]:
        args = dict(dict(ibpa_deg=[0.0], aero=synthetic), **kwargs)
        with pytest.raises(ValueError, match=match):
            fl.pk(m, **args)
    # numpy scalars and 0-d arrays are numbers
    r = fl.pk(m, ibpa_deg=np.float32(30.0), tol=np.array(1e-8), max_iter=np.int64(50), aero=synthetic)
    assert r.all_converged


def test_boundary_callback_errors_are_value_errors():
    def builder(v):  # invalid model (M >= 1) at the second value
        s = fl.Strip(chord=0.2, span=1.0, gap_chord=1.0, stagger_deg=30, mach=v / 340, velocity=v, density=1.2,
                     mode_shape=np.eye(2), pitch_axis=0.4)
        return fl.BladeModel(mass=np.diag([0.77, 0.0019]), stiffness=np.diag([1232.0, 19.0]), strips=[s])

    # a sweep keeps going: the invalid value is a failed point, flagged with the model's message
    b = fl.flutter_boundary(builder, [100.0, 400.0], [180.0])
    assert b.point_failed.tolist() == [False, True]
    assert "strip.mach" in b.point_messages[1] and b.point_messages[0] == ""
    assert not b.converged and "sweep point 1 failed" in b.message
    # invalid at every value: an error before any work
    with pytest.raises(ValueError, match="(?s)every sweep point.*strip.mach"):
        fl.flutter_boundary(builder, [400.0, 500.0], [180.0])
    with pytest.raises(ValueError, match="must return a turboflutter.flutter.BladeModel"):
        fl.flutter_boundary(lambda v: None, [1.0, 2.0], [180.0])

    def failing(v):
        raise KeyError("no such case")

    with pytest.raises(RuntimeError, match="no such case"):
        fl.flutter_boundary(failing, [1.0, 2.0], [180.0])


def test_default_cascade_provider_matches_a_callable_linsub():
    # the same case from C++ (pk.test.cpp, start_aero): the built-in provider sums to 1e-9 and
    # starts each root with a coarser solve; a callable calling the full-accuracy cascade solver
    # (no coarse start) gives the same roots to the frequency tolerance's effect
    m = two_mode_model()
    strips = m.strips

    def full(i, lam, sigma_deg):
        s = strips[i]
        c = tf.linsub(s.gap_chord, s.stagger_deg, s.mach, lam, sigma_deg, pitch_axis=s.pitch_axis).coefficients
        return c[:2, :2]

    ib = [-120.0, 30.0]
    r0 = fl.pk(m, ibpa_deg=ib)
    r1 = fl.pk(m, ibpa_deg=ib, aero=full)
    assert r0.converged.all() and r1.converged.all()
    np.testing.assert_allclose(r0.eigenvalues, r1.eigenvalues, rtol=0,
                               atol=1e-6 * np.abs(r1.eigenvalues.real).min())
