"""Rotor formulations: travelling waves, influence coefficients, standing waves, mistuned rotors.

A tuned rotor can be analysed one inter-blade phase angle at a time; a mistuned one (blades not
exactly alike) needs the whole rotor.  This module gives the three formulations of the theory's
chapter 2 (individual blades, travelling waves, standing waves), the conversions between them, the
influence coefficients from travelling-wave coefficients and back, the frozen-frequency eigenvalues
of tuned and mistuned rotors and mistuning tools.  The compiled core is
``turboflutter._core.rotor``.

Conventions
-----------
- Time factor ``exp(+i w t)``; a root ``s`` means a motion ``exp(s t)``, ``s = sigma + i w``; a rotor
  is stable when every ``Re s < 0``.
- ``N`` blades, blade ``m = 0..N-1``; travelling wave ``n`` has the inter-blade phase angle
  ``sigma_n = 2 pi n / N`` (``360 n / N`` degrees, :func:`ibpa_deg`) and blade ``m`` leads blade 0
  by ``m sigma_n``: ``q_m = q_0 exp(i m sigma_n)`` -- the IBPA of :func:`turboflutter.linsub`.
- ``G`` degrees of freedom per blade, **blade-major** ordering: entry ``m*G + g`` of a rotor vector
  is DOF ``g`` of blade ``m`` (eq. 2.60); travelling-wave vectors have entry ``n*G + g`` for wave
  ``n`` (eq. 2.61); standing-wave vectors entry ``j*G + g`` for column ``j`` of ``P``, the columns
  being ``c0, c1, s1, c2, s2, ...`` and ending with ``c_{N/2}`` (N even) or ``s_{(N-1)/2}`` (N odd)
  (eq. 2.52-2.54, 2.62; :func:`standing_wave_labels`).
- ``q_i = E q_beta``, ``q_i = P q_cs``, ``q_beta = E^* P q_cs`` with the unitary Fourier matrix
  ``E[k, l] = exp(i 2 pi k l / N) / sqrt(N)`` and ``P^T P = D`` (eq. 2.8-2.10, 2.55-2.59, 2.63-2.64).
- Per-wave coefficients ``l`` have shape ``(N,)`` (one DOF) or ``(N, G, G)``; ``l[n]`` is the load
  per unit motion of a rotor vibrating in wave ``n`` (row: force DOF, column: motion DOF).  The
  influence matrix ``L = E diag(l) E^*`` is block-circulant, block ``(j, k)`` being ``L_{(j-k) mod N}``:
  the load on blade ``j`` due to unit motion of blade ``k`` (eq. 2.13-2.15, 2.33).
- Rotor equations ``M q'' + C q' + K q = A q`` with ``A`` the complex aerodynamic stiffness (the
  influence coefficients scaled by the dynamic pressure and strip size, e.g. ``rho U**2 c**2 span``
  times LINSUB's moment coefficient per radian), frozen at one reduced frequency.

Examples
--------
>>> import numpy as np
>>> import turboflutter as tf
>>> E = tf.rotor.fourier_matrix(8)
>>> bool(np.allclose(E @ E.conj().T, np.eye(8)))
True
>>> l = np.array([1.0 + 0.1j, 0.5, -0.2j, 0.3])
>>> L = tf.rotor.influence_coefficients(l)
>>> bool(np.allclose(tf.rotor.travelling_wave_coefficients(L, 4), l))
True
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import List, Optional, Tuple

import numpy as np
from numpy.typing import ArrayLike

from . import _args, _core

_r = _core.rotor

__all__ = [
    "CentroidPrediction",
    "FrozenEigensystem",
    "MonteCarloResult",
    "WaveRoots",
    "alternate_mistuning",
    "blade_from_standing",
    "blade_from_travelling",
    "block_diagonal",
    "circulant_deviation",
    "eigensolver_backend",
    "eigenvalue_centroid",
    "fourier_matrix",
    "frozen_eigensystem",
    "frozen_eigenvalues",
    "ibpa_deg",
    "influence_blocks",
    "influence_coefficients",
    "mistune",
    "monte_carlo",
    "permutation_matrix",
    "predict_centroid",
    "random_mistuning",
    "standing_from_blade",
    "standing_from_travelling",
    "standing_wave_eigenvalues",
    "standing_wave_labels",
    "standing_wave_matrix",
    "standing_wave_scale",
    "travelling_from_blade",
    "travelling_from_standing",
    "travelling_wave_coefficients",
    "travelling_wave_eigenvalues",
]


# ---------------------------------------------------------------------------------------------
# input helpers
# ---------------------------------------------------------------------------------------------


def _block_diag(blocks: np.ndarray) -> np.ndarray:
    n, g, _ = blocks.shape
    out = np.zeros((n * g, n * g), dtype=blocks.dtype)
    for m in range(n):
        out[m * g : (m + 1) * g, m * g : (m + 1) * g] = blocks[m]
    return out


def _rotor_matrix(value, name: str) -> Tuple[np.ndarray, Optional[int]]:
    """A whole-rotor structural matrix from (N,), (N, G, G) or (N*G, N*G); returns (full, N or None)."""
    a = _args.real_array(value, name)
    if a.ndim == 1:
        if a.size == 0:
            raise ValueError(f"{name} must not be empty")
        return np.diag(a), a.shape[0]
    if a.ndim == 3:
        if a.shape[0] == 0 or a.shape[1] != a.shape[2] or a.shape[1] == 0:
            raise ValueError(f"{name} of shape (N, G, G) must have N >= 1 square G x G blocks, got shape {a.shape}")
        return _block_diag(a), a.shape[0]
    if a.ndim == 2:
        if a.shape[0] != a.shape[1] or a.shape[0] == 0:
            raise ValueError(f"{name} as a full matrix must be square (N*G, N*G), got shape {a.shape}")
        return a, None
    raise ValueError(f"{name} must have shape (N,), (N, G, G) or (N*G, N*G), got shape {a.shape}")


def _blade_matrix(value, name: str) -> np.ndarray:
    """A blade matrix: scalar (one DOF) or (G, G)."""
    a = _args.real_array(value, name)
    if a.ndim == 0:
        return a.reshape(1, 1)
    if a.ndim == 2 and a.shape[0] == a.shape[1] and a.shape[0] > 0:
        return a
    raise ValueError(f"{name} must be a scalar (one DOF) or a square (G, G) blade matrix, got shape {a.shape}")


def _stacked(value, name: str, dtype=complex) -> Tuple[np.ndarray, int, int]:
    """Per-wave or per-blade (N,) / (N, G, G) -> stacked ((N*G), G), N, G."""
    a = _args.complex_array(value, name) if dtype is complex else _args.real_array(value, name)
    if a.ndim == 1 and a.size > 0:
        return a.reshape(-1, 1), a.shape[0], 1
    if a.ndim == 3 and a.shape[0] > 0 and a.shape[1] == a.shape[2] and a.shape[1] > 0:
        n, g, _ = a.shape
        return a.reshape(n * g, g), n, g
    raise ValueError(f"{name} must have shape (N,) or (N, G, G) with N, G >= 1, got shape {a.shape}")


def _unstack(blocks: np.ndarray, n: int) -> np.ndarray:
    """Stacked ((N*G), G) -> (N,) for G = 1, else (N, G, G)."""
    g = blocks.shape[1]
    if g == 1:
        return blocks[:, 0].copy()
    return blocks.reshape(n, g, g).copy()


def _vectors(q, name: str) -> Tuple[np.ndarray, bool]:
    a = _args.complex_array(q, name)
    if a.ndim == 1:
        return a.reshape(-1, 1), True
    if a.ndim == 2:
        return a, False
    raise ValueError(f"{name} must have shape (N*G,) or (N*G, k), got shape {a.shape}")


def _convert(fn, q, n_blades: int) -> np.ndarray:
    v, one = _vectors(q, "q")
    out = np.asarray(fn(v, _args.integer(n_blades, "n_blades")))
    return out[:, 0] if one else out


def _kind(kind: str):
    return _r.parse_mistuning_kind(_args.text(kind, "kind"))


def _distribution(distribution: str):
    return _r.parse_distribution(_args.text(distribution, "distribution"))


# ---------------------------------------------------------------------------------------------
# transformation matrices
# ---------------------------------------------------------------------------------------------


def ibpa_deg(n_blades: int) -> np.ndarray:
    """Inter-blade phase angles of the N travelling waves.

    Parameters
    ----------
    n_blades : int
        Number of blades ``N >= 1``.

    Returns
    -------
    numpy.ndarray
        ``(N,)`` float: ``sigma_n = 360 n / N`` degrees, ``n = 0..N-1`` (in ``[0, 360)``).
    """
    return np.degrees(np.asarray(_r.ibpa_values(_args.integer(n_blades, "n_blades"))))


def fourier_matrix(n_blades: int, dofs: int = 1) -> np.ndarray:
    """Unitary Fourier matrix ``E`` (eq. 2.8), or its block form ``E (x) I_G`` (eq. 2.22).

    Parameters
    ----------
    n_blades : int
        Number of blades ``N >= 1``.
    dofs : int, optional
        DOFs per blade ``G >= 1`` (default 1).

    Returns
    -------
    numpy.ndarray
        Complex ``(N*G, N*G)``: ``E[k, l] = exp(i 2 pi k l / N) / sqrt(N)``; column ``n`` is
        travelling wave ``n``.  ``E @ E.conj().T`` is the identity.
    """
    return np.asarray(_r.fourier_matrix(_args.integer(n_blades, "n_blades"), _args.integer(dofs, "dofs")))


def standing_wave_matrix(n_blades: int, dofs: int = 1) -> np.ndarray:
    """Standing-wave matrix ``P`` (eq. 2.52-2.54, block form eq. 2.58).

    Parameters
    ----------
    n_blades : int
        Number of blades ``N >= 1``.
    dofs : int, optional
        DOFs per blade ``G >= 1`` (default 1).

    Returns
    -------
    numpy.ndarray
        Real ``(N*G, N*G)``; row ``k`` is blade ``k``, columns ``cos(k r 2 pi/N)`` and
        ``sin(k r 2 pi/N)`` in the order of :func:`standing_wave_labels`.  ``D = P.T @ P`` is
        diagonal (:func:`standing_wave_scale`).
    """
    return np.asarray(_r.standing_wave_matrix(_args.integer(n_blades, "n_blades"), _args.integer(dofs, "dofs")))


def standing_wave_scale(n_blades: int, dofs: int = 1) -> np.ndarray:
    """The diagonal scale matrix ``D = P^T P`` (eq. 2.56-2.57, 2.59).

    Parameters
    ----------
    n_blades : int
        Number of blades ``N >= 1``.
    dofs : int, optional
        DOFs per blade ``G >= 1`` (default 1).

    Returns
    -------
    numpy.ndarray
        Real diagonal ``(N*G, N*G)``: ``N`` for ``c0`` and (N even) ``c_{N/2}``, ``N/2`` otherwise.
    """
    return np.diag(np.asarray(_r.standing_wave_scale(_args.integer(n_blades, "n_blades"), _args.integer(dofs, "dofs"))))


def standing_wave_labels(n_blades: int) -> List[str]:
    """Names of the columns of ``P``: ``["c0", "c1", "s1", "c2", ...]``.

    Parameters
    ----------
    n_blades : int
        Number of blades ``N >= 1``.

    Returns
    -------
    list of str
        ``N`` labels, ``"c<r>"`` for the cosine and ``"s<r>"`` for the sine of harmonic ``r``.
    """
    return [("s" if sine else "c") + str(r) for r, sine in _r.standing_wave_columns(_args.integer(n_blades, "n_blades"))]


def permutation_matrix(n_blades: int, n_stations: int, dofs_per_station: int = 1) -> np.ndarray:
    """Permutation ``T`` of eq. 2.26-2.27 from blade-major to station-major ordering.

    Parameters
    ----------
    n_blades : int
        Number of blades ``N >= 1``.
    n_stations : int
        Spanwise stations per blade ``M >= 1``.
    dofs_per_station : int, optional
        DOFs per station ``G >= 1`` (default 1).

    Returns
    -------
    numpy.ndarray
        Real 0/1 ``(N*M*G, N*M*G)`` with ``q_station_major = T @ q_blade_major``: blade-major entry
        ``(blade*M + station)*G + g`` goes to station-major entry ``(station*N + blade)*G + g``.
        ``T.T @ T`` is the identity.
    """
    return np.asarray(
        _r.permutation_matrix(
            _args.integer(n_blades, "n_blades"), _args.integer(n_stations, "n_stations"), _args.integer(dofs_per_station, "dofs_per_station")
        )
    )


# ---------------------------------------------------------------------------------------------
# coordinate conversions
# ---------------------------------------------------------------------------------------------

_CONVERSION_DOC = """{title}

    Parameters
    ----------
    q : array_like
        ``(N*G,)`` one vector, or ``(N*G, k)`` one vector per column ({src} coordinates).
    n_blades : int
        Number of blades ``N >= 1``; ``G = len(q) / N``.

    Returns
    -------
    numpy.ndarray
        Complex, the same shape as ``q``: ``{formula}`` ({dst} coordinates).  Evaluated with an FFT
        over the blade index (``O(N log N)`` per vector).
    """


def blade_from_travelling(q: ArrayLike, n_blades: int) -> np.ndarray:
    return _convert(_r.blade_from_travelling, q, n_blades)


def travelling_from_blade(q: ArrayLike, n_blades: int) -> np.ndarray:
    return _convert(_r.travelling_from_blade, q, n_blades)


def blade_from_standing(q: ArrayLike, n_blades: int) -> np.ndarray:
    return _convert(_r.blade_from_standing, q, n_blades)


def standing_from_blade(q: ArrayLike, n_blades: int) -> np.ndarray:
    return _convert(_r.standing_from_blade, q, n_blades)


def travelling_from_standing(q: ArrayLike, n_blades: int) -> np.ndarray:
    return _convert(_r.travelling_from_standing, q, n_blades)


def standing_from_travelling(q: ArrayLike, n_blades: int) -> np.ndarray:
    return _convert(_r.standing_from_travelling, q, n_blades)


for _fn, _title, _src, _dst, _formula in (
    (blade_from_travelling, "Blade from travelling-wave coordinates (eq. 2.10).", "travelling-wave", "blade",
     "q_i = E q_beta"),
    (travelling_from_blade, "Travelling-wave from blade coordinates.", "blade", "travelling-wave",
     "q_beta = E^* q_i"),
    (blade_from_standing, "Blade from standing-wave coordinates (eq. 2.55, 2.63).", "standing-wave", "blade",
     "q_i = P q_cs"),
    (standing_from_blade, "Standing-wave from blade coordinates (eq. 2.56).", "blade", "standing-wave",
     "q_cs = D^-1 P^T q_i"),
    (travelling_from_standing, "Travelling-wave from standing-wave coordinates (eq. 2.64).", "standing-wave",
     "travelling-wave", "q_beta = E^* P q_cs"),
    (standing_from_travelling, "Standing-wave from travelling-wave coordinates.", "travelling-wave",
     "standing-wave", "q_cs = D^-1 P^T E q_beta"),
):
    _fn.__doc__ = _CONVERSION_DOC.format(title=_title, src=_src, dst=_dst, formula=_formula)


# ---------------------------------------------------------------------------------------------
# influence coefficients
# ---------------------------------------------------------------------------------------------


def influence_coefficients(l: ArrayLike) -> np.ndarray:
    """Influence-coefficient matrix ``L = E diag(l) E^*`` from travelling-wave coefficients.

    Parameters
    ----------
    l : array_like
        ``(N,)`` complex, one DOF per blade: ``l[n]`` at ``sigma_n = 2 pi n / N``; or
        ``(N, G, G)`` for ``G`` DOFs per blade.

    Returns
    -------
    numpy.ndarray
        Complex ``(N, N)`` circulant (eq. 2.13), or ``(N*G, N*G)`` block-circulant, blade-major
        (eq. 2.33): block ``(j, k)`` is ``L_{(j-k) mod N}`` with
        ``L_K = (1/N) sum_n l_n exp(+i 2 pi K n / N)`` (eq. 2.14, by FFT).  Its eigenvalues are the
        ``l_n`` (the eigenvalues of the blocks ``l[n]`` for ``G > 1``).
    """
    blocks, _, _ = _stacked(l, "l")
    return np.asarray(_r.influence_coefficients(blocks))


def influence_blocks(l: ArrayLike) -> np.ndarray:
    """The distinct influence coefficients ``L_K``, ``K = 0..N-1`` (eq. 2.14).

    Parameters
    ----------
    l : array_like
        ``(N,)`` or ``(N, G, G)`` travelling-wave coefficients, as in :func:`influence_coefficients`.

    Returns
    -------
    numpy.ndarray
        The same shape as ``l``: ``L_0`` (the self term of one blade), ``L_1`` (load on blade
        ``j + 1`` due to blade ``j``), ...  The first column of ``L``.
    """
    blocks, n, _ = _stacked(l, "l")
    return _unstack(np.asarray(_r.influence_blocks(blocks)), n)


def travelling_wave_coefficients(L: ArrayLike, n_blades: int) -> np.ndarray:
    """Travelling-wave coefficients ``l`` of an influence matrix (the inverse of eq. 2.13).

    Parameters
    ----------
    L : array_like
        Complex ``(N*G, N*G)`` influence matrix, blade-major.
    n_blades : int
        Number of blades ``N >= 1`` (``G = len(L) / N``).

    Returns
    -------
    numpy.ndarray
        ``(N,)`` for ``G = 1``, else ``(N, G, G)``: the diagonal blocks of ``E^* L E``
        (``l_n = sum_K L_K exp(-i 2 pi K n / N)``, eq. 2.15, with ``L_K`` the mean of block-diagonal
        ``K``).  Exact inverse of :func:`influence_coefficients` for a block-circulant ``L``; the
        block-circulant projection otherwise (see :func:`circulant_deviation`).
    """
    n = _args.integer(n_blades, "n_blades")
    return _unstack(np.asarray(_r.travelling_wave_coefficients(_args.complex_array(L, "L", ndim=2, what="a complex (N*G, N*G) matrix"), n)), n)


def circulant_deviation(L: ArrayLike, n_blades: int) -> float:
    """Relative distance of ``L`` from the block-circulant matrices.

    Parameters
    ----------
    L : array_like
        Complex ``(N*G, N*G)`` matrix, blade-major.
    n_blades : int
        Number of blades ``N >= 1``.

    Returns
    -------
    float
        ``||L - C(L)||_F / ||L||_F`` with ``C(L)`` the block-circulant projection; 0 (to rounding)
        for a tuned rotor's influence matrix.
    """
    return float(_r.circulant_deviation(_args.complex_array(L, "L", ndim=2, what="a complex (N*G, N*G) matrix"), _args.integer(n_blades, "n_blades")))


# ---------------------------------------------------------------------------------------------
# eigenvalues
# ---------------------------------------------------------------------------------------------


def eigensolver_backend() -> str:
    """The dense complex eigensolver of this build.

    Returns
    -------
    str
        ``"lapack-zgeev"`` (built with LAPACK) or ``"eigen"`` (Eigen's ComplexEigenSolver).
    """
    return str(_r.eigensolver_backend())


@dataclass(frozen=True)
class FrozenEigensystem:
    """Roots and eigenvectors of a rotor (see :func:`frozen_eigensystem`).

    Attributes
    ----------
    s : numpy.ndarray
        ``(N*G,)`` complex roots, ``Im s >= 0``, ascending ``Im s``.
    blade, travelling, standing : numpy.ndarray
        ``(N*G, N*G)`` complex; column ``k`` is the eigenvector of ``s[k]`` in blade coordinates
        (unit 2-norm, largest entry real positive), ``E^* blade`` and ``D^-1 P^T blade``.
    n_blades, dofs : int
        ``N`` and ``G``.
    converged : bool
        False if the eigenvalue iteration failed.
    message : str
        Empty, or what went wrong / what to watch.
    """

    s: np.ndarray
    blade: np.ndarray
    travelling: np.ndarray
    standing: np.ndarray
    n_blades: int
    dofs: int
    converged: bool
    message: str


def _rotor_system(mass, stiffness, aero_stiffness, damping, n_blades):
    M, nm = _rotor_matrix(mass, "mass")
    K, nk = _rotor_matrix(stiffness, "stiffness")
    n = M.shape[0]
    if K.shape != M.shape:
        raise ValueError(f"stiffness must describe the same {n} DOFs as mass, got a {K.shape[0]} x {K.shape[1]} system")
    if damping is None:
        C, nc = np.zeros((0, 0)), None
    else:
        C, nc = _rotor_matrix(damping, "damping")
        if C.shape != M.shape:
            raise ValueError(
                f"damping must describe the same {n} DOFs as mass, got a {C.shape[0]} x {C.shape[1]} system"
            )
    A = _args.complex_array(aero_stiffness, "aero_stiffness")
    if A.shape != (n, n):
        raise ValueError(f"aero_stiffness must be a complex ({n}, {n}) matrix like mass, got shape {A.shape}")
    blades = {x for x in (nm, nk, nc) if x is not None}
    if n_blades is not None:
        blades.add(_args.integer(n_blades, "n_blades"))
    if len(blades) > 1:
        raise ValueError(f"mass, stiffness, damping and n_blades imply different numbers of blades: {sorted(blades)}")
    nb = blades.pop() if blades else None
    if nb is not None and n % nb != 0:
        raise ValueError(f"n_blades = {nb} must divide the number of DOFs {n}")
    return M, K, C, A, nb


def frozen_eigenvalues(
    mass: ArrayLike, stiffness: ArrayLike, aero_stiffness: ArrayLike, damping: Optional[ArrayLike] = None
) -> np.ndarray:
    """Frozen-frequency roots of a tuned or mistuned rotor.

    Solves ``det(s**2 M + s C + K - A) = 0`` for the ``N*G`` physical roots (``Im s > 0``, motion
    ``exp(s t)``, ``s ~ i w``) in individual-blade coordinates.  A statically divergent root
    (``K - A`` not positive definite) has ``Im s = 0``: of such a pair the one with ``Re s > 0``
    (the unstable one) is returned.

    Parameters
    ----------
    mass, stiffness : array_like
        Real: ``(N,)`` one DOF per blade (a diagonal matrix), ``(N, G, G)`` one block per blade
        (block-diagonal; unequal blocks = mistuning), or the full ``(N*G, N*G)`` matrix.  ``mass``
        must be symmetric positive definite.
    aero_stiffness : array_like
        Complex ``(N*G, N*G)`` aerodynamic stiffness ``A`` (the influence coefficients scaled by
        the dynamic pressure and strip size), blade-major.
    damping : array_like, optional
        Structural damping ``C`` in any of the forms of ``mass``; None (default) for none.

    Returns
    -------
    numpy.ndarray
        ``(N*G,)`` complex roots, ascending ``Im s``.  A rotor is stable when all ``Re s < 0``.

    Raises
    ------
    ValueError
        Mis-sized or non-finite inputs, a mass that is not symmetric positive definite.

    Notes
    -----
    Undamped: the eigenvalues ``mu`` of ``M^-1 (K - A)`` give ``s = i sqrt(mu)``; damped: the
    ``N*G`` roots of largest ``Im s`` of the companion form.  Dense, ``O((N G)**3)``.
    """
    M, K, C, A, _ = _rotor_system(mass, stiffness, aero_stiffness, damping, None)
    r = _r.frozen_eigenvalues(M, K, A, C, 0, False)
    return np.asarray(r.s)


def frozen_eigensystem(
    mass: ArrayLike,
    stiffness: ArrayLike,
    aero_stiffness: ArrayLike,
    damping: Optional[ArrayLike] = None,
    n_blades: Optional[int] = None,
) -> FrozenEigensystem:
    """Frozen-frequency roots with eigenvectors in blade, travelling- and standing-wave coordinates.

    Parameters
    ----------
    mass, stiffness, aero_stiffness, damping : array_like
        As in :func:`frozen_eigenvalues`.
    n_blades : int, optional
        Number of blades ``N``; needed only when every structural matrix is given in full form
        (the ``(N,)`` and ``(N, G, G)`` forms carry it).

    Returns
    -------
    FrozenEigensystem
        Roots ``s`` and the eigenvector matrices ``blade``, ``travelling``, ``standing``.
    """
    M, K, C, A, nb = _rotor_system(mass, stiffness, aero_stiffness, damping, n_blades)
    if nb is None:
        raise ValueError("n_blades is required when mass, stiffness and damping are all full (N*G, N*G) matrices")
    r = _r.frozen_eigenvalues(M, K, A, C, nb, True)
    return FrozenEigensystem(
        s=np.asarray(r.s),
        blade=np.asarray(r.blade_vectors),
        travelling=np.asarray(r.travelling_vectors),
        standing=np.asarray(r.standing_vectors),
        n_blades=int(r.n_blades),
        dofs=int(r.dofs),
        converged=bool(r.converged),
        message=str(r.message),
    )


@dataclass(frozen=True)
class WaveRoots:
    """Roots of a tuned rotor solved wave by wave.

    Attributes
    ----------
    s : numpy.ndarray
        ``(N*G,)`` complex roots grouped by wave, ascending ``Im s`` within a group.
    wave : numpy.ndarray
        ``(N*G,)`` int: the IBPA index ``n`` (travelling waves) or the harmonic ``r`` (standing waves).
    converged : bool
    message : str
    """

    s: np.ndarray
    wave: np.ndarray
    converged: bool
    message: str


def _tuned(fn, mass, stiffness, aero_coefficients, damping) -> WaveRoots:
    Mb = _blade_matrix(mass, "mass")
    Kb = _blade_matrix(stiffness, "stiffness")
    Cb = np.zeros((0, 0)) if damping is None else _blade_matrix(damping, "damping")
    blocks, _, g = _stacked(aero_coefficients, "aero_coefficients")
    if g != Mb.shape[0]:
        raise ValueError(f"aero_coefficients must have G x G blocks with G = {Mb.shape[0]} (from mass), got G = {g}")
    r = fn(Mb, Kb, blocks, Cb)
    return WaveRoots(np.asarray(r.s), np.asarray(r.wave), bool(r.converged), str(r.message))


def travelling_wave_eigenvalues(
    mass: ArrayLike, stiffness: ArrayLike, aero_coefficients: ArrayLike, damping: Optional[ArrayLike] = None
) -> WaveRoots:
    """Roots of a tuned rotor, one inter-blade phase angle at a time (eq. 2.19, 2.48).

    Parameters
    ----------
    mass, stiffness : array_like
        The blade's real matrices: a scalar (one DOF) or ``(G, G)``.
    aero_coefficients : array_like
        ``(N,)`` or ``(N, G, G)`` complex aerodynamic stiffness per travelling wave (the scaled
        ``l(sigma_n)``).
    damping : array_like, optional
        Blade damping, scalar or ``(G, G)``.

    Returns
    -------
    WaveRoots
        For each ``n`` the ``G`` roots of ``det(s**2 M + s C + K - A_n) = 0``.
    """
    return _tuned(_r.travelling_wave_eigenvalues, mass, stiffness, aero_coefficients, damping)


def standing_wave_eigenvalues(
    mass: ArrayLike, stiffness: ArrayLike, aero_coefficients: ArrayLike, damping: Optional[ArrayLike] = None
) -> WaveRoots:
    """Roots of a tuned rotor in standing-wave coordinates (eq. 2.68-2.69).

    ``P^T (.) P`` decouples the tuned rotor into harmonics ``r = 0..N//2``: ``c0`` and (N even)
    ``c_{N/2}`` are ``G x G`` problems, each pair ``(c_r, s_r)`` a ``2G x 2G`` problem with the
    aerodynamic stiffness ``[[S, -iD], [iD, S]]``, ``S = (A_r + A_{N-r})/2``, ``D = (A_r - A_{N-r})/2``.

    Parameters
    ----------
    mass, stiffness, aero_coefficients, damping
        As in :func:`travelling_wave_eigenvalues`.

    Returns
    -------
    WaveRoots
        Roots grouped by harmonic ``r`` (``wave``).
    """
    return _tuned(_r.standing_wave_eigenvalues, mass, stiffness, aero_coefficients, damping)


def block_diagonal(blocks: ArrayLike) -> np.ndarray:
    """Whole-rotor block-diagonal matrix from per-blade values.

    Parameters
    ----------
    blocks : array_like
        ``(N,)`` (one DOF per blade) or ``(N, G, G)`` real.

    Returns
    -------
    numpy.ndarray
        ``(N*G, N*G)`` with blade ``m``'s block on the diagonal.
    """
    if np.ndim(blocks) not in (1, 3):
        raise ValueError(f"blocks must have shape (N,) or (N, G, G), got shape {np.shape(blocks)}")
    return _rotor_matrix(blocks, "blocks")[0]


# ---------------------------------------------------------------------------------------------
# mistuning
# ---------------------------------------------------------------------------------------------


def alternate_mistuning(n_blades: int, amplitude: float, zero_mean: bool = False) -> np.ndarray:
    """Alternate mistuning pattern.

    Parameters
    ----------
    n_blades : int
        Number of blades ``N >= 1``.
    amplitude : float
        Mistuning of the changed blades (``> -1``; ``-0.1``: 10 % less).
    zero_mean : bool, optional
        False (default): ``eps = (0, a, 0, a, ...)``, half the blades changed (the theory's
        Fig. 2.13 example); True: ``eps = (+a, -a, +a, ...)``.

    Returns
    -------
    numpy.ndarray
        ``(N,)``: blade ``m``'s property is ``(1 + eps[m])`` times the tuned one.
    """
    return np.asarray(_r.alternate_mistuning(_args.integer(n_blades, "n_blades"), _args.real(amplitude, "amplitude"), _args.flag(zero_mean, "zero_mean")))


def random_mistuning(n_blades: int, std_dev: float, seed: int = 0, distribution: str = "normal") -> np.ndarray:
    """Random mistuning pattern, reproducible from a seed on any platform.

    Parameters
    ----------
    n_blades : int
        Number of blades ``N >= 1``.
    std_dev : float
        Standard deviation, ``0 <= std_dev < 1``.
    seed : int, optional
        Seed (``0 <= seed < 2**64``).
    distribution : {"normal", "uniform"}, optional
        Gaussian, or uniform on ``[-sqrt(3) std_dev, sqrt(3) std_dev]``.

    Returns
    -------
    numpy.ndarray
        ``(N,)`` independent ``eps[m]`` (clipped at ``-0.999``).
    """
    seed = _args.seed(seed)
    return np.asarray(
        _r.random_mistuning(_args.integer(n_blades, "n_blades"), _args.real(std_dev, "std_dev"), seed, _distribution(distribution))
    )


def mistune(blade: ArrayLike, eps: ArrayLike) -> np.ndarray:
    """Per-blade matrices of a mistuned rotor.

    Parameters
    ----------
    blade : array_like
        The tuned blade's matrix: scalar or ``(G, G)`` real.
    eps : array_like
        ``(N,)`` mistuning pattern, every ``eps[m] > -1``.

    Returns
    -------
    numpy.ndarray
        ``(N,)`` for a scalar blade, else ``(N, G, G)``: ``(1 + eps[m]) * blade``; pass it as
        ``mass`` / ``stiffness`` / ``damping`` of :func:`frozen_eigenvalues`.
    """
    b = _blade_matrix(blade, "blade")
    e = _args.real_array(eps, "eps")
    if e.ndim != 1 or e.size == 0:
        raise ValueError(f"eps must have shape (N,) with N >= 1, got shape {e.shape}")
    return _unstack(np.asarray(_r.mistune(b, e)), e.size)


def eigenvalue_centroid(s: ArrayLike, n_blades: int) -> np.ndarray:
    """Centroid of each mode family of rotor roots (eq. 2.81).

    Parameters
    ----------
    s : array_like
        ``(N*G,)`` complex roots.
    n_blades : int
        Number of blades ``N``.

    Returns
    -------
    numpy.ndarray
        ``(G,)`` complex: the roots sorted by ``Im s`` and cut into ``G`` groups of ``N`` (family
        ``k`` near the blade's ``k``-th natural frequency; the families must not overlap), the mean
        of each group.
    """
    v = _args.complex_array(s, "s")
    if v.ndim != 1:
        raise ValueError(f"s must have shape (N*G,), got shape {v.shape}")
    return np.asarray(_r.eigenvalue_centroid(v, _args.integer(n_blades, "n_blades")))


@dataclass(frozen=True)
class CentroidPrediction:
    """First-order centroid of each mode family (see :func:`predict_centroid`).

    Attributes
    ----------
    tuned_frequency : numpy.ndarray
        ``(G,)`` natural frequencies ``w_k`` [rad/s] of the blade in vacuum, ascending.
    self_term : numpy.ndarray
        ``(G,)`` ``a_k = phi_k^T A_0 phi_k`` with mass-normalised modes ``phi_k``.
    shift : numpy.ndarray
        ``(G,)`` predicted ``<s~_k>`` = centroid minus ``i w_k``.
    centroid : numpy.ndarray
        ``(G,)`` predicted centroid ``i w_k + <s~_k>``.
    """

    tuned_frequency: np.ndarray
    self_term: np.ndarray
    shift: np.ndarray
    centroid: np.ndarray


def predict_centroid(
    mass: ArrayLike, stiffness: ArrayLike, aero_self: ArrayLike, mean_mistuning: float, kind: str = "mass"
) -> CentroidPrediction:
    """First-order prediction of the eigenvalue centroid from the single-blade term (eq. 2.81-2.86).

    Parameters
    ----------
    mass, stiffness : array_like
        The tuned blade: scalar or ``(G, G)`` real symmetric positive definite.
    aero_self : array_like
        The single-blade aerodynamic stiffness ``A_0`` (the diagonal block ``L_0`` of the scaled
        influence matrix, e.g. ``influence_blocks(l)[0]``): scalar or ``(G, G)`` complex.
    mean_mistuning : float
        Mean of the mistuning pattern ``<eps>`` (eq. 2.82), ``> -1``.
    kind : {"mass", "stiffness"}, optional
        Which property the pattern scales (default "mass", eq. 2.74).

    Returns
    -------
    CentroidPrediction
        With ``2 i w_k <s~_k> = <eps> w_k**2 + (1 - <eps>) a_k`` (mass) or
        ``-<eps> w_k**2 + a_k`` (stiffness): ``Re <s~_k> = Im(a_k) (1 - <eps>) / (2 w_k)``, so only
        the imaginary part of ``L_0`` moves the real part of the centroid (eq. 2.86).

    Notes
    -----
    For one DOF this is eq. 2.85-2.86; for ``G > 1`` each mode gets its own ``a_k`` where the
    theory shares ``trace(M^-1 A_0)`` equally (the sum over ``k`` is eq. 2.83 either way).
    """
    Mb = _blade_matrix(mass, "mass")
    Kb = _blade_matrix(stiffness, "stiffness")
    a = _args.complex_array(aero_self, "aero_self", ndim=(0, 2), what="a complex scalar or (G, G) matrix")
    a = a.reshape(1, 1) if a.ndim == 0 else a
    r = _r.predict_centroid(Mb, Kb, a, _args.real(mean_mistuning, "mean_mistuning"), _kind(kind))
    return CentroidPrediction(
        np.asarray(r.tuned_frequency), np.asarray(r.self_term), np.asarray(r.shift), np.asarray(r.centroid)
    )


@dataclass(frozen=True)
class MonteCarloResult:
    """Distribution of the least stable root over random mistuning (see :func:`monte_carlo`).

    Attributes
    ----------
    max_real : numpy.ndarray
        ``(n_samples,)`` max ``Re s`` of each rotor (``> 0``: flutter).
    least_stable : numpy.ndarray
        ``(n_samples,)`` complex: the root with that real part.
    mistuning : numpy.ndarray
        ``(n_samples, N)``: the pattern of each sample.
    tuned_least_stable : complex
        Least stable root of the tuned rotor.
    mean_max_real, std_max_real, unstable_fraction : float
        Sample mean and standard deviation of ``max_real``; fraction of samples with ``max_real > 0``.
    threads_used : int
    converged : bool
    message : str
    """

    max_real: np.ndarray
    least_stable: np.ndarray
    mistuning: np.ndarray
    tuned_least_stable: complex
    mean_max_real: float
    std_max_real: float
    unstable_fraction: float
    threads_used: int
    converged: bool
    message: str


def monte_carlo(
    mass: ArrayLike,
    stiffness: ArrayLike,
    aero_stiffness: ArrayLike,
    std_dev: float,
    n_samples: int,
    *,
    seed: int = 0,
    threads: int = 1,
    kind: str = "stiffness",
    distribution: str = "normal",
    damping: Optional[ArrayLike] = None,
) -> MonteCarloResult:
    """Monte Carlo over random mistuning: the distribution of the least stable root.

    Parameters
    ----------
    mass, stiffness : array_like
        The tuned blade: scalar or ``(G, G)`` real (``mass`` symmetric positive definite).
    aero_stiffness : array_like
        Complex ``(N*G, N*G)`` aerodynamic stiffness of the whole rotor (``N`` follows from its size).
    std_dev : float
        Standard deviation of the pattern, ``0 <= std_dev < 1``.
    n_samples : int
        Number of random rotors, ``>= 1``.
    seed : int, optional
        Sample ``j`` uses the pattern ``random_mistuning(N, std_dev, seed_j)`` with ``seed_j`` derived
        from ``(seed, j)`` (SplitMix64), so the result does not depend on ``threads``.
    threads : int, optional
        Worker threads, ``>= 1``.
    kind : {"stiffness", "mass"}, optional
        Property scaled by ``(1 + eps[m])``.
    distribution : {"normal", "uniform"}, optional
    damping : array_like, optional
        Tuned blade damping (scalar or ``(G, G)``).

    Returns
    -------
    MonteCarloResult
    """
    p = _r.MonteCarloParams()
    p.mass_blade = _blade_matrix(mass, "mass")
    p.stiffness_blade = _blade_matrix(stiffness, "stiffness")
    if damping is not None:
        p.damping_blade = _blade_matrix(damping, "damping")
    A = _args.complex_array(aero_stiffness, "aero_stiffness")
    g = p.mass_blade.shape[0]
    if A.ndim != 2 or A.shape[0] != A.shape[1] or A.shape[0] % g != 0 or A.shape[0] == 0:
        raise ValueError(f"aero_stiffness must be a square (N*G, N*G) matrix with G = {g}, got shape {A.shape}")
    p.aero_stiffness = A
    p.n_blades = A.shape[0] // g
    p.std_dev = _args.real(std_dev, "std_dev")
    p.n_samples = _args.integer(n_samples, "n_samples")
    seed = _args.seed(seed)
    p.seed = seed
    p.threads = _args.integer(threads, "threads")
    p.kind = _kind(kind)
    p.distribution = _distribution(distribution)
    r = _r.monte_carlo(p)
    return MonteCarloResult(
        max_real=np.asarray(r.max_real),
        least_stable=np.asarray(r.least_stable),
        mistuning=np.asarray(r.mistuning),
        tuned_least_stable=complex(r.tuned_least_stable),
        mean_max_real=float(r.mean_max_real),
        std_max_real=float(r.std_max_real),
        unstable_fraction=float(r.unstable_fraction),
        threads_used=int(r.threads_used),
        converged=bool(r.converged),
        message=str(r.message),
    )
