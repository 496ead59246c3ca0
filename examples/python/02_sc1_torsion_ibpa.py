"""SC1 (Standard Configuration 1, Table 4.1): torsional aerodynamic damping against IBPA.

Torsion about mid-chord of the SC1 compressor cascade (s/c = 0.75, stagger 55 deg, M = 0.18,
lambda = 0.244), by the assumed-mode energy method (theory chapter 4).  Prints a table of the
damping every 30 degrees and the IBPA range where the torsion is unstable (negative damping),
and plots the damping curve, with the acoustic resonances marked, to ``sc1_torsion_damping.png``.

Run:  python examples/python/02_sc1_torsion_ibpa.py [output_dir | file.png]
(default: ``$TURBOFLUTTER_OUTPUT_DIR``, else the current directory)
"""

import os
import pathlib
import sys

import numpy as np

import turboflutter as tf
from turboflutter import plot

SC1 = dict(gap_chord=0.75, stagger_deg=55.0, mach=0.18, reduced_frequency=0.244)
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
    png = output_path(argv, "sc1_torsion_damping.png")
    lo, hi = tf.resonance_ibpa_deg(**SC1)
    # 360 IBPAs at 1-degree steps, offset by half a degree (never exactly at a resonance)
    ibpa = np.arange(-180.0, 180.0, 1.0) + 0.5
    xi = tf.aerodynamic_damping(**SC1, ibpa_deg=ibpa, mode="pitch", pitch_axis=PITCH_AXIS)

    print(f"turboflutter {tf.__version__}: SC1 torsion about x = {PITCH_AXIS} (s/c 0.75, stagger 55 deg, "
          f"M 0.18, lambda 0.244)")
    print(f"acoustic resonances at IBPA = {lo:.3f} and {hi:.3f} deg")
    table = np.arange(-180.0, 180.0, 30.0) + 0.5
    for s, x in zip(table, tf.aerodynamic_damping(**SC1, ibpa_deg=table, mode="pitch", pitch_axis=PITCH_AXIS)):
        print(f"  IBPA {s:8.1f} deg   damping {x:+.5f}   {'unstable' if x < 0 else 'stable'}")
    unstable = ibpa[xi < 0.0]
    if unstable.size:
        print(f"unstable (damping < 0) for {unstable.size} of {ibpa.size} IBPAs, "
              f"between {unstable.min():.1f} and {unstable.max():.1f} deg; "
              f"least damped IBPA {ibpa[np.argmin(xi)]:.1f} deg (damping {xi.min():+.5f})")
    else:
        print(f"stable at every IBPA; least damped IBPA {ibpa[np.argmin(xi)]:.1f} deg (damping {xi.min():+.5f})")

    plot.damping_vs_ibpa(ibpa, xi, resonance_ibpa_deg=(lo, hi), label="torsion about mid-chord",
                         title="SC1: s/c = 0.75, stagger 55$^\\circ$, M = 0.18, $\\lambda$ = 0.244", path=png)
    print(f"wrote {png}")
    return 0 if np.isfinite(xi).all() else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
