"""Mistuned rotors from Python: the Monte Carlo of mistuned p-k, frequency and measured mistuning,
the frozen-frequency whole-rotor aerodynamic matrix."""
import pathlib

import numpy as np
import pytest

import turboflutter as tf

fl = tf.flutter
CASES = pathlib.Path(__file__).resolve().parents[2] / "examples" / "cases"


def model():
    strips = [fl.Strip(chord=0.05 + 0.005 * j, span=0.01, gap_chord=0.9 + 0.05 * j, stagger_deg=40 + 2 * j,
                       mach=0.5 + 0.03 * j, velocity=170 + 10 * j, density=1.0,
                       mode_shape=[[0.1 + 0.3 * j, 0.01 * j], [0.02 * j, 0.2 + 0.25 * j]], pitch_axis=0.45)
              for j in range(3)]
    M = np.array([[0.02, 0.001], [0.001, 0.004]])
    K = np.diag([0.02 * (2 * np.pi * 400) ** 2, 0.004 * (2 * np.pi * 1100) ** 2])
    return fl.BladeModel(mass=M, stiffness=K, strips=strips)


def synthetic(index, lam, sigma_deg):
    f = 1.0 + 0.3 * np.exp(1j * np.deg2rad(sigma_deg)) + 0.1 * np.exp(-2j * np.deg2rad(sigma_deg))
    return fl.theodorsen_coefficients(lam, 0.45) * f


def test_monte_carlo_zero_spread_is_tuned_and_threads_do_not_matter():
    m, n = model(), 5
    t = fl.pk(m, ibpa_deg=360.0 * np.arange(n) / n, aero=synthetic)
    z = fl.mistuned_monte_carlo(m, n, samples=2, seed=3, aero=synthetic)
    assert z.least_damping_ratio == pytest.approx([t.damping_ratio.min()] * 2, rel=1e-8)
    assert z.tuned_least_damping_ratio == pytest.approx(t.damping_ratio.min(), rel=1e-9)
    a = fl.mistuned_monte_carlo(m, n, frequency_std=0.02, samples=4, seed=3, threads=1, aero=synthetic)
    b = fl.mistuned_monte_carlo(m, n, frequency_std=0.02, samples=4, seed=3, threads=2, aero=synthetic)
    np.testing.assert_array_equal(a.least_damping_ratio, b.least_damping_ratio)
    np.testing.assert_array_equal(a.stiffness_mistuning, b.stiffness_mistuning)
    assert all(a.converged)
    np.testing.assert_allclose(a.ibpa_content.sum(axis=1), 1.0, rtol=1e-9)
    # a sample equals the mistuned p-k of its rotor
    r = fl.mistuned_pk(m, stiffness_mistuning=a.stiffness_mistuning[2], aero=synthetic)
    assert a.least_damping_ratio[2] == pytest.approx(r.damping_ratio.min(), rel=1e-7)
    # explicit patterns
    g = fl.mistuned_monte_carlo(m, n, stiffness_mistuning=a.stiffness_mistuning[1:3], aero=synthetic, keep_roots=True)
    assert g.least_damping_ratio == pytest.approx(a.least_damping_ratio[1:3], rel=1e-9)
    assert len(g.roots) == 2 and g.roots[0].eigenvalues.shape == (2 * n,)
    assert [x.damping_ratio.min() for x in g.roots] == pytest.approx(g.least_damping_ratio, rel=1e-12)
    v = g.roots[1].eigenvectors[g.roots[1].least_stable]
    assert abs(np.vdot(v, g.eigenvector[1])) == pytest.approx(np.linalg.norm(v) * np.linalg.norm(g.eigenvector[1]))
    with pytest.raises(ValueError, match="frequency_std"):
        fl.mistuned_monte_carlo(m, n, frequency_std=0.5, samples=2, aero=synthetic)
    with pytest.raises(ValueError, match="stiffness_mistuning"):
        fl.mistuned_monte_carlo(m, n, stiffness_mistuning=np.zeros((2, 3)), aero=synthetic)


def test_frequency_and_measured_mistuning():
    m = model()
    delta = np.array([0.0, 0.02, -0.01])
    off = fl.mistuned_pk(m, frequency_mistuning=delta, aero="none")
    f0 = fl.structural_roots(m.mass, m.stiffness)[0].imag / (2 * np.pi)
    expected = np.sort(np.outer(1 + delta, f0).ravel())
    np.testing.assert_allclose(np.sort(off.frequency_hz), expected, rtol=1e-10)
    ping = f0[0] * np.array([1.0, 1.01, 0.995])
    r = fl.mistuned_pk(m, blade_frequency_hz=ping, aero="none")
    np.testing.assert_allclose(np.sort(r.frequency_hz)[:3], np.sort(ping), rtol=1e-10)
    assert fl.frequency_to_stiffness_mistuning(0.1) == pytest.approx(0.21, rel=1e-14)
    with pytest.raises(ValueError, match="blade_frequency_hz"):
        fl.mistuned_pk(m, blade_frequency_hz=[100.0, -1.0])
    with pytest.raises(ValueError, match="frequency_mode"):
        fl.mistuned_pk(m, blade_frequency_hz=ping, frequency_mode=5)


def test_rotor_aero_matrix_travelling_waves():
    m, n, w = model(), 4, 2500.0
    L = fl.rotor_aero_matrix(m, n, w, aero=synthetic)
    assert L.shape == (2 * n, 2 * n)
    for k in range(n):
        A = fl.generalized_aero_force(m, w, 360.0 * k / n, aero=synthetic)
        ph = np.exp(1j * 2 * np.pi * k * np.arange(n) / n)
        for c in range(2):
            x = np.kron(ph, np.eye(2)[c])
            np.testing.assert_allclose(L @ x, np.kron(ph, A[:, c]), rtol=1e-12, atol=1e-12 * np.abs(A).max())
    with pytest.raises(ValueError, match="omega"):
        fl.rotor_aero_matrix(m, n, -1.0)


def frozen_root(m, w, ibpa_deg, mode):
    """Root ``mode`` (by frequency) of s^2 M + s (C - Im A / w) + (K - Re A) at the frozen w, composed
    here from generalized_aero_force (a companion matrix, not the library's state matrix)."""
    a = fl.generalized_aero_force(m, w, ibpa_deg)
    p = m.n_modes
    mi = np.linalg.inv(m.mass)
    c = np.zeros((2 * p, 2 * p), dtype=complex)
    c[:p, p:] = np.eye(p)
    c[p:, :p] = -mi @ (m.stiffness - a.real)
    c[p:, p:] = -mi @ (-a.imag / w)
    ev = np.linalg.eigvals(c)
    up = ev[ev.imag > 0]
    return up[np.argsort(up.imag)][mode]


def test_table61_branch_with_three_fixed_points_is_flagged_and_every_one_is_a_fixed_point():
    # the Table 6.1 rotor's bending branch at IBPA 75 deg crosses a strip's acoustic resonance
    m = tf.case.load(CASES / "compressor_rotor.toml").model()
    r = fl.pk(m, [75.0])
    assert r.non_unique
    assert r.multiplicity[0, 0] == 3 and r.scanned[0, 0]
    fp = r.fixed_points[0][0]
    assert fp.shape == (3,)
    assert np.all(np.diff(fp.imag) > 0)
    for s in fp:  # each is the frozen root of the bending mode at its own frequency
        assert abs(frozen_root(m, s.imag, 75.0, 0) - s) < 1e-6 * abs(s)
    assert r.damping_ratio[0, 0] == pytest.approx(np.min(-fp.real / np.abs(fp)), rel=1e-6)
    assert r.multiplicity[0, 1] == 1 and len(r.fixed_points[0][1]) == 0
    off = fl.pk(m, [75.0], scan="off")
    assert not off.non_unique and off.multiplicity[0, 0] == 1 and not off.scanned[0, 0]
    with pytest.raises(ValueError, match="scan"):
        fl.pk(m, [75.0], scan="sometimes")
    with pytest.raises(ValueError, match="scan_width"):
        fl.pk(m, [75.0], scan_width=0.7)


def test_tuned_mistuned_pk_returns_each_pk_root_once():
    m, n = model(), 5
    t = fl.pk(m, ibpa_deg=360.0 * np.arange(n) / n, aero=synthetic, track=False)
    r = fl.mistuned_pk(m, n_blades=n, aero=synthetic)
    assert r.all_converged and r.collisions == 0
    labels = set(zip(r.wave.tolist(), r.start_mode.tolist()))
    assert len(labels) == n * m.n_modes
    for i in range(n * m.n_modes):
        w, k = r.wave[i], r.start_mode[i]
        assert r.eigenvalues[i] == pytest.approx(t.eigenvalues[w, k], rel=1e-8)
        assert r.ibpa_content[i, w] == pytest.approx(1.0, abs=1e-9)
    assert np.sort_complex(r.eigenvalues) == pytest.approx(np.sort_complex(t.eigenvalues.ravel()), rel=1e-8)
    assert r.least_stable == int(np.argmin(r.damping_ratio))
    assert r.tuned.n_ibpa == n and not r.non_unique and np.all(r.multiplicity == 1)
