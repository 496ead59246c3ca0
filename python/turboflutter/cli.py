"""The ``turboflutter`` command: ``run CASE [-o DIR] [--threads N] [--quiet]``, ``check CASE``,
``schema``, ``--version``.

Exit codes: 0 done (unconverged roots and failed points are results: flagged in the outputs and
in one warning line each, at most ten, then a count), 2 invalid case file (one line per problem:
``file:line: key.path: what was expected``), 1 anything else.  Never a Python traceback.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path
from typing import List, Optional

EXIT_OK, EXIT_ERROR, EXIT_INVALID = 0, 1, 2


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # a usage error is "anything else" (2 is for invalid case files)
        self.print_usage(sys.stderr)
        print(f"{self.prog}: error: {message}", file=sys.stderr)
        sys.exit(EXIT_ERROR)


def _version() -> str:
    from . import __version__

    return __version__


def _parser() -> argparse.ArgumentParser:
    p = _Parser(prog="turboflutter", description="Flutter analysis of turbomachine blade rows from a case file "
                                                 "(TOML; see docs/case-files.md or `turboflutter schema`).")
    p.add_argument("--version", action="store_true", help="print the version and exit")
    sub = p.add_subparsers(dest="command", parser_class=_Parser)
    r = sub.add_parser("run", help="compute a case and write results.nc, summary.csv, flutter_summary.txt, plots")
    r.add_argument("case", help="case file (TOML)")
    r.add_argument("-o", "--output", default=None, help="output directory (default: the case's name without .toml)")
    r.add_argument("--threads", type=int, default=1, help="worker threads (results do not depend on it)")
    r.add_argument("--quiet", action="store_true", help="no progress bar and no summary lines (warnings stay)")
    r.add_argument("--no-plots", action="store_true", help="do not write the PNG plots")
    r.add_argument("--dask", default=None, metavar="ADDRESS|local:N",
                   help="run the tasks on a Dask cluster: a scheduler address, or local:N worker processes")
    c = sub.add_parser("check", help="validate a case file")
    c.add_argument("case", help="case file (TOML)")
    sub.add_parser("schema", help="print the case-file JSON Schema")
    return p


def _load(path):
    from .case import load

    p = Path(path)
    if not p.is_file():
        raise FileNotFoundError(f"{path}: no such case file")
    return load(p)


def _warnings(ds) -> List[str]:
    """One line per failed point or unconverged root (at most ten, then a count)."""
    import numpy as np

    from .case._run import failure_lines

    lines = [f"failed: {x}" for x in ds.attrs.get("failure_summary", "").splitlines() if x]
    if "root_message" in ds:
        bad = []
        ok = ds.status.values == "ok"
        conv = ds.converged.values
        dims = ds.converged.dims
        okb = np.broadcast_to(ok.reshape(ok.shape + (1,) * (conv.ndim - ok.ndim)), conv.shape)
        for idx in zip(*np.nonzero(okb & ~conv)):
            sel = dict(zip(dims, idx))
            where = ", ".join(f"{d} {ds[d].values[i]:g}" if d in ds.coords else f"{d} {i}" for d, i in sel.items())
            msg = str(ds.root_message.values[idx]) or "not converged"
            bad.append(f"not converged: {where}: {msg}")
        lines += failure_lines(bad)
    return lines


def _run(args) -> int:
    case = _load(args.case)
    if args.threads < 1:
        raise ValueError(f"--threads must be >= 1, got {args.threads}")
    out = Path(args.output) if args.output else Path(args.case).with_suffix("")
    t0 = time.perf_counter()
    progress = False if args.quiet else None
    strips = case.strips() if case.spec.analysis["type"] == "pk" and not args.no_plots else None
    from .case._plotter import Plotter

    plotter = Plotter(strips) if not args.no_plots else None
    try:
        if args.dask:
            from .case import _dask

            ds = _dask.run_cli(case, args.dask, threads=args.threads, progress=progress)
        else:
            ds = case.run(threads=args.threads, progress=progress)
        from .case._output import write_all, write_plots

        out.mkdir(parents=True, exist_ok=True)
        sent = plotter is not None and plotter.send(ds, out)
        files = write_all(ds, out, plots=not args.no_plots and not sent, strips=strips)
        if sent:
            plots = plotter.receive()
            files += plots if plots is not None else write_plots(ds, out, strips=strips)
    finally:
        if plotter is not None:
            plotter.close()
    for w in _warnings(ds):
        print(f"turboflutter: warning: {w}", file=sys.stderr)
    if not args.quiet:
        print(f"{case.source}: {ds.attrs['analysis']} done in {time.perf_counter() - t0:.2f} s; wrote "
              + ", ".join(str(f) for f in files))
    return EXIT_OK


def _check(args) -> int:
    case = _load(args.case)
    s = case.spec
    extra = {"boundary": lambda: f", {s.values.size} {s.analysis['parameter']} values",
             "mistuned": lambda: f", {s.analysis['samples']} samples"}.get(s.analysis["type"], lambda: "")()
    p = max(x.n_modes for x in s.structure.values())
    print(f"{case.source}: ok ({s.analysis['type']}, {s.n_blades} blades, {s.n_strips} strips, {p} modes, "
          f"{s.ibpa_deg.size if s.analysis['type'] != 'mistuned' else s.n_blades} IBPAs{extra}"
          f"{', disk-coupled' if s.disk_coupled else ''})")
    return EXIT_OK


def _schema(args) -> int:
    from .case._check import SCHEMA_PATH

    sys.stdout.write(SCHEMA_PATH.read_text(encoding="utf-8"))
    return EXIT_OK


def main(argv: Optional[List[str]] = None) -> int:
    args = _parser().parse_args(argv)
    if args.version:
        print(f"turboflutter {_version()}")
        return EXIT_OK
    if args.command is None:
        _parser().print_usage(sys.stderr)
        print("turboflutter: error: give a command (run, check, schema)", file=sys.stderr)
        return EXIT_ERROR
    from .case._check import CaseError

    try:
        return {"run": _run, "check": _check, "schema": _schema}[args.command](args)
    except CaseError as e:
        print(str(e), file=sys.stderr)
        return EXIT_INVALID
    except KeyboardInterrupt:
        print("turboflutter: interrupted", file=sys.stderr)
        return EXIT_ERROR
    except BrokenPipeError:
        return EXIT_ERROR
    except Exception as e:  # noqa: BLE001  (the command never shows a traceback)
        print(f"turboflutter: error: {type(e).__name__}: {' '.join(str(e).split())}" if not isinstance(
            e, (ValueError, OSError)) else f"turboflutter: error: {' '.join(str(e).split())}", file=sys.stderr)
        return EXIT_ERROR


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
