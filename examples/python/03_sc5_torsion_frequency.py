"""SC5 (Standard Configuration 5, Table 4.2): torsional aerodynamic damping against reduced frequency.

Torsion about mid-chord of the SC5 cascade (s/c = 0.95, stagger 59.3 deg, M = 0.5) at an
inter-blade phase angle of 180 deg, for reduced frequencies lambda = 0.05 ... 1.5 (theory
section 4.1.1: the damping tends to grow with the reduced frequency).  Prints a table and plots
the curve to ``sc5_torsion_damping.png``.

Run:  python examples/python/03_sc5_torsion_frequency.py [output_dir | file.png]
(default: ``$TURBOFLUTTER_OUTPUT_DIR``, else the current directory)
"""

import os
import pathlib
import sys

import numpy as np

import turboflutter as tf
from turboflutter import plot

SC5 = dict(gap_chord=0.95, stagger_deg=59.3, mach=0.5)
IBPA_DEG = 180.0
PITCH_AXIS = 0.5


def output_path(argv, default_name):
    arg = argv[1] if len(argv) > 1 else os.environ.get("TURBOFLUTTER_OUTPUT_DIR", ".")
    p = pathlib.Path(arg)
    if p.suffix.lower() == ".png":
        p.parent.mkdir(parents=True, exist_ok=True)
        return p
    p.mkdir(parents=True, exist_ok=True)
    return p / default_name


def main(argv):
    png = output_path(argv, "sc5_torsion_damping.png")
    lam = np.linspace(0.05, 1.5, 59)
    xi = tf.aerodynamic_damping(**SC5, reduced_frequency=lam, ibpa_deg=IBPA_DEG, mode="pitch",
                                pitch_axis=PITCH_AXIS, threads=2)
    print(f"turboflutter {tf.__version__}: SC5 torsion about x = {PITCH_AXIS} at IBPA = {IBPA_DEG:g} deg "
          f"(s/c 0.95, stagger 59.3 deg, M 0.5)")
    for l, x in list(zip(lam, xi))[::6]:
        print(f"  lambda {l:6.3f}   damping {x:+.5f}   {'unstable' if x < 0 else 'stable'}")
    print(f"damping from {xi[0]:+.4f} (lambda {lam[0]:g}) to {xi[-1]:+.4f} (lambda {lam[-1]:g})")
    plot.damping_vs_frequency(lam, xi, label="torsion about mid-chord, $\\sigma$ = 180$^\\circ$",
                              title="SC5: s/c = 0.95, stagger 59.3$^\\circ$, M = 0.5", path=png)
    print(f"wrote {png}")
    return 0 if np.isfinite(xi).all() else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
