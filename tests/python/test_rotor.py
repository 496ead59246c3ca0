"""turboflutter.rotor: formulations, influence coefficients, frozen eigenvalues, mistuning.

Expected values come from identities (unitarity, P^T P = D, circulant structure, round trips),
closed forms, numpy's own LAPACK eigensolver and the printed reference data of the theory text.
"""

import json

import numpy as np
import pytest

import turboflutter as tf
from turboflutter import rotor  # noqa: F401  (makes tf.rotor available)



def rng(seed=0):
    return np.random.default_rng(seed)


def crandn(r, *shape):
    return r.standard_normal(shape) + 1j * r.standard_normal(shape)


def spd(r, g, lo, hi):
    q, _ = np.linalg.qr(r.standard_normal((g, g)))
    return q @ np.diag(np.linspace(lo, hi, g)) @ q.T


def match(a, b):
    """Largest distance of a greedy nearest-neighbour matching, relative to max |b|."""
    a, b = list(np.asarray(a)), list(np.asarray(b))
    assert len(a) == len(b)
    worst = 0.0
    for x in a:
        d = [abs(x - y) for y in b]
        j = int(np.argmin(d))
        worst = max(worst, d[j])
        b.pop(j)
    return worst / max(1e-300, np.max(np.abs(a)))


def numpy_roots(M, K, A, C=None):
    """Roots with Im s > 0 by numpy (an independent LAPACK eigensolver)."""
    n = M.shape[0]
    B = np.linalg.solve(M, K - A)
    if C is None:
        s = 1j * np.sqrt(np.linalg.eigvals(B).astype(complex))
        return s
    Z = np.block([[np.zeros((n, n)), np.eye(n)], [-B, -np.linalg.solve(M, C)]])
    w = np.linalg.eigvals(Z)
    return w[np.argsort(-w.imag)][:n]


# ---------------------------------------------------------------------------------------------
# matrices
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("n", [1, 2, 5, 8, 24])
def test_fourier_matrix_unitary(n):
    E = tf.rotor.fourier_matrix(n)
    assert E.shape == (n, n) and np.iscomplexobj(E)
    assert np.allclose(E @ E.conj().T, np.eye(n), atol=1e-13)
    k = np.arange(n)
    assert np.allclose(E, np.exp(2j * np.pi * np.outer(k, k) / n) / np.sqrt(n), atol=1e-13)
    E2 = tf.rotor.fourier_matrix(n, dofs=3)
    assert np.allclose(E2, np.kron(E, np.eye(3)), atol=1e-15)


@pytest.mark.parametrize("n", [1, 2, 3, 6, 7, 12, 13])
def test_standing_wave_matrix(n):
    P = tf.rotor.standing_wave_matrix(n)
    assert P.shape == (n, n) and P.dtype == float
    D = P.T @ P
    assert np.allclose(D, np.diag(np.diag(D)), atol=1e-12)
    assert np.allclose(D, tf.rotor.standing_wave_scale(n), atol=1e-12)
    d = np.diag(D)
    assert d[0] == pytest.approx(n)
    if n > 1:
        assert d[-1] == pytest.approx(n if n % 2 == 0 else n / 2)
        assert np.allclose(d[1:-1], n / 2)
    labels = tf.rotor.standing_wave_labels(n)
    assert labels[0] == "c0" and len(labels) == n
    k = np.arange(n)
    for j, lab in enumerate(labels):
        r = int(lab[1:])
        f = np.sin if lab[0] == "s" else np.cos
        assert np.allclose(P[:, j], f(2 * np.pi * k * r / n), atol=1e-13)
    assert np.allclose(tf.rotor.standing_wave_matrix(n, 2), np.kron(P, np.eye(2)))


def test_ibpa_and_permutation():
    assert np.allclose(tf.rotor.ibpa_deg(8), np.arange(8) * 45.0)
    T = tf.rotor.permutation_matrix(3, 2, 2)
    assert np.array_equal(T.T @ T, np.eye(12))
    blade_major = np.array([100 * b + 10 * m + g for b in range(3) for m in range(2) for g in range(2)])
    station_major = np.array([100 * b + 10 * m + g for m in range(2) for b in range(3) for g in range(2)])
    assert np.array_equal(T @ blade_major, station_major)


# ---------------------------------------------------------------------------------------------
# conversions and influence coefficients
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("n,g", [(1, 1), (4, 1), (7, 2), (24, 3), (50, 1)])
def test_conversions(n, g):
    r = rng(n * 10 + g)
    q = crandn(r, n * g, 3)
    E = tf.rotor.fourier_matrix(n, g)
    P = tf.rotor.standing_wave_matrix(n, g)
    Pinv = np.linalg.inv(P)
    R = tf.rotor
    assert np.allclose(R.blade_from_travelling(q, n), E @ q, atol=1e-12)
    assert np.allclose(R.travelling_from_blade(q, n), E.conj().T @ q, atol=1e-12)
    assert np.allclose(R.blade_from_standing(q, n), P @ q, atol=1e-12)
    assert np.allclose(R.standing_from_blade(q, n), Pinv @ q, atol=1e-11)
    assert np.allclose(R.travelling_from_standing(q, n), E.conj().T @ P @ q, atol=1e-12)
    assert np.allclose(R.standing_from_travelling(q, n), Pinv @ E @ q, atol=1e-11)
    for there, back in [
        (R.blade_from_travelling, R.travelling_from_blade),
        (R.blade_from_standing, R.standing_from_blade),
        (R.travelling_from_standing, R.standing_from_travelling),
    ]:
        assert np.max(np.abs(back(there(q, n), n) - q)) < 1e-12
        assert np.max(np.abs(there(back(q, n), n) - q)) < 1e-12
    # a single vector keeps its 1-D shape
    assert R.travelling_from_blade(q[:, 0], n).shape == (n * g,)


@pytest.mark.parametrize("n", [2, 3, 4, 9, 24])
def test_influence_one_dof(n):
    l = crandn(rng(n), n)
    L = tf.rotor.influence_coefficients(l)
    assert L.shape == (n, n)
    E = tf.rotor.fourier_matrix(n)
    assert np.allclose(L, E @ np.diag(l) @ E.conj().T, atol=1e-13)
    for j in range(n):
        assert np.allclose(np.roll(L[0], j), L[j], atol=1e-14)  # circulant
    assert match(np.linalg.eigvals(L), l) < 1e-12  # eigenvalues of L are the l_n
    assert np.allclose(tf.rotor.travelling_wave_coefficients(L, n), l, atol=1e-13)
    # eq. 2.15 from any row: l_n = sum_K L_K exp(-i 2 pi K n / N) with L_K = L[K, 0]
    assert np.allclose(np.fft.fft(L[:, 0]), l, atol=1e-12)
    assert np.allclose(tf.rotor.influence_blocks(l), L[:, 0])
    assert tf.rotor.circulant_deviation(L, n) < 1e-14


@pytest.mark.parametrize("n,g", [(3, 2), (6, 2), (5, 3)])
def test_influence_block_circulant(n, g):
    l = crandn(rng(n + g), n, g, g)
    L = tf.rotor.influence_coefficients(l)
    assert L.shape == (n * g, n * g)
    blocks = tf.rotor.influence_blocks(l)
    for j in range(n):
        for k in range(n):
            assert np.allclose(L[j * g : (j + 1) * g, k * g : (k + 1) * g], blocks[(j - k) % n], atol=1e-14)
    expected = np.concatenate([np.linalg.eigvals(b) for b in l])
    assert match(np.linalg.eigvals(L), expected) < 1e-11
    back = tf.rotor.travelling_wave_coefficients(L, n)
    assert back.shape == (n, g, g)
    assert np.allclose(back, l, atol=1e-13)
    noisy = L + 0.1 * crandn(rng(1), n * g, n * g)
    assert tf.rotor.circulant_deviation(noisy, n) > 1e-3


def test_influence_row_n4_reference(test_data):
    ref = json.loads((test_data / "linsub_reference.json").read_text())["sc1_influence_n4_first_row"]
    n = ref["n_blades"]
    l = np.array(
        [
            2.0
            * tf.linsub(
                gap_chord=ref["gap_chord"],
                stagger_deg=ref["stagger_deg"],
                mach=ref["mach"],
                reduced_frequency=ref["reduced_frequency"],
                ibpa_deg=d,
                pitch_axis=ref["pitch_axis"],
            ).coefficients[1, 1]
            for d in tf.rotor.ibpa_deg(n)
        ]
    )
    L = tf.rotor.influence_coefficients(l)
    row = np.array([c["re"] + 1j * c["im"] for c in ref["row"]])
    assert np.max(np.abs(L[0] - row)) < 1e-4


# ---------------------------------------------------------------------------------------------
# eigenvalues
# ---------------------------------------------------------------------------------------------


def test_tuned_one_dof_closed_form():
    n, m, k = 7, 0.01, 3364.0
    a = 20 * crandn(rng(3), n)
    L = tf.rotor.influence_coefficients(a)
    s = tf.rotor.frozen_eigenvalues(np.full(n, m), np.full(n, k), L)
    expected = 1j * np.sqrt((k - a) / m)
    assert s.shape == (n,)
    assert np.all(s.imag > 0)
    assert np.all(np.diff(s.imag) >= 0)
    assert match(s, expected) < 1e-10
    tw = tf.rotor.travelling_wave_eigenvalues(m, k, a)
    assert np.allclose(tw.s, expected, rtol=1e-12)
    assert np.array_equal(tw.wave, np.arange(n))
    sw = tf.rotor.standing_wave_eigenvalues(m, k, a)
    assert match(sw.s, expected) < 1e-10


@pytest.mark.parametrize("n", [4, 5, 8, 9])
@pytest.mark.parametrize("g", [1, 2, 3])
@pytest.mark.parametrize("damped", [False, True])
def test_tuned_formulations_agree(n, g, damped):
    r = rng(100 * n + 10 * g + damped)
    Mb, Kb = spd(r, g, 0.5, 2.0), spd(r, g, 1e4, 9e4)
    Cb = spd(r, g, 1.0, 4.0) if damped else None
    l = 300.0 * crandn(r, n, g, g)
    A = tf.rotor.influence_coefficients(l)
    Mfull = np.kron(np.eye(n), Mb)
    s_blade = tf.rotor.frozen_eigenvalues(
        np.broadcast_to(Mb, (n, g, g)), np.broadcast_to(Kb, (n, g, g)), A,
        damping=None if Cb is None else np.broadcast_to(Cb, (n, g, g)),
    )
    tw = tf.rotor.travelling_wave_eigenvalues(Mb, Kb, l, damping=Cb)
    sw = tf.rotor.standing_wave_eigenvalues(Mb, Kb, l, damping=Cb)
    assert s_blade.shape == (n * g,)
    assert match(s_blade, tw.s) < 1e-10
    assert match(sw.s, tw.s) < 1e-10
    # and numpy's LAPACK on the full rotor (an independent solver)
    ref = numpy_roots(Mfull, np.kron(np.eye(n), Kb), A, None if Cb is None else np.kron(np.eye(n), Cb))
    assert match(s_blade, ref) < 1e-9


def test_eigensolver_backend():
    assert tf.rotor.eigensolver_backend() in ("eigen", "lapack-zgeev")


def test_input_forms_equivalent_and_eigensystem():
    n = 6
    r = rng(5)
    m = 0.01 * (1 + 0.05 * r.standard_normal(n))
    k = 3364.0 * (1 + 0.05 * r.standard_normal(n))
    A = tf.rotor.influence_coefficients(20 * crandn(r, n))
    s1 = tf.rotor.frozen_eigenvalues(m, k, A)
    s2 = tf.rotor.frozen_eigenvalues(m.reshape(n, 1, 1), k.reshape(n, 1, 1), A)
    s3 = tf.rotor.frozen_eigenvalues(np.diag(m), np.diag(k), A)
    assert np.allclose(s1, s2, rtol=1e-13) and np.allclose(s1, s3, rtol=1e-13)
    assert match(s1, numpy_roots(np.diag(m), np.diag(k), A)) < 1e-10  # mistuned rotor vs numpy
    es = tf.rotor.frozen_eigensystem(m, k, A)
    assert np.allclose(es.s, s1)
    assert es.n_blades == n and es.dofs == 1 and es.converged
    M, K = np.diag(m), np.diag(k)
    for j in range(n):
        x = es.blade[:, j]
        res = (es.s[j] ** 2 * M + K - A) @ x
        assert np.linalg.norm(res) < 1e-10 * np.linalg.norm(K)
        assert np.linalg.norm(x) == pytest.approx(1.0)
    E = tf.rotor.fourier_matrix(n)
    P = tf.rotor.standing_wave_matrix(n)
    assert np.allclose(E @ es.travelling, es.blade, atol=1e-12)
    assert np.allclose(P @ es.standing, es.blade, atol=1e-12)
    with pytest.raises(ValueError, match="n_blades is required"):
        tf.rotor.frozen_eigensystem(M, K, A)
    es2 = tf.rotor.frozen_eigensystem(M, K, A, n_blades=n)
    assert np.allclose(es2.s, s1)


def test_frozen_eigenvalues_errors():
    n = 4
    m, k = np.full(n, 0.01), np.full(n, 3364.0)
    A = np.zeros((n, n), complex)
    with pytest.raises(ValueError, match="mass must be positive definite"):
        tf.rotor.frozen_eigenvalues(-m, k, A)
    with pytest.raises(ValueError, match="mass must be symmetric"):
        tf.rotor.frozen_eigenvalues(np.triu(np.ones((n, n))), k, A)
    with pytest.raises(ValueError, match="aero_stiffness"):
        tf.rotor.frozen_eigenvalues(m, k, np.zeros((n, n + 1)))
    with pytest.raises(ValueError, match="stiffness"):
        tf.rotor.frozen_eigenvalues(m, np.full(n + 1, 1.0), A)
    with pytest.raises(ValueError, match="damping"):
        tf.rotor.frozen_eigenvalues(m, k, A, damping=np.ones(3))
    with pytest.raises(ValueError, match="finite"):
        tf.rotor.frozen_eigenvalues(m, np.array([1.0, np.nan, 1.0, 1.0]), A)
    with pytest.raises(ValueError, match="finite"):
        tf.rotor.frozen_eigenvalues(m, k, np.full((n, n), np.inf + 0j))
    with pytest.raises(ValueError, match="shape"):
        tf.rotor.frozen_eigenvalues(np.ones((2, 2, 3)), k, A)
    with pytest.raises(ValueError, match="real"):
        tf.rotor.frozen_eigenvalues(m + 1j, k, A)
    with pytest.raises(ValueError):
        tf.rotor.influence_coefficients(np.ones((4, 2, 3)))
    with pytest.raises(ValueError, match="N\\*G rows"):
        tf.rotor.travelling_wave_coefficients(np.eye(6), 4)
    with pytest.raises(ValueError, match="n_blades"):
        tf.rotor.fourier_matrix(0)
    with pytest.raises(ValueError, match="q"):
        tf.rotor.blade_from_travelling(np.ones(7), 2)
    with pytest.raises(ValueError, match="aero_coefficients"):
        tf.rotor.travelling_wave_eigenvalues(np.eye(2), np.eye(2), np.ones(4))


# ---------------------------------------------------------------------------------------------
# mistuning
# ---------------------------------------------------------------------------------------------


def test_patterns():
    assert np.array_equal(tf.rotor.alternate_mistuning(4, -0.1), [0.0, -0.1, 0.0, -0.1])
    assert np.array_equal(tf.rotor.alternate_mistuning(4, 0.1, zero_mean=True), [0.1, -0.1, 0.1, -0.1])
    assert np.array_equal(tf.rotor.alternate_mistuning(4, np.array(0.1)), [0.0, 0.1, 0.0, 0.1])  # a 0-d array is a number
    with pytest.raises(ValueError, match="amplitude must be a real number"):
        tf.rotor.alternate_mistuning(4, "x")
    a = tf.rotor.random_mistuning(5000, 0.02, seed=3)
    assert np.array_equal(a, tf.rotor.random_mistuning(5000, 0.02, seed=3))
    assert not np.array_equal(a, tf.rotor.random_mistuning(5000, 0.02, seed=4))
    assert np.std(a) == pytest.approx(0.02, rel=0.05)
    u = tf.rotor.random_mistuning(5000, 0.02, seed=3, distribution="uniform")
    assert np.max(np.abs(u)) <= np.sqrt(3) * 0.02
    kb = np.array([[2.0, 0.5], [0.5, 1.0]])
    blocks = tf.rotor.mistune(kb, [0.0, 0.1])
    assert blocks.shape == (2, 2, 2) and np.allclose(blocks[1], 1.1 * kb)
    assert tf.rotor.mistune(3.0, [0.0, -0.5]).tolist() == [3.0, 1.5]
    with pytest.raises(ValueError, match="distribution"):
        tf.rotor.random_mistuning(4, 0.1, distribution="cauchy")
    with pytest.raises(ValueError, match="std_dev"):
        tf.rotor.random_mistuning(4, 1.5)
    with pytest.raises(ValueError, match="eps"):
        tf.rotor.mistune(1.0, [0.0, -1.0])


def test_centroid_relation_second_order():
    """Centroid minus its first-order prediction shrinks like h^2 (mistuning and aero both ~ h)."""
    n = 10
    r = rng(11)
    m, k = 0.01, 3364.0
    l_ref = 30.0 * crandn(r, n)
    e_ref = 0.3 + tf.rotor.random_mistuning(n, 0.3, seed=2)
    errors = []
    for h in (0.2, 0.1, 0.05):
        l = h * l_ref
        eps = h * e_ref
        s = tf.rotor.frozen_eigenvalues(np.full(n, m), tf.rotor.mistune(k, eps), tf.rotor.influence_coefficients(l))
        exact = tf.rotor.eigenvalue_centroid(s, n)[0]
        pred = tf.rotor.predict_centroid(m, k, tf.rotor.influence_blocks(l)[0], np.mean(eps), kind="stiffness")
        errors.append(abs(exact - pred.centroid[0]))
        # eq. 2.86: Re of the predicted centroid = Im(L_0) / (2 m w)
        w = np.sqrt(k / m)
        assert pred.centroid[0].real == pytest.approx(tf.rotor.influence_blocks(l)[0].imag / (2 * m * w), rel=1e-12)
    assert 3.3 < errors[0] / errors[1] < 4.7
    assert 3.3 < errors[1] / errors[2] < 4.7


def test_monte_carlo():
    n = 8
    r = rng(12)
    A = tf.rotor.influence_coefficients(20 * crandn(r, n))
    r1 = tf.rotor.monte_carlo(0.01, 3364.0, A, 0.02, 30, seed=9, threads=1)
    r2 = tf.rotor.monte_carlo(0.01, 3364.0, A, 0.02, 30, seed=9, threads=2)
    assert np.array_equal(r1.max_real, r2.max_real)
    assert r1.mistuning.shape == (30, n)
    assert r2.threads_used == 2
    j = 13
    s = tf.rotor.frozen_eigenvalues(np.full(n, 0.01), tf.rotor.mistune(3364.0, r1.mistuning[j]), A)
    assert r1.max_real[j] == pytest.approx(np.max(s.real), rel=1e-10)
    assert r1.least_stable[j].real == r1.max_real[j]
    assert r1.mean_max_real == pytest.approx(np.mean(r1.max_real))
    assert r1.std_max_real == pytest.approx(np.std(r1.max_real, ddof=1))
    assert r1.unstable_fraction == np.mean(r1.max_real > 0)
    with pytest.raises(ValueError, match="n_samples"):
        tf.rotor.monte_carlo(0.01, 3364.0, A, 0.02, 0)
    with pytest.raises(ValueError, match="aero_stiffness"):
        tf.rotor.monte_carlo(np.eye(3), np.eye(3), A, 0.02, 5)
