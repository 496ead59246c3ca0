"""The plots of ``turboflutter run`` drawn in a second process.

Started (forked) when the run starts, the process imports the plotting stack (matplotlib, xarray)
while the analysis runs on the other CPU, then draws the plots from the finished Dataset while the
main process writes results.nc, summary.csv and flutter_summary.txt.  Used on Linux with 2 or more
CPUs; otherwise, or if the process cannot start or dies, the plots are drawn in process.  The files
are the same either way; an error of the plotting is raised in the main process (as the built-in
exception of its name, else RuntimeError).  Ctrl-C is left to the main process (the plotting
process ignores SIGINT and is ended by ``close``, or ends itself when the main process is gone).
"""

from __future__ import annotations

import os
import signal
import sys
from pathlib import Path
from typing import List, Optional


def _child(conn, main_end, strips, parent: int) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    main_end.close()  # the main process's end of the pipe, inherited by the fork
    try:
        import matplotlib.figure  # noqa: F401
        import xarray  # noqa: F401
        from matplotlib.backends import backend_agg  # noqa: F401

        from ._output import write_plots

        while not conn.poll(1.0):  # a main process that died without closing its end ends this one
            if os.getppid() != parent:
                return
        job = conn.recv()
        if job is None:
            return
        ds, out = job
        conn.send(("ok", [str(p) for p in write_plots(ds, Path(out), strips=strips)]))
    except (EOFError, OSError, KeyboardInterrupt):
        pass
    except BaseException as e:  # noqa: BLE001  (handed to the main process, which reports it)
        try:
            conn.send(("error", (type(e).__name__, str(e))))
        except Exception:  # noqa: BLE001
            pass
    finally:
        conn.close()


def _error(name: str, message: str) -> Exception:
    """The plotting process's error as the built-in exception of that name, else RuntimeError."""
    import builtins

    cls = getattr(builtins, name, None)
    if isinstance(cls, type) and issubclass(cls, Exception):
        try:
            return cls(message)
        except Exception:  # noqa: BLE001
            pass
    return RuntimeError(f"{name}: {message}")


class Plotter:
    """The plotting process, or nothing where it does not apply (``active`` False)."""

    def __init__(self, strips=None):
        self._proc = self._conn = None
        if not sys.platform.startswith("linux") or len(os.sched_getaffinity(0)) < 2:
            return
        import multiprocessing as mp

        try:
            ctx = mp.get_context("fork")
            self._conn, theirs = ctx.Pipe()
            self._proc = ctx.Process(target=_child, args=(theirs, self._conn, strips, os.getpid()), daemon=True)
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
        except Exception:  # noqa: BLE001  (the process died, or ds does not pickle: draw in process)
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
            raise _error(*value)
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
