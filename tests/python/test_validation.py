"""The validation layer: C++ owns the checks and their messages, turboflutter._args converts.

Each issue reproducer of hostile input is a regression test here: a TypeError / ValueError naming
the parameter in the caller's units, or finite values with honest flags."""

import math

import numpy as np
import pytest

import turboflutter as tf
import turboflutter.energy as en
import turboflutter.flutter as fl
import turboflutter.rotor as rot
import turboflutter.statespace as ss
from turboflutter import _args, _core


def blade(rho=1.2, n=1):
    s = fl.Strip(chord=0.1, span=0.05, stagger_deg=40.0, mach=0.5, velocity=170.0, density=rho,
                 mode_shape=np.eye(2), gap_chord=0.9, pitch_axis=0.5)
    m = np.diag([0.5, 2e-4])
    k = np.diag(m.diagonal() * (2 * np.pi * np.array([80.0, 250.0])) ** 2)
    return fl.BladeModel(mass=m, stiffness=k, strips=[s] * n)


def synthetic(index, lam, sigma_deg):
    return np.array([[-0.5 + 0.1j * lam, -1.0], [0.05, -0.2j * lam]])


# --------------------------------------------------------------------------- the exception
def test_invalid_argument_is_a_value_error_with_the_parameter():
    with pytest.raises(_core.InvalidArgument) as e:
        tf.linsub(0.75, 55.0, 1.5, 0.244, 72.0)
    assert isinstance(e.value, ValueError)
    assert e.value.parameter == "mach"
    assert e.value.requirement == "in [0, 1)"
    assert e.value.value == 1.5


def test_angles_are_restated_in_degrees():
    # C++ checks the stagger in radians; the message and the attributes are in degrees
    with pytest.raises(ValueError, match=r"^stagger_deg must be finite and in \(-90, 90\) deg, got 91$") as e:
        tf.linsub(0.75, 91.0, 0.5, 0.244, 72.0)
    assert e.value.parameter == "stagger_deg"
    assert e.value.value == pytest.approx(91.0, rel=1e-14)
    with pytest.raises(ValueError, match=r"^strips\[0\]\.stagger_deg must be .* got 95$"):
        s = fl.Strip(chord=0.1, span=0.05, stagger_deg=40.0, mach=0.5, velocity=170.0, density=1.2,
                     mode_shape=np.eye(2), gap_chord=0.9)
        s._c.stagger = math.radians(95.0)
        fl.BladeModel(mass=np.eye(2), stiffness=np.eye(2), strips=[s])
    with pytest.raises(ValueError, match=r"ibpa_deg\[1\] must be finite, got nan"):
        fl.pk(blade(), [0.0, np.nan], aero=synthetic)
    # the radian C++ API says both units
    p = _core.cascade.CascadeParams()
    p.gap_chord, p.mach, p.reduced_frequency, p.stagger = 1.0, 0.5, 1.0, 2.0
    with pytest.raises(ValueError, match=r"got 114\.59\d* deg|got 114\.59"):
        p.validate()


def test_angular_frequency_restated_in_hz():
    m = blade()
    with pytest.raises(ValueError, match=r"^start_frequency_hz\[0, 1\] must be > 0 .*got -2$"):
        fl.pk(m, [0.0], aero=synthetic, start_frequency_hz=[[np.nan, -2.0]])


def test_context_keeps_the_parameter():
    # a point of an energy sweep and a model built in a sweep keep the name (and the degrees)
    with pytest.raises(ValueError, match=r"^stagger_deg must be .* got 95 \(at point 1\)$"):
        en.aerodynamic_damping(0.75, [55.0, 95.0], 0.18, 0.244, 72.0)


def test_n_points_none_is_the_default_everywhere():
    r0 = tf.linsub(0.75, 55.0, 0.18, 0.244, 72.0, n_points=None)
    assert r0.n_points >= 2
    for call in (lambda n: tf.linsub(0.75, 55.0, 0.18, 0.244, 72.0, n_points=n),
                 lambda n: en.aerodynamic_damping(0.75, 55.0, 0.18, 0.244, 72.0, n_points=n),
                 lambda n: fl.generalized_aero_force(blade(), 500.0, 45.0, n_points=n)):
        call(None)
        with pytest.raises(ValueError, match="n_points must be None"):
            call(0)
        with pytest.raises(ValueError, match="n_points"):
            call(1)
    np.testing.assert_array_equal(fl.generalized_aero_force(blade(), 500.0, 45.0),
                                  fl.generalized_aero_force(blade(), 500.0, 45.0, n_points=None))


# --------------------------------------------------------------------------- issue 19, item 5
def test_numeric_strings_are_not_numbers():
    with pytest.raises(TypeError, match="k must be a real number, got str '0.5'"):
        fl.theodorsen_function("0.5")
    with pytest.raises(TypeError, match="reduced_frequency"):
        tf.linsub(0.75, 55.0, 0.18, "0.244", 72.0)
    with pytest.raises(TypeError, match="ibpa_deg"):
        en.aerodynamic_damping(0.75, 55.0, 0.18, 0.244, "72")


def test_bools_are_not_numbers():
    with pytest.raises(TypeError, match="gap_chord"):
        tf.linsub(True, 55.0, 0.18, 0.244, 72.0)
    with pytest.raises(TypeError, match="n_blades"):
        fl.gap_chord_from_radius(0.1, True, 0.03)
    with pytest.raises(TypeError, match="mach"):
        en.aerodynamic_damping(0.75, 55.0, [True, False], 0.244, 72.0)
    with pytest.raises(TypeError, match="secant"):
        fl.pk(blade(), [0.0], aero=synthetic, secant=1)


def test_complex_where_real_is_meant():
    with pytest.raises(TypeError, match="rpm must be real, got complex entries"):
        fl.StructuralTable(np.array([0.0, 1e4]) * (1 + 1j), np.eye(2), np.eye(2))
    with pytest.raises(TypeError, match="omega"):
        fl.generalized_aero_force(blade(), 500.0 + 1j, 45.0)
    # a zero imaginary part is a real number
    assert fl.theodorsen_function(0.5 + 0j) == fl.theodorsen_function(0.5)


def test_non_integer_counts():
    with pytest.raises(TypeError, match="n_blades must be an integer, got float 2.5"):
        fl.gap_chord_from_radius(0.1, 2.5, 0.03)
    assert fl.gap_chord_from_radius(0.1, 3.0, 0.03) == pytest.approx(2 * np.pi * 0.1 / (3 * 0.03), rel=1e-15)
    with pytest.raises(TypeError, match="n_blades"):
        rot.ibpa_deg(7.5)
    with pytest.raises(TypeError, match="n_points"):
        tf.linsub(0.75, 55.0, 0.18, 0.244, 72.0, n_points=20.5)


def test_overflowing_work_is_an_error():
    with pytest.raises(ValueError, match="plunge and pitch: the work per cycle .* beyond the double range"):
        tf.work_per_cycle(0.75, 55, 0.18, 0.244, 72, plunge=1e200, pitch=1e200)
    # large but representable amplitudes: C_w is exactly quadratic in them
    cw1 = tf.work_per_cycle(0.75, 55, 0.18, 0.244, 72, plunge=1.0, pitch=1.0)
    cw = tf.work_per_cycle(0.75, 55, 0.18, 0.244, 72, plunge=1e150, pitch=1e150)
    assert math.isfinite(cw) and cw == pytest.approx(cw1 * 1e300, rel=1e-12)
    with pytest.raises(ValueError, match="amplitude"):
        en.damping_from_work(1e300, 1e-200)


def test_mac_of_huge_and_tiny_vectors_in_unit_interval():
    expected = 36.0 / 42.0  # |(1,1,1).(1,2,3)|^2 / (3 * 14): MAC is scale invariant
    assert fl.mac([1e300] * 3, [1, 2, 3]) == pytest.approx(expected, rel=1e-14)
    assert fl.mac([1e-300] * 3, [1, 2, 3]) == pytest.approx(expected, rel=1e-14)
    assert fl.mac([1.0, 2.0], [1.0, 2.0]) <= 1.0
    m = fl.mac_matrix(np.array([[1e300], [1e300], [1e300]]), np.array([[1.0], [2.0], [3.0]]))
    assert 0.0 <= m[0, 0] <= 1.0


def test_track_sweep_refuses_different_ibpa_sets():
    m = blade()
    a = fl.pk(m, [0.0, 90.0], aero=synthetic)
    b = fl.pk(m, [0.0, 180.0], aero=synthetic)
    with pytest.raises(ValueError, match=r"results\[1\] must have the IBPAs and modes of results\[0\]"):
        fl.track_sweep([a, b])
    with pytest.raises(TypeError, match=r"results\[1\] must be a turboflutter"):
        fl.track_sweep([a, None])
    out = fl.track_sweep([a, a])
    assert len(out) == 2 and isinstance(out[0], fl.PkResult)
    np.testing.assert_array_equal(out[1].eigenvalues, a.eigenvalues)  # the same point: identity


# --------------------------------------------------------------------------- issue 19, item 6
@pytest.mark.parametrize("big", [2**31, 2**63, -(2**31) - 1])
def test_integers_beyond_range(big):
    for call in (lambda: tf.linsub(0.75, 55.0, 0.18, 0.244, 72.0, n_points=big),
                 lambda: fl.pk(blade(), [0.0], aero=synthetic, max_iter=big),
                 lambda: rot.ibpa_deg(big),
                 lambda: tf.linsub_grid(0.75, 55.0, 0.18, [0.2], [30.0], threads=big)):
        with pytest.raises(ValueError) as e:
            call()
        assert "incompatible function arguments" not in str(e.value)
        assert str(big) in str(e.value)


def test_wrong_object_types_name_the_parameter():
    with pytest.raises(TypeError, match="model must be a turboflutter.flutter.BladeModel, got NoneType"):
        fl.generalized_aero_force(None, 500.0, 45.0)
    with pytest.raises(TypeError, match="model"):
        fl.pk("blade", [0.0])
    with pytest.raises(TypeError, match="model"):
        ss.fit_strips(None, 0.0, [0.1, 0.2])
    with pytest.raises(TypeError, match="strips"):
        fl.modal_mass(None, [])
    with pytest.raises(TypeError, match="aero"):
        fl.pk(blade(), [0.0], aero=3)


def test_wrong_shapes_name_the_parameter():
    with pytest.raises(TypeError, match="ibpa_deg must be 0-D or 1-D"):
        fl.pk(blade(), np.zeros((2, 2)), aero=synthetic)
    with pytest.raises(TypeError, match="a must be 1-D"):
        fl.mac(np.eye(2), [1.0, 2.0])
    with pytest.raises(ValueError, match="linsub_block must have shape"):
        ss.strip_transfer(np.eye(3), 0.5)
    with pytest.raises(ValueError, match="broadcast"):
        en.aerodynamic_damping(0.75, [55.0, 50.0], 0.18, [0.2, 0.3, 0.4], 72.0)


def test_empty_arrays_name_the_right_parameter():
    with pytest.raises(ValueError, match="^ibpa_deg must not be empty"):
        tf.aerodynamic_damping(0.75, 55, 0.18, 0.244, [])
    with pytest.raises(ValueError, match="^plunge must not be empty"):
        tf.work_per_cycle(0.75, 55, 0.18, 0.244, 72, plunge=[], pitch=0.1)


def test_theodorsen_function_at_tiny_frequency():
    # C(k) -> 1 as k -> 0; no Bessel overflow escapes for subnormal k
    for k in (5e-324, 1e-300, 1e-20, 1e-9):
        c = fl.theodorsen_function(k)
        assert np.isfinite(c.real) and np.isfinite(c.imag)
        assert abs(c - 1.0) < 1e-6
    # the small-argument branch joins the Bessel-function evaluation smoothly
    below, above = fl.theodorsen_function(0.999999e-8), fl.theodorsen_function(1.000001e-8)
    assert abs(below - above) < 1e-12
    # against an independent evaluation of H1 / (H1 + i H0) in 50-digit arithmetic
    mpmath = pytest.importorskip("mpmath")
    mpmath.mp.dps = 50
    for k in (1e-300, 1e-12, 3e-9, 2e-8, 0.3):
        h0 = mpmath.besselj(0, k) - 1j * mpmath.bessely(0, k)
        h1 = mpmath.besselj(1, k) - 1j * mpmath.bessely(1, k)
        ref = complex(h1 / (h1 + 1j * h0))
        assert abs(fl.theodorsen_function(k) - ref) <= 1e-14 * abs(ref), k


# --------------------------------------------------------------------------- results are bound classes
def test_results_are_bound_classes_with_repr():
    m = blade()
    r = fl.pk(m, [0.0, 90.0], aero=synthetic)
    assert type(r) is _core.flutter.PkResult and fl.PkResult is _core.flutter.PkResult
    assert repr(r).startswith("PkResult(n_ibpa=2, P=2")
    assert r.eigenvalues.shape == (2, 2) and r.eigenvectors.shape == (2, 2, 2)
    assert r.reduced_frequency.shape == (2, 2, 1) and r.messages[0][0] == ""
    np.testing.assert_array_equal(r.ibpa_deg, [0.0, 90.0])
    np.testing.assert_allclose(r.frequency_hz, r.eigenvalues.imag / (2 * np.pi), rtol=1e-15)
    np.testing.assert_allclose(r.damping_ratio, -r.eigenvalues.real / np.abs(r.eigenvalues), rtol=1e-14)
    # the mass factor is the upper Cholesky factor of the modal mass
    np.testing.assert_allclose(r.mass_factor.T @ r.mass_factor, m.mass, rtol=1e-14)
    with pytest.raises(AttributeError):
        r.eigenvalues = None
    c = tf.linsub(0.75, 55.0, 0.18, 0.244, 72.0)
    assert isinstance(c, tf.CascadeResult) and "CascadeResult(" in repr(c)
    assert c.coefficients.flags.c_contiguous
    lo, hi = tf.resonance_ibpa_deg(0.75, 55.0, 0.18, 0.244)
    assert c.resonance_ibpa_deg == pytest.approx((lo, hi), rel=1e-15)


def test_args_signature_convention():
    # every helper takes (value, name, ...)
    assert _args.real(np.float32(2.5), "x") == 2.5
    assert _args.integer(np.int64(3), "n") == 3
    with pytest.raises(TypeError, match="x must be a real number"):
        _args.real([1.0], "x")
    assert _args.n_points(None) == 0
    with pytest.raises(ValueError):
        _args.seed(-1)
    assert issubclass(_args.ArgumentTypeError, TypeError) and issubclass(_args.ArgumentTypeError, ValueError)


# --------------------------------------------------------------------------- fuzz findings
def test_derived_quantities_beyond_the_double_range_are_errors():
    # s/c = 2 pi r / (N c) overflows for a subnormal chord
    with pytest.raises(ValueError, match="radius and chord: s/c"):
        fl.gap_chord_from_radius(0.3, 20, 5e-324)
    # the section inertia grows as chord^3
    with pytest.raises(ValueError, match="material_density, thickness and chord"):
        fl.flat_plate_section(7800.0, 0.002, 1e200, 0.4)
    m, s, i = fl.flat_plate_section(7800.0, 0.002, 0.1, 0.4)
    assert m == pytest.approx(7800.0 * 0.002 * 0.1, rel=1e-15)
    # lambda^2 x_p^2 overflows
    with pytest.raises(ValueError, match="reduced_frequency and pitch_axis"):
        fl.theodorsen_coefficients(1e200, -1.0)


def test_gap_chord_has_a_lower_bound():
    # a collocation at s/c = 1e-300 was singular ("internal error"); now refused up front
    with pytest.raises(ValueError, match=r"^gap_chord must be >= 1e-3"):
        tf.linsub(1e-300, 55.0, 0.18, 0.244, 72.0, n_points=12)
    with pytest.raises(ValueError, match="gap_chord"):
        en.aerodynamic_damping(1e-300, 55.0, 0.18, 0.244, 72.0, n_points=12)


def test_matrix_arguments_of_the_wrong_dimension_name_the_parameter():
    for call in (lambda: rot.travelling_wave_coefficients(np.zeros((2, 2, 2)), 2),
                 lambda: rot.circulant_deviation(np.inf, 8)):
        with pytest.raises(TypeError, match="^L must be 2-D"):
            call()
    with pytest.raises(TypeError, match="aero_self"):
        rot.predict_centroid(1.0, 1e4, np.zeros((2, 2, 2)), 0.01)


def test_infinite_ibpa_is_refused_without_a_numpy_warning():
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(ValueError, match="ibpa_deg"):
            tf.work_per_cycle(0.75, 55.0, 0.18, 0.244, -np.inf, plunge=0.01, pitch=0.02j)


def test_fuzz_findings_at_the_ends_of_the_double_range():
    # a subnormal Mach number made the Smith kernel singular ("internal error"): refused, 0 is the
    # incompressible value; the smallest normal one gives the incompressible coefficients
    with pytest.raises(ValueError, match="^mach must be 0 or normal"):
        tf.linsub(0.75, 55.0, 5e-324, 0.244, 72.0, n_points=12)
    c0 = tf.linsub(0.75, 55.0, 0.0, 0.244, 72.0, n_points=12).coefficients
    c1 = tf.linsub(0.75, 55.0, 1e-300, 0.244, 72.0, n_points=12).coefficients
    assert np.abs(c1 - c0).max() <= 1e-12 * np.abs(c0).max()
    # resonance IBPAs of a gap beyond the cascade's range overflowed to inf: refused
    with pytest.raises(ValueError, match="^gap_chord must be in"):
        tf.resonance_ibpa_deg(1e308, 55.0, 0.5, 0.244)
    # Theodorsen's function at huge k: the Bessel functions returned NaN; from k = 1e3 on the
    # large-argument form C(k) = 1/2 + 1/(16 k^2) - i (1/(8 k) - 7/(128 k^3)) + O(k^-4) (Hankel
    # asymptotics, three terms): the limit 1/2 at 1e308; the Bessel form agrees with it to O(k^-4)
    # at k = 100 and joins it continuously at 1e3
    for k in (1e308, 1e12):
        c = fl.theodorsen_function(k)
        assert np.isfinite(c) and abs(c - (0.5 - 0.125j / k)) <= 1e-15
    def form(k):
        return 0.5 + 0.0625 / k**2 - 1j * (0.125 / k - 7.0 / 128.0 / k**3)

    assert abs(fl.theodorsen_function(100.0) - form(100.0)) <= 0.2 / 100.0**4
    for k in (0.9999999e3, 1.0000001e3):  # the Bessel form below 1e3, the large-k form above
        assert abs(fl.theodorsen_function(k) - form(k)) <= 1e-12
