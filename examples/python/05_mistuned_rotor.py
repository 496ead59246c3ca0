"""Tuned and alternately mistuned 24-blade torsion rotor (theory, Table 2.1 and Fig. 2.13).

The aerodynamics are frozen at the blade's reduced frequency lambda = w c / V; the eigenvalues of
the tuned rotor and of alternate stiffness mistuning of several sizes are plotted in the complex
plane with their centroid and its first-order prediction from the single-blade term L_0
(eq. 2.81-2.86).

Moment per unit span about midchord with the consistent LINSUB scaling
``m = rho U**2 c**2 C[1,1] alpha`` (``C[1,1]``: moment due to pitch, ``pitch_axis = 0.5``).  As
``shared/reference/README.md`` notes, with this normalisation the outcome stated in the theory text
(tuned rotor flutters, 10 % alternate mistuning stabilises it) is not a reliable check: the script
prints what this rotor does.  Output: ``05_mistuned_rotor.png`` in ``$TURBOFLUTTER_OUTPUT_DIR``
(default: the current directory).
"""

import os

import matplotlib

if not os.environ.get("DISPLAY") and "MPLBACKEND" not in os.environ:
    matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import turboflutter as tf
from turboflutter import rotor  # noqa: F401  (tf.rotor)

# Table 2.1
N = 24
MACH, STAGGER_DEG, GAP_CHORD = 0.7, 45.0, 1.0
SPEED, RHO, CHORD, SPAN, AXIS = 232.0, 1.0, 0.1, 1.0, 0.5
INERTIA, STIFFNESS = 0.01, 3364.0

omega = np.sqrt(STIFFNESS / INERTIA)  # 580 rad/s
lam = omega * CHORD / SPEED  # 0.25
q = RHO * SPEED**2 * CHORD**2 * SPAN

# travelling-wave aerodynamic stiffness l(sigma_n) [N m / rad] and the circulant influence matrix
c11 = np.array(
    [
        tf.linsub(
            gap_chord=GAP_CHORD, stagger_deg=STAGGER_DEG, mach=MACH, reduced_frequency=lam, ibpa_deg=sigma,
            pitch_axis=AXIS,
        ).coefficients[1, 1]
        for sigma in tf.rotor.ibpa_deg(N)
    ]
)
l = q * c11
A = tf.rotor.influence_coefficients(l)
L0 = tf.rotor.influence_blocks(l)[0]
print(f"w = {omega:.1f} rad/s, lambda = {lam:.4f}, L_0 = {L0:.4f} N m/rad "
      f"({'self-excited' if L0.imag > 0 else 'self-damped'} single blade)")

# the per-IBPA roots of the tuned rotor (travelling-wave formulation)
tw = tf.rotor.travelling_wave_eigenvalues(INERTIA, STIFFNESS, l)
worst = int(np.argmax(tw.s.real))
print(f"tuned: least stable travelling wave sigma = {tf.rotor.ibpa_deg(N)[tw.wave[worst]]:.0f} deg, "
      f"Re s = {tw.s.real[worst]:.3f} 1/s")

fig, ax = plt.subplots(figsize=(8, 6))
print(f"{'eps':>6} {'max Re s':>10} {'unstable':>9} {'centroid':>22} {'predicted':>22}")
for eps, color in zip((0.0, -0.02, -0.05, -0.10), ("C0", "C2", "C1", "C3")):
    pattern = tf.rotor.alternate_mistuning(N, eps)  # 0, eps, 0, eps, ...
    s = tf.rotor.frozen_eigenvalues(np.full(N, INERTIA), tf.rotor.mistune(STIFFNESS, pattern), A)
    centroid = tf.rotor.eigenvalue_centroid(s, N)[0]
    pred = tf.rotor.predict_centroid(INERTIA, STIFFNESS, L0, pattern.mean(), kind="stiffness").centroid[0]
    print(f"{eps:6.2f} {s.real.max():10.4f} {int(np.sum(s.real > 0)):6d}/{N} "
          f"{centroid.real:9.4f}{centroid.imag:+11.3f}i {pred.real:9.4f}{pred.imag:+11.3f}i")
    ax.plot(s.real, s.imag, "o", color=color, ms=4, label=f"alternate stiffness mistuning {eps:+.2f}")
    ax.plot(centroid.real, centroid.imag, "x", color=color, ms=12, mew=2.5)
    ax.plot(pred.real, pred.imag, "s", color=color, ms=10, mfc="none", mew=1.5)
ax.axvline(0.0, color="k", lw=1)
x_lo, x_hi = ax.get_xlim()
ax.axvspan(0.0, max(x_hi, 1.0), color="mistyrose", zorder=0, label="unstable (Re s > 0)")
ax.set_xlim(x_lo, max(x_hi, 1.0))
ax.plot([], [], "kx", ms=10, mew=2, label="centroid (eq. 2.81)")
ax.plot([], [], "ks", ms=9, mfc="none", label="first-order prediction from L_0 (eq. 2.85-2.86)")
ax.set_xlabel("Re s [1/s]")
ax.set_ylabel("Im s [rad/s]")
ax.set_title(f"{N}-blade torsion rotor, M = {MACH}, stagger {STAGGER_DEG:.0f} deg, lambda = {lam:.3f}")
ax.grid(True, alpha=0.4)
ax.legend(fontsize=8, loc="lower left")
out = os.path.join(os.environ.get("TURBOFLUTTER_OUTPUT_DIR", "."), "05_mistuned_rotor.png")
fig.tight_layout()
fig.savefig(out, dpi=120)
print(f"to first order Re of the centroid stays at Im L_0 / (2 I w) = {L0.imag / (2 * INERTIA * omega):.4f} 1/s")
print(f"plot: {out}")
