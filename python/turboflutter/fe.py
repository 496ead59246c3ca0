"""FE mode shapes of a cyclic-symmetry modal analysis -> strip plunge and pitch.

A cyclic-symmetry finite-element modal analysis gives, per mode and harmonic index (nodal
diameter), the displacements of the blade's nodes.  This module reads the displacements of the
leading- and trailing-edge nodes of blade sections (a CSV or NumPy ``.npz`` file, format in
``docs/fe-modes.md``) and turns them into the strip model's mode shapes: plunge ``h`` [m]
normal to the chord (+y of LINSUB) at the pitch axis and pitch ``alpha`` [rad], positive
anticlockwise (trailing edge towards +y), per strip.

Conventions (``docs/fe-modes.md`` has the derivation):

- each node's displacement is taken in its own cylindrical frame (radial, tangential, axial);
  the section is the unrolled cylinder at the mean radius of its two nodes (the strip-theory
  cascade plane); the radial component is not part of the 2-D section motion (reported apart);
- the library's cascade axes are xi = axial downstream (the leading edge lies upstream, so the
  flow direction follows from the nodes) and eta = against the direction of rotation (so that a
  rotor's stagger is positive, as in eq. 6.6); the pitch is then positive anticlockwise seen
  from the tip looking at the hub when the rotor turns anticlockwise about the downstream axis;
- harmonic index ``n``: sector ``k`` (counted in the +theta direction, right-handed about the
  +axial axis of the file) moves as ``Re{U exp(i (w t + 2 pi k n / N))}``; its IBPA is
  ``sigma = -rotation * 360 n / N`` degrees (positive = forward, with the rotation).

Examples
--------
>>> import numpy as np
>>> from turboflutter import fe
>>> c = [[[0.2, 0.0, 0.0], [0.2, -8.0, 0.04]]]        # one section: LE, TE as (r, theta_deg, axial)
>>> d = [[[[0.0, 1e-3, 0.0], [0.0, 1e-3, 0.0]]]]      # 1 mm tangential, with the rotation
>>> s = fe.FEModes(c, d, rotation=+1, frame="cylindrical").to_strips()
>>> round(float(s.stagger_deg[0]), 3), round(float(s.plunge[0, 0]) * 1e3, 3), float(s.pitch[0, 0])
(34.92, -0.82, 0.0)
"""

from __future__ import annotations

import csv
import math
import numbers
import os
import re
from dataclasses import dataclass
from typing import Callable, List, Optional, Sequence, Union

import numpy as np
from numpy.typing import ArrayLike

__all__ = ["FEModes", "FEStripModes", "load_fe_modes", "save_fe_modes", "LENGTH_UNITS"]

#: Length units accepted by the ``length_unit`` metadata (factor to metres).
LENGTH_UNITS = {"m": 1.0, "cm": 1e-2, "mm": 1e-3, "in": 0.0254}

_FORMAT = "turboflutter-fe-modes"
_VERSION = 1
_AXES = ("x", "y", "z")
_EDGE_NAMES = {"le": 0, "leading": 0, "leading_edge": 0, "te": 1, "trailing": 1, "trailing_edge": 1}
_CART = (("x", "y", "z"), ("ux", "uy", "uz"))
_CYL = (("r", "theta_deg", "axial"), ("ur", "utheta", "uaxial"))
_CSV_REQUIRED = ("mode", "section", "edge")
_CSV_OPTIONAL = ("harmonic_index", "nodal_diameter", "frequency_hz")
_META_KEYS = ("format", "rotation", "axial_axis", "n_blades", "length_unit")
_NPZ_KEYS = ("format", "version", "coordinates", "displacements", "frame", "rotation", "axial_axis", "n_blades",
             "harmonic_index", "nodal_diameter", "frequency_hz", "mode_labels", "section_labels", "length_unit")


# --------------------------------------------------------------------------- small helpers
def _wrap_deg(x):
    """Wrap degrees to (-180, 180]."""
    return 180.0 - np.mod(180.0 - np.asarray(x, dtype=float), 360.0)


def _rotation(value, where: str) -> int:
    if isinstance(value, str):
        v = value.strip()
        value = {"+1": 1, "1": 1, "-1": -1}.get(v, v)
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real) or float(value) not in (1.0, -1.0):
        raise ValueError(f"{where}: rotation must be +1 (the rotor turns anticlockwise about the +axial axis, "
                         f"right-hand rule) or -1 (clockwise), got {value!r}")
    return int(value)


def _n_blades(value, where: str) -> Optional[int]:
    if value is None:
        return None
    if isinstance(value, str):
        try:
            value = int(value.strip())
        except ValueError:
            raise ValueError(f"{where}: n_blades must be an integer >= 1, got {value!r}") from None
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral) or int(value) < 1:
        raise ValueError(f"{where}: n_blades must be an integer >= 1, got {value!r}")
    return int(value)


def _axial_axis(value, where: str) -> str:
    v = str(value).strip().lower()
    if v not in _AXES:
        raise ValueError(f"{where}: axial_axis must be one of 'x', 'y', 'z', got {value!r}")
    return v


def _length_unit(value, where: str) -> float:
    v = str(value).strip().lower()
    if v not in LENGTH_UNITS:
        raise ValueError(f"{where}: length_unit must be one of {', '.join(LENGTH_UNITS)}, got {value!r}")
    return LENGTH_UNITS[v]


def _int_vector(value, name: str, n: int, where: str, lo: Optional[int] = None) -> Optional[np.ndarray]:
    if value is None:
        return None
    a = np.asarray(value)
    if a.shape != (n,):
        raise ValueError(f"{where}: {name} must have shape ({n},) (one per mode), got {a.shape}")
    if a.dtype.kind == "f" and np.all(np.isfinite(a)) and np.all(a == np.round(a)):
        a = a.astype(np.int64)
    if a.dtype.kind not in "iu":
        raise ValueError(f"{where}: {name} must be integers, got {a.dtype} values {a.tolist()!r}")
    if lo is not None and np.any(a < lo):
        k = int(np.argmax(a < lo))
        raise ValueError(f"{where}: {name}[{k}] must be >= {lo}, got {int(a[k])}")
    return a.astype(np.int64)


def _labels(value, name: str, n: int, default_start: int, where: str) -> List[str]:
    if value is None:
        return [str(k + default_start) for k in range(n)]
    labels = [str(v) for v in np.asarray(value).reshape(-1).tolist()] if not isinstance(value, (list, tuple)) \
        else [str(v) for v in value]
    if len(labels) != n:
        raise ValueError(f"{where}: {name} must give {n} labels, got {len(labels)}")
    if len(set(labels)) != n:
        raise ValueError(f"{where}: {name} must be unique, got {labels!r}")
    return labels


def _interp_matrix(xs: np.ndarray, x: np.ndarray, extrapolate: bool, where: str) -> np.ndarray:
    """(len(x), len(xs)) weights of piecewise-linear interpolation in sorted xs."""
    n = xs.size
    w = np.zeros((x.size, n))
    tol = 1e-9 * max(float(np.max(np.abs(xs))), 1.0)
    for i, xi in enumerate(x):
        if n == 1:
            if abs(xi - xs[0]) > tol and not extrapolate:
                raise ValueError(f"{where}: radius[{i}] = {xi:g} m differs from the only FE section's radius "
                                 f"{xs[0]:g} m (pass extrapolate=True to use that section's shape unchanged)")
            w[i, 0] = 1.0
            continue
        if (xi < xs[0] - tol or xi > xs[-1] + tol) and not extrapolate:
            raise ValueError(f"{where}: radius[{i}] = {xi:g} m lies outside the FE sections' radii "
                             f"[{xs[0]:g}, {xs[-1]:g}] m (pass extrapolate=True to extrapolate linearly)")
        j = int(np.clip(np.searchsorted(xs, xi, side="right"), 1, n - 1))
        t = (xi - xs[j - 1]) / (xs[j] - xs[j - 1])
        w[i, j - 1] = 1.0 - t
        w[i, j] = t
    return w


def _broadcast_strip(value, name: str, n: int, where: str) -> Optional[np.ndarray]:
    if value is None:
        return None
    a = np.asarray(value, dtype=float).reshape(-1) if np.ndim(value) else np.full(n, float(value))
    if a.size == 1 and n != 1:
        a = np.full(n, float(a[0]))
    if a.size != n:
        raise ValueError(f"{where}: {name} must be one value or one per strip ({n}), got {a.size}")
    if not np.all(np.isfinite(a)):
        k = int(np.argmax(~np.isfinite(a)))
        raise ValueError(f"{where}: {name}[{k}] must be finite, got {a[k]!r}")
    return a


# --------------------------------------------------------------------------- results
@dataclass
class FEStripModes:
    """FE mode shapes converted to strips (the result of :meth:`FEModes.to_strips`).

    Attributes
    ----------
    radius : ndarray, shape (n_strips,)
        Strip radii [m].
    plunge : ndarray, shape (n_modes, n_strips)
        Plunge ``h`` [m] of the pitch axis normal to the strip's chord (+y of LINSUB); complex when
        the FE shapes are.
    pitch : ndarray, shape (n_modes, n_strips)
        Pitch ``alpha`` [rad], positive anticlockwise (trailing edge towards +y); complex when the
        FE shapes are.
    chordwise : ndarray, shape (n_modes, n_strips)
        Translation of the pitch axis along the chord (towards the trailing edge) [m]; the cascade
        theory ignores it (reported so that it can be judged).
    radial : ndarray, shape (n_modes, n_strips)
        Radial (spanwise) displacement of the pitch axis [m]; not part of the section motion.
    stagger_deg : ndarray, shape (n_strips,)
        Stagger the plunge is normal to (the one given, else the FE sections', interpolated).
    section_stagger_deg, section_chord : ndarray, shape (n_strips,)
        The FE sections' stagger [deg] and chord [m] (leading- to trailing-edge node), interpolated.
    pitch_axis : ndarray, shape (n_strips,)
        Pitch axis, chord fraction from the leading edge.
    mode_labels : list of str
    frequency_hz : ndarray, shape (n_modes,), or None
    harmonic_index : ndarray of int, shape (n_modes,), or None
        Signed FE harmonic index (None when the file gives nodal diameters only).
    nodal_diameter : ndarray of int, shape (n_modes,), or None
    ibpa_deg : ndarray, shape (n_modes,), or None
        IBPA in (-180, 180] (library convention, positive = forward travelling), from the harmonic
        index when ``n_blades`` is known; None otherwise.
    n_blades : int or None
    """

    radius: np.ndarray
    plunge: np.ndarray
    pitch: np.ndarray
    chordwise: np.ndarray
    radial: np.ndarray
    stagger_deg: np.ndarray
    section_stagger_deg: np.ndarray
    section_chord: np.ndarray
    pitch_axis: np.ndarray
    mode_labels: List[str]
    frequency_hz: Optional[np.ndarray]
    harmonic_index: Optional[np.ndarray]
    nodal_diameter: Optional[np.ndarray]
    ibpa_deg: Optional[np.ndarray]
    n_blades: Optional[int]

    @property
    def n_modes(self) -> int:
        return int(self.plunge.shape[0])

    @property
    def n_strips(self) -> int:
        return int(self.plunge.shape[1])

    @property
    def is_complex(self) -> bool:
        return bool(np.iscomplexobj(self.plunge))

    def select(self, modes) -> "FEStripModes":
        """The modes ``modes`` (indices, labels or a boolean mask), e.g. those of one nodal diameter:
        ``s.select(s.nodal_diameter == 3)``.

        Raises
        ------
        ValueError
            For an unknown label, an index out of range or a mask of the wrong length.
        """
        sel = np.asarray(modes)
        if sel.dtype.kind == "b":
            if sel.shape != (self.n_modes,):
                raise ValueError(f"select: a mask must have shape ({self.n_modes},), got {sel.shape}")
            idx = np.flatnonzero(sel)
        elif sel.dtype.kind in "US":
            idx = []
            for lab in sel.reshape(-1).tolist():
                if lab not in self.mode_labels:
                    raise ValueError(f"select: unknown mode label {lab!r} (labels: {self.mode_labels})")
                idx.append(self.mode_labels.index(lab))
            idx = np.asarray(idx, dtype=int)
        elif sel.dtype.kind in "iu":
            idx = sel.reshape(-1)
            if np.any((idx < -self.n_modes) | (idx >= self.n_modes)):
                raise ValueError(f"select: mode indices must be in [0, {self.n_modes - 1}], got {idx.tolist()}")
        else:
            raise ValueError(f"select: give mode indices, labels or a boolean mask, got {sel.dtype}")

        def pick(a):
            return None if a is None else np.asarray(a)[idx]

        return FEStripModes(radius=self.radius, plunge=self.plunge[idx], pitch=self.pitch[idx],
                            chordwise=self.chordwise[idx], radial=self.radial[idx], stagger_deg=self.stagger_deg,
                            section_stagger_deg=self.section_stagger_deg, section_chord=self.section_chord,
                            pitch_axis=self.pitch_axis, mode_labels=[self.mode_labels[i] for i in idx],
                            frequency_hz=pick(self.frequency_hz), harmonic_index=pick(self.harmonic_index),
                            nodal_diameter=pick(self.nodal_diameter), ibpa_deg=pick(self.ibpa_deg),
                            n_blades=self.n_blades)

    def mode_shapes(self) -> np.ndarray:
        """Mode-shape blocks ``U_m`` as :func:`turboflutter.flutter.rotor_strips` takes them.

        Returns
        -------
        ndarray, shape (n_strips, 2, n_modes)
            ``[:, 0, :]`` plunge [m], ``[:, 1, :]`` pitch [rad] (complex when the shapes are; the
            strip model takes real shapes).
        """
        return np.stack([self.plunge.T, self.pitch.T], axis=1)


# --------------------------------------------------------------------------- the FE data
class FEModes:
    """Edge-node displacements of FE modes (sector 0 of a cyclic-symmetry analysis).

    Parameters
    ----------
    coordinates : array_like, shape (n_sections, 2, 3)
        Node positions, ``[:, 0]`` leading edge, ``[:, 1]`` trailing edge [m].  ``frame =
        "cartesian"``: ``(x, y, z)`` in the machine frame, ``axial_axis`` the axis of rotation;
        ``"cylindrical"``: ``(r, theta_deg, axial)``, theta anticlockwise about the +axial axis.
    displacements : array_like, shape (n_modes, n_sections, 2, 3), real or complex
        Node displacements per unit modal coordinate [m], in the same frame (``(ux, uy, uz)``, or
        ``(ur, utheta, uaxial)`` in each node's own cylindrical frame).
    rotation : {+1, -1}
        Direction of rotation: +1 anticlockwise about the +axial axis (right-hand rule), -1
        clockwise.  It decides the sign of the pitch and of the IBPA: there is no default.
    frame : {"cartesian", "cylindrical"}, optional
    axial_axis : {"x", "y", "z"}, optional
        The Cartesian axis of rotation (default ``"x"``); the cylindrical frame is right-handed
        about it: theta runs from ``y`` to ``z`` (axis x), ``z`` to ``x`` (y), ``x`` to ``y`` (z).
    harmonic_index : array_like of int, shape (n_modes,), optional
        Signed FE harmonic index (sector ``k`` moves as ``exp(i 2 pi k n / N)``).
    nodal_diameter : array_like of int, shape (n_modes,), optional
        Instead of ``harmonic_index`` (standing modes: no travelling direction).
    frequency_hz : array_like, shape (n_modes,), optional
    n_blades : int, optional
        Sector count N (gives ``ibpa_deg`` and folds the harmonic index to a nodal diameter).
    mode_labels, section_labels : sequence of str, optional
    source : str, optional
        Where the data came from (file name), used in error messages.

    Raises
    ------
    ValueError
        For wrong shapes, non-finite values, a node on the axis, coincident edge nodes, leading
        edges not all on the same axial side of the trailing edges, or two sections at one radius.
    """

    def __init__(self, coordinates: ArrayLike, displacements: ArrayLike, *, rotation, frame: str = "cartesian",
                 axial_axis: str = "x", harmonic_index=None, nodal_diameter=None, frequency_hz=None,
                 n_blades: Optional[int] = None, mode_labels: Optional[Sequence[str]] = None,
                 section_labels: Optional[Sequence[str]] = None, source: Optional[str] = None,
                 _section_where: Optional[Callable[[int], str]] = None):
        where = source or "FEModes"
        self.source = source
        sw = _section_where or (lambda j: f"section {self.section_labels[j]!r}")
        frame = str(frame).strip().lower()
        if frame not in ("cartesian", "cylindrical"):
            raise ValueError(f"{where}: frame must be 'cartesian' or 'cylindrical', got {frame!r}")
        self.frame = frame
        self.axial_axis = _axial_axis(axial_axis, where)
        self.rotation = _rotation(rotation, where)
        self.n_blades = _n_blades(n_blades, where)

        c = np.asarray(coordinates)
        if c.dtype.kind not in "iuf" or c.ndim != 3 or c.shape[1:] != (2, 3) or c.shape[0] < 1:
            raise ValueError(f"{where}: coordinates must be real with shape (n_sections, 2, 3) (per section the "
                             f"leading- and trailing-edge node), got {c.dtype} {c.shape}")
        c = c.astype(float)
        u = np.asarray(displacements)
        if u.dtype.kind not in "iufc" or u.ndim != 4 or u.shape[1:] != c.shape or u.shape[0] < 1:
            raise ValueError(f"{where}: displacements must have shape (n_modes, {c.shape[0]}, 2, 3) "
                             f"(n_modes x the coordinates' shape), got {u.dtype} {u.shape}")
        u = u.astype(complex if u.dtype.kind == "c" else float)
        for name, a in (("coordinates", c), ("displacements", u)):
            bad = ~np.isfinite(a)
            if bad.any():
                idx = tuple(int(i) for i in np.argwhere(bad)[0])
                raise ValueError(f"{where}: {name}[{', '.join(map(str, idx))}] must be finite, got {a[idx]!r}")
        self.coordinates = c
        self.displacements = u
        n_modes, n_sec = u.shape[0], c.shape[0]
        self.mode_labels = _labels(mode_labels, "mode_labels", n_modes, 1, where)
        self.section_labels = _labels(section_labels, "section_labels", n_sec, 1, where)
        if harmonic_index is not None and nodal_diameter is not None:
            raise ValueError(f"{where}: give harmonic_index or nodal_diameter, not both")
        self.harmonic_index = _int_vector(harmonic_index, "harmonic_index", n_modes, where)
        nd = _int_vector(nodal_diameter, "nodal_diameter", n_modes, where, lo=0)
        if nd is None and self.harmonic_index is not None:
            n = self.harmonic_index
            if self.n_blades is not None:
                m = np.mod(n, self.n_blades)
                nd = np.minimum(m, self.n_blades - m)
            else:
                nd = np.abs(n)
        self.nodal_diameter = nd
        if frequency_hz is not None:
            f = np.asarray(frequency_hz, dtype=float).reshape(-1) if np.ndim(frequency_hz) else \
                np.array([float(frequency_hz)])
            if f.shape != (n_modes,):
                raise ValueError(f"{where}: frequency_hz must have shape ({n_modes},) (one per mode), got {f.shape}")
            if not np.all(np.isfinite(f) & (f > 0.0)):
                k = int(np.argmax(~(np.isfinite(f) & (f > 0.0))))
                raise ValueError(f"{where}: frequency_hz[{k}] must be finite and > 0 Hz, got {f[k]!r}")
            self.frequency_hz = f
        else:
            self.frequency_hz = None
        self._geometry(where, sw)

    # the cylindrical components of positions (r, theta [rad], axial) and displacements (ur, ut, ua)
    def _cylindrical(self):
        c, u = self.coordinates, self.displacements
        if self.frame == "cylindrical":
            return c[..., 0], np.deg2rad(c[..., 1]), c[..., 2], u[..., 0], u[..., 1], u[..., 2]
        ia = _AXES.index(self.axial_axis)
        ip, iq = (ia + 1) % 3, (ia + 2) % 3          # right-handed (axial, p, q)
        p, q = c[..., ip], c[..., iq]
        th = np.arctan2(q, p)
        ct, st = np.cos(th), np.sin(th)
        up, uq = u[..., ip], u[..., iq]
        return np.hypot(p, q), th, c[..., ia], ct * up + st * uq, -st * up + ct * uq, u[..., ia]

    def _geometry(self, where, sw):
        r, th, ax, ur, ut, ua = self._cylindrical()
        for j in range(r.shape[0]):
            for e in range(2):
                if not r[j, e] > 0.0:
                    raise ValueError(f"{where}: {sw(j)}: the {('leading', 'trailing')[e]}-edge node lies on the "
                                     f"axis of rotation (radius {r[j, e]:g} m); check axial_axis "
                                     f"({self.axial_axis!r}) or the frame")
        R = 0.5 * (r[:, 0] + r[:, 1])
        dth = np.deg2rad(_wrap_deg(np.rad2deg(th[:, 1] - th[:, 0])))
        da = ax[:, 1] - ax[:, 0]
        for j in range(R.size):
            if abs(dth[j]) > 0.5 * np.pi:
                raise ValueError(f"{where}: {sw(j)}: the leading- and trailing-edge nodes are "
                                 f"{np.rad2deg(abs(dth[j])):.1f} deg apart about the axis (not one blade "
                                 f"section? check axial_axis {self.axial_axis!r})")
            if not abs(da[j]) > 1e-12 * R[j]:
                raise ValueError(f"{where}: {sw(j)}: the leading- and trailing-edge nodes are at the same axial "
                                 f"position (stagger 90 deg: outside the cascade theory's |stagger| < 90 deg)")
        flow = np.sign(da)
        if np.any(flow != flow[0]):
            j = int(np.argmax(flow != flow[0]))
            raise ValueError(f"{where}: {sw(j)}: its leading edge lies downstream of its trailing edge along the "
                             f"{self.axial_axis or 'axial'} axis, the other way round than in {sw(0)} (the leading "
                             f"edge must be upstream in every section)")
        self._flow = float(flow[0])
        # chord vector in the cascade plane (xi axial downstream, eta against the rotation)
        cx = self._flow * da
        ce = -self.rotation * R * dth
        L = np.hypot(cx, ce)
        order = np.argsort(R, kind="stable")
        Rs = R[order]
        if np.any(np.diff(Rs) <= 1e-12 * Rs[-1]):
            k = int(np.argmax(np.diff(Rs) <= 1e-12 * Rs[-1]))
            raise ValueError(f"{where}: {sw(int(order[k]))} and {sw(int(order[k + 1]))} are at the same radius "
                             f"{Rs[k]:g} m (one section per radius)")
        self._order = order
        self._R, self._L = R, L
        self._ex, self._ee = cx / L, ce / L
        # displacements in the cascade plane, (n_modes, n_sections, 2)
        self._dx = self._flow * ua
        self._de = -self.rotation * ut
        self._dr = ur

    # ------------------------------------------------------------------ properties
    @property
    def n_modes(self) -> int:
        return int(self.displacements.shape[0])

    @property
    def n_sections(self) -> int:
        return int(self.coordinates.shape[0])

    @property
    def is_complex(self) -> bool:
        return bool(np.iscomplexobj(self.displacements))

    @property
    def section_radius(self) -> np.ndarray:
        """Section radii [m]: the mean radius of the two edge nodes, shape (n_sections,)."""
        return self._R.copy()

    @property
    def section_chord(self) -> np.ndarray:
        """Section chords [m]: leading- to trailing-edge node in the unrolled cylinder."""
        return self._L.copy()

    @property
    def section_stagger_deg(self) -> np.ndarray:
        """Section staggers [deg] in the library's convention (from the axial direction, positive
        against the direction of rotation)."""
        return np.rad2deg(np.arctan2(self._ee, self._ex))

    @property
    def flow_direction(self) -> int:
        """+1 when the flow (leading to trailing edge) goes along +axial, -1 otherwise."""
        return int(self._flow)

    @property
    def ibpa_deg(self) -> Optional[np.ndarray]:
        """IBPA [deg] in (-180, 180] of each mode, ``-rotation * 360 n / N`` (None without the harmonic
        index or ``n_blades``)."""
        if self.harmonic_index is None or self.n_blades is None:
            return None
        return _wrap_deg(-self.rotation * 360.0 * self.harmonic_index / self.n_blades)

    def __repr__(self) -> str:
        return (f"FEModes(n_modes={self.n_modes}, n_sections={self.n_sections}, frame={self.frame!r}, "
                f"rotation={self.rotation:+d}, complex={self.is_complex}, source={self.source!r})")

    # ------------------------------------------------------------------ conversion
    def to_strips(self, radius: Optional[ArrayLike] = None, chord: Optional[ArrayLike] = None,
                  stagger_deg: Optional[ArrayLike] = None, pitch_axis: ArrayLike = 0.5, *,
                  extrapolate: bool = False, chord_rtol: Optional[float] = 0.05,
                  stagger_tol_deg: Optional[float] = 5.0) -> FEStripModes:
        """Plunge and pitch of every mode at the strip radii.

        Per section, with the edge nodes' displacements ``d_LE``, ``d_TE`` in the cascade plane
        (each node's own cylindrical frame), the chord vector ``L e`` and its normal ``n`` (the
        chord turned anticlockwise by 90 deg): pitch ``alpha = (d_TE - d_LE) . n / L`` and the
        pitch-axis translation ``t = d_LE + a (d_TE - d_LE)``.  ``d_LE``, ``d_TE - d_LE`` and
        ``alpha`` are interpolated linearly in radius to the strips, and the plunge is
        ``h = t . y`` with ``y`` the normal of the strip's chord (``stagger_deg``).  Exact for
        rigid section motions; the chord's stretching goes into ``chordwise``.

        Parameters
        ----------
        radius : array_like, shape (n_strips,), optional
            Strip radii [m]; default the sections' radii (in order of radius).
        chord : float or array_like, optional
            Strip chords [m]: checked against the sections' (``chord_rtol``).
        stagger_deg : float or array_like, optional
            Strip staggers [deg] (from the axial direction, positive against the rotation, as in
            :func:`turboflutter.flutter.rotor_strips`): the plunge is normal to this chord; checked
            against the sections' (``stagger_tol_deg``).  Default: the sections' stagger.
        pitch_axis : float or array_like, optional
            Pitch axis, chord fraction from the leading edge (one value or one per strip).
        extrapolate : bool, optional
            Allow strips outside the sections' radii (linear extrapolation).
        chord_rtol : float or None, optional
            Largest relative difference of ``chord`` from the sections' chord; None: no check.
        stagger_tol_deg : float or None, optional
            Largest difference [deg] of ``stagger_deg`` from the sections' stagger; None: no check.

        Returns
        -------
        FEStripModes

        Raises
        ------
        ValueError
            For a strip outside the sections (without ``extrapolate``), wrong lengths, non-finite
            values, or a chord or stagger that does not match the FE sections (naming the strip).
        """
        where = (self.source + ": to_strips") if self.source else "to_strips"
        o = self._order
        Rs = self._R[o]
        if radius is None:
            x = Rs.copy()
        else:
            x = np.asarray(radius, dtype=float).reshape(-1)
            if x.size < 1:
                raise ValueError(f"{where}: radius must give at least one strip radius")
            if not np.all(np.isfinite(x) & (x > 0.0)):
                k = int(np.argmax(~(np.isfinite(x) & (x > 0.0))))
                raise ValueError(f"{where}: radius[{k}] must be finite and > 0 m, got {x[k]!r}")
        n = x.size
        a = _broadcast_strip(pitch_axis, "pitch_axis", n, where)
        chord_s = _broadcast_strip(chord, "chord", n, where)
        stag = _broadcast_strip(stagger_deg, "stagger_deg", n, where)
        if chord_s is not None and np.any(chord_s <= 0.0):
            k = int(np.argmax(chord_s <= 0.0))
            raise ValueError(f"{where}: chord[{k}] must be > 0 m, got {chord_s[k]!r}")
        if stag is not None and np.any(np.abs(stag) >= 90.0):
            k = int(np.argmax(np.abs(stag) >= 90.0))
            raise ValueError(f"{where}: stagger_deg[{k}] must be in (-90, 90) deg, got {stag[k]!r}")
        W = _interp_matrix(Rs, x, bool(extrapolate), where)          # (n, n_sec)

        ex, ee, L = self._ex[o], self._ee[o], self._L[o]
        dx, de, dr = self._dx[:, o], self._de[:, o], self._dr[:, o]   # (P, n_sec, 2)
        alpha = ((dx[..., 1] - dx[..., 0]) * (-ee) + (de[..., 1] - de[..., 0]) * ex) / L
        sec_stagger = W @ np.rad2deg(np.arctan2(ee, ex))
        sec_chord = W @ L
        if chord_s is not None and chord_rtol is not None:
            rel = np.abs(chord_s - sec_chord) / sec_chord
            if np.any(rel > chord_rtol):
                k = int(np.argmax(rel > chord_rtol))
                raise ValueError(f"{where}: chord[{k}] = {chord_s[k]:g} m differs from the FE sections' chord "
                                 f"{sec_chord[k]:g} m at radius {x[k]:g} m by more than chord_rtol = {chord_rtol:g}")
        if stag is None:
            stag = sec_stagger
        elif stagger_tol_deg is not None:
            diff = np.abs(stag - sec_stagger)
            if np.any(diff > stagger_tol_deg):
                k = int(np.argmax(diff > stagger_tol_deg))
                hint = (" - the opposite sign: check rotation (the stagger's sign follows it) and which node is "
                        "the leading edge" if abs(stag[k] + sec_stagger[k]) < stagger_tol_deg else "")
                raise ValueError(f"{where}: stagger_deg[{k}] = {stag[k]:g} deg differs from the FE sections' "
                                 f"stagger {sec_stagger[k]:g} deg at radius {x[k]:g} m by more than "
                                 f"stagger_tol_deg = {stagger_tol_deg:g}{hint}")

        def at_strips(v):  # (P, n_sec) -> (P, n)
            return v @ W.T

        tx = at_strips(dx[..., 0]) + a * at_strips(dx[..., 1] - dx[..., 0])
        te = at_strips(de[..., 0]) + a * at_strips(de[..., 1] - de[..., 0])
        tr = at_strips(dr[..., 0]) + a * at_strips(dr[..., 1] - dr[..., 0])
        g = np.deg2rad(stag)
        plunge = -np.sin(g) * tx + np.cos(g) * te
        chordwise = np.cos(g) * tx + np.sin(g) * te
        return FEStripModes(radius=x, plunge=plunge, pitch=at_strips(alpha), chordwise=chordwise, radial=tr,
                            stagger_deg=np.asarray(stag, dtype=float), section_stagger_deg=sec_stagger,
                            section_chord=sec_chord, pitch_axis=a, mode_labels=list(self.mode_labels),
                            frequency_hz=None if self.frequency_hz is None else self.frequency_hz.copy(),
                            harmonic_index=None if self.harmonic_index is None else self.harmonic_index.copy(),
                            nodal_diameter=None if self.nodal_diameter is None else self.nodal_diameter.copy(),
                            ibpa_deg=self.ibpa_deg, n_blades=self.n_blades)


# --------------------------------------------------------------------------- reading
def _meta_value(meta: dict, key: str, given, where: str):
    """The file's value of ``key`` unless the caller gives one; both and different: an error."""
    if given is None:
        return meta.get(key)
    if key in meta and str(meta[key]).strip().lower() != str(given).strip().lower():
        try:
            same = float(meta[key]) == float(given)
        except (TypeError, ValueError):
            same = False
        if not same:
            raise ValueError(f"{where}: {key} = {given!r} given, but the file says {key} = {meta[key]!r}")
    return given


def _load_csv(path: str, overrides: dict) -> FEModes:
    meta: dict = {}
    rows = []
    header = None
    header_line = 0
    with open(path, newline="", encoding="utf-8-sig") as f:
        lines = f.read().splitlines()
    data_lines = []
    for no, line in enumerate(lines, start=1):
        s = line.strip()
        if not s:
            continue
        if s.startswith("#"):
            m = re.match(r"#\s*([A-Za-z_][A-Za-z0-9_]*)\s*=\s*(.*?)\s*$", s)
            if m:
                key, value = m.group(1).lower(), m.group(2)
                if header is not None:
                    raise ValueError(f"{path}: line {no}: metadata '# {key} = ...' must come before the header row")
                if key not in _META_KEYS:
                    raise ValueError(f"{path}: line {no}: unknown metadata key {key!r} (known: "
                                     f"{', '.join(_META_KEYS)}; free comments must not read '# word = ...')")
                if key in meta:
                    raise ValueError(f"{path}: line {no}: metadata key {key!r} given twice")
                meta[key] = value
            continue
        if header is None:
            header = [h.strip().lower() for h in next(csv.reader([line]))]
            header_line = no
        else:
            data_lines.append((no, line))
    if header is None:
        raise ValueError(f"{path}: no header row (expected columns {', '.join(_CSV_REQUIRED)}, ...)")
    if "format" in meta and meta["format"].split()[0] != _FORMAT:
        raise ValueError(f"{path}: format must be {_FORMAT!r}, got {meta['format']!r}")
    seen = set()
    for h in header:
        if h in seen:
            raise ValueError(f"{path}: line {header_line}: column {h!r} appears twice")
        seen.add(h)
    has_cart = any(h in header for h in _CART[0] + _CART[1])
    has_cyl = any(h in header for h in _CYL[0] + _CYL[1])
    if has_cart and has_cyl:
        raise ValueError(f"{path}: line {header_line}: columns of both frames (x, y, z, ux, ... and r, theta_deg, "
                         f"axial, ur, ...): use one")
    frame = "cylindrical" if has_cyl else "cartesian"
    pos, disp = _CYL if has_cyl else _CART
    imag = tuple(d + "_im" for d in disp)
    for col in _CSV_REQUIRED + pos + disp:
        if col not in header:
            raise ValueError(f"{path}: line {header_line}: missing column {col!r} (required: "
                             f"{', '.join(_CSV_REQUIRED + pos + disp)})")
    known = set(_CSV_REQUIRED + _CSV_OPTIONAL + pos + disp + imag)
    for h in header:
        if h not in known:
            raise ValueError(f"{path}: line {header_line}: unknown column {h!r} (known: "
                             f"{', '.join(_CSV_REQUIRED + _CSV_OPTIONAL + pos + disp + imag)})")
    n_im = sum(c in header for c in imag)
    if n_im not in (0, 3):
        raise ValueError(f"{path}: line {header_line}: imaginary parts need all three of {', '.join(imag)} "
                         f"(got {n_im})")
    if "harmonic_index" in header and "nodal_diameter" in header:
        raise ValueError(f"{path}: line {header_line}: give harmonic_index or nodal_diameter, not both")
    col = {h: i for i, h in enumerate(header)}
    if not data_lines:
        raise ValueError(f"{path}: no data rows after the header (line {header_line})")

    def num(no, fields, name):
        text = fields[col[name]].strip()
        try:
            v = float(text)
        except ValueError:
            raise ValueError(f"{path}: line {no}: column {name!r}: expected a number, got {text!r}") from None
        if not math.isfinite(v):
            raise ValueError(f"{path}: line {no}: column {name!r}: expected a finite number, got {text!r}")
        return v

    def integer(no, fields, name):
        text = fields[col[name]].strip()
        try:
            return int(text)
        except ValueError:
            try:
                v = float(text)
            except ValueError:
                v = math.nan
            if math.isfinite(v) and v == round(v):
                return int(v)
            raise ValueError(f"{path}: line {no}: column {name!r}: expected an integer, got {text!r}") from None

    modes: dict = {}            # label -> {"rows": {(section, edge): (no, pos, disp)}, "hi":..., "f":...}
    sections: List[str] = []
    index_col = "harmonic_index" if "harmonic_index" in header else ("nodal_diameter" if "nodal_diameter" in header
                                                                     else None)
    for no, line in data_lines:
        fields = next(csv.reader([line]))
        if len(fields) != len(header):
            raise ValueError(f"{path}: line {no}: expected {len(header)} fields (as the header), got {len(fields)}")
        mode = fields[col["mode"]].strip()
        sec = fields[col["section"]].strip()
        if not mode:
            raise ValueError(f"{path}: line {no}: column 'mode' is empty")
        if not sec:
            raise ValueError(f"{path}: line {no}: column 'section' is empty")
        etext = fields[col["edge"]].strip()
        edge = _EDGE_NAMES.get(etext.lower())
        if edge is None:
            raise ValueError(f"{path}: line {no}: column 'edge': expected LE or TE, got {etext!r}")
        p = [num(no, fields, c) for c in pos]
        d = [num(no, fields, c) for c in disp]
        if n_im:
            d = [complex(re_, num(no, fields, c)) for re_, c in zip(d, imag)]
        entry = modes.setdefault(mode, {"rows": {}, "index": None, "f": None, "first": no})
        key = (sec, edge)
        if key in entry["rows"]:
            raise ValueError(f"{path}: line {no}: mode {mode!r}, section {sec!r}, edge {etext!r} already given "
                             f"on line {entry['rows'][key][0]}")
        entry["rows"][key] = (no, p, d)
        if sec not in sections:
            sections.append(sec)
        for name, slot, conv in ((index_col, "index", integer), ("frequency_hz", "f", num)):
            if name is None or name not in col:
                continue
            v = conv(no, fields, name)
            if entry[slot] is None:
                entry[slot] = (v, no)
            elif entry[slot][0] != v:
                raise ValueError(f"{path}: line {no}: column {name!r}: mode {mode!r} has {entry[slot][0]!r} on "
                                 f"line {entry[slot][1]}, here {v!r} (one value per mode)")
    mode_labels = list(modes)
    n_sec = len(sections)
    coords = np.zeros((n_sec, 2, 3))
    first_rows = {}
    dtype = complex if n_im else float
    disps = np.zeros((len(mode_labels), n_sec, 2, 3), dtype=dtype)
    for k, mlabel in enumerate(mode_labels):
        rows = modes[mlabel]["rows"]
        for j, sec in enumerate(sections):
            for e in range(2):
                if (sec, e) not in rows:
                    raise ValueError(f"{path}: mode {mlabel!r} (from line {modes[mlabel]['first']}) has no "
                                     f"{('LE', 'TE')[e]} row for section {sec!r}")
                no, p, d = rows[(sec, e)]
                if (j, e) not in first_rows:
                    first_rows[(j, e)] = no
                    coords[j, e] = p
                else:
                    ref = coords[j, e]
                    scale = max(float(np.max(np.abs(coords))), 1e-300)
                    if np.max(np.abs(np.asarray(p) - ref)) > 1e-6 * scale:
                        raise ValueError(f"{path}: line {no}: the coordinates of section {sec!r} "
                                         f"{('LE', 'TE')[e]} differ from line {first_rows[(j, e)]} (the same "
                                         f"nodes in every mode)")
                disps[k, j, e] = d
    unit = _length_unit(meta.get("length_unit", "m"), path)
    if frame == "cylindrical":
        coords[..., 0] *= unit
        coords[..., 2] *= unit
    else:
        coords *= unit
    disps = disps * unit

    def index(slot):
        vals = [modes[m][slot] for m in mode_labels]
        return None if all(v is None for v in vals) else [v[0] for v in vals]

    rotation = _meta_value(meta, "rotation", overrides.get("rotation"), path)
    if rotation is None:
        raise ValueError(f"{path}: the direction of rotation is not given: add a line '# rotation = +1' (the rotor "
                         f"turns anticlockwise about the +axial axis, right-hand rule) or '# rotation = -1' before "
                         f"the header, or pass rotation= (it decides the pitch and IBPA signs)")
    axis = _meta_value(meta, "axial_axis", overrides.get("axial_axis"), path) or "x"
    nb = _meta_value(meta, "n_blades", overrides.get("n_blades"), path)
    hi = index("index")

    def section_where(j):
        return (f"section {sections[j]!r} (lines {first_rows[(j, 0)]} and {first_rows[(j, 1)]})")

    return FEModes(coords, disps, rotation=rotation, frame=frame, axial_axis=axis,
                   harmonic_index=hi if index_col == "harmonic_index" else None,
                   nodal_diameter=hi if index_col == "nodal_diameter" else None,
                   frequency_hz=index("f"), n_blades=nb, mode_labels=mode_labels, section_labels=sections,
                   source=path, _section_where=section_where)


def _npz_scalar(z, key, path):
    a = z[key]
    if a.ndim != 0 and a.size != 1:
        raise ValueError(f"{path}: key {key!r} must be a single value, got shape {a.shape}")
    return a.reshape(()).item()


def _load_npz(path: str, overrides: dict) -> FEModes:
    try:
        z = np.load(path, allow_pickle=False)
    except Exception as exc:  # zipfile / format errors
        raise ValueError(f"{path}: not a readable .npz file ({exc})") from None
    with z:
        keys = list(z.files)
        for k in keys:
            if k not in _NPZ_KEYS:
                raise ValueError(f"{path}: unknown key {k!r} (known: {', '.join(_NPZ_KEYS)})")
        for k in ("coordinates", "displacements"):
            if k not in keys:
                raise ValueError(f"{path}: missing key {k!r}")
        try:
            arrays = {k: z[k] for k in keys}
        except ValueError as exc:  # object arrays need pickle
            raise ValueError(f"{path}: {exc} (store strings as fixed-width unicode arrays)") from None
        meta = {k: _npz_scalar(z, k, path) for k in ("format", "version", "frame", "rotation", "axial_axis",
                                                      "n_blades", "length_unit") if k in keys}
    if "format" in meta and str(meta["format"]) != _FORMAT:
        raise ValueError(f"{path}: key 'format' must be {_FORMAT!r}, got {meta['format']!r}")
    if "version" in meta and meta["version"] != _VERSION:
        raise ValueError(f"{path}: key 'version': this reader knows version {_VERSION}, got {meta['version']!r}")
    rotation = _meta_value(meta, "rotation", overrides.get("rotation"), path)
    if rotation is None:
        raise ValueError(f"{path}: missing key 'rotation' (+1: the rotor turns anticlockwise about the +axial axis, "
                         f"right-hand rule; -1 clockwise), or pass rotation=")
    axis = _meta_value(meta, "axial_axis", overrides.get("axial_axis"), path) or "x"
    nb = _meta_value(meta, "n_blades", overrides.get("n_blades"), path)
    unit = _length_unit(meta.get("length_unit", "m"), path)
    frame = str(meta.get("frame", "cartesian"))
    c = arrays["coordinates"]
    u = arrays["displacements"]
    for k, a in (("coordinates", c), ("displacements", u)):
        if a.dtype.kind not in ("iuf" if k == "coordinates" else "iufc"):
            raise ValueError(f"{path}: key {k!r} must hold numbers, got dtype {a.dtype}")
    c = np.array(c, dtype=float)
    if c.ndim == 3 and c.shape[-1] == 3:
        if frame.strip().lower() == "cylindrical":
            c[..., 0] *= unit
            c[..., 2] *= unit
        else:
            c *= unit
    u = u * unit
    return FEModes(c, u, rotation=rotation, frame=frame, axial_axis=axis,
                   harmonic_index=arrays.get("harmonic_index"), nodal_diameter=arrays.get("nodal_diameter"),
                   frequency_hz=arrays.get("frequency_hz"), n_blades=nb, mode_labels=arrays.get("mode_labels"),
                   section_labels=arrays.get("section_labels"), source=path)


def load_fe_modes(path: Union[str, os.PathLike], *, rotation=None, axial_axis: Optional[str] = None,
                  n_blades: Optional[int] = None) -> FEModes:
    """Read FE edge-node mode shapes from a CSV or ``.npz`` file (format: ``docs/fe-modes.md``).

    Parameters
    ----------
    path : str or path-like
        ``*.csv`` or ``*.npz``.
    rotation : {+1, -1}, optional
        Direction of rotation, when the file does not state it (a different value than the
        file's is an error).
    axial_axis : {"x", "y", "z"}, optional
        The Cartesian axis of rotation, when the file does not state it (default ``"x"``).
    n_blades : int, optional
        Sector count, when the file does not state it.

    Returns
    -------
    FEModes

    Raises
    ------
    ValueError
        For a malformed file: the message names the file, the column or key and the line.
    """
    path = os.fspath(path)
    ext = os.path.splitext(path)[1].lower()
    if ext not in (".csv", ".npz"):
        raise ValueError(f"{path}: FE mode files must end in .csv or .npz, got {ext or 'no extension'!r}")
    if not os.path.isfile(path):
        raise ValueError(f"{path}: no such file")
    overrides = {"rotation": rotation, "axial_axis": axial_axis, "n_blades": n_blades}
    return _load_csv(path, overrides) if ext == ".csv" else _load_npz(path, overrides)


# --------------------------------------------------------------------------- writing
def save_fe_modes(path: Union[str, os.PathLike], modes: FEModes) -> None:
    """Write FE edge-node mode shapes as CSV or ``.npz`` (by the extension of ``path``).

    Lengths are written in metres; values with 17 significant digits, so that
    ``load_fe_modes(path)`` gives back the same numbers.

    Parameters
    ----------
    path : str or path-like
        ``*.csv`` or ``*.npz``.
    modes : FEModes

    Raises
    ------
    ValueError
        For another extension or something that is not an :class:`FEModes`.
    """
    if not isinstance(modes, FEModes):
        raise ValueError(f"modes must be a turboflutter.fe.FEModes, got {type(modes).__name__}")
    path = os.fspath(path)
    ext = os.path.splitext(path)[1].lower()
    if ext == ".npz":
        out = dict(format=np.array(_FORMAT), version=np.array(_VERSION), coordinates=modes.coordinates,
                   displacements=modes.displacements, frame=np.array(modes.frame),
                   rotation=np.array(modes.rotation), axial_axis=np.array(modes.axial_axis),
                   mode_labels=np.array(modes.mode_labels), section_labels=np.array(modes.section_labels),
                   length_unit=np.array("m"))
        if modes.n_blades is not None:
            out["n_blades"] = np.array(modes.n_blades)
        if modes.harmonic_index is not None:
            out["harmonic_index"] = modes.harmonic_index
        elif modes.nodal_diameter is not None:
            out["nodal_diameter"] = modes.nodal_diameter
        if modes.frequency_hz is not None:
            out["frequency_hz"] = modes.frequency_hz
        with open(path, "wb") as f:
            np.savez(f, **out)
        return
    if ext != ".csv":
        raise ValueError(f"{path}: FE mode files must end in .csv or .npz, got {ext or 'no extension'!r}")
    pos, disp = _CYL if modes.frame == "cylindrical" else _CART
    cols = ["mode"]
    if modes.harmonic_index is not None:
        cols.append("harmonic_index")
    elif modes.nodal_diameter is not None:
        cols.append("nodal_diameter")
    if modes.frequency_hz is not None:
        cols.append("frequency_hz")
    cols += ["section", "edge", *pos, *disp]
    if modes.is_complex:
        cols += [d + "_im" for d in disp]
    with open(path, "w", newline="", encoding="utf-8") as f:
        f.write(f"# format = {_FORMAT} {_VERSION}\n")
        f.write(f"# rotation = {modes.rotation:+d}\n")
        if modes.frame == "cartesian":
            f.write(f"# axial_axis = {modes.axial_axis}\n")
        if modes.n_blades is not None:
            f.write(f"# n_blades = {modes.n_blades}\n")
        f.write("# length_unit = m\n")
        w = csv.writer(f, lineterminator="\n")
        w.writerow(cols)
        for k, ml in enumerate(modes.mode_labels):
            head = [ml]
            if modes.harmonic_index is not None:
                head.append(int(modes.harmonic_index[k]))
            elif modes.nodal_diameter is not None:
                head.append(int(modes.nodal_diameter[k]))
            if modes.frequency_hz is not None:
                head.append(repr(float(modes.frequency_hz[k])))
            for j, sl in enumerate(modes.section_labels):
                for e in range(2):
                    d = modes.displacements[k, j, e]
                    row = head + [sl, ("LE", "TE")[e]] + [repr(float(v)) for v in modes.coordinates[j, e]]
                    row += [repr(float(v)) for v in np.real(d)]
                    if modes.is_complex:
                        row += [repr(float(v)) for v in np.imag(d)]
                    w.writerow(row)
