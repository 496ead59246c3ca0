"""Aerodynamic damping identified from periodic load records, as from CFD (theory section 8.1).

The Standard Configuration 10 bending case of Table 8.1 (s/c 1, stagger 45 deg, M 0.7, lambda 0.5,
plunge amplitude 0.1 % chord at 184.56 Hz, time step 5e-5 s, eight IBPAs every 45 deg).  No CFD is
run here: each record is synthesised from the cascade solver's lift coefficient plus what a CFD
record carries besides - a start-up transient, a second harmonic of 2 % and 0.5 % noise - and then
processed as a CFD record would be: harmonic fit over the last whole periods (amplitude, phase,
distortion), the lift coefficient per unit plunge velocity, the work per cycle and the damping,
compared with the energy method applied to the cascade solver directly.

Writes ``identified_damping.png``.

Run:  python examples/python/08_identification.py [output_dir]
"""

import os
import pathlib
import sys

import numpy as np

import turboflutter as tf

S, STAGGER, MACH, LAM = 1.0, 45.0, 0.7, 0.5
CHORD, FREQ, DT = 0.1, 184.56, 5e-5
H0 = 1e-3  # plunge amplitude / chord


def main(argv):
    out = pathlib.Path(argv[1] if len(argv) > 1 else os.environ.get("TURBOFLUTTER_OUTPUT_DIR", "."))
    out.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(8)
    w = 2 * np.pi * FREQ
    t = DT * np.arange(int(12 * 2 * np.pi / w / DT) + 1)  # twelve periods
    ibpa = np.arange(0.0, 360.0, 45.0)
    print(f"turboflutter {tf.__version__}: SC10 bending, lambda {LAM}, {t.size} samples of {DT:g} s "
          f"({t[-1] * FREQ:.1f} periods), plunge {100 * H0:g} % chord")
    print("  IBPA   |C_Lh|     distortion  residual   damping (identified)  damping (energy method)")
    xi_id, xi_ref = [], []
    for s in ibpa:
        c = tf.linsub(gap_chord=S, stagger_deg=STAGGER, mach=MACH, reduced_frequency=LAM, ibpa_deg=s).coefficients
        # plunge h/c = H0 cos(w t) (LINSUB: +y normal to the chord); lift f/(rho U^2 c) = i lambda C00 h/c
        h = H0 * np.cos(w * t)
        cl = (1j * LAM * c[0, 0] * H0 * np.exp(1j * w * t)).real
        amp = abs(1j * LAM * c[0, 0] * H0)
        record = (cl + 0.02 * amp * np.cos(2 * w * t + 0.3) + 0.5 * amp * np.exp(-t / 0.01) * np.cos(1.7 * w * t)
                  + 0.005 * amp * rng.standard_normal(t.size))
        fit = tf.identification.harmonic_fit(t, record, w, periods=6)
        coef = tf.identification.coefficient(t, h, record, w, periods=6)  # lift per unit h/c
        work = tf.identification.work_per_cycle(t, h, record, w, periods=6)
        # energy method normalisation: C_w = 2 * work (rho U^2 c vs (1/2) rho U^2 c), Xi = -C_w / (pi H0^2)
        xi = -2.0 * work / (np.pi * H0**2)
        ref = float(tf.aerodynamic_damping(S, STAGGER, MACH, LAM, s, mode="plunge"))
        xi_id.append(xi)
        xi_ref.append(ref)
        print(f"  {s:5.0f}  {abs(coef):.4f}    {100 * fit.distortion:5.2f} %     {fit.residual:.1e}    {xi:+.5f}"
              f"             {ref:+.5f}")
    err = np.max(np.abs(np.array(xi_id) - np.array(xi_ref))) / np.max(np.abs(xi_ref))
    print(f"largest difference {100 * err:.2f} % of the largest damping (noise and the finite record)")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4))
    grid = np.linspace(0.0, 360.0, 181)
    ax.plot(grid, tf.aerodynamic_damping(S, STAGGER, MACH, LAM, grid, mode="plunge"), "-", label="energy method (cascade solver)")
    ax.plot(ibpa, xi_id, "o", label="identified from synthetic records")
    ax.axhline(0.0, color="k", lw=0.5)
    ax.set_xlabel("IBPA [deg]")
    ax.set_ylabel("aerodynamic damping")
    ax.set_title("SC10 bending, lambda 0.5: damping from periodic records")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    p = out / "identified_damping.png"
    fig.savefig(p, dpi=110)
    plt.close(fig)
    print(f"wrote {p}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
