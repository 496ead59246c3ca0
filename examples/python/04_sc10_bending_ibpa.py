"""SC10 (Standard Configuration 10, Table 8.1) as a flat plate: bending damping against IBPA.

Plunge (bending) of the SC10 cascade modelled as flat plates (s/c = 1, stagger 45 deg, inlet
Mach number 0.7, lambda = 0.5; the thickness and camber of Table 8.1 are ignored by the linearized
theory).  The flat-plate theory predicts stable bending at every IBPA (theory section 4.1.1);
the damping is smallest near the acoustic resonances, which are marked.  Prints a table and plots
the curve to ``sc10_bending_damping.png``.

Run:  python examples/python/04_sc10_bending_ibpa.py [output_dir | file.png]
(default: ``$TURBOFLUTTER_OUTPUT_DIR``, else the current directory)
"""

import os
import pathlib
import sys

import numpy as np

import turboflutter as tf
from turboflutter import plot

SC10 = dict(gap_chord=1.0, stagger_deg=45.0, mach=0.7, reduced_frequency=0.5)


def output_path(argv, default_name):
    arg = argv[1] if len(argv) > 1 else os.environ.get("TURBOFLUTTER_OUTPUT_DIR", ".")
    p = pathlib.Path(arg)
    if p.suffix.lower() == ".png":
        p.parent.mkdir(parents=True, exist_ok=True)
        return p
    p.mkdir(parents=True, exist_ok=True)
    return p / default_name


def main(argv):
    png = output_path(argv, "sc10_bending_damping.png")
    lo, hi = tf.resonance_ibpa_deg(**SC10)
    ibpa = np.arange(-180.0, 180.0, 1.0) + 0.5
    xi = tf.aerodynamic_damping(**SC10, ibpa_deg=ibpa, mode="plunge", threads=2)
    print(f"turboflutter {tf.__version__}: SC10 flat-plate bending (s/c 1, stagger 45 deg, M 0.7, lambda 0.5)")
    print(f"acoustic resonances at IBPA = {lo:.3f} and {hi:.3f} deg")
    table = np.arange(-180.0, 180.0, 45.0) + 0.5
    for s, x in zip(table, tf.aerodynamic_damping(**SC10, ibpa_deg=table, mode="plunge")):
        print(f"  IBPA {s:8.1f} deg   damping {x:+.5f}   {'unstable' if x < 0 else 'stable'}")
    print(f"minimum damping {xi.min():+.5f} at IBPA {ibpa[np.argmin(xi)]:.1f} deg; "
          f"{'stable at every IBPA' if (xi > 0).all() else 'UNSTABLE somewhere'}")
    plot.damping_vs_ibpa(ibpa, xi, resonance_ibpa_deg=(lo, hi), label="bending (plunge)",
                         title="SC10 flat plate: s/c = 1, stagger 45$^\\circ$, M = 0.7, $\\lambda$ = 0.5",
                         path=png)
    print(f"wrote {png}")
    return 0 if np.isfinite(xi).all() else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
