"""State-space models (turboflutter.statespace): the Roger fit and the eq. 7.3-7.8 assembly.

The same cases as tests/cpp/statespace/*.test.cpp where it matters (exact recovery of a rational
transfer matrix; structural free response; agreement with p-k)."""

import numpy as np
import pytest
import turboflutter as tf


def _rational(lam):
    D0 = np.array([[0.1, -1.2], [0.3, 0.05]])
    D1 = np.array([[0.8, 0.2], [-0.1, 0.4]])
    D2 = np.array([[0.05, 0.0], [0.02, -0.03]])
    A1 = np.array([[0.3, -0.1], [0.2, 0.05]])
    A2 = np.array([[-0.4, 0.6], [0.1, -0.2]])
    s = 1j * lam
    return D0 + s * D1 + s * s * D2 + A1 / (0.2 + s) + A2 / (0.9 + s), (D0, D1, D2, A1, A2)


def test_roger_fit_recovers_rational_matrix():
    lam = np.linspace(0.0, 2.5, 40)
    H = [_rational(l)[0] for l in lam]
    fit = tf.statespace.roger_fit(lam, H, n_lags=2, lags=[0.05, 2.0])
    assert fit.converged, fit.message
    assert fit.residual < 1e-9
    np.testing.assert_allclose(fit.lags, [0.2, 0.9], atol=1e-6)
    D0, D1, D2, A1, A2 = _rational(0.0)[1]
    np.testing.assert_allclose(fit.D0, D0, atol=1e-6)
    np.testing.assert_allclose(fit.D1, D1, atol=1e-6)
    np.testing.assert_allclose(fit.D2, D2, atol=1e-6)
    np.testing.assert_allclose(fit.A[0], A1, atol=1e-6)
    np.testing.assert_allclose(fit.A[1], A2, atol=1e-6)
    np.testing.assert_allclose(fit.evaluate(1.234), _rational(1.234)[0], atol=1e-8)
    # a (n, nh, nh) array works as well as a list
    assert abs(tf.statespace.roger_fit(lam, np.array(H), n_lags=2).residual) < 1e-9


def test_roger_fit_errors():
    lam = np.array([0.0, 0.5, 1.0])
    H = [np.eye(2)] * 3
    with pytest.raises(ValueError, match="enough samples"):
        tf.statespace.roger_fit(lam, H, n_lags=3)
    with pytest.raises(ValueError, match="n_lags"):
        tf.statespace.roger_fit(lam, H, n_lags=-1)
    with pytest.raises(ValueError, match=r"lags\[0\]"):
        tf.statespace.roger_fit(lam, H, n_lags=1, lags=[0.0])
    with pytest.raises(ValueError, match="distinct"):
        tf.statespace.roger_fit(np.array([0.0, 0.5, 0.5]), H, n_lags=0)
    with pytest.raises(ValueError, match="samples.size"):
        tf.statespace.roger_fit(lam, H[:2], n_lags=0)


def _section(velocity, stagger_deg=0.0, mach=0.0, gap_chord=1e4, mass_scale=1.0):
    # a two-degree-of-freedom section: plunge h [m] and pitch [rad] about 40 % chord
    m, S, I = 7.7 * mass_scale, 0.19 * mass_scale, 0.115 * mass_scale
    strip = tf.flutter.Strip(chord=1.0, span=1.0, stagger_deg=stagger_deg, mach=mach, velocity=velocity,
                             density=1.225, mode_shape=np.eye(2), gap_chord=gap_chord, pitch_axis=0.4)
    return tf.flutter.BladeModel(mass=[[m, S], [S, I]], stiffness=[[m * 24.0 ** 2, 0.0], [0.0, I * 60.0 ** 2]],
                                 strips=[strip])


def test_structural_free_response():
    model = _section(40.0)
    zero = tf.statespace.fit_strips(model, 0.0, np.linspace(0.05, 1.0, 5), n_lags=0, aero="none")
    ss = tf.statespace.state_space(model, zero)
    assert ss.n_states == 4 and ss.n_aero_states == 0
    roots = tf.statespace.eigenvalues(ss)
    assert roots.complete
    # coupled structure: the state-space roots equal the structural ones (aerodynamics off)
    np.testing.assert_allclose(roots.aeroelastic, ss.structural_eigenvalues, rtol=1e-12)
    # free response: q(t) = Re sum of the modes; compare with the modal solution of M q'' + K q = 0
    M, K = model.mass, model.stiffness
    w2, V = np.linalg.eig(np.linalg.solve(M, K))
    q0 = np.array([0.01, 0.0])
    c = np.linalg.solve(V, q0)
    t = np.linspace(0.0, 0.3, 7)
    exact = (V * c) @ np.cos(np.outer(np.sqrt(w2), t))
    q = tf.statespace.free_response(ss, np.r_[q0, 0.0, 0.0], t)
    np.testing.assert_allclose(q, exact, atol=1e-12)
    with pytest.raises(ValueError, match="z0.size"):
        tf.statespace.free_response(ss, np.zeros(3), t)


def test_state_space_matches_pk_for_a_cascade_strip():
    # as the C++ test: a LINSUB strip at IBPA 0, two lags.  A heavy section (mass ratio ~80), so
    # that the damping ratios stay small: p-k evaluates the aerodynamics at s = i w and differs
    # from the state-space roots at first order in the damping ratio.
    # M 0.3: the first acoustic resonance at IBPA 0 lies far above the sampled lambda <= 2.4
    model = _section(30.0, stagger_deg=45.0, mach=0.3, gap_chord=1.0, mass_scale=10.0)
    lam = np.linspace(0.02, 1.2 * 60.0 / 30.0, 30)
    fits = tf.statespace.fit_strips(model, 0.0, lam, n_lags=2)
    assert fits[0].residual < 2e-2
    roots = tf.statespace.eigenvalues(tf.statespace.state_space(model, fits))
    assert roots.complete
    pk = tf.flutter.pk(model, [0.0])
    assert pk.all_converged
    np.testing.assert_allclose(roots.aeroelastic.imag, pk.eigenvalues[0].imag, rtol=2e-3)
    zeta = pk.damping_ratio[0]
    assert np.all(np.abs(roots.aeroelastic.real - pk.eigenvalues[0].real)
                  <= np.maximum(0.6 * zeta, 0.02) * np.abs(pk.eigenvalues[0].real))


def test_state_space_errors():
    model = _section(30.0)
    with pytest.raises(ValueError, match="fits.size"):
        tf.statespace.state_space(model, [])
    with pytest.raises(ValueError, match="BladeModel"):
        tf.statespace.state_space("not a model", [])
    with pytest.raises(ValueError, match=r"reduced_frequency\[0\]"):
        tf.statespace.fit_strips(model, 0.0, [-0.5, 1.0, 2.0], n_lags=0, aero="none")
    with pytest.raises(ValueError, match="reduced_frequency"):
        tf.statespace.strip_transfer(np.eye(2), float("nan"))
