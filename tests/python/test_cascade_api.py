"""API tests of the cascade bindings: shapes, types, keyword names, errors.

The numerical validation of the solver is in test_cascade.py.
"""

import math
import threading

import numpy as np
import pytest

import turboflutter as tf
from turboflutter import _core

SC1 = dict(gap_chord=0.75, stagger_deg=55.0, mach=0.18, reduced_frequency=0.244)


def sc1(**kw):
    args = dict(SC1, ibpa_deg=72.0)
    args.update(kw)
    return args


# --------------------------------------------------------------------------- linsub
def test_linsub_result_types():
    r = tf.linsub(gap_chord=0.75, stagger_deg=55.0, mach=0.18, reduced_frequency=0.244, ibpa_deg=72.0,
                  n_points=None, pitch_axis=0.0, kernel="auto")
    assert isinstance(r, tf.CascadeResult)
    assert isinstance(r.coefficients, np.ndarray)
    assert r.coefficients.shape == (5, 5)
    assert r.coefficients.dtype == np.complex128
    assert np.all(np.isfinite(r.coefficients))
    assert isinstance(r.waves_propagate, bool)
    assert isinstance(r.resonance_ibpa_deg, tuple) and len(r.resonance_ibpa_deg) == 2
    lo, hi = r.resonance_ibpa_deg
    assert isinstance(lo, float) and isinstance(hi, float)
    assert -180.0 <= lo <= hi <= 180.0
    assert isinstance(r.n_points, int) and r.n_points >= 2
    assert r.kernel in ("smith", "whitehead")
    assert isinstance(r.series_terms, int) and r.series_terms >= 0
    assert not hasattr(r, "truncation_error")  # removed: it did not estimate the coefficients' error


def test_linsub_positional_equals_keywords():
    a = tf.linsub(0.75, 55.0, 0.18, 0.244, 72.0)
    b = tf.linsub(**sc1())
    np.testing.assert_array_equal(a.coefficients, b.coefficients)


def test_linsub_accepts_numpy_scalars_and_ints():
    a = tf.linsub(np.float64(0.75), np.float32(55.0), 0.18, 0.244, np.int64(72), n_points=np.int32(12))
    b = tf.linsub(0.75, 55.0, 0.18, 0.244, 72, n_points=12)
    assert a.n_points == 12
    np.testing.assert_allclose(a.coefficients, b.coefficients, rtol=1e-6)


def test_linsub_result_is_frozen():
    r = tf.linsub(**sc1())
    with pytest.raises(AttributeError):
        r.n_points = 3


def test_n_points_option():
    r = tf.linsub(**sc1(n_points=12))
    assert r.n_points == 12
    assert tf.linsub(**sc1()).n_points >= 2


def test_kernel_option_and_auto_routing():
    r = tf.linsub(**sc1(mach=0.0, ibpa_deg=0.0, kernel="auto"))
    assert r.kernel == "whitehead"
    assert tf.linsub(**sc1(mach=0.0, ibpa_deg=60.0, kernel="whitehead")).kernel == "whitehead"
    assert tf.linsub(**sc1(kernel="smith")).kernel == "smith"
    assert tf.linsub(**sc1(kernel="SMITH")).kernel == "smith"


def test_wave_rows_and_columns_zero_when_cut_off():
    lo, hi = tf.resonance_ibpa_deg(**SC1)
    for sigma in np.linspace(-179.0, 179.0, 37):
        if abs(sigma - lo) < 1e-6 or abs(sigma - hi) < 1e-6:
            continue
        r = tf.linsub(**sc1(ibpa_deg=float(sigma), n_points=10))
        if not r.waves_propagate:
            assert np.all(r.coefficients[3:, :] == 0)
            assert np.all(r.coefficients[:, 3:] == 0)


def test_resonance_ibpa_deg_matches_result():
    lo, hi = tf.resonance_ibpa_deg(**SC1)
    assert (lo, hi) == pytest.approx(tf.linsub(**sc1()).resonance_ibpa_deg, abs=1e-12)
    assert lo <= hi
    lo0, hi0 = tf.resonance_ibpa_deg(0.75, 55.0, 0.0, 0.244)
    assert lo0 == 0.0 and hi0 == 0.0
    assert isinstance(lo, float)


def test_ibpa_wrapping_in_degrees():
    a = tf.linsub(**sc1(ibpa_deg=72.0))
    b = tf.linsub(**sc1(ibpa_deg=72.0 + 3 * 360.0))
    c = tf.linsub(**sc1(ibpa_deg=72.0 - 360.0))
    np.testing.assert_allclose(a.coefficients, b.coefficients, rtol=0, atol=1e-13)
    np.testing.assert_allclose(a.coefficients, c.coefficients, rtol=0, atol=1e-13)


# --------------------------------------------------------------------------- aero_matrix
def test_aero_matrix_shape():
    h = tf.aero_matrix(0.75, 55.0, 0.18, 0.244, 72.0)
    assert isinstance(h, np.ndarray) and h.shape == (2, 2) and h.dtype == np.complex128
    assert np.all(np.isfinite(h))
    h0 = tf.aero_matrix(0.75, 55.0, 0.18, 0.244, 72.0, pitch_axis=0.0)
    h5 = tf.aero_matrix(0.75, 55.0, 0.18, 0.244, 72.0, pitch_axis=0.5)
    np.testing.assert_array_equal(h, h5)
    # the plunge-force entry does not depend on the axis
    assert h0[0, 0] == pytest.approx(h5[0, 0], rel=1e-12)


# --------------------------------------------------------------------------- linsub_grid
def test_linsub_grid_shape_and_values():
    lam = np.array([0.1, 0.244, 0.8])
    ibpa = np.array([-150.0, -30.0, 72.0, 150.0])
    g = tf.linsub_grid(gap_chord=0.75, stagger_deg=55.0, mach=0.18, reduced_frequency=lam, ibpa_deg=ibpa,
                       n_points=20, pitch_axis=0.0, threads=2)
    assert isinstance(g, np.ndarray) and g.dtype == np.complex128
    assert g.shape == (len(ibpa), len(lam), 5, 5)
    assert g.flags.c_contiguous
    for i, s in enumerate(ibpa):
        for j, k in enumerate(lam):
            r = tf.linsub(0.75, 55.0, 0.18, float(k), float(s), n_points=20)
            np.testing.assert_allclose(g[i, j], r.coefficients, rtol=1e-12, atol=1e-14)


def test_linsub_grid_independent_of_threads():
    lam = np.linspace(0.05, 1.5, 7)
    ibpa = np.linspace(-175.0, 175.0, 11)
    g1 = tf.linsub_grid(**SC1 | dict(reduced_frequency=lam), ibpa_deg=ibpa, n_points=16, threads=1)
    g2 = tf.linsub_grid(**SC1 | dict(reduced_frequency=lam), ibpa_deg=ibpa, n_points=16, threads=2)
    g3 = tf.linsub_grid(**SC1 | dict(reduced_frequency=lam), ibpa_deg=ibpa, n_points=16, threads=5)
    np.testing.assert_array_equal(g1, g2)
    np.testing.assert_array_equal(g1, g3)


def test_linsub_grid_scalars_and_lists():
    lam = [0.1, 0.5]
    g = tf.linsub_grid(0.75, 55.0, 0.18, reduced_frequency=lam, ibpa_deg=30.0, n_points=10, threads=1)
    assert g.shape == (2, 5, 5)
    g = tf.linsub_grid(0.75, 55.0, 0.18, reduced_frequency=0.5, ibpa_deg=[30.0, 60.0, 90.0], n_points=10)
    assert g.shape == (3, 5, 5)
    g = tf.linsub_grid(0.75, 55.0, 0.18, reduced_frequency=0.5, ibpa_deg=30.0, n_points=10)
    assert g.shape == (5, 5)
    g = tf.linsub_grid(0.75, 55.0, 0.18, reduced_frequency=[0.5], ibpa_deg=[30.0], n_points=10)
    assert g.shape == (1, 1, 5, 5)
    g = tf.linsub_grid(0.75, 55.0, 0.18, reduced_frequency=np.array([], dtype=float), ibpa_deg=[30.0])
    assert g.shape == (1, 0, 5, 5) and g.dtype == np.complex128


def test_linsub_grid_from_python_threads():
    """The GIL is released: concurrent calls from Python threads work and agree."""
    lam = np.linspace(0.1, 1.0, 5)
    ibpa = np.linspace(-170.0, 170.0, 9)
    ref = tf.linsub_grid(0.75, 55.0, 0.18, lam, ibpa, n_points=12, threads=1)
    out = [None] * 3

    def work(i):
        out[i] = tf.linsub_grid(0.75, 55.0, 0.18, lam, ibpa, n_points=12, threads=1)

    ts = [threading.Thread(target=work, args=(i,)) for i in range(3)]
    for t in ts:
        t.start()
    for t in ts:
        t.join(timeout=300)
    for o in out:
        np.testing.assert_array_equal(o, ref)


# --------------------------------------------------------------------------- errors
NAN, INF = math.nan, math.inf

BAD_INPUTS = [
    ("gap_chord", 0.0), ("gap_chord", -1.0), ("gap_chord", NAN), ("gap_chord", INF), ("gap_chord", "1"),
    ("gap_chord", None), ("gap_chord", 1 + 1j), ("gap_chord", True),
    ("stagger_deg", 90.0), ("stagger_deg", -90.0), ("stagger_deg", 120.0), ("stagger_deg", NAN),
    ("stagger_deg", "55"),
    ("mach", 1.0), ("mach", 1.5), ("mach", -0.1), ("mach", NAN), ("mach", -INF),
    ("reduced_frequency", -0.1), ("reduced_frequency", NAN), ("reduced_frequency", INF),
    ("reduced_frequency", [0.1]), ("reduced_frequency", None),
    ("ibpa_deg", NAN), ("ibpa_deg", INF), ("ibpa_deg", "72"), ("ibpa_deg", None),
    ("n_points", 1), ("n_points", 0), ("n_points", -5), ("n_points", 2.5), ("n_points", "20"), ("n_points", True),
    ("pitch_axis", NAN), ("pitch_axis", INF), ("pitch_axis", "0"), ("pitch_axis", 1e200), ("pitch_axis", -2e4),
    ("kernel", "foo"), ("kernel", 3), ("kernel", None), ("kernel", ""),
]


@pytest.mark.parametrize("name,value", BAD_INPUTS)
def test_linsub_invalid_input_raises_value_error(name, value):
    with pytest.raises(ValueError, match=name):
        tf.linsub(**sc1(**{name: value}))


@pytest.mark.parametrize("name,value", [bi for bi in BAD_INPUTS if bi[0] != "reduced_frequency" or bi[1] != [0.1]])
def test_aero_matrix_invalid_input_raises_value_error(name, value):
    with pytest.raises(ValueError, match=name):
        tf.aero_matrix(**sc1(**{name: value}))


@pytest.mark.parametrize("name,value", [bi for bi in BAD_INPUTS if bi[0] in ("gap_chord", "stagger_deg", "mach")
                                        or (bi[0] == "reduced_frequency" and bi[1] != [0.1])])
def test_resonance_invalid_input_raises_value_error(name, value):
    with pytest.raises(ValueError, match=name):
        tf.resonance_ibpa_deg(**dict(SC1, **{name: value}))


def test_error_message_names_range():
    with pytest.raises(ValueError, match=r"mach.*\[0, 1\)"):
        tf.linsub(**sc1(mach=1.2))
    with pytest.raises(ValueError, match=r"stagger_deg.*90"):
        tf.linsub(**sc1(stagger_deg=91.0))
    with pytest.raises(ValueError, match=r"n_points.*2"):
        tf.linsub(**sc1(n_points=1))
    with pytest.raises(ValueError, match=r"kernel.*whitehead"):
        tf.linsub(**sc1(kernel="bogus"))


def test_actuator_disc_limit_is_value_error():
    with pytest.raises(ValueError):
        tf.linsub(**sc1(reduced_frequency=0.0, ibpa_deg=0.0))
    with pytest.raises(ValueError):
        tf.linsub(**sc1(reduced_frequency=0.0, ibpa_deg=360.0))


def test_steady_cascade_with_nonzero_ibpa_works():
    r = tf.linsub(**sc1(reduced_frequency=0.0, ibpa_deg=45.0))
    assert np.all(np.isfinite(r.coefficients))


def test_exact_resonance_is_value_error():
    lo, hi = tf.resonance_ibpa_deg(**SC1)
    assert lo < hi
    for s in (lo, hi):
        with pytest.raises(ValueError):
            tf.linsub(**sc1(ibpa_deg=s))


def test_whitehead_kernel_needs_zero_mach():
    with pytest.raises(ValueError, match="kernel|mach"):
        tf.linsub(**sc1(mach=0.3, kernel="whitehead"))


@pytest.mark.parametrize(
    "kw",
    [
        dict(reduced_frequency=[[0.1, 0.2]]),
        dict(ibpa_deg=np.zeros((2, 2))),
        dict(reduced_frequency=[0.1, NAN]),
        dict(ibpa_deg=[10.0, INF]),
        dict(reduced_frequency=[0.1, -0.2]),
        dict(reduced_frequency=["a"]),
        dict(ibpa_deg="30"),
        dict(ibpa_deg=[1 + 2j]),
        dict(threads=0),
        dict(threads=-1),
        dict(threads=1.5),
        dict(n_points=1),
        dict(mach=1.0),
    ],
)
def test_linsub_grid_invalid_input(kw):
    args = dict(SC1, reduced_frequency=[0.1, 0.2], ibpa_deg=[30.0, 60.0])
    args.update(kw)
    name = next(iter(kw))
    with pytest.raises(ValueError, match=name):
        tf.linsub_grid(**args)


def test_core_maps_invalid_argument_to_value_error():
    p = _core.cascade.CascadeParams()
    p.mach = 2.0
    p.ibpa = 1.0
    with pytest.raises(ValueError, match="mach"):
        p.validate()
    with pytest.raises(ValueError, match="mach"):
        _core.cascade.linsub(p)
    with pytest.raises(ValueError):
        _core.cascade.parse_kernel("nope")


def test_core_radian_api():
    p = _core.cascade.CascadeParams()
    p.gap_chord, p.stagger, p.mach, p.reduced_frequency = 0.75, math.radians(55.0), 0.18, 0.244
    p.ibpa = math.radians(72.0)
    r = _core.cascade.linsub(p)
    assert r.coefficients.shape == (5, 5)
    np.testing.assert_allclose(r.coefficients, tf.linsub(**sc1()).coefficients, rtol=1e-12, atol=1e-15)
    assert _core.cascade.kernel_name(r.kernel_used) in ("smith", "whitehead")
    assert _core.cascade.default_n_points(0.244) >= 2
    # more points at high Mach (the chordwise acoustic wavenumber scale lambda / (1 - M^2))
    assert _core.cascade.default_n_points(2.0, 0.95) > _core.cascade.default_n_points(2.0, 0.0)
    with pytest.raises(ValueError, match="mach"):
        _core.cascade.default_n_points(1.0, 1.0)
    with pytest.raises(ValueError, match="reduced_frequency"):
        _core.cascade.default_n_points(float("nan"))
    assert _core.cascade.wrap_ibpa(3 * math.pi) == pytest.approx(math.pi)


def test_public_names_exported():
    for name in ("linsub", "linsub_grid", "aero_matrix", "resonance_ibpa_deg", "CascadeResult"):
        assert hasattr(tf, name)
        assert getattr(tf, name) is getattr(tf.cascade, name)
        assert getattr(tf, name).__doc__


def test_docstrings_are_numpydoc():
    for f in (tf.linsub, tf.linsub_grid, tf.aero_matrix, tf.resonance_ibpa_deg):
        doc = f.__doc__
        assert "Parameters\n    ----------" in doc and "Returns\n    -------" in doc


# --------------------------------------------------------------------------- series_tol
@pytest.mark.parametrize("ibpa_deg", [-150.0, 30.0, 72.0])
def test_linsub_series_tol_stays_within_its_target(ibpa_deg):
    # the same case from C++ (tests/cpp/cascade/linsub.test.cpp, random cascades): a looser
    # summation target changes the coefficients by less than itself and sums no more terms
    kw = sc1(ibpa_deg=ibpa_deg, mach=0.6, reduced_frequency=1.7)
    ref = tf.linsub(**kw)
    for tol in (1e-9, 1e-7):
        loose = tf.linsub(**kw, series_tol=tol)
        assert np.max(np.abs(loose.coefficients - ref.coefficients)) <= tol * np.max(np.abs(ref.coefficients))
        assert loose.series_terms <= ref.series_terms


@pytest.mark.parametrize("value", [1e-14, 1e-5, NAN, INF, "1e-9", None, True])
def test_linsub_series_tol_out_of_range_raises_value_error(value):
    with pytest.raises(ValueError, match="series_tol"):
        tf.linsub(**sc1(), series_tol=value)
