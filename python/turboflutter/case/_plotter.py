"""The plots of ``turboflutter run`` drawn in a second process.

Started (forked) when the run starts, the process imports the plotting stack (matplotlib, xarray)
while the analysis runs on the other CPU, then draws the plots from the finished Dataset while the
main process writes results.nc, summary.csv and flutter_summary.txt.  Used on Linux with 2 or more
CPUs; otherwise, or if the process cannot start or dies, the plots are drawn in process.  The files
are the same either way.  Ctrl-C is left to the main process (the plotting process ignores SIGINT
and is ended by ``close``).
"""

from __future__ import annotations

import os
import signal
import sys
from pathlib import Path
from typing import List, Optional


def _child(conn, strips) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        import matplotlib.figure  # noqa: F401
        import xarray  # noqa: F401
        from matplotlib.backends import backend_agg  # noqa: F401

        from ._output import write_plots

        job = conn.recv()
        if job is None:
            return
        ds, out = job
        try:
            conn.send(("ok", [str(p) for p in write_plots(ds, Path(out), strips=strips)]))
        except Exception as e:  # noqa: BLE001  (handed to the main process, which reports it)
            try:
                conn.send(("error", e))
            except Exception:  # noqa: BLE001  (an exception that does not pickle)
                conn.send(("error", RuntimeError(f"{type(e).__name__}: {e}")))
    except (EOFError, OSError, KeyboardInterrupt):
        pass
    finally:
        conn.close()


class Plotter:
    """The plotting process, or nothing where it does not apply (``active`` False)."""

    def __init__(self, strips=None):
        self._proc = self._conn = None
        if not sys.platform.startswith("linux") or (os.cpu_count() or 1) < 2:
            return
        import multiprocessing as mp

        try:
            ctx = mp.get_context("fork")
            self._conn, theirs = ctx.Pipe()
            self._proc = ctx.Process(target=_child, args=(theirs, strips), daemon=True)
            self._proc.start()
            theirs.close()
        except OSError:
            self._proc = self._conn = None

    @property
    def active(self) -> bool:
        return self._proc is not None

    def send(self, ds, out: Path) -> bool:
        """Hand ``ds`` to the process to draw its plots into ``out`` (which must exist); False when
        the process is not available (draw them in process then)."""
        if self._proc is None:
            return False
        try:
            self._conn.send((ds, str(out)))
        except OSError:  # the process died
            return False
        return True

    def receive(self) -> Optional[List[Path]]:
        """The plot paths of the last ``send``; None when the process died before it answered (draw
        them in process then).  An error of the plotting is raised here."""
        try:
            status, value = self._conn.recv()
        except (EOFError, OSError):
            return None
        if status == "error":
            raise value
        return [Path(p) for p in value]

    def close(self) -> None:
        """End the process (at once if it is still working)."""
        if self._proc is None:
            return
        try:
            self._conn.send(None)
        except OSError:
            pass
        self._proc.join(timeout=0.05)
        if self._proc.is_alive():
            self._proc.terminate()
            self._proc.join()
        self._conn.close()
        self._proc = self._conn = None
