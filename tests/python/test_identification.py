"""Identification from sampled signals (turboflutter.identification); the same cases as
tests/cpp/identification/signals.test.cpp where it matters, plus the chain from a synthetic
"CFD" record of harmonic pitching to the aerodynamic damping of the energy method."""

import numpy as np
import pytest
import turboflutter as tf


def test_harmonic_fit_after_transient():
    w = 2 * np.pi * 184.56
    Y = 0.0027 * np.exp(0.4j)
    t = 5e-5 * np.arange(4000)
    y = 0.3 + (Y * np.exp(1j * w * t)).real + 1e-3 * np.exp(-t / 0.01) * np.cos(2 * w * t)
    f = tf.identification.harmonic_fit(t, y, w, periods=4)
    assert abs(f.amplitude - Y) < 1e-9
    assert abs(f.mean - 0.3) < 1e-9
    assert f.residual < 1e-6


def test_first_order_lag_frequency_response():
    # exact response of y' = (K q - y)/tau to a sharp step (ramp tau/10), sampled finely
    K, tau, ramp, t0 = 1.7, 0.01, 0.001, 0.002
    t = np.arange(0.0, 0.12, tau / 200)
    q = tf.identification.step_motion(t, 1.0, t0, ramp)
    # integrate with many substeps (exponential integrator for the linear ODE, q linear in between)
    y = np.zeros_like(t)
    for i in range(1, t.size):
        ts = np.linspace(t[i - 1], t[i], 51)
        qs = tf.identification.step_motion(ts, 1.0, t0, ramp)
        v = y[i - 1]
        for j in range(1, ts.size):
            h = ts[j] - ts[j - 1]
            qm = 0.5 * (qs[j] + qs[j - 1])
            v = K * qm + (v - K * qm) * np.exp(-h / tau)
        y[i] = v
    w = np.array([10.0, 100.0, 300.0])
    H = tf.identification.frequency_response(t, q, y, w)
    np.testing.assert_allclose(H, K / (1 + 1j * w * tau), rtol=2e-4)


def test_synthetic_record_to_damping():
    # a "CFD" record: pitch about mid-chord alpha = a0 sin(w t) (LINSUB's pitch, anticlockwise),
    # the moment coefficient from LINSUB's coefficient C11 plus a start-up transient; the
    # identified coefficient and the work per cycle give the energy method's damping
    sc1 = dict(gap_chord=0.75, stagger_deg=55.0, mach=0.18, reduced_frequency=0.244, ibpa_deg=72.0, pitch_axis=0.5)
    c11 = tf.linsub(**sc1).coefficients[1, 1]
    w, a0 = 2 * np.pi * 20.0, 0.01
    t = np.linspace(0.0, 1.0, 20001)
    alpha = (a0 * np.exp(1j * w * t) * (-1j)).real          # a0 sin(w t): Q = -i a0
    m = (c11 * a0 * (-1j) * np.exp(1j * w * t)).real + 2e-4 * np.exp(-t / 0.05)
    c = tf.identification.coefficient(t, alpha, m, w, periods=10)
    assert abs(c - c11) < 1e-6 * abs(c11)
    # work of the moment (LINSUB normalisation m / (rho U^2 c^2)) on the pitch per cycle:
    # pi a0^2 Im C11; the energy method normalises the work with (1/2) rho U^2 c^2, so
    # C_w = 2 * work and the damping is -C_w / (pi a0^2) = -2 Im C11
    work = tf.identification.work_per_cycle(t, alpha, m, w, periods=10)
    assert work == pytest.approx(np.pi * a0**2 * c11.imag, rel=1e-5)
    xi = tf.aerodynamic_damping(0.75, 55.0, 0.18, 0.244, 72.0, mode="pitch", pitch_axis=0.5)
    assert -2.0 * work / (np.pi * a0**2) == pytest.approx(xi, rel=1e-5)


def test_errors():
    t = np.linspace(0.0, 1.0, 100)
    with pytest.raises(ValueError, match="omega"):
        tf.identification.harmonic_fit(t, np.zeros(100), -1.0)
    with pytest.raises(ValueError, match="y.size"):
        tf.identification.harmonic_fit(t, np.zeros(99), 20.0)
    with pytest.raises(ValueError, match="strictly increasing"):
        tf.identification.work_per_cycle(np.r_[t[:5], t[4:-1]], np.zeros(100), np.zeros(100), 20.0)
    with pytest.raises(ValueError, match="motion has no component"):
        tf.identification.coefficient(t, np.zeros(100), np.ones(100), 20.0)
