"""State-space model of the Table 6.1 compressor rotor at IBPA 0 (theory chapter 7, Table 7.1).

Each of the ten strips' LINSUB transfer matrix H_m(lambda) = [[i lambda C00, C01],
[i lambda C10, C11]] is fitted with Roger's rational functions (two lags), the blade becomes a
linear state-space system (eq. 7.3-7.8), and its eigenvalues - no iteration - are compared with
the p-k roots of the same model (example 06; the same assumed cantilever mode shapes).  The
theory's Table 7.1 (other mode shapes, one mid-span cascade for all strips) is printed for
context.  Then the free response to an initial bending deflection.

Writes ``state_space_fit.png`` (LINSUB and the fit at mid-span, Fig. 7.1-7.4 style) and
``state_space_response.png`` (modal coordinates after a bending deflection).

Run:  python examples/python/07_state_space.py [output_dir]
(default: ``$TURBOFLUTTER_OUTPUT_DIR``, else the current directory)
"""

import importlib.util
import os
import pathlib
import sys
import time

import numpy as np

import turboflutter as tf


def example_06():
    """The rotor model of example 06 (loaded from the same directory)."""
    path = pathlib.Path(__file__).with_name("06_compressor_rotor_flutter.py")
    spec = importlib.util.spec_from_file_location("example_06", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


# Table 7.1 of the theory (p-k; p-k with constant cascade properties; state space), 1/s
TABLE_7_1 = {"bending": (-146.27 + 5131.9j, -136.27 + 5131.4j, -136.79 + 5132j),
             "torsion": (-469.13 + 11531j, -431.35 + 11517j, -428.79 + 11536j)}


def main(argv):
    out = pathlib.Path(argv[1] if len(argv) > 1 else os.environ.get("TURBOFLUTTER_OUTPUT_DIR", "."))
    out.mkdir(parents=True, exist_ok=True)
    ex6 = example_06()
    model = ex6.rotor_model()
    lam_t = max(2 * np.pi * ex6.F_TORSION * s.chord / s.velocity for s in model.strips)
    lam = np.linspace(0.02, 1.25 * lam_t, 40)  # lambda = 0 at IBPA 0 is the actuator-disc limit

    t0 = time.perf_counter()
    fits = tf.statespace.fit_strips(model, 0.0, lam, n_lags=2)
    t_fit = time.perf_counter() - t0
    ss = tf.statespace.state_space(model, fits)
    t0 = time.perf_counter()
    roots = tf.statespace.eigenvalues(ss)
    t_eig = time.perf_counter() - t0
    t0 = time.perf_counter()
    pk = tf.flutter.pk(model, [0.0])
    t_pk = time.perf_counter() - t0

    print(f"turboflutter {tf.__version__}: Table 6.1 rotor at IBPA 0, {model.n_strips} strips, two Roger lags each")
    print(f"fits over lambda in [{lam[0]:.2f}, {lam[-1]:.2f}] ({lam.size} LINSUB samples per strip): {t_fit:.2f} s; "
          f"residual {min(f.residual for f in fits):.1e} .. {max(f.residual for f in fits):.1e}, "
          f"lags {min(f.lags.min() for f in fits):.3f} .. {max(f.lags.max() for f in fits):.3f}")
    print(f"state space: {ss.n_states} states ({ss.n_aero_states} aerodynamic); eigenvalues in {1e3 * t_eig:.2f} ms; "
          f"p-k (exact LINSUB, iterated) in {1e3 * t_pk:.0f} ms")
    if not roots.complete:
        print("  " + roots.message)
    print("\n  mode      p-k (this model)        state space             difference (Re, Im)")
    for k, name in enumerate(("bending", "torsion")):
        a, b = pk.eigenvalues[0, k], roots.aeroelastic[k]
        print(f"  {name:8s}  {a.real:8.2f}{a.imag:+10.1f}i   {b.real:8.2f}{b.imag:+10.1f}i   "
              f"{100 * (b.real - a.real) / abs(a.real):+6.2f} %  {100 * (b.imag - a.imag) / a.imag:+6.3f} %")
    print("\n  Table 7.1 (other mode shapes): p-k, p-k constant cascade, state space")
    for name, (a, b, c) in TABLE_7_1.items():
        print(f"  {name:8s}  {a.real:8.2f}{a.imag:+9.1f}i  {b.real:8.2f}{b.imag:+9.1f}i  {c.real:8.2f}{c.imag:+9.1f}i")
    print("  (the theory's p-k and state space differ by 7-9 % in Re s, mostly from its constant-cascade fit;"
          " here every strip has its own fit)")

    # free response to a bending deflection (tip plunge 0.1 mm)
    z0 = np.zeros(ss.n_states)
    z0[0] = 1e-4
    t = np.linspace(0.0, 0.02, 801)
    q = tf.statespace.free_response(ss, z0, t)

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    mid = model.n_strips // 2
    s = model.strips[mid]
    fine = np.linspace(lam[0], lam[-1], 300)
    labels = [["lift / plunge", "lift / pitch"], ["moment / plunge", "moment / pitch"]]
    fig, axes = plt.subplots(2, 2, figsize=(10, 7), sharex=True)
    linsub = [tf.statespace.strip_transfer(tf.linsub(gap_chord=s.gap_chord, stagger_deg=s.stagger_deg, mach=s.mach,
                                                     reduced_frequency=l, ibpa_deg=0.0,
                                                     pitch_axis=s.pitch_axis).coefficients[:2, :2], l) for l in lam]
    fitted = np.array([fits[mid].evaluate(l) for l in fine])
    for i in range(2):
        for j in range(2):
            ax = axes[i, j]
            h = np.array([x[i, j] for x in linsub])
            ax.plot(lam, h.real, "o", ms=3, color="C0", label="LINSUB, real")
            ax.plot(lam, h.imag, "s", ms=3, color="C1", label="LINSUB, imaginary")
            ax.plot(fine, fitted[:, i, j].real, "-", color="C0", label="Roger fit, real")
            ax.plot(fine, fitted[:, i, j].imag, "-", color="C1", label="Roger fit, imaginary")
            ax.set_title(f"H {labels[i][j]}")
            ax.grid(alpha=0.3)
            if i == 1:
                ax.set_xlabel("reduced frequency lambda")
    axes[0, 0].legend(fontsize=8)
    fig.suptitle(f"Strip {mid} (s/c {s.gap_chord:.3f}, stagger {s.stagger_deg:.1f} deg, M {s.mach:.3f}), IBPA 0: "
                 f"two-lag Roger fit, residual {fits[mid].residual:.1e}")
    fig.tight_layout()
    p1 = out / "state_space_fit.png"
    fig.savefig(p1, dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(9, 4))
    ax.plot(1e3 * t, 1e3 * q[0], label="q1 (bending) [mm at the tip]")
    ax.plot(1e3 * t, 1e3 * q[1], label="q2 (torsion) [mrad at the tip]")
    zb = roots.aeroelastic[0]
    ax.plot(1e3 * t, 1e3 * z0[0] * np.exp(zb.real * t), "k--", lw=0.8, label=f"envelope exp({zb.real:.0f} t)")
    ax.set_xlabel("time [ms]")
    ax.set_title("Free response to a 0.1 mm bending deflection (state space, IBPA 0)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    p2 = out / "state_space_response.png"
    fig.savefig(p2, dpi=110)
    plt.close(fig)
    print(f"\nwrote {p1} and {p2}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
