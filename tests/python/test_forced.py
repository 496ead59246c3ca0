"""tf.forced: forced response of tuned and mistuned rotors (issue 17's checks).

Expected values are independent of the library's forced module: Theodorsen's and Sears' functions
from scipy's Hankel and Bessel functions, the blade-coordinate equations assembled here from
the LINSUB coefficients (tf.linsub), Whitehead's bound, and the dense path for the sparse one.
"""

import numpy as np
import pytest
from scipy.special import hankel2, jv

import turboflutter as tf

fl = tf.flutter


def blade(gap_chord=0.9, stagger_deg=20.0, mach=0.3, shape=((1.0, 0.1), (0.0, 1.0)), f_hz=(150.0, 320.0),
          zeta=0.002, n_strips=1):
    """A blade of one or more identical strips (chord 0.1 m, span 0.5 m, V = 100 m/s)."""
    shape = np.asarray(shape, dtype=float)
    strips = [fl.Strip(chord=0.1, span=0.5, gap_chord=gap_chord, stagger_deg=stagger_deg, mach=mach, velocity=100.0,
                       density=1.2, mode_shape=shape, pitch_axis=0.4) for _ in range(n_strips)]
    p = shape.shape[1]
    m = np.full(p, 2.0)
    w = 2 * np.pi * np.asarray(f_hz, dtype=float)
    return fl.BladeModel(mass=np.diag(m), stiffness=np.diag(m * w**2), damping=np.diag(2 * zeta * m * w),
                         strips=strips)


EXC = dict(vorticity=0.5 + 0.2j, pressure_upstream=30.0 - 10.0j)


def theodorsen(k):
    h1, h0 = hankel2(1, k), hankel2(0, k)
    return h1 / (h1 + 1j * h0)


def test_isolated_plate_plunge_follows_theodorsen_and_sears():
    # M = 0 and a gap of 1000 chords: the cascade tends to the isolated plate
    b = blade(gap_chord=1000.0, stagger_deg=0.0, mach=0.0, shape=[[1.0], [0.0]], f_hz=[200.0], zeta=0.0)
    w = 0.7 - 0.3j
    f = np.array([60.0, 150.0, 200.0, 260.0, 400.0])
    r = tf.forced.response(b, f, n_blades=2, ibpa_deg=180.0, vorticity=w, aero_samples=0)
    rho, v, semi, span = 1.2, 100.0, 0.05, 0.5
    m, k = b.mass[0, 0], b.stiffness[0, 0]
    om = 2 * np.pi * f
    kr = om * semi / v
    c = theodorsen(kr)
    sears = c * (jv(0, kr) - 1j * jv(1, kr)) + 1j * jv(1, kr)
    lift = 2 * np.pi * rho * v * semi * (w * np.exp(-1j * kr)) * sears * span  # gust referred to mid-chord
    z = k - om**2 * m - (np.pi * rho * semi**2 * om**2 - 2j * np.pi * rho * v * semi * c * om) * span
    np.testing.assert_allclose(r.force[:, 0], lift, rtol=2e-4)
    np.testing.assert_allclose(r.modal_amplitude[:, 0, 0], lift / z, rtol=2e-4)
    np.testing.assert_allclose(r.modal_amplitude[:, 1, 0], -lift / z, rtol=2e-4)  # blade 1: exp(i pi)
    assert r.strip_motion.shape == (5, 2, 1, 2)
    np.testing.assert_allclose(r.strip_motion[:, 0, 0, 0], lift / z, rtol=2e-4)  # plunge [m]
    assert np.all(r.strip_motion[..., 1] == 0)


def test_tuned_equal_amplitudes_phases_step_by_sigma_and_zero_mistuning_equals_tuned():
    n = 6
    b = blade()
    f = np.linspace(120.0, 350.0, 24)
    t = tf.forced.response(b, f, n, engine_order=2, rotation=1, aero_samples=0, **EXC)
    assert t.ibpa_deg == pytest.approx(120.0)
    assert t.engine_order == 2
    assert t.solver_used == "tuned"
    assert t.modal_amplitude.shape == (24, n, 2)
    assert t.peak_amplitude.shape == (n, 2)
    assert t.frequency_hz.shape == (24,)
    sigma = np.deg2rad(120.0)
    q0 = t.modal_amplitude[:, :1, :]
    phase = np.exp(1j * sigma * np.arange(n))[None, :, None]
    np.testing.assert_allclose(t.modal_amplitude, q0 * phase, rtol=1e-12, atol=0)
    np.testing.assert_allclose(t.peak_amplitude, np.broadcast_to(t.peak_amplitude[0], (n, 2)), rtol=1e-12)
    z = tf.forced.response(b, f, n, engine_order=2, rotation=1, stiffness_mistuning=np.zeros(n), aero_samples=0,
                           **EXC)
    assert z.mistuned and z.solver_used == "dense"
    scale = np.abs(t.modal_amplitude).max()
    assert np.abs(z.modal_amplitude - t.modal_amplitude).max() <= 1e-10 * scale
    assert tf.forced.amplification_factor(z, t) == pytest.approx(1.0, abs=1e-10)
    # the rotation flips the IBPA
    assert tf.forced.engine_order_ibpa_deg(2, n, -1) == pytest.approx(-120.0)
    assert tf.forced.rotation_direction(b) == -1  # positive stagger
    r = tf.forced.response(b, f[:3], n, engine_order=2, **EXC)
    assert r.ibpa_deg == pytest.approx(-120.0)


def _assembled(b, n, ibpa_deg, eps, om, vort, pu):
    """Z and F of the blade-coordinate equations, composed from the LINSUB coefficients."""
    p = b.n_modes
    s = b.strips[0]
    u = np.asarray(s.mode_shape)
    lam = om * s.chord / s.velocity

    def coefficients(ibpa):
        return tf.linsub(gap_chord=s.gap_chord, stagger_deg=s.stagger_deg, mach=s.mach, reduced_frequency=lam,
                         ibpa_deg=ibpa, pitch_axis=s.pitch_axis).coefficients

    def force_matrix(c):  # flutter.py's strip force matrix Q_m, then span U^T Q U
        q = s.density * s.velocity**2 * np.array([[1j * lam * c[0, 0], s.chord * c[0, 1]],
                                                  [1j * lam * s.chord * c[1, 0], s.chord**2 * c[1, 1]]])
        return s.span * u.T @ q @ u

    sig = 2 * np.pi * np.arange(n) / n
    a = [force_matrix(coefficients(np.rad2deg(x))) for x in sig]
    z = np.zeros((n * p, n * p), dtype=complex)
    for j in range(n):
        for k in range(n):
            # travelling-wave decomposition: L_jk = (1/N) sum_n A_n exp(i (j - k) sigma_n)
            z[j * p:(j + 1) * p, k * p:(k + 1) * p] = -sum(a[i] * np.exp(1j * (j - k) * sig[i])
                                                           for i in range(n)) / n
        z[j * p:(j + 1) * p, j * p:(j + 1) * p] += ((1 + eps[j]) * b.stiffness - om**2 * b.mass
                                                    + 1j * om * b.damping)
    c = coefficients(ibpa_deg)
    rho_v_c = s.density * s.velocity * s.chord
    fm = np.array([rho_v_c * c[0, 2] * vort + s.chord * c[0, 3] * pu,
                   rho_v_c * s.chord * c[1, 2] * vort + s.chord**2 * c[1, 3] * pu])
    f0 = s.span * (u.T @ fm)
    f = np.concatenate([f0 * np.exp(1j * j * np.deg2rad(ibpa_deg)) for j in range(n)])
    return z, f


def test_mistuned_solution_satisfies_the_assembled_equations():
    n = 5
    b = blade(gap_chord=0.8, stagger_deg=17.0, mach=0.4, zeta=0.001)
    eps = np.array([0.03, -0.02, 0.01, 0.0, -0.04])
    f = np.array([140.0, 151.0, 300.0])
    r = tf.forced.response(b, f, n, ibpa_deg=144.0, stiffness_mistuning=eps, aero_samples=0, **EXC)
    assert r.residual < 1e-12
    for i, fi in enumerate(f):
        z, rhs = _assembled(b, n, 144.0, eps, 2 * np.pi * fi, EXC["vorticity"], EXC["pressure_upstream"])
        q = r.modal_amplitude[i].ravel()  # blade-major
        assert np.linalg.norm(z @ q - rhs) / np.linalg.norm(rhs) < 1e-11
        np.testing.assert_allclose(q, np.linalg.solve(z, rhs), rtol=1e-9, atol=1e-12 * np.abs(q).max())


@pytest.mark.skipif(tf.forced.sparse_available(), reason="built with SuiteSparse")
def test_without_suitesparse_sparse_is_refused_and_auto_is_dense():
    n = 10
    b = blade(gap_chord=0.8, stagger_deg=17.0, mach=0.4, zeta=0.001)
    kw = dict(ibpa_deg=108.0, stiffness_mistuning=0.02 * np.sin(np.arange(n)), coupling_neighbours=1, **EXC)
    with pytest.raises(ValueError, match="solver='sparse'.*SuiteSparse"):
        tf.forced.response(b, [150.0], n, solver="sparse", **kw)
    assert tf.forced.response(b, [150.0], n, **kw).solver_used == "dense"


@pytest.mark.skipif(not tf.forced.sparse_available(), reason="built without SuiteSparse")
def test_dense_and_sparse_agree_and_the_dropped_coupling_is_reported():
    n = 10
    b = blade(gap_chord=0.8, stagger_deg=17.0, mach=0.4, zeta=0.001)
    eps = 0.02 * np.sin(1.7 * np.arange(n) + 0.3)
    f = np.linspace(130.0, 330.0, 40)
    kw = dict(ibpa_deg=108.0, stiffness_mistuning=eps, **EXC)
    d = tf.forced.response(b, f, n, coupling_neighbours=n // 2, solver="dense", **kw)
    s = tf.forced.response(b, f, n, coupling_neighbours=n // 2, solver="sparse", **kw)
    assert (d.solver_used, s.solver_used) == ("dense", "sparse")
    scale = np.abs(d.modal_amplitude).max()
    assert np.abs(s.modal_amplitude - d.modal_amplitude).max() <= 1e-10 * scale
    assert d.coupling_dropped == 0.0
    k1 = tf.forced.response(b, f, n, coupling_neighbours=1, **kw)
    assert k1.solver_used == "sparse" and k1.coupling_neighbours == 1
    assert 0.0 < k1.coupling_dropped < 0.5
    k1t = tf.forced.response(b, f, n, coupling_neighbours=1, threads=2, **kw)
    assert np.array_equal(k1t.modal_amplitude, k1.modal_amplitude)


def test_amplification_factors_lie_between_one_and_whiteheads_bound():
    n = 8
    b = blade(gap_chord=1.0, stagger_deg=28.6, shape=[[1.0], [0.0]], f_hz=[150.0], zeta=0.001)
    f = np.linspace(138.0, 162.0, 600)
    bound = (1 + np.sqrt(n)) / 2
    assert tf.forced.whitehead_bound(n) == pytest.approx(bound)
    mc = tf.forced.amplification_monte_carlo(b, f, n, std_dev=[0.01, 0.03], engine_order=3, vorticity=1.0,
                                             n_samples=12, seed=7)
    assert mc.amplification.shape == (2, 12)
    assert mc.mistuning.shape == (2, 12, n)
    assert mc.whitehead_bound == pytest.approx(bound)
    assert np.all(mc.amplification >= 1.0) and np.all(mc.amplification <= bound)
    assert mc.residual < 1e-12
    mc2 = tf.forced.amplification_monte_carlo(b, f, n, std_dev=[0.01, 0.03], engine_order=3, vorticity=1.0,
                                              n_samples=12, seed=7, threads=2)
    assert np.array_equal(mc2.amplification, mc.amplification)
    # one sample through the public response: the same factor
    eps = mc.mistuning[1, 4]
    t = tf.forced.response(b, f, n, engine_order=3, vorticity=1.0)
    m = tf.forced.response(b, f, n, engine_order=3, vorticity=1.0, stiffness_mistuning=eps)
    assert tf.forced.amplification_factor(m, t) == pytest.approx(mc.amplification[1, 4], rel=1e-9)
    assert tf.forced.amplification_factor_per_mode(m, t).shape == (1,)


def test_resonance_crossings_match_the_closed_form_campbell_diagram():
    # one station, bending and torsion with f_k^2 = f0_k^2 + c_k (rpm/60)^2 exactly
    f0, c, mm = np.array([80.0, 260.0]), np.array([1.5, 0.5]), np.array([0.5, 0.002])
    rpm1 = 6000.0
    k0 = np.diag(mm * (2 * np.pi * f0) ** 2)
    k1 = np.diag(mm * 4 * np.pi**2 * (f0**2 + c * (rpm1 / 60) ** 2))
    table = fl.StructuralTable([0.0, rpm1], np.diag(mm), np.array([k0, k1]))
    rb = fl.RotorBlade(table, radius=[0.5], span=[0.1], chord=[0.1], stagger_deg=[np.rad2deg(0.6)], n_blades=20,
                       inflow_mach=0.3, temperature=288.0, density=1.2, rpm=3000.0, pitch_axis=0.4,
                       mode_shapes=[np.eye(2)])
    rpm = np.linspace(1000.0, 6000.0, 31)
    r = tf.forced.resonance_crossings(rb, rpm, [2, 4], vorticity=1.0)
    assert r.frequency_hz.shape == (31, 2)
    np.testing.assert_allclose(r.frequency_hz, np.sqrt(f0**2 + c * (rpm[:, None] / 60) ** 2), rtol=1e-9)
    expected = [(eo, k, 60 * f0[k] / np.sqrt(eo**2 - c[k])) for eo in (2, 4) for k in (0, 1)]
    expected = [e for e in expected if rpm[0] <= e[2] <= rpm[-1]]
    assert len(r.crossings) == len(expected) >= 3
    for eo, k, rpm_c in expected:
        (x,) = [x for x in r.crossings if x.engine_order == eo and x.mode == k]
        assert x.rpm == pytest.approx(rpm_c, rel=1e-9)
        assert x.ibpa_deg == pytest.approx(-360.0 * eo / 20)
        assert x.converged and x.damping_ratio > 0 and x.has_response and x.peak_amplitude > 0


def test_invalid_input_names_the_parameter():
    b = blade()
    f = [140.0, 150.0]
    with pytest.raises(ValueError, match="excitation"):
        tf.forced.response(b, f, 6, ibpa_deg=60.0)
    with pytest.raises(ValueError, match="ibpa_deg.*engine_order"):
        tf.forced.response(b, f, 6, ibpa_deg=60.0, engine_order=1, vorticity=1.0)
    with pytest.raises(ValueError, match="ibpa_deg.*engine_order"):
        tf.forced.response(b, f, 6, vorticity=1.0)
    with pytest.raises(ValueError, match="ibpa_deg must be a multiple of 360/N"):
        tf.forced.response(b, f, 6, ibpa_deg=50.0, vorticity=1.0)
    with pytest.raises(ValueError, match=r"vorticity.*\(M,\) = \(1,\).*\(2,\)"):
        tf.forced.response(b, f, 6, ibpa_deg=60.0, vorticity=[1.0, 2.0])
    with pytest.raises(ValueError, match=r"pressure_downstream\[0\] must be finite"):
        tf.forced.response(b, f, 6, ibpa_deg=60.0, pressure_downstream=[np.nan])
    with pytest.raises(ValueError, match=r"stiffness_mistuning must have shape \(N,\) = \(6,\)"):
        tf.forced.response(b, f, 6, ibpa_deg=60.0, vorticity=1.0, stiffness_mistuning=np.zeros(5))
    with pytest.raises(ValueError, match=r"stiffness_mistuning\[2\]"):
        tf.forced.response(b, f, 6, ibpa_deg=60.0, vorticity=1.0, stiffness_mistuning=[0, 0, -1.5, 0, 0, 0])
    with pytest.raises(ValueError, match=r"frequency_hz\[1\]"):
        tf.forced.response(b, [140.0, -1.0], 6, ibpa_deg=60.0, vorticity=1.0)
    with pytest.raises(ValueError, match="frequency_hz"):
        tf.forced.response(b, np.ones((2, 2)), 6, ibpa_deg=60.0, vorticity=1.0)
    with pytest.raises(ValueError, match="solver"):
        tf.forced.response(b, f, 6, ibpa_deg=60.0, vorticity=1.0, solver="umfpack")
    with pytest.raises(ValueError, match="coupling_neighbours"):
        tf.forced.response(b, f, 6, ibpa_deg=60.0, vorticity=1.0, coupling_neighbours=-2)
    with pytest.raises(ValueError, match="threads"):
        tf.forced.response(b, f, 6, ibpa_deg=60.0, vorticity=1.0, threads=0)
    with pytest.raises(ValueError, match="excitation.*too large"):
        tf.forced.response(b, f, 6, ibpa_deg=60.0, vorticity=1e308)
    with pytest.raises(ValueError, match="excitation.*too large"):
        tf.forced.response(b, f, 6, ibpa_deg=60.0, vorticity=1e308, stiffness_mistuning=np.zeros(6),
                           coupling_neighbours=1)
    with pytest.raises(ValueError, match=r"aero_samples.*\[4, 256\]"):
        tf.forced.response(b, f, 6, ibpa_deg=60.0, vorticity=1.0, aero_samples=3)
    with pytest.raises(ValueError, match="kernel"):
        tf.forced.response(b, f, 6, ibpa_deg=60.0, vorticity=1.0, kernel=3)
    with pytest.raises(ValueError, match="engine_order"):
        tf.forced.response(b, f, 6, engine_order=0, vorticity=1.0)
    with pytest.raises(ValueError, match="model"):
        tf.forced.response("blade", f, 6, ibpa_deg=60.0, vorticity=1.0)
    # negative structural damping: the tuned rotor flutters at the forcing IBPA; reported, not solved
    u = blade(zeta=-0.05)
    with pytest.raises(ValueError, match="unstable.*ibpa_deg"):
        tf.forced.response(u, f, 6, ibpa_deg=60.0, vorticity=1.0)
    with pytest.raises(ValueError, match="unstable"):
        tf.forced.response(u, f, 6, ibpa_deg=60.0, vorticity=1.0, stiffness_mistuning=np.zeros(6))
    r = tf.forced.response(u, f, 6, ibpa_deg=60.0, vorticity=1.0, check_stability=False)
    assert np.all(np.isfinite(r.modal_amplitude))
    t = tf.forced.response(b, f, 6, ibpa_deg=60.0, vorticity=1.0)
    with pytest.raises(ValueError, match="tuned"):
        tf.forced.amplification_factor(t, "x")


def test_plots_write_pngs_and_reject_bad_arguments(tmp_path):
    pytest.importorskip("matplotlib")
    from turboflutter import plot

    n = 6
    b = blade()
    f = np.linspace(130.0, 170.0, 30)
    t = tf.forced.response(b, f, n, ibpa_deg=60.0, **EXC)
    m = tf.forced.response(b, f, n, ibpa_deg=60.0, stiffness_mistuning=0.02 * np.sin(np.arange(n)), **EXC)
    fig = plot.forced_response(m, mode=0, tuned=t, path=tmp_path / "r.png")
    ax = fig.axes[0]
    assert len(ax.lines) == n + 1  # one curve per blade and the tuned one
    np.testing.assert_allclose(ax.lines[3].get_ydata(), np.abs(m.modal_amplitude[:, 3, 0]))
    assert (tmp_path / "r.png").stat().st_size > 0
    with pytest.raises(ValueError, match="mode"):
        plot.forced_response(m, mode=2)
    with pytest.raises(ValueError, match="blades"):
        plot.forced_response(m, blades=[n])
    fig = plot.amplification_histogram([[1.0, 1.1, 1.2], [1.3, 1.5, 1.9]], n, labels=["a", "b"],
                                       path=tmp_path / "h.png")
    bound = [ln.get_xdata()[0] for ln in fig.axes[0].lines if "Whitehead" in ln.get_label()]
    assert bound == [pytest.approx((1 + np.sqrt(n)) / 2)]
    assert fig.axes[0].get_xlim()[1] > bound[0]
    bars = fig.axes[0].patches  # every sample counted once per row
    assert sum(b.get_height() for b in bars) == 6
    assert max(b.get_width() for b in bars) == pytest.approx(0.9 / 20)  # bins over the samples' range 1.0-1.9
    with pytest.raises(ValueError, match="bins"):
        plot.amplification_histogram([1.0, 1.1], n, bins=0)
    with pytest.raises(ValueError, match="labels"):
        plot.amplification_histogram([[1.0, 1.1]], n, labels=["a", "b"])
    with pytest.raises(ValueError, match="n_blades"):
        plot.amplification_histogram([1.0, 1.1], 0)
    # the mode line f = 80 + (rpm - 1000) / 400 meets the EO 2 line f = rpm / 30 at rpm = 77.5 / (1/30 - 1/400)
    rpm_x = 77.5 / (1.0 / 30.0 - 1.0 / 400.0)
    x = tf.forced.Crossing(mode=0, engine_order=2, nodal_diameter=2, ibpa_deg=120.0, rpm=rpm_x,
                           frequency_hz=2 * rpm_x / 60, converged=True, eigenvalue=complex(-3.0, 2 * np.pi * 80.6),
                           damping_ratio=0.006, has_response=False, peak_amplitude=np.nan,
                           peak_frequency_hz=np.nan, message="")
    camp = tf.forced.CampbellResult(rpm=np.array([1000.0, 5000.0]), frequency_hz=np.array([[80.0], [90.0]]),
                                    engine_orders=[2], n_blades=n, rotation=1, crossings=[x])
    fig = plot.campbell_diagram(camp, path=tmp_path / "c.png")
    lines = fig.axes[0].lines
    np.testing.assert_allclose(lines[1].get_ydata(), 2 * camp.rpm / 60)  # the EO 2 line
    (marker,) = [ln for ln in lines if ln.get_label() == "crossing"]
    np.testing.assert_allclose([marker.get_xdata()[0], marker.get_ydata()[0]],
                               [rpm_x, 80.0 + (rpm_x - 1000.0) / 400.0])
    assert any("0.60%" in t.get_text() for t in fig.axes[0].texts)  # its damping ratio


# --- case files: [analysis] type = "forced" -------------------------------------------------------

FORCED_CASE = """
title = "forced"
[rotor]
n_blades = 6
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
damping_ratio = 0.002
[modes]
plunge = [[0.1, 0.5, 1.0], [0.0, 0.0, 0.0]]
pitch = [[0.0, 0.0, 0.0], [0.1, 0.5, 1.0]]
[analysis]
type = "forced"
engine_order = 2
frequency_start_hz = 280.0
frequency_stop_hz = 320.0
frequency_num = 21
vorticity = [1.0, 2.0, 3.0]
stiffness_mistuning = [0.01, -0.02, 0.0, 0.03, -0.01, 0.02]
"""


def _case_model():
    shapes = np.zeros((3, 2, 2))
    shapes[:, 0, 0] = [0.1, 0.5, 1.0]
    shapes[:, 1, 1] = [0.1, 0.5, 1.0]
    strips = fl.rotor_strips(radius=[0.16, 0.20, 0.24], span=[0.04] * 3, chord=[0.06] * 3,
                             stagger_deg=[35.0, 45.0, 55.0], n_blades=6, inflow_mach=0.4, temperature=288.15,
                             density=1.2, rpm=6000.0, mode_shapes=shapes, pitch_axis=0.5)
    m, k, d = fl.modal_structure([0.05, 2e-5], [300.0, 900.0], [0.002, 0.002])
    return fl.BladeModel(mass=m, stiffness=k, strips=strips, damping=d)


def test_case_file_forced_analysis_equals_the_library_call(tmp_path):
    pytest.importorskip("xarray")
    from turboflutter.case import CaseError
    from turboflutter.case._output import write_all

    ds = tf.case.loads(FORCED_CASE).run(progress=False)
    eps = [0.01, -0.02, 0.0, 0.03, -0.01, 0.02]
    f = np.linspace(280.0, 320.0, 21)
    model = _case_model()
    r = tf.forced.response(model, f, 6, engine_order=2, vorticity=[1.0, 2.0, 3.0], stiffness_mistuning=eps)
    t = tf.forced.response(model, f, 6, engine_order=2, vorticity=[1.0, 2.0, 3.0])
    assert ds.attrs["status"] == "ok"
    assert ds.amplitude.dims == ("frequency_hz", "blade", "mode")
    np.testing.assert_array_equal(ds.amplitude.values, np.abs(r.modal_amplitude))
    np.testing.assert_array_equal(ds.peak_amplitude.values, r.peak_amplitude)
    assert ds.attrs["amplification_factor"] == tf.forced.amplification_factor(r, t)
    assert ds.attrs["ibpa_deg"] == pytest.approx(-120.0)  # positive stagger: rotation -1
    files = write_all(ds, tmp_path)
    assert all(p.stat().st_size > 0 for p in files)
    assert "AMPLIFICATION FACTOR" in (tmp_path / "flutter_summary.txt").read_text()
    # errors by key path
    with pytest.raises(CaseError, match="analysis.ibpa_deg"):
        tf.case.loads(FORCED_CASE.replace("engine_order = 2", "engine_order = 2\nibpa_deg = 60.0"))
    with pytest.raises(CaseError, match="analysis.engine_order"):
        tf.case.loads(FORCED_CASE.replace("engine_order = 2\n", ""))
    with pytest.raises(CaseError, match="analysis.vorticity"):
        tf.case.loads(FORCED_CASE.replace("vorticity = [1.0, 2.0, 3.0]\n", ""))
    with pytest.raises(CaseError, match="analysis.vorticity"):
        tf.case.loads(FORCED_CASE.replace("vorticity = [1.0, 2.0, 3.0]", "vorticity = [1.0, 2.0]"))
    with pytest.raises(CaseError, match="analysis.stiffness_mistuning"):
        tf.case.loads(FORCED_CASE.replace("0.03, -0.01, 0.02]", "0.03]"))
    with pytest.raises(CaseError, match="analysis.samples"):
        tf.case.loads(FORCED_CASE.replace("engine_order = 2", "engine_order = 2\nsamples = 3"))
    # an unstable tuned rotor (negative structural damping) is a recorded failure, not a traceback
    unstable = FORCED_CASE.replace("frequency_hz = [300.0, 900.0]\nmodal_mass = [0.05, 2e-5]\ndamping_ratio = 0.002",
                                   "mass = [[0.05, 0.0], [0.0, 2e-5]]\n"
                                   "stiffness = [[177652.88, 0.0], [0.0, 639.47]]\n"
                                   "damping = [[-9.42, 0.0], [0.0, -0.0113]]")
    assert unstable != FORCED_CASE
    bad = tf.case.loads(unstable).run(progress=False)
    assert bad.attrs["status"] == "failed"
    assert "unstable" in bad.attrs["message"] and "ibpa" in bad.attrs["message"]
    assert np.all(np.isnan(bad.amplitude.values))
    files = write_all(bad, tmp_path / "bad")
    assert "FAILED POINTS" in (tmp_path / "bad" / "flutter_summary.txt").read_text()


def test_interpolated_sweep_aerodynamics_agree_with_exact_solves():
    # 45 deg on this cascade: the r = 0 acoustic waves cut on inside 200-600 Hz (about 391 Hz)
    b = blade(stagger_deg=np.rad2deg(0.4))
    f = np.linspace(200.0, 600.0, 300)
    kw = dict(ibpa_deg=45.0, vorticity=0.5 + 0.2j, pressure_downstream=-20.0 + 5.0j)
    e = tf.forced.response(b, f, 8, aero_samples=0, **kw)
    a = tf.forced.response(b, f, 8, **kw)
    assert e.aero_samples == 0 and e.cascade_solves == f.size
    assert a.aero_samples == 16 and a.aero_interpolation_error <= 1e-9
    assert a.cascade_solves < e.cascade_solves
    scale = np.abs(e.modal_amplitude).max()
    assert np.abs(a.modal_amplitude - e.modal_amplitude).max() <= 1e-7 * scale


HOSTILE = [None, True, "1", 1 + 2j, np.nan, np.inf, -np.inf, 1e308, 5e-324, 2**40, 2**70, 2.5, -3, 0, [],
           np.zeros((2, 2)), object(), [np.nan] * 6, np.full(6, 1e308)]


def test_hostile_arguments_raise_value_or_type_errors_or_give_finite_results():
    """Each argument of response / amplification_monte_carlo replaced by a hostile value: a
    TypeError or ValueError with a message, or a result with finite amplitudes; never another
    exception (RuntimeError, SystemError), NaN or inf."""
    b = blade()
    cases = [
        (tf.forced.response, dict(model=b, frequency_hz=[140.0, 150.0], n_blades=6, ibpa_deg=60.0, vorticity=1.0,
                                  pressure_upstream=None, pressure_downstream=None, stiffness_mistuning=None,
                                  coupling_neighbours=None, solver="auto", threads=1, mass_mistuning=None,
                                  damping_mistuning=None, rotation=None, check_stability=True, n_points=None,
                                  kernel="auto", aero_samples=None, interpolation_tol=1e-9),
         lambda r: r.modal_amplitude),
        (tf.forced.amplification_monte_carlo, dict(model=b, frequency_hz=[140.0, 150.0], n_blades=6, std_dev=[0.01],
                                                   ibpa_deg=60.0, vorticity=1.0, n_samples=2, seed=1,
                                                   distribution="normal", threads=1, coupling_neighbours=None,
                                                   solver="auto"),
         lambda r: r.amplification),
    ]
    for fn, valid, values in cases:
        for name in list(valid) + ["engine_order"]:
            for h in HOSTILE:
                kw = dict(valid)
                kw[name] = h
                if name == "engine_order" and h is not None:
                    kw.pop("ibpa_deg")
                try:
                    out = fn(**kw)
                except (TypeError, ValueError) as e:
                    assert str(e), (fn.__name__, name, h)
                    continue
                assert np.all(np.isfinite(values(out))), (fn.__name__, name, repr(h))
