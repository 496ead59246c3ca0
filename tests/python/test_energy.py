"""Tests of turboflutter.energy and turboflutter.plot.

Expected values come from independent sources:
- Theodorsen's isolated flat plate: Xi_plunge = 2 pi lambda F(k) and
  Xi_pitch(a) = -(pi/2) [-k (1/2 - a) + 2 (a + 1/2) (G + F k (1/2 - a))] (a = 2 x - 1, k = lambda/2,
  C = F + iG = H1 / (H1 + i H0), Hankel functions of the second kind), obtained by integrating
  Theodorsen's lift and moment over a cycle by hand; the Bessel functions by their power series
  below (independent of the library);
- the LINSUB-normalised isolated-plate matrix about the leading edge (tests/data/README.md)
  as a given coefficient matrix;
- eq. 4.5 / 4.10-4.13 of the theory text coded literally (numerical quadrature) as a third route;
- the conventional aerodynamic matrix of the cascade module (tf.aero_matrix, eq. 4.14):
  C_w = pi Im(q^H H q).
"""

import json
import math

import numpy as np
import pytest

import turboflutter as tf
from turboflutter import energy


EULER = 0.57721566490153286061


# --------------------------------------------------------------------------- independent references
def _bessel(x, terms=60):
    """J0, J1, Y0, Y1 by their power series (accurate to ~1e-15 for 0 < x <= 4)."""
    h = x / 2.0
    j0 = j1 = s0 = s1 = 0.0
    harm = 0.0
    fact = 1.0
    for m in range(terms):
        if m > 0:
            fact *= m
            harm += 1.0 / m
        t0 = (-1) ** m * h ** (2 * m) / (fact * fact)
        t1 = (-1) ** m * h ** (2 * m + 1) / (fact * fact * (m + 1))
        j0 += t0
        j1 += t1
        s0 += t0 * harm
        s1 += t1 * (2.0 * harm + 1.0 / (m + 1))
    y0 = (2.0 / math.pi) * ((math.log(h) + EULER) * j0 - s0)
    y1 = (2.0 / math.pi) * (math.log(h) + EULER) * j1 - 2.0 / (math.pi * x) - s1 / math.pi
    return j0, j1, y0, y1


def theodorsen(k):
    j0, j1, y0, y1 = _bessel(k)
    h0 = complex(j0, -y0)
    h1 = complex(j1, -y1)
    return h1 / (h1 + 1j * h0)


def isolated_le(lam):
    """Isolated flat plate, LINSUB normalisation, about the leading edge (README closed forms)."""
    C = theodorsen(lam / 2.0)
    pi = math.pi
    return np.array(
        [
            [-pi * C - 1j * pi * lam / 4, -pi * C * (1 + 0.75j * lam) - 1j * pi * lam / 4 + pi * lam**2 / 8],
            [-pi * C / 4 - 1j * pi * lam / 8, -(pi / 4) * (C * (1 + 0.75j * lam) + 0.75j * lam - 9 * lam**2 / 32)],
        ]
    )


def xi_plunge_theodorsen(lam):
    return 2.0 * math.pi * lam * theodorsen(lam / 2.0).real


def xi_pitch_theodorsen(lam, x):
    k, a = lam / 2.0, 2.0 * x - 1.0
    C = theodorsen(k)
    return -(math.pi / 2.0) * (-k * (0.5 - a) + 2.0 * (a + 0.5) * (C.imag + C.real * k * (0.5 - a)))


def work_eq45(c_le, lam, ybar, thbar, x, n=4000):
    """Eq. 4.5 with eq. 4.10-4.13 (matrix about the leading edge), trapezoidal rule."""
    t = np.linspace(0.0, 2.0 * np.pi, n + 1)
    ey, et = ybar * np.exp(1j * t), thbar * np.exp(1j * t)
    CL = 2 * c_le[0, 0] * 1j * lam * (ey + x * et) - 2 * c_le[0, 1] * et
    CM = 2 * c_le[1, 0] * 1j * lam * (ey + x * et) - 2 * c_le[1, 1] * et
    g = CL.real * (1j * ey + 1j * x * et).real + CM.real * (-1j * et).real
    return float(np.trapezoid(g, t) if hasattr(np, "trapezoid") else np.trapz(g, t))


def test_bessel_series_sanity():
    # Wronskian J1 Y0 - J0 Y1 = 2 / (pi x): checks the series independently of any library
    for x in (0.05, 0.3, 1.0, 2.5):
        j0, j1, y0, y1 = _bessel(x)
        assert j1 * y0 - j0 * y1 == pytest.approx(2.0 / (math.pi * x), rel=1e-13)


# --------------------------------------------------------------------------- given coefficients
@pytest.mark.parametrize("lam", [0.05, 0.244, 0.5, 1.0, 2.0])
def test_isolated_plunge_damping_is_theodorsen(lam):
    c = isolated_le(lam)
    assert energy.damping_from_coefficients(c, lam, "plunge", coefficient_axis=0.0) == pytest.approx(
        xi_plunge_theodorsen(lam), rel=1e-12
    )
    w = energy.work_per_cycle_from_coefficients(c, lam, plunge=0.01, coefficient_axis=0.0, method="integrate")
    assert energy.damping_from_work(w, 0.01) == pytest.approx(xi_plunge_theodorsen(lam), rel=1e-12)


@pytest.mark.parametrize("x", [-0.25, 0.0, 0.25, 0.5, 0.8])
def test_isolated_pitch_damping_any_axis_is_theodorsen(x):
    lam = np.array([0.1, 0.5, 1.2])
    c = np.stack([isolated_le(v) for v in lam])
    got = energy.damping_from_coefficients(c, lam, "pitch", pitch_axis=x, coefficient_axis=0.0)
    want = [xi_pitch_theodorsen(v, x) for v in lam]
    np.testing.assert_allclose(got, want, rtol=1e-11, atol=1e-13)


def test_closed_form_equals_time_integration_and_eq45():
    rng = np.random.default_rng(2024)
    for _ in range(20):
        c = rng.uniform(-2, 2, (2, 2)) + 1j * rng.uniform(-2, 2, (2, 2))
        lam = rng.uniform(0.01, 2.0)
        x = rng.uniform(-0.5, 1.5)
        y = complex(*rng.uniform(-1, 1, 2))
        th = complex(*rng.uniform(-1, 1, 2))
        ref = work_eq45(c, lam, y, th, x)
        closed = energy.work_per_cycle_from_coefficients(c, lam, y, th, pitch_axis=x, coefficient_axis=0.0)
        integ = energy.work_per_cycle_from_coefficients(
            c, lam, y, th, pitch_axis=x, coefficient_axis=0.0, method="integrate", n_steps=5
        )
        assert closed == pytest.approx(ref, rel=1e-9, abs=1e-9)
        assert integ == pytest.approx(closed, rel=1e-12, abs=1e-12)


def test_five_by_five_and_broadcasting():
    rng = np.random.default_rng(5)
    c5 = rng.normal(size=(3, 4, 5, 5)) + 1j * rng.normal(size=(3, 4, 5, 5))
    lam = np.linspace(0.2, 1.0, 4)
    out = energy.damping_from_coefficients(c5, lam, "pitch", pitch_axis=0.5)
    assert out.shape == (3, 4)
    np.testing.assert_allclose(out, -2.0 * c5[..., 1, 1].imag)  # closed form about the pitch axis
    outp = energy.damping_from_coefficients(c5, lam, "plunge")
    np.testing.assert_allclose(outp, -2.0 * lam * c5[..., 0, 0].real)
    cw = energy.work_per_cycle_from_coefficients(c5[0, 0], 0.3, plunge=0.01, pitch=np.array([0.0, 0.01j, 0.02]))
    assert cw.shape == (3,)
    assert isinstance(energy.damping_from_coefficients(c5[0, 0], 0.3), float)
    A = energy.work_matrix(c5, lam)
    assert A.shape == (3, 4, 2, 2)
    np.testing.assert_allclose(A, np.conj(np.swapaxes(A, -1, -2)), atol=1e-14)  # Hermitian
    np.testing.assert_allclose(-A[..., 1, 1].real, out, rtol=1e-12)


def test_amplitude_independence_and_quadratic_form():
    rng = np.random.default_rng(11)
    c = rng.normal(size=(2, 2)) + 1j * rng.normal(size=(2, 2))
    lam, x = 0.7, 0.35
    ybar, thbar = 0.03, 0.02

    def W(y, th):
        return energy.work_per_cycle_from_coefficients(c, lam, y, th, pitch_axis=x, coefficient_axis=0.1)

    base = W(ybar, thbar * np.exp(0.4j))
    for s in (1e-3, 2.5j, -7.0 + 1.0j):
        assert W(s * ybar, s * thbar * np.exp(0.4j)) == pytest.approx(abs(s) ** 2 * base, rel=1e-12)
    wy, wt = W(ybar, 0.0), W(0.0, thbar)
    b = 0.5 * (W(ybar, thbar) - W(ybar, -thbar))
    s = 0.5 * (W(ybar, 1j * thbar) - W(ybar, -1j * thbar))
    phi = np.linspace(0.0, 2.0 * np.pi, 37)
    sweep = W(ybar, thbar * np.exp(1j * phi))
    np.testing.assert_allclose(sweep, wy + wt + b * np.cos(phi) + s * np.sin(phi), rtol=1e-12, atol=1e-15)
    # pure modes normalised are the pure-mode dampings
    assert -wt / (np.pi * thbar**2) == pytest.approx(
        energy.damping_from_coefficients(c, lam, "pitch", pitch_axis=x, coefficient_axis=0.1), rel=1e-12
    )


def test_invalid_input_given_coefficients():
    c = isolated_le(0.5)
    with pytest.raises(ValueError, match="mode"):
        energy.damping_from_coefficients(c, 0.5, "flap")
    with pytest.raises(ValueError, match="plunge"):
        energy.work_per_cycle_from_coefficients(c, 0.5, plunge=complex("nan"))
    with pytest.raises(ValueError, match="pitch"):
        energy.work_per_cycle_from_coefficients(c, 0.5, pitch=np.inf)
    with pytest.raises(ValueError, match="2, 2"):
        energy.damping_from_coefficients(np.zeros((3, 3)), 0.5)
    with pytest.raises(ValueError, match="reduced_frequency"):
        energy.damping_from_coefficients(c, -1.0)
    with pytest.raises(ValueError, match="n_steps"):
        energy.work_per_cycle_from_coefficients(c, 0.5, plunge=0.1, method="integrate", n_steps=2)
    with pytest.raises(ValueError, match="method"):
        energy.work_per_cycle_from_coefficients(c, 0.5, plunge=0.1, method="fft")
    with pytest.raises(ValueError, match="amplitude"):
        energy.damping_from_work(0.3, 0.0)
    with pytest.raises(ValueError, match="finite"):
        energy.damping_from_coefficients(np.full((2, 2), np.nan + 0j), 0.5)


# --------------------------------------------------------------------------- cascade (solver)
SC1 = dict(gap_chord=0.75, stagger_deg=55.0, mach=0.18, reduced_frequency=0.244)


def test_top_level_api():
    # the acceptance checks call tf.aerodynamic_damping / tf.work_per_cycle
    assert tf.aerodynamic_damping is energy.aerodynamic_damping
    assert tf.work_per_cycle is energy.work_per_cycle


def test_sc1_sigma0_damping_from_printed_linsub_matrix(test_data):
    """The original program's printed SC1 matrix (about the leading edge, 5 digits) as given coefficients."""
    with open(test_data / "linsub_reference.json") as f:
        ref = json.load(f)["sc1_sigma0"]
    c = np.array([[complex(z["re"], z["im"]) for z in row] for row in ref["coefficients"]])
    lam = ref["reduced_frequency"]
    for mode, x in (("pitch", 0.0), ("pitch", 0.5), ("plunge", 0.5)):
        expected = energy.damping_from_coefficients(c, lam, mode, pitch_axis=x, coefficient_axis=0.0)
        got = tf.aerodynamic_damping(ref["gap_chord"], ref["stagger_deg"], ref["mach"], lam, ref["ibpa_deg"],
                                     mode=mode, pitch_axis=x)
        assert got == pytest.approx(expected, abs=3e-4)


@pytest.mark.parametrize("lam", [0.1, 0.5, 1.0, 2.0])
def test_isolated_limit_plunge_vs_theodorsen(lam):
    xi = tf.aerodynamic_damping(1000.0, 0.0, 0.0, lam, 180.0, mode="plunge")
    assert xi == pytest.approx(xi_plunge_theodorsen(lam), rel=2e-5)


@pytest.mark.parametrize("x", [0.0, 0.5])
def test_isolated_limit_pitch_vs_theodorsen(x):
    xi = tf.aerodynamic_damping(1000.0, 0.0, 0.0, 0.5, 180.0, mode="pitch", pitch_axis=x)
    assert xi == pytest.approx(xi_pitch_theodorsen(0.5, x), rel=2e-5, abs=1e-6)


def test_cascade_damping_two_routes():
    for sig in (-150.0, -40.0, 0.0, 72.0, 170.0):
        r = tf.linsub(ibpa_deg=sig, pitch_axis=0.5, **SC1)
        xi = tf.aerodynamic_damping(ibpa_deg=sig, mode="pitch", pitch_axis=0.5, **SC1)
        assert xi == pytest.approx(-2.0 * r.coefficients[1, 1].imag, rel=1e-12, abs=1e-14)
        w = energy.work_per_cycle_from_coefficients(
            r.coefficients, SC1["reduced_frequency"], pitch=0.01, pitch_axis=0.5, method="integrate", n_steps=32
        )
        assert energy.damping_from_work(w, 0.01) == pytest.approx(xi, rel=1e-10, abs=1e-12)
        # the original program's leading-edge matrix, transferred: the same damping
        r0 = tf.linsub(ibpa_deg=sig, pitch_axis=0.0, **SC1)
        xi0 = energy.damping_from_coefficients(
            r0.coefficients, SC1["reduced_frequency"], "pitch", pitch_axis=0.5, coefficient_axis=0.0
        )
        assert xi0 == pytest.approx(xi, rel=1e-7, abs=1e-9)


def test_work_matches_conventional_aero_matrix():
    y, th = 0.02 * np.exp(0.3j), 0.015 * np.exp(-1.1j)
    for sig in (-90.0, 30.0, 120.0):
        H = tf.aero_matrix(ibpa_deg=sig, pitch_axis=0.4, **SC1)
        q = np.array([y, th])
        expected = math.pi * float(np.imag(np.conj(q) @ H @ q))
        cw = tf.work_per_cycle(ibpa_deg=sig, plunge=y, pitch=th, pitch_axis=0.4, **SC1)
        assert cw == pytest.approx(expected, rel=1e-9, abs=1e-12)


def test_broadcasting_periodicity_and_amplitude_independence():
    sig = np.array([-135.0, -45.0, 15.0, 100.0])
    lam = np.array([[0.2], [0.6]])
    xi = tf.aerodynamic_damping(0.75, 55.0, 0.18, lam, sig, mode="pitch", pitch_axis=0.5)
    assert xi.shape == (2, 4)
    assert xi[1, 2] == tf.aerodynamic_damping(0.75, 55.0, 0.18, 0.6, 15.0, mode="pitch", pitch_axis=0.5)
    np.testing.assert_array_equal(xi, tf.aerodynamic_damping(0.75, 55.0, 0.18, lam, sig + 360.0, pitch_axis=0.5))
    np.testing.assert_array_equal(xi, tf.aerodynamic_damping(0.75, 55.0, 0.18, lam, sig - 720.0, pitch_axis=0.5))
    np.testing.assert_array_equal(xi, tf.aerodynamic_damping(0.75, 55.0, 0.18, lam, sig, pitch_axis=0.5, threads=2))
    for a in (1e-4, 0.05, 2.0):
        cw = tf.work_per_cycle(0.75, 55.0, 0.18, lam, sig, pitch=a, pitch_axis=0.5)
        np.testing.assert_allclose(-cw / (np.pi * a**2), xi, rtol=1e-12, atol=1e-14)
        dm = energy.mode_damping(0.75, 55.0, 0.18, lam, sig, plunge=0.0, pitch=a * 1j, pitch_axis=0.5)
        np.testing.assert_allclose(dm, xi, rtol=1e-12, atol=1e-14)
    assert tf.work_per_cycle(ibpa_deg=30.0, **SC1) == 0.0  # no motion, no work


def test_combined_mode_phase_sweep_from_pure_modes():
    y, thbar = 0.01, 0.02
    phi = np.linspace(-np.pi, np.pi, 25)
    sweep = tf.work_per_cycle(ibpa_deg=60.0, plunge=y, pitch=thbar * np.exp(1j * phi), pitch_axis=0.3, **SC1)
    xi_h = tf.aerodynamic_damping(ibpa_deg=60.0, mode="plunge", pitch_axis=0.3, **SC1)
    xi_t = tf.aerodynamic_damping(ibpa_deg=60.0, mode="pitch", pitch_axis=0.3, **SC1)
    pure = -np.pi * (xi_h * y**2 + xi_t * thbar**2)
    w = lambda th: tf.work_per_cycle(ibpa_deg=60.0, plunge=y, pitch=th, pitch_axis=0.3, **SC1)  # noqa: E731
    b = 0.5 * (w(thbar) - w(-thbar))
    s = 0.5 * (w(1j * thbar) - w(-1j * thbar))
    np.testing.assert_allclose(sweep, pure + b * np.cos(phi) + s * np.sin(phi), rtol=1e-10, atol=1e-14)


def test_near_resonance_finite_and_one_sided_continuous():
    lo, hi = tf.resonance_ibpa_deg(**SC1)
    for r in (lo, hi):
        for side in (-1.0, 1.0):
            eps = np.array([1e-2, 1e-3, 1e-4, 1e-5, 1e-6])
            xi = tf.aerodynamic_damping(ibpa_deg=r + side * eps, mode="pitch", pitch_axis=0.5, **SC1)
            assert np.isfinite(xi).all()
            d = np.abs(np.diff(xi))
            # one-sided limit exists: successive differences shrink (Cauchy), the last ones are small
            assert d[-1] < d[0]
            assert d[-1] < 0.05 * max(1.0, abs(xi[-1]))
    with pytest.raises(ValueError):
        tf.aerodynamic_damping(ibpa_deg=lo, **SC1)


def test_invalid_input_cascade():
    with pytest.raises(ValueError, match="mode"):
        tf.aerodynamic_damping(ibpa_deg=0.0, mode="bend-twist", **SC1)
    with pytest.raises(ValueError, match="gap_chord"):
        tf.aerodynamic_damping(-1.0, 55.0, 0.18, 0.244, 10.0)
    with pytest.raises(ValueError, match="stagger_deg"):
        tf.aerodynamic_damping(0.75, 95.0, 0.18, 0.244, 10.0)
    with pytest.raises(ValueError, match="mach"):
        tf.aerodynamic_damping(0.75, 55.0, 1.2, 0.244, 10.0)
    with pytest.raises(ValueError, match="reduced_frequency"):
        tf.aerodynamic_damping(0.75, 55.0, 0.18, [0.2, -0.1], 10.0)
    with pytest.raises(ValueError, match="ibpa_deg"):
        tf.aerodynamic_damping(0.75, 55.0, 0.18, 0.244, np.nan)
    with pytest.raises(ValueError, match="pitch"):
        tf.work_per_cycle(ibpa_deg=10.0, pitch=complex(0, np.inf), **SC1)
    with pytest.raises(ValueError, match="plunge"):
        tf.work_per_cycle(ibpa_deg=10.0, plunge=np.nan, **SC1)
    with pytest.raises(ValueError, match="pitch amplitude must be non-zero"):
        energy.mode_damping(ibpa_deg=10.0, plunge=0.1, pitch=0.0, reference="pitch", **SC1)
    with pytest.raises(ValueError, match="broadcast"):
        tf.aerodynamic_damping(0.75, 55.0, 0.18, [0.1, 0.2], [10.0, 20.0, 30.0])
    with pytest.raises(ValueError, match="threads"):
        tf.aerodynamic_damping(ibpa_deg=10.0, threads=0, **SC1)


# --------------------------------------------------------------------------- plots
def test_plots_return_figure_and_write_png(tmp_path):
    pytest.importorskip("matplotlib")
    from matplotlib.figure import Figure

    from turboflutter import plot

    s = np.linspace(-180.0, 180.0, 73)
    p1 = tmp_path / "ibpa.png"
    fig = plot.damping_vs_ibpa(s, np.c_[np.sin(np.deg2rad(s)), 0.5 + 0 * s], resonance_ibpa_deg=(-50.0, 130.0),
                               label=["a", "b"], path=p1)
    assert isinstance(fig, Figure)
    assert p1.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    ax = fig.axes[0]
    assert sorted(round(line.get_xdata()[0], 6) for line in ax.lines if line.get_linestyle() == "--") == [-50.0, 130.0]
    p2 = tmp_path / "lam.png"
    fig2 = plot.damping_vs_frequency(np.linspace(0.1, 1.0, 10), np.linspace(-1, 1, 10), path=p2)
    assert isinstance(fig2, Figure) and p2.stat().st_size > 1000
    with pytest.raises(ValueError, match="shape"):
        plot.damping_vs_ibpa(s, np.zeros(5))


def test_damping_curve_plot_marks_solver_resonances(tmp_path):
    pytest.importorskip("matplotlib")
    from turboflutter import plot

    fig = plot.damping_curve(**SC1, mode="pitch", pitch_axis=0.5, n=37, path=tmp_path / "sc1.png")
    lo, hi = tf.resonance_ibpa_deg(**SC1)
    marks = sorted(line.get_xdata()[0] for line in fig.axes[0].lines if line.get_linestyle() == "--")
    np.testing.assert_allclose(marks, sorted([lo, hi]))
    assert (tmp_path / "sc1.png").stat().st_size > 1000
