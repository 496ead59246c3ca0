"""SC1 (Standard Configuration 1): LINSUB coefficients against the inter-blade phase angle.

Prints the 5x5 coefficient matrix at IBPA = 0 and plots the lift and moment coefficients due to
plunge and pitch over IBPA in (-180, 180] degrees to ``sc1_coefficients.png`` (in
``$TURBOFLUTTER_OUTPUT_DIR``, else the current directory; or the directory given as the first
argument).  The dashed lines mark the two acoustic resonances.

Run:  python examples/python/01_sc1_coefficients.py [output_dir]
"""

import os
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import turboflutter as tf  # noqa: E402

# SC1: s/c = 0.75, stagger 55 deg, M = 0.18, lambda = 0.244 (LINSUB's pitch axis: leading edge)
SC1 = dict(gap_chord=0.75, stagger_deg=55.0, mach=0.18, reduced_frequency=0.244)
ROWS = ["lift", "moment", "shed vorticity", "upstream wave", "downstream wave"]
COLS = ["plunge vel.", "pitch", "vorticity", "p wave up", "p wave down"]


def main(argv):
    out_dir = pathlib.Path(argv[1] if len(argv) > 1 else os.environ.get("TURBOFLUTTER_OUTPUT_DIR", "."))
    out_dir.mkdir(parents=True, exist_ok=True)

    r = tf.linsub(**SC1, ibpa_deg=0.0)
    print(f"turboflutter {tf.__version__}: SC1, IBPA = 0 deg "
          f"(n_points {r.n_points}, kernel {r.kernel}, waves propagate: {r.waves_propagate})")
    print(" " * 16 + "".join(f"{c:>24s}" for c in COLS))
    for i, name in enumerate(ROWS):
        print(f"{name:>16s}" + "".join(f"{z.real:>12.5f}{z.imag:>+11.5f}i" for z in r.coefficients[i]))
    lo, hi = r.resonance_ibpa_deg
    print(f"acoustic resonances at IBPA = {lo:.3f} and {hi:.3f} deg")

    # IBPA grid at half-degree steps, offset by a quarter degree (never exactly at a resonance).
    ibpa = np.arange(-180.0, 180.0, 0.5) + 0.25
    c = tf.linsub_grid(**SC1, ibpa_deg=ibpa, n_points=None, threads=None)  # (n_ibpa, 5, 5)

    fig, axes = plt.subplots(2, 2, figsize=(10, 7), sharex=True)
    for ax, (i, j, label) in zip(axes.flat, [(0, 0, "lift / plunge velocity  $C_{00}$"),
                                             (0, 1, "lift / pitch  $C_{01}$"),
                                             (1, 0, "moment / plunge velocity  $C_{10}$"),
                                             (1, 1, "moment / pitch  $C_{11}$")]):
        ax.plot(ibpa, c[:, i, j].real, label="real")
        ax.plot(ibpa, c[:, i, j].imag, label="imaginary")
        for s in (lo, hi):
            ax.axvline(s, color="grey", ls="--", lw=0.8)
        ax.set_title(label)
        ax.grid(True, alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("inter-blade phase angle [deg]")
        ax.set_xlim(-180, 180)
        ax.set_xticks(np.arange(-180, 181, 60))
    axes[0, 0].legend()
    fig.suptitle("SC1 (s/c = 0.75, stagger 55$^\\circ$, M = 0.18, $\\lambda$ = 0.244): LINSUB coefficients")
    fig.tight_layout()
    png = out_dir / "sc1_coefficients.png"
    fig.savefig(png, dpi=120)
    print(f"wrote {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
