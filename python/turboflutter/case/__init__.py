"""Case files: one TOML file describes a blade row and what to compute (see docs/case-files.md).

>>> import turboflutter as tf
>>> c = tf.case.loads('''
... [rotor]
... n_blades = 20
... rpm = 6000.0
... radius = [0.16, 0.20, 0.24]
... span = 0.04
... chord = 0.06
... stagger_deg = [35.0, 45.0, 55.0]
... [flow]
... inflow_mach = 0.4
... temperature = 288.15
... density = 1.2
... [structure]
... frequency_hz = [300.0, 900.0]
... [modes]
... plunge = [[0.1, 0.5, 1.0], [0.0, 0.0, 0.0]]
... pitch = [[0.0, 0.0, 0.0], [0.1, 0.5, 1.0]]
... [analysis]
... type = "pk"
... ibpa_deg = [0.0, 18.0]
... ''')
>>> tf.case.loads(tf.case.dumps(c)) == c
True
>>> c.spec.n_strips, c.spec.structure[None].n_modes
(3, 2)

The format's reference is the JSON Schema shipped with the package (:func:`schema`, printed by
``turboflutter schema``); :func:`load` validates against it and then checks what a schema cannot
(lengths per mode and per strip, alternatives, a subsonic station at the operating point), raising
:class:`CaseError` with one line per problem: ``file:line: key.path: what was expected``.
"""

from __future__ import annotations

import copy
import hashlib
import sys
from pathlib import Path
from typing import Optional

from ._check import CaseError, Problem, check_schema, schema, toml_error, with_lines
from ._run import Chunk, chunks, run_chunk  # noqa: F401  (the task interface of a run)
from ._toml import dumps as _dumps

__all__ = ["Case", "CaseError", "Problem", "load", "loads", "dumps", "schema", "Chunk", "chunks", "run_chunk"]


def _tomllib():
    if sys.version_info >= (3, 11):
        import tomllib
    else:  # pragma: no cover
        import tomli as tomllib
    return tomllib


class Case:
    """A validated case: its data (the TOML tables as a dict), where it came from, and the arrays
    and objects it describes (``spec``).

    Two cases are equal when their data are equal (the source and the text are provenance).

    Parameters
    ----------
    data : dict
        The tables of a case file (as :func:`tomllib.loads` gives them).
    source : str
        Name used in messages and in the results' attributes.
    text : str, optional
        The file's text (for line numbers and the SHA-256); default: ``dumps`` of the data.
    base_dir : path, optional
        Directory against which relative file names (``modes.file``) are resolved.

    Raises
    ------
    CaseError
        For every problem found (schema, then semantic checks).
    """

    def __init__(self, data: dict, source: str = "case.toml", text: Optional[str] = None, base_dir=None,
                 sha256: Optional[str] = None):
        self.data = copy.deepcopy(data)
        self.source = source
        self.text = text if text is not None else _dumps(self.data)
        self.base_dir = None if base_dir is None else str(base_dir)
        self.sha256 = sha256 or hashlib.sha256(self.text.encode("utf-8")).hexdigest()
        problems = check_schema(self.data)
        if not problems:
            from ._spec import build_spec

            self.spec, problems = build_spec(self.data, self.base_dir)
        if problems:
            raise CaseError(with_lines(problems, text), source)

    def __eq__(self, other) -> bool:
        return isinstance(other, Case) and self.data == other.data

    def __repr__(self) -> str:
        a = self.data["analysis"]["type"]
        return f"Case({self.source!r}, analysis={a!r}, N={self.spec.n_blades}, M={self.spec.n_strips})"

    def __getstate__(self):
        # the validated spec travels with the data (plain arrays): a worker neither validates
        # again nor reads the files the case names (FE mode shapes), which it may not have
        return dict(data=self.data, source=self.source, text=self.text, base_dir=self.base_dir, sha256=self.sha256,
                    spec=self.spec)

    def __setstate__(self, state):
        self.__dict__.update(state)

    def run(self, threads: int = 1, progress: Optional[bool] = None, client=None):
        """Compute the case.

        Parameters
        ----------
        threads : int
            Worker threads of each library call (results do not depend on it).
        progress : bool or None
            A progress bar on stderr: True always, False never, None only on a terminal.
        client : dask.distributed.Client, optional
            Run the work as tasks on a Dask cluster (p-k groups, Monte-Carlo samples, a
            boundary's continuation chains and then its crossings; see docs/dask.md): the
            same Dataset, bit for bit.

        Returns
        -------
        xarray.Dataset
            pk: dims ``ibpa_deg``, ``mode``, ``strip``; boundary: plus the swept parameter (and
            ``crossing``); mistuned: ``sample``, ``blade``, ``ibpa_deg``.  Variables
            ``growth_rate`` [1/s], ``frequency_hz``, ``damping_ratio``, ``damping_g``,
            ``log_decrement``, ``converged``, per-strip ``reduced_frequency``, ``status`` and
            ``message`` of each point; coordinate ``nodal_diameter`` wherever ``ibpa_deg`` is;
            attributes: library version, the case's SHA-256, options.
        """
        from . import _run

        if client is not None:
            from . import _dask

            return _dask.run(self, client, threads=threads, progress=progress)
        return _run.run_local(self, threads=threads, progress=progress)

    def model(self, nodal_diameter: Optional[int] = None):
        """The BladeModel at the operating point (of a nodal diameter's group when disk-coupled)."""
        from ._spec import blade_model

        return blade_model(self.spec, nodal_diameter)

    def strips(self, nodal_diameter: Optional[int] = None):
        """The strips at the operating point (those of a nodal diameter's mode shapes when the modes
        are disk-coupled; default the first group's: the aerodynamics of a strip do not depend on
        the mode shapes)."""
        from .. import flutter as fl

        h = nodal_diameter
        if h is None and None not in self.spec.shapes:
            h = sorted(self.spec.shapes)[0]
        return fl.rotor_strips(**self.spec.rotor_kwargs(h))

    def rotor_blade(self, nodal_diameter: Optional[int] = None):
        """The RotorBlade of the case (needs a structure table over rpm, or constant matrices)."""
        from .. import flutter as fl
        from ._spec import structure_at

        s = self.spec.structure_for(nodal_diameter)
        if s.table_rpm is not None:
            table = fl.StructuralTable(s.table_rpm, s.mass, s.stiffness, s.damping)
        else:
            m, k, d = structure_at(self.spec, nodal_diameter, fl.rotor_strips(**self.spec.rotor_kwargs(nodal_diameter)))
            table = fl.StructuralTable([self.spec.rpm], m, k, d)
        return fl.RotorBlade(structure=table, **self.spec.rotor_kwargs(nodal_diameter))

    @classmethod
    def from_rotor(cls, blade, analysis: dict, title: Optional[str] = None, source: str = "case.toml") -> "Case":
        """A case from a :class:`turboflutter.flutter.RotorBlade` (its strips' parameters and its
        StructuralTable) and an ``[analysis]`` table.

        A table of one speed becomes constant ``mass``/``stiffness``/``damping`` matrices, a longer
        one ``[[structure.table]]``.
        """
        import numpy as np

        p, t = blade._c.strips, blade._c.structure
        fl_ = lambda x: [float(v) for v in x]  # noqa: E731
        one = lambda x: float(x[0]) if len(x) == 1 else fl_(x)  # noqa: E731
        shapes = np.array([np.asarray(u) for u in p.mode_shapes])  # (M, 2, P)
        data = {}
        if title is not None:
            data["title"] = title
        data["rotor"] = dict(n_blades=int(p.n_blades), rpm=float(p.rpm), radius=fl_(p.radius), span=one(p.span),
                             chord=one(p.chord), stagger_deg=one(np.rad2deg(p.stagger)), pitch_axis=float(p.pitch_axis))
        data["flow"] = dict(inflow_mach=float(p.inflow_mach), temperature=float(p.temperature),
                            density=float(p.density), flow_angle_deg=float(np.rad2deg(p.flow_angle)),
                            gamma=float(p.gamma), gas_constant=float(p.gas_constant))

        def mats(sm):
            d = dict(mass=np.asarray(sm.mass).tolist(), stiffness=np.asarray(sm.stiffness).tolist())
            if np.asarray(sm.damping).size:
                d["damping"] = np.asarray(sm.damping).tolist()
            return d

        if len(t.rpm) == 1:
            data["structure"] = mats(t.models[0])
        else:
            data["structure"] = {"table": [dict(rpm=float(r), **mats(sm)) for r, sm in zip(t.rpm, t.models)]}
        data["modes"] = dict(plunge=shapes[:, 0, :].T.tolist(), pitch=shapes[:, 1, :].T.tolist())
        data["analysis"] = dict(analysis)
        return cls(data, source=source)


def loads(text: str, source: str = "case.toml", base_dir=None, sha256: Optional[str] = None) -> Case:
    """A Case from TOML text (CaseError for any problem, with line numbers)."""
    try:
        data = _tomllib().loads(text)
    except _tomllib().TOMLDecodeError as e:
        raise toml_error(e, source) from None
    return Case(data, source=source, text=text, base_dir=base_dir, sha256=sha256)


def load(path) -> Case:
    """A Case from a TOML file (CaseError naming the file, the key path and the line)."""
    path = Path(path)
    raw = path.read_bytes()
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as e:
        raise CaseError([Problem("", f"not UTF-8 text ({e.reason} at byte {e.start})")], path.name) from None
    return loads(text, source=path.name, base_dir=path.parent, sha256=hashlib.sha256(raw).hexdigest())


def dumps(case: Case) -> str:
    """TOML text of a case (``loads(dumps(c)) == c``; floats written exactly)."""
    return _dumps(case.data if isinstance(case, Case) else case)
