"""A schema-valid case's data as arrays (``Spec``), the semantic checks, and the turboflutter
objects it describes (strips, structure, blade models, rotor blades)."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Dict, List, Optional

import numpy as np

from . import _forced
from ._check import Problem

TWO_PI = 2.0 * math.pi


@dataclass
class Structure:
    """One modal structure: either constant matrices or a table over rpm."""

    mass: Optional[np.ndarray] = None  # (P, P); None with flat_plate until strips are known
    stiffness: Optional[np.ndarray] = None
    damping: Optional[np.ndarray] = None
    frequency_hz: Optional[np.ndarray] = None  # for flat_plate: stiffness from diag(M) (2 pi f)^2
    flat_plate: Optional[tuple] = None  # (material_density, thickness)
    table_rpm: Optional[np.ndarray] = None  # (n,) for a table; then mass etc. are (n, P, P)

    @property
    def n_modes(self) -> int:
        a = self.mass if self.mass is not None else self.frequency_hz
        return a.shape[-1]


@dataclass
class Spec:
    n_blades: int
    rpm: float
    radius: np.ndarray
    span: np.ndarray
    chord: np.ndarray
    stagger_deg: np.ndarray
    pitch_axis: float
    inflow_mach: float
    temperature: float
    density: float
    flow_angle_deg: float
    gamma: float
    gas_constant: float
    structure: Dict[Optional[int], Structure]  # key None: every nodal diameter; else h
    shapes: Dict[Optional[int], np.ndarray]  # (M, 2, P) per nodal diameter (None: all)
    analysis: dict
    ibpa_deg: np.ndarray
    values: Optional[np.ndarray] = None  # boundary sweep
    options: dict = field(default_factory=dict)

    @property
    def n_strips(self) -> int:
        return self.radius.size

    @property
    def disk_coupled(self) -> bool:
        return None not in self.structure or None not in self.shapes

    def nodal_diameter(self, ibpa_deg) -> np.ndarray:
        """Harmonic index n in 0..N-1 of each IBPA (NaN-free: IBPAs need not be multiples)."""
        n = np.asarray(ibpa_deg, dtype=float) * self.n_blades / 360.0
        return np.mod(np.round(n), self.n_blades).astype(int)

    def group_key(self, n: int) -> int:
        """The nodal diameter h (0 <= h <= N/2) of harmonic index n."""
        return int(min(n % self.n_blades, (-n) % self.n_blades))

    def rotor_kwargs(self, h: Optional[int] = None, rpm=None, inflow_mach=None, density=None) -> dict:
        return dict(radius=self.radius, span=self.span, chord=self.chord, stagger_deg=self.stagger_deg,
                    n_blades=self.n_blades, inflow_mach=self.inflow_mach if inflow_mach is None else inflow_mach,
                    temperature=self.temperature, density=self.density if density is None else density,
                    rpm=self.rpm if rpm is None else rpm, mode_shapes=self.shapes_for(h),
                    flow_angle_deg=self.flow_angle_deg, pitch_axis=self.pitch_axis, gamma=self.gamma,
                    gas_constant=self.gas_constant)

    def shapes_for(self, h):
        return self.shapes[h] if h in self.shapes else self.shapes[None]

    def structure_for(self, h) -> Structure:
        return self.structure[h] if h in self.structure else self.structure[None]

    def groups(self) -> List[Optional[int]]:
        """Nodal diameters with their own data (None: a single group for every IBPA)."""
        if not self.disk_coupled:
            return [None]
        return sorted({self.group_key(n) for n in self.nodal_diameter(self.ibpa_deg)})


# --- semantic checks ----------------------------------------------------------------------------

class _Collect:
    def __init__(self):
        self.problems: List[Problem] = []

    def add(self, path, msg):
        self.problems.append(Problem(path, msg))


def _per(c: _Collect, value, n, path, what) -> Optional[np.ndarray]:
    """A scalar broadcast to n values, or a list of exactly n."""
    if value is None:
        return None
    a = np.atleast_1d(np.asarray(value, dtype=float))
    if a.size == 1 and not isinstance(value, list):
        return np.full(n, a[0])
    if a.size != n:
        c.add(path, f"expected {n} values ({what}), got {a.size}")
        return None
    return a


def _matrix(c, value, p, path) -> Optional[np.ndarray]:
    rows = len(value)
    if any(len(r) != rows for r in value):
        c.add(path, f"expected a square matrix (a list of {rows} rows of {rows} values)")
        return None
    if p is not None and rows != p:
        c.add(path, f"expected a {p} x {p} matrix (one row per mode), got {rows} x {rows}")
        return None
    return np.array(value, dtype=float)


def _structure(c: _Collect, d: dict, path: str, p: Optional[int], allow=("frequency_hz", "mass")) -> Optional[Structure]:
    has_f, has_m = "frequency_hz" in d, ("mass" in d or "stiffness" in d)
    if has_f and has_m:
        c.add(path, "give frequency_hz or mass/stiffness matrices, not both")
        return None
    if has_f:
        for k in ("damping",):
            if k in d:
                c.add(f"{path}.{k}", "a damping matrix goes with mass/stiffness; with frequency_hz give damping_ratio")
        f = np.array(d["frequency_hz"], dtype=float)
        if p is not None and f.size != p:
            c.add(f"{path}.frequency_hz", f"expected {p} values (one per mode), got {f.size}")
            return None
        n = f.size
        if "flat_plate" in d and "modal_mass" in d:
            c.add(f"{path}.flat_plate", "give modal_mass or flat_plate, not both")
            return None
        zeta = _per(c, d.get("damping_ratio"), n, f"{path}.damping_ratio", "one per mode")
        if "flat_plate" in d:
            fp = d["flat_plate"]
            return Structure(frequency_hz=f, flat_plate=(float(fp["material_density"]), float(fp["thickness"])),
                             damping=None if zeta is None else zeta)
        m = _per(c, d.get("modal_mass", 1.0), n, f"{path}.modal_mass", "one per mode")
        if m is None:
            return None
        from .. import flutter as fl

        mass, stiff, damp = fl.modal_structure(m, f, zeta)
        return Structure(mass=mass, stiffness=stiff, damping=damp, frequency_hz=f)
    if has_m:
        for k in ("modal_mass", "damping_ratio", "flat_plate"):
            if k in d:
                c.add(f"{path}.{k}", "goes with frequency_hz, not with mass/stiffness matrices")
        missing = [k for k in ("mass", "stiffness") if k not in d]
        for k in missing:
            c.add(f"{path}.{k}", "missing key (mass and stiffness go together)")
        if missing:
            return None
        m = _matrix(c, d["mass"], p, f"{path}.mass")
        k = _matrix(c, d["stiffness"], p if m is None else m.shape[0], f"{path}.stiffness")
        dm = _matrix(c, d["damping"], None if m is None else m.shape[0], f"{path}.damping") if "damping" in d else None
        if m is None or k is None or ("damping" in d and dm is None):
            return None
        return Structure(mass=m, stiffness=k, damping=dm)
    c.add(path, "expected frequency_hz, or mass and stiffness matrices")
    return None


def _shapes(c, d, path, p, m) -> Optional[np.ndarray]:
    out = []
    for key in ("plunge", "pitch"):
        v = d.get(key)
        if v is None:
            c.add(f"{path}.{key}", "missing key (plunge and pitch go together)")
            return None
        if p is not None and len(v) != p:
            c.add(f"{path}.{key}", f"expected {p} lists (one per mode), got {len(v)}")
            return None
        for j, row in enumerate(v):
            if len(row) != m:
                c.add(f"{path}.{key}[{j}]", f"expected {m} values (one per strip), got {len(row)}")
                return None
        out.append(np.array(v, dtype=float))  # (P, M)
    if out[0].shape != out[1].shape:
        c.add(f"{path}.pitch", f"expected {out[0].shape[0]} lists (as many as plunge), got {out[1].shape[0]}")
        return None
    return np.transpose(np.stack(out), (2, 0, 1))  # (M, 2, P)


def build_spec(data: dict, base_dir=None):
    """(Spec or None, problems) for schema-valid ``data``."""
    c = _Collect()
    rot, flow, st, modes, an = data["rotor"], data["flow"], data["structure"], data["modes"], data["analysis"]
    n_blades = int(rot["n_blades"])
    radius = np.array(rot["radius"], dtype=float)
    m = radius.size
    if np.any(np.diff(radius) <= 0):
        c.add("rotor.radius", "expected strictly increasing radii (strip centres, hub to tip)")
    span = _per(c, rot["span"], m, "rotor.span", "one per strip, as rotor.radius")
    chord = _per(c, rot["chord"], m, "rotor.chord", "one per strip, as rotor.radius")
    stagger = _per(c, rot["stagger_deg"], m, "rotor.stagger_deg", "one per strip, as rotor.radius")

    # flow in the user's terms
    gamma = float(flow.get("gamma", 1.4))
    gas = float(flow.get("gas_constant", 287.0))
    beta = float(flow.get("flow_angle_deg", 0.0))
    has_t, has_a = "temperature" in flow, "speed_of_sound" in flow
    temperature = float("nan")
    if has_t == has_a:
        c.add("flow.temperature", "give exactly one of temperature [K] and speed_of_sound [m/s]"
              + (" (both given)" if has_t else ""))
    elif has_t:
        temperature = float(flow["temperature"])
    else:
        temperature = float(flow["speed_of_sound"]) ** 2 / (gamma * gas)
    has_m, has_v = "inflow_mach" in flow, "axial_velocity" in flow
    mach = float("nan")
    if has_m == has_v:
        c.add("flow.inflow_mach", "give exactly one of inflow_mach and axial_velocity [m/s]"
              + (" (both given)" if has_m else ""))
    elif has_m:
        mach = float(flow["inflow_mach"])
    elif math.isfinite(temperature):
        a = math.sqrt(gamma * gas * temperature)
        mach = float(flow["axial_velocity"]) / (a * math.cos(math.radians(beta)))
        if not mach < 1.0:
            c.add("flow.axial_velocity", f"expected a subsonic inflow (M1 < 1), got M1 = {mach:.4g}")

    # modes
    # modes first: the mode shapes define the modes, the structure must match their number P
    shapes: Dict[Optional[int], np.ndarray] = {}
    p = None
    mk = [k for k in ("plunge", "file", "nodal_diameter") if k in modes or (k == "plunge" and "pitch" in modes)]
    if len(mk) != 1:
        c.add("modes", "give plunge and pitch, or file, or [[modes.nodal_diameter]]" + (f"; got {', '.join(mk)}" if mk else ""))
    elif mk[0] == "file":
        u = _fe_shapes(c, modes["file"], base_dir, radius, chord, stagger, rot.get("pitch_axis", 0.5), n_blades)
        if u is not None:
            shapes.update(u)
    elif mk[0] == "nodal_diameter":
        for i, e in enumerate(modes["nodal_diameter"]):
            path = f"modes.nodal_diameter[{i}]"
            h = int(e["nodal_diameter"])
            if h > n_blades // 2:
                c.add(f"{path}.nodal_diameter", f"expected 0 <= h <= N/2 = {n_blades // 2}, got {h}")
                continue
            if h in shapes:
                c.add(f"{path}.nodal_diameter", f"nodal diameter {h} given twice")
                continue
            u = _shapes(c, e, path, p, m)
            if u is not None:
                shapes[h] = u
                p = u.shape[2]
    else:
        u = _shapes(c, modes, "modes", p, m)
        if u is not None:
            shapes[None] = u

    p = next(iter(shapes.values())).shape[2] if shapes else None

    # structure
    structure: Dict[Optional[int], Structure] = {}
    kinds = [k for k in ("frequency_hz", "mass", "table", "nodal_diameter") if k in st or (k == "mass" and "stiffness" in st)]
    if len(kinds) > 1:
        c.add("structure", f"give one of frequency_hz, mass/stiffness, [[structure.table]], "
                           f"[[structure.nodal_diameter]]; got {', '.join(kinds)}")
    elif not kinds:
        c.add("structure", "expected frequency_hz, mass/stiffness, [[structure.table]] or [[structure.nodal_diameter]]")
    elif kinds[0] == "table":
        extra = sorted(set(st) - {"table"})
        for k in extra:
            c.add(f"structure.{k}", "goes inside each [[structure.table]] entry")
        entries, pe = [], p
        for i, e in enumerate(st["table"]):
            path = f"structure.table[{i}]"
            if "rpm" not in e:
                c.add(f"{path}.rpm", "missing key")
                continue
            if "nodal_diameter" in e:
                c.add(f"{path}.nodal_diameter", "not allowed in a table over rpm")
            if "flat_plate" in e:
                c.add(f"{path}.flat_plate", "not allowed in a table over rpm (give modal_mass)")
                continue
            s = _structure(c, e, path, pe)
            if s is not None:
                pe = s.n_modes
                entries.append((float(e["rpm"]), s))
        if entries and len(entries) == len(st["table"]):
            rpm = np.array([r for r, _ in entries])
            if np.any(np.diff(rpm) <= 0):
                c.add("structure.table", "expected strictly increasing rpm over the entries")
            stack = lambda a: np.stack(a)  # noqa: E731
            damp = [s.damping for _, s in entries]
            if any(d is None for d in damp) and not all(d is None for d in damp):
                damp = [np.zeros_like(s.mass) if s.damping is None else s.damping for _, s in entries]
            structure[None] = Structure(mass=stack([s.mass for _, s in entries]),
                                        stiffness=stack([s.stiffness for _, s in entries]),
                                        damping=None if damp[0] is None else stack(damp), table_rpm=rpm)
    elif kinds[0] == "nodal_diameter":
        pe = p
        for i, e in enumerate(st["nodal_diameter"]):
            path = f"structure.nodal_diameter[{i}]"
            if "nodal_diameter" not in e:
                c.add(f"{path}.nodal_diameter", "missing key")
                continue
            if "rpm" in e:
                c.add(f"{path}.rpm", "not allowed in a nodal-diameter entry")
            h = int(e["nodal_diameter"])
            if h > n_blades // 2:
                c.add(f"{path}.nodal_diameter", f"expected 0 <= h <= N/2 = {n_blades // 2}, got {h}")
                continue
            if h in structure:
                c.add(f"{path}.nodal_diameter", f"nodal diameter {h} given twice")
                continue
            s = _structure(c, e, path, pe)
            if s is not None:
                pe = s.n_modes
                structure[h] = s
    else:
        s = _structure(c, st, "structure", p)
        if s is not None:
            structure[None] = s

    # analysis
    kind = an["type"]
    allowed = {"pk": set(), "boundary": {"parameter", "values", "start", "stop", "num", "xtol", "max_refine"},
               "mistuned": {"samples", "frequency_std", "stiffness_std", "seed"},
               "forced": _forced.KEYS}
    specific = set().union(*allowed.values())
    for k in sorted(set(an) & specific - allowed[kind]):
        c.add(f"analysis.{k}", f"not used by analysis type \"{kind}\"")
    if "ibpa_deg" in an:
        ib = np.atleast_1d(np.array(an["ibpa_deg"], dtype=float))
        if ib.size == 0:
            c.add("analysis.ibpa_deg", "expected at least one IBPA")
        if kind == "mistuned":
            c.add("analysis.ibpa_deg", "not used by analysis type \"mistuned\" (every nodal diameter is included)")
        elif ib.size and np.all(np.isfinite(ib)):
            # a rotor's travelling waves are its nodal diameters: IBPA = 360 n / N
            off = _off_nodal_diameters(ib, n_blades)
            if off.size:
                c.add(f"analysis.ibpa_deg[{off[0]}]", f"expected a multiple of 360/N = {360.0 / n_blades:g} deg "
                                                       f"(a nodal diameter of the {n_blades}-blade rotor), got "
                                                       f"{ib[off[0]]:g}")
    else:
        ib = 360.0 * np.arange(n_blades) / n_blades
    values = None
    if kind == "boundary":
        if "parameter" not in an:
            c.add("analysis.parameter", "missing key (\"rpm\", \"inflow_mach\" or \"density\")")
        has_list, lin = "values" in an, [k for k in ("start", "stop", "num") if k in an]
        if has_list and lin:
            c.add("analysis.values", "give values or start/stop/num, not both")
        elif has_list:
            values = np.array(an["values"], dtype=float)
        elif len(lin) == 3:
            values = np.linspace(float(an["start"]), float(an["stop"]), int(an["num"]))
        else:
            miss = [k for k in ("start", "stop", "num") if k not in an]
            c.add("analysis.values" if not lin else f"analysis.{miss[0]}",
                  "missing key (give values, or start, stop and num)")
        if values is not None:
            d = np.diff(values)
            if not (np.all(d > 0) or np.all(d < 0)):
                c.add("analysis.values", "expected strictly monotone sweep values")
            par = an.get("parameter")
            lo = {"rpm": (0.0, ">= 0"), "inflow_mach": (0.0, ">= 0"), "density": (0.0, "> 0")}.get(par)
            if lo and (np.any(values < lo[0]) or (par == "density" and np.any(values <= 0))):
                c.add("analysis.values", f"expected {par} values {lo[1]}")
            if par == "inflow_mach" and "axial_velocity" in flow:
                pass  # the sweep replaces M1 itself
    elif kind == "forced":
        _forced.check(c, an, n_blades, m, st, modes)
    elif kind == "mistuned":
        if "samples" not in an:
            c.add("analysis.samples", "missing key (number of random rotors)")
        g = [k for k in ("frequency_std", "stiffness_std") if k in an]
        if len(g) != 1:
            c.add("analysis.frequency_std", "give exactly one of frequency_std and stiffness_std"
                  + (" (both given)" if len(g) == 2 else ""))
        if "nodal_diameter" in st or "nodal_diameter" in modes:
            c.add("analysis.type", "mistuned needs one blade structure and mode set (not per nodal diameter)")
        if "table" in st:
            pass  # the table is interpolated at rotor.rpm

    # disk-coupled: every IBPA is a nodal diameter and has its data
    if (None not in structure and structure) or (None not in shapes and shapes):
        if not _off_nodal_diameters(ib, n_blades).size:  # (an IBPA off them is reported above)
            for n in sorted(set(np.mod(np.round(ib * n_blades / 360.0), n_blades).astype(int))):
                h = int(min(n, n_blades - n)) if n else 0
                for name, dd in (("structure", structure), ("modes", shapes)):
                    if dd and None not in dd and h not in dd:
                        c.add(f"{name}.nodal_diameter", f"no entry for nodal diameter {h} (IBPA "
                                                        f"{360.0 * n / n_blades:g} deg)")
    if c.problems:
        return None, c.problems
    an_opts = {k: an[k] for k in ("tol", "max_iter", "aero", "kernel", "n_points", "selection") if k in an}
    spec = Spec(n_blades=n_blades, rpm=float(rot["rpm"]), radius=radius, span=span, chord=chord, stagger_deg=stagger,
                pitch_axis=float(rot.get("pitch_axis", 0.5)), inflow_mach=mach, temperature=temperature,
                density=float(flow["density"]), flow_angle_deg=beta, gamma=gamma, gas_constant=gas,
                structure=structure, shapes=shapes, analysis=dict(an), ibpa_deg=ib, values=values, options=an_opts)
    return spec, check_operating_point(spec)


def _fe_shapes(c, name, base_dir, radius, chord, stagger, pitch_axis, n_blades):
    """``[modes] file = ...``: FE edge-node displacements (CSV or .npz, docs/fe-modes.md) converted
    by :mod:`turboflutter.fe` to plunge and pitch at the strips (normal to the case's chord, at its
    pitch axis).  A file whose modes carry several nodal diameters gives disk-coupled shapes (one
    set per nodal diameter h = min(n, N - n)); otherwise one set for every IBPA.  Complex
    (travelling-wave) shapes are turned to their real form when their phase is uniform (a standing
    wave times a complex factor); a shape whose phase varies along the span cannot be given to
    the strip model (real modal coordinates) and is an error."""
    from pathlib import Path

    from .. import fe

    path = Path(name)
    if not path.is_absolute() and base_dir is not None:
        path = Path(base_dir) / path
    if chord is None or stagger is None:
        return None  # reported already
    try:
        s = fe.load_fe_modes(path, n_blades=None).to_strips(radius, chord=chord, stagger_deg=stagger,
                                                              pitch_axis=float(pitch_axis))
    except (ValueError, OSError) as e:
        c.add("modes.file", " ".join(str(e).split()))
        return None
    if s.n_blades is not None and s.n_blades != n_blades:
        c.add("modes.file", f"{path.name} is for n_blades = {s.n_blades}, the case has rotor.n_blades = {n_blades}")
        return None
    u = s.mode_shapes()  # (M, 2, P)
    if np.iscomplexobj(u):
        u = _real_shapes(c, u, s.mode_labels, path.name)
        if u is None:
            return None
    nd = s.nodal_diameter
    if nd is None and s.harmonic_index is not None:
        nd = np.array([min(int(n) % n_blades, (-int(n)) % n_blades) for n in s.harmonic_index])
    if nd is None or np.unique(nd).size <= 1:
        return {None: u}
    out = {}
    counts = {int(h): int(np.count_nonzero(nd == h)) for h in np.unique(nd)}
    if len(set(counts.values())) != 1:
        c.add("modes.file", f"{path.name}: expected the same number of modes at every nodal diameter, got "
                            + ", ".join(f"{n} at nodal diameter {h}" for h, n in counts.items()))
        return None
    for h in counts:
        if h > n_blades // 2:
            c.add("modes.file", f"{path.name}: nodal diameter {h} is not in 0 .. N/2 = {n_blades // 2}")
            return None
        out[h] = u[:, :, np.flatnonzero(nd == h)]
    return out


def _real_shapes(c, u, labels, name):
    """Real form of complex mode shapes (M, 2, P): each mode turned by the phase that makes it
    real when its phase is uniform (relative imaginary part <= 1e-9), else a problem."""
    out = np.empty(u.shape)
    for k in range(u.shape[2]):
        v = u[:, :, k]
        z = np.sum(v * v)
        phase = 0.5 * np.angle(z) if abs(z) > 0 else 0.0
        w = v * np.exp(-1j * phase)
        if np.linalg.norm(w.imag) > 1e-9 * max(np.linalg.norm(w), np.finfo(float).tiny):
            c.add("modes.file", f"{name}: mode {labels[k]!r} is a travelling wave (its phase varies over the "
                                f"strips); the strip model takes real (standing-wave) mode shapes: give the "
                                f"real and imaginary parts as two modes")
            return None
        if w.real[np.unravel_index(np.argmax(np.abs(w.real)), w.shape)] < 0:
            w = -w
        out[:, :, k] = w.real
    return out


def check_operating_point(spec: Spec) -> List[Problem]:
    """The strips at the operating point (M < 1 at every station, valid geometry), and the structure
    (a table must cover rotor.rpm unless the boundary sweeps rpm)."""
    from .. import flutter as fl

    out = []
    sweeping = spec.analysis.get("parameter") if spec.analysis["type"] == "boundary" else None
    for h in ([None] if None in spec.shapes else sorted(spec.shapes)):
        try:
            fl.rotor_strips(**spec.rotor_kwargs(h))
        except ValueError as e:
            if sweeping:
                continue  # each sweep point is checked by the run and recorded if invalid
            out.append(Problem(_strip_error_key(str(e)), f"{e} (at the operating point: rotor.rpm = {spec.rpm:g}, "
                                                          f"flow inflow Mach {spec.inflow_mach:.4g})"))
            break
    for h, s in spec.structure.items():
        path = "structure" if h is None else "structure.nodal_diameter"
        try:
            if s.table_rpm is not None:
                fl.StructuralTable(s.table_rpm, s.mass, s.stiffness, s.damping)
                if sweeping != "rpm" and not (s.table_rpm[0] <= spec.rpm <= s.table_rpm[-1]):
                    out.append(Problem("rotor.rpm", f"expected a speed inside structure.table "
                                                    f"[{s.table_rpm[0]:g}, {s.table_rpm[-1]:g}] rpm, got {spec.rpm:g}"))
            elif s.mass is not None:
                fl.structural_roots(s.mass, s.stiffness, s.damping)
        except ValueError as e:
            out.append(Problem(path, str(e)))
    return out


def _off_nodal_diameters(ibpa_deg: np.ndarray, n_blades: int) -> np.ndarray:
    """Indices of the IBPAs [deg] that are not multiples of 360 / n_blades (to 1e-9 of a step)."""
    steps = ibpa_deg * n_blades / 360.0
    return np.flatnonzero(np.abs(steps - np.round(steps)) > 1e-9)


def _strip_error_key(msg: str) -> str:
    low = msg.lower()
    if "mach" in low:
        return "flow.inflow_mach"
    for k in ("radius", "span", "chord", "stagger"):
        if k in low:
            return f"rotor.{k}" + ("_deg" if k == "stagger" else "")
    return "rotor"


# --- objects ------------------------------------------------------------------------------------

def structure_at(spec: Spec, h, strips, rpm=None):
    """(mass, stiffness, damping) of group h at ``rpm`` (default: the operating point)."""
    from .. import flutter as fl

    s = spec.structure_for(h)
    if s.table_rpm is not None:
        t = fl.StructuralTable(s.table_rpm, s.mass, s.stiffness, s.damping)
        return t.at(spec.rpm if rpm is None else rpm)
    if s.flat_plate is not None:
        sec = fl.flat_plate_section(s.flat_plate[0], s.flat_plate[1], float(spec.chord[0]), spec.pitch_axis) \
            if np.all(spec.chord == spec.chord[0]) else None
        secs = [sec] * len(strips) if sec is not None else \
            [fl.flat_plate_section(s.flat_plate[0], s.flat_plate[1], float(cc), spec.pitch_axis) for cc in spec.chord]
        mass = fl.modal_mass(strips, secs)
        omega = TWO_PI * s.frequency_hz
        stiff = np.diag(np.diag(mass) * omega**2)
        damp = None if s.damping is None else np.diag(2.0 * s.damping * np.diag(mass) * omega)
        return mass, stiff, damp
    return s.mass, s.stiffness, s.damping


def blade_model(spec: Spec, h=None, rpm=None, inflow_mach=None, density=None):
    """BladeModel of group h at the operating point with one parameter replaced."""
    from .. import flutter as fl

    strips = fl.rotor_strips(**spec.rotor_kwargs(h, rpm=rpm, inflow_mach=inflow_mach, density=density))
    m, k, d = structure_at(spec, h, strips, rpm=rpm)
    return fl.BladeModel(mass=m, stiffness=k, strips=strips, damping=d)


def boundary_model(spec: Spec, h=None):
    """(model, parameter) for flutter_boundary: a RotorBlade when the structure is a table over rpm
    (strips and structure rebuilt by the library at each value), else a callable of the value."""
    from .. import flutter as fl

    par = spec.analysis["parameter"]
    s = spec.structure_for(h)
    if s.table_rpm is not None:
        table = fl.StructuralTable(s.table_rpm, s.mass, s.stiffness, s.damping)
        return fl.RotorBlade(structure=table, **spec.rotor_kwargs(h)), par
    return (lambda v: blade_model(spec, h, **{par: float(v)})), par
