"""Numerical validation of the cascade solver from Python (the same cases as the C++ tests where
it matters): reference LINSUB output, isolated flat-plate closed forms, Smith vs Whitehead,
convergence, invariances and the resonance condition."""
import json
import math

import numpy as np
import pytest

import turboflutter as tf

SC1 = dict(gap_chord=0.75, stagger_deg=55.0, mach=0.18, reduced_frequency=0.244)


def _reference(test_data):
    with open(test_data / "linsub_reference.json") as f:
        return json.load(f)


def _cplx(rows):
    return np.array([[e["re"] + 1j * e["im"] for e in row] for row in rows])


# --- Bessel functions by their power series (independent of the library), fine for x <= 3 ---
def _j(n, x, terms=40):
    return sum((-1) ** k * (x / 2) ** (2 * k + n) / (math.factorial(k) * math.factorial(k + n)) for k in range(terms))


def _y0(x):
    g = 0.57721566490153286
    s = 0.0
    h = 0.0
    for k in range(1, 40):
        h += 1.0 / k
        s += (-1) ** (k + 1) * h * (x / 2) ** (2 * k) / math.factorial(k) ** 2
    return 2 / math.pi * ((math.log(x / 2) + g) * _j(0, x) + s)


def _y1(x):
    # Y1 = (J1 Y0 - 2/(pi x)) / J0 from the Wronskian J1 Y0 - J0 Y1 = 2/(pi x)
    return (_j(1, x) * _y0(x) - 2 / (math.pi * x)) / _j(0, x)


def _theodorsen(k):
    h1 = _j(1, k) - 1j * _y1(k)
    h0 = _j(0, k) - 1j * _y0(k)
    return h1 / (h1 + 1j * h0)


def test_sc1_sigma0_reference(test_data):
    ref = _reference(test_data)["sc1_sigma0"]
    r = tf.linsub(**SC1, ibpa_deg=0.0)
    c_ref = _cplx(ref["coefficients"])
    assert r.waves_propagate
    err = np.abs(r.coefficients - c_ref) / np.maximum(np.abs(c_ref), 0.05)
    assert err.max() < 1e-4
    assert np.allclose(r.resonance_ibpa_deg, ref["resonance_ibpa_deg"], rtol=5e-5)


def test_sc1_influence_row_n4(test_data):
    ref = _reference(test_data)["sc1_influence_n4_first_row"]
    n = ref["n_blades"]
    l = np.array([2 * tf.linsub(**SC1, ibpa_deg=360.0 * k / n, pitch_axis=0.5).coefficients[1, 1] for k in range(n)])
    row = np.array([e["re"] + 1j * e["im"] for e in ref["row"]])
    # L = E diag(l) E*, first row = (1/N) sum_n l_n exp(-2 pi i n k / N)
    got = np.array([np.mean(l * np.exp(-2j * np.pi * np.arange(n) * k / n)) for k in range(n)])
    assert np.all(np.abs(got - row) < 2e-4 * np.maximum(0.1, np.abs(row)))


@pytest.mark.parametrize("lam", [0.1, 0.5, 1.0, 2.0, 4.0])
def test_isolated_flat_plate_theodorsen(lam):
    c = tf.linsub(gap_chord=1000.0, stagger_deg=0.0, mach=0.0, reduced_frequency=lam, ibpa_deg=180.0).coefficients
    k = lam / 2
    C = _theodorsen(k)
    S = (_j(0, k) - 1j * _j(1, k)) * C + 1j * _j(1, k)
    pi = math.pi
    expected = {
        (0, 0): -pi * C - 1j * pi * lam / 4,
        (0, 1): -pi * C * (1 + 3j * lam / 4) - 1j * pi * lam / 4 + pi * lam ** 2 / 8,
        (1, 0): -pi * C / 4 - 1j * pi * lam / 8,
        (1, 1): -(pi / 4) * (C * (1 + 3j * lam / 4) + 3j * lam / 4 - 9 * lam ** 2 / 32),
        (0, 2): pi * S * np.exp(-1j * lam / 2),
        (1, 2): pi * S * np.exp(-1j * lam / 2) / 4,
    }
    for (i, j), v in expected.items():
        assert abs(c[i, j] - v) < 5e-5, (i, j, c[i, j], v)


@pytest.mark.parametrize("stagger", [-45.0, 0.0, 55.0])
@pytest.mark.parametrize("ibpa", [-90.0, 30.0, 180.0])
def test_smith_equals_whitehead_at_m0(stagger, ibpa):
    kw = dict(gap_chord=0.9, stagger_deg=stagger, mach=0.0, reduced_frequency=0.7, ibpa_deg=ibpa, n_points=16)
    a = tf.linsub(**kw, kernel="smith").coefficients
    b = tf.linsub(**kw, kernel="whitehead").coefficients
    assert np.abs(a - b).max() < 1e-10 * max(1.0, np.abs(b).max())


def test_convergence_default_points():
    for lam in (0.1, 1.0, 2.0):
        kw = dict(gap_chord=0.75, stagger_deg=55.0, mach=0.5, reduced_frequency=lam, ibpa_deg=72.0)
        d = tf.linsub(**kw).coefficients
        fine = tf.linsub(**kw, n_points=64).coefficients
        assert np.abs(d - fine).max() <= 1e-8 * np.abs(fine).max()


def test_convergence_default_points_tight_cascade():
    kw = dict(gap_chord=0.361, stagger_deg=-63.7, mach=0.782, reduced_frequency=0.667, ibpa_deg=-65.25)
    d = tf.linsub(**kw)
    fine = tf.linsub(**kw, n_points=2 * d.n_points).coefficients
    # the neighbouring blades come close to the chord: more points than an open cascade needs
    assert d.n_points > tf._core.cascade.default_n_points(0.667, 0.782)
    assert np.abs(d.coefficients - fine).max() <= 1e-8 * np.abs(fine).max()


def test_ibpa_periodicity_and_mirror_symmetry():
    a = tf.linsub(**SC1, ibpa_deg=72.0, n_points=12).coefficients
    b = tf.linsub(**SC1, ibpa_deg=72.0 + 360.0, n_points=12).coefficients
    assert np.abs(a - b).max() < 1e-11
    kw = dict(gap_chord=0.75, mach=0.6, reduced_frequency=0.8, n_points=14)
    p = tf.linsub(stagger_deg=40.0, ibpa_deg=25.0, **kw).coefficients
    m = tf.linsub(stagger_deg=-40.0, ibpa_deg=-25.0, **kw).coefficients
    sign = np.ones((5, 5))
    sign[3:, :3] = -1
    sign[:3, 3:] = -1
    assert np.abs(p - sign * m).max() < 1e-11


def test_resonance_condition_and_cutoff():
    lo, hi = tf.resonance_ibpa_deg(0.75, 55.0, 0.5, 1.0)
    s, th, M, lam = 0.75, math.radians(55.0), 0.5, 1.0
    for sig in (lo, hi):
        beta = math.radians(sig) / s
        E = beta ** 2 - M ** 2 * (lam ** 2 + 2 * lam * beta * math.sin(th) + beta ** 2)
        assert abs(E) < 1e-12 * (1 + beta ** 2)
    inside = tf.linsub(gap_chord=0.75, stagger_deg=55.0, mach=0.5, reduced_frequency=1.0, ibpa_deg=0.5 * (lo + hi))
    outside = tf.linsub(gap_chord=0.75, stagger_deg=55.0, mach=0.5, reduced_frequency=1.0, ibpa_deg=hi + 5.0)
    assert inside.waves_propagate and not outside.waves_propagate
    assert np.all(outside.coefficients[3:, :] == 0) and np.all(outside.coefficients[:, 3:] == 0)
    with pytest.raises(ValueError, match="resonance"):
        tf.linsub(gap_chord=0.75, stagger_deg=55.0, mach=0.5, reduced_frequency=1.0, ibpa_deg=hi)
    near = tf.linsub(gap_chord=0.75, stagger_deg=55.0, mach=0.5, reduced_frequency=1.0, ibpa_deg=hi - 1e-6)
    assert np.isfinite(near.coefficients).all()


def test_steady_limit():
    a = tf.linsub(**{**SC1, "reduced_frequency": 0.0}, ibpa_deg=40.0).coefficients
    b = tf.linsub(**{**SC1, "reduced_frequency": 1e-6}, ibpa_deg=40.0).coefficients
    assert np.abs(a[:3, :3] - b[:3, :3]).max() < 1e-4
    with pytest.raises(ValueError, match="actuator"):
        tf.linsub(**{**SC1, "reduced_frequency": 0.0}, ibpa_deg=0.0)


def test_grid_matches_single_solves_and_thread_count():
    lam = np.array([0.1, 0.9])
    ibpa = np.array([-100.0, 10.0, 170.0])
    g1 = tf.linsub_grid(gap_chord=0.75, stagger_deg=55.0, mach=0.18, reduced_frequency=lam, ibpa_deg=ibpa, n_points=12, threads=1)
    g2 = tf.linsub_grid(gap_chord=0.75, stagger_deg=55.0, mach=0.18, reduced_frequency=lam, ibpa_deg=ibpa, n_points=12, threads=2)
    assert g1.shape == (3, 2, 5, 5)
    assert np.array_equal(g1, g2)
    one = tf.linsub(gap_chord=0.75, stagger_deg=55.0, mach=0.18, reduced_frequency=0.9, ibpa_deg=10.0, n_points=12).coefficients
    assert np.array_equal(g1[1, 1], one)


def test_fuzz_finite_or_value_error():
    rng = np.random.default_rng(7)
    bad = 0
    for _ in range(300):
        kw = dict(
            gap_chord=float(rng.uniform(0.2, 3.0)),
            stagger_deg=float(rng.uniform(-80, 80)),
            mach=float(rng.uniform(0, 0.95)),
            reduced_frequency=float(rng.uniform(0, 5)),
            ibpa_deg=float(rng.uniform(-200, 200)),
            n_points=int(rng.integers(2, 20)),
        )
        try:
            c = tf.linsub(**kw).coefficients
        except ValueError:
            bad += 1
            continue
        assert np.isfinite(c).all(), kw
    assert bad < 30


@pytest.mark.parametrize("mach", [0.01, 0.18, 0.5, 0.9])
def test_small_lambda_ibpa0_follows_its_expansion(mach):
    # At IBPA 0 the coefficients are even in lambda in their real parts and odd in their imaginary
    # parts (C = R0 + R2 l^2 + ... + R6 l^6 + i l (I1 + I3 l^2 + ... + I7 l^6) + ...).  The expansion
    # is fitted through four solves at lambda = 0.01..0.04, where the shed-wake factor loses at most
    # 2e-12 to cancellation in either of its forms, and every solve at lambda 1e-9..1e-2 must agree
    # with it to 1e-8 (issue 19 item 3: the old wake factor drifted by 3e-4 at 1e-6 and failed
    # below 1.5e-8).
    kw = dict(gap_chord=0.75, stagger_deg=55.0, mach=mach, ibpa_deg=0.0)
    anchors = np.array([0.01, 0.02, 0.03, 0.04])
    ca = np.array([tf.linsub(reduced_frequency=x, **kw).coefficients for x in anchors])
    v = np.vander(anchors**2, 4, increasing=True)  # [1, l^2, l^4, l^6]
    re = np.linalg.solve(v, ca.real.reshape(4, -1))
    im = np.linalg.solve(v, (ca.imag / anchors[:, None, None]).reshape(4, -1))
    for lam in np.logspace(-9, -2, 15):
        c = tf.linsub(reduced_frequency=lam, **kw).coefficients
        basis = lam ** np.array([0.0, 2.0, 4.0, 6.0])
        expected = (basis @ re + 1j * lam * (basis @ im)).reshape(c.shape)
        assert np.abs(c - expected).max() <= 1e-8, (mach, lam, np.abs(c - expected).max())


def test_small_lambda_ibpa0_grid():
    # the same small-lambda solves through linsub_grid
    lam = np.array([1e-9, 1e-7, 1e-5])
    g = tf.linsub_grid(gap_chord=0.75, stagger_deg=55.0, mach=0.18, reduced_frequency=lam, ibpa_deg=[0.0])
    for k, x in enumerate(lam):
        one = tf.linsub(gap_chord=0.75, stagger_deg=55.0, mach=0.18, reduced_frequency=x, ibpa_deg=0.0)
        assert np.array_equal(g[0, k], one.coefficients)


# --- bounded solve times (issue 19 item 7): refused up front above the bound, allow_slow opts in ---
_SLOW = [  # issue 19's reproducers: 35 s, > 200 s, and a refusal that came after 47 s
    dict(gap_chord=0.75, stagger_deg=55.0, mach=0.9998033444360377, reduced_frequency=0.244, ibpa_deg=72.0),
    dict(gap_chord=0.75, stagger_deg=52.39498201353496, mach=0.9999999999999999, reduced_frequency=0.1,
         ibpa_deg=10.0, n_points=2),
    dict(gap_chord=3.0, stagger_deg=55.0, mach=0.9999999999, reduced_frequency=1e-8, ibpa_deg=72.0),
]


@pytest.mark.parametrize("kw", _SLOW)
def test_slow_solves_are_refused_up_front(kw):
    from turboflutter import _core

    est = tf.linsub_cost_estimate(**kw)
    assert est > _core.cascade.kSolveTimeBound == 1.0
    with pytest.raises(ValueError, match=r"^allow_slow: this cascade solve is estimated to take") as info:
        tf.linsub(**kw)
    assert info.value.parameter == "allow_slow" and "allow_slow=True" in str(info.value)
    # up front: the refusal is the O(1) parameter check (CascadeParams.validate), before any sum
    p = tf.cascade._params(kw["gap_chord"], kw["stagger_deg"], kw["mach"], kw["reduced_frequency"],
                           kw["ibpa_deg"], kw.get("n_points"), 0.0, "auto")
    with pytest.raises(ValueError, match="allow_slow"):
        p.validate()
    p.allow_slow = True
    p.validate()  # the opt-in
    grid = {k: v for k, v in kw.items() if k not in ("reduced_frequency", "ibpa_deg")}
    with pytest.raises(ValueError, match="allow_slow"):
        tf.linsub_grid(reduced_frequency=[0.5 * kw["reduced_frequency"], kw["reduced_frequency"]], ibpa_deg=[kw["ibpa_deg"], 30.0], **grid)


def test_allow_slow_is_a_flag_and_reaches_the_solver():
    with pytest.raises(TypeError, match="allow_slow"):
        tf.linsub(allow_slow=1, ibpa_deg=72.0, **SC1)
    with pytest.raises(TypeError, match="allow_slow"):
        tf.linsub(allow_slow="yes", ibpa_deg=72.0, **SC1)
    p = tf.cascade._params(0.75, 55.0, 0.18, 0.244, 72.0, None, 0.0, "auto", allow_slow=True)
    assert p.allow_slow is True
    # an everyday solve is far inside the bound and gives the same result either way
    assert tf.linsub_cost_estimate(ibpa_deg=72.0, **SC1) < 0.01
    a = tf.linsub(ibpa_deg=72.0, **SC1).coefficients
    b = tf.linsub(ibpa_deg=72.0, allow_slow=True, **SC1).coefficients
    assert np.array_equal(a, b)


def test_cost_estimate_refuses_invalid_cascades_by_name():
    base = dict(gap_chord=0.75, stagger_deg=55.0, mach=0.5, reduced_frequency=1.0, ibpa_deg=72.0)
    for k, v, what in (("gap_chord", -1.0, "> 0"), ("stagger_deg", 95.0, "deg"), ("mach", 1.2, r"\[0, 1\)")):
        with pytest.raises(ValueError, match=rf"{k}.*{what}"):
            tf.linsub_cost_estimate(**dict(base, **{k: v}))


def test_cost_estimate_grows_along_the_slow_directions():
    base = dict(gap_chord=0.75, stagger_deg=55.0, mach=0.5, reduced_frequency=1.0, ibpa_deg=72.0)
    t0 = tf.linsub_cost_estimate(**base)
    for k, v in (("mach", 0.99), ("reduced_frequency", 30.0), ("n_points", 300)):
        assert tf.linsub_cost_estimate(**{**base, k: v}) > t0, k
    wide = dict(base, reduced_frequency=20.0, mach=0.9)
    assert tf.linsub_cost_estimate(**dict(wide, gap_chord=30.0)) > tf.linsub_cost_estimate(**dict(wide, gap_chord=3.0))
    assert tf.linsub_cost_estimate(**dict(base, ibpa_deg=-30.0)) == t0
    with pytest.raises(ValueError, match="mach"):
        tf.linsub_cost_estimate(**dict(base, mach=1.0))


def test_a_slow_solve_honours_ctrl_c():
    # a solve of about a minute (allow_slow) stops within moments of SIGINT with KeyboardInterrupt,
    # and the next call works
    import os
    import signal
    import threading
    import time

    if threading.current_thread() is not threading.main_thread():
        pytest.skip("signals reach the main thread only")
    old = signal.signal(signal.SIGINT, signal.default_int_handler)
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    try:
        t = time.perf_counter()
        timer.start()
        with pytest.raises(KeyboardInterrupt):
            tf.linsub(allow_slow=True, **_SLOW[2])
        assert time.perf_counter() - t < 10.0
    finally:
        timer.cancel()
        signal.signal(signal.SIGINT, old)
    assert np.isfinite(tf.linsub(ibpa_deg=72.0, **SC1).coefficients).all()
