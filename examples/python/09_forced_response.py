"""Forced response of the Table 6.1 compressor rotor to the wakes of an upstream stator row.

The 24-blade rotor of Table 6.1 (theory chapter 6; the model of example 06: ten LINSUB strips
from eq. 6.3-6.6, cantilever bending and torsion modes at 822 and 1882 Hz, speed-independent as
the theory tabulates one speed only) runs behind an upstream row of 7 stator vanes (an
assumption of this example).  Their wakes are fixed in the stationary frame, so the rotor sees
engine order EO = 7: frequency 7 rpm / 60 and IBPA = rotation 360 * 7 / 24 deg.

1. Campbell diagram over 12000-22000 rpm with EO 3 and EO 7 and their crossings, with the p-k
   damping ratio of the crossing mode at that speed (``resonance_crossings``).
2. At the EO 7 crossing (torsion), the wake as an incoming vorticity wave: a velocity defect of
   5 % of the axial inflow velocity, whose component normal to each strip's chord is
   ``w_m = 0.05 V_x sin(stagger_m)`` (radial wakes: in phase on every strip at the leading edge).
3. Tuned and mistuned (2 % standard deviation of the blade stiffnesses, seeded) responses over the
   resonance, the amplification factor, and a Monte Carlo of it against Whitehead's bound.

Writes ``forced_campbell.png``, ``forced_response_tuned.png``, ``forced_response_mistuned.png``
and ``forced_amplification.png``.

Run:  python examples/python/09_forced_response.py [output_dir]
(default: ``$TURBOFLUTTER_OUTPUT_DIR``, else the current directory)
"""

import os
import pathlib
import sys
import time

import numpy as np

import turboflutter as tf
import turboflutter.flutter as fl
from turboflutter import plot

# Table 6.1 (as in example 06)
N_BLADES = 24
RPM = 16926.0
HUB, TIP = 0.0862, 0.10778
CHORD = 0.0254
STAGGER_HUB_DEG, STAGGER_TIP_DEG = 41.9, 47.06
INFLOW_MACH, TEMPERATURE, DENSITY = 0.495, 301.67, 0.9461
RHO_TI, THICKNESS = 4428.785, 0.00026
F_BENDING, F_TORSION = 822.0, 1882.0
N_STRIPS = 10
PITCH_AXIS = 0.5
# this example's assumptions
N_VANES = 7            # upstream stator vanes -> engine order 7
WAKE_DEFECT = 0.05     # wake velocity defect / axial inflow velocity
MISTUNING_STD = 0.02   # standard deviation of the blade stiffness mistuning


def output_dir(argv):
    d = pathlib.Path(argv[1] if len(argv) > 1 else os.environ.get("TURBOFLUTTER_OUTPUT_DIR", "."))
    d.mkdir(parents=True, exist_ok=True)
    return d


def rotor_kwargs(rpm=RPM):
    dr = (TIP - HUB) / N_STRIPS
    radius = HUB + (np.arange(N_STRIPS) + 0.5) * dr
    xi = (radius - HUB) / (TIP - HUB)
    shapes = np.zeros((N_STRIPS, 2, 2))
    shapes[:, 0, 0] = fl.cantilever_bending_shape(xi)
    shapes[:, 1, 1] = fl.cantilever_torsion_shape(xi)
    return dict(radius=radius, span=np.full(N_STRIPS, dr), chord=CHORD,
                stagger_deg=np.linspace(STAGGER_HUB_DEG, STAGGER_TIP_DEG, N_STRIPS), n_blades=N_BLADES,
                inflow_mach=INFLOW_MACH, temperature=TEMPERATURE, density=DENSITY, rpm=rpm, mode_shapes=shapes,
                pitch_axis=PITCH_AXIS)


def rotor_blade():
    """The Table 6.1 blade as a RotorBlade: strips rebuilt at each speed, structure speed-independent."""
    kw = rotor_kwargs()
    strips = fl.rotor_strips(**kw)
    mass = fl.modal_mass(strips, [fl.flat_plate_section(RHO_TI, THICKNESS, CHORD, PITCH_AXIS)] * N_STRIPS)
    stiffness = np.diag(np.diag(mass) * (2 * np.pi * np.array([F_BENDING, F_TORSION])) ** 2)
    return fl.RotorBlade(fl.StructuralTable([0.0], mass, stiffness), **kw)


def wake(model):
    """Vorticity-wave amplitude per strip [m/s]: the normal component of an axial velocity defect."""
    a = np.sqrt(1.4 * 287.0 * TEMPERATURE)
    vx = INFLOW_MACH * a
    return np.array([WAKE_DEFECT * vx * np.sin(np.deg2rad(s.stagger_deg)) for s in model.strips], dtype=complex)


def main(argv):
    out = output_dir(argv)
    blade = rotor_blade()
    print(f"turboflutter {tf.__version__}: Table 6.1 rotor ({N_BLADES} blades) behind {N_VANES} stator vanes; "
          f"sparse solves available: {tf.forced.sparse_available()}")

    # 1. Campbell diagram and crossings (p-k damping at each crossing, tuned resonant response)
    rpm = np.linspace(12000.0, 22000.0, 41)
    w0 = wake(blade.model())
    t0 = time.perf_counter()
    camp = tf.forced.resonance_crossings(blade, rpm, [3, N_VANES], vorticity=w0, response_points=101)
    print(f"Campbell diagram {rpm[0]:g}-{rpm[-1]:g} rpm, EO 3 and {N_VANES}: {len(camp.crossings)} crossings "
          f"({time.perf_counter() - t0:.2f} s), rotation {camp.rotation:+d}")
    for c in camp.crossings:
        print(f"  mode {c.mode} x EO {c.engine_order}: {c.rpm:8.1f} rpm, {c.frequency_hz:7.1f} Hz, ND {c.nodal_diameter:+d}"
              f" (IBPA {c.ibpa_deg:+7.2f} deg), damping ratio {100 * c.damping_ratio:.3f} %, peak |q| "
              f"{c.peak_amplitude:.3e} at {c.peak_frequency_hz:.1f} Hz {c.message}")
    plot.campbell_diagram(camp, path=out / "forced_campbell.png", mode_labels=["1st bending", "1st torsion"])
    (x,) = [c for c in camp.crossings if c.engine_order == N_VANES]
    if not x.converged:
        print("the p-k root at the EO 7 crossing did not converge: " + x.message)
        return 1

    # 2. tuned response over the resonance at the crossing speed (aerodynamics of that speed)
    model = blade.model(x.rpm)
    w = wake(model)
    f_res = x.eigenvalue.imag / (2 * np.pi)
    band = min(max(4 * x.damping_ratio, 0.01), 0.25) * f_res  # +-4 damping ratios, at most +-25 %
    f = np.linspace(f_res - band, f_res + band, 401)
    t0 = time.perf_counter()
    tuned = tf.forced.response(model, f, N_BLADES, engine_order=N_VANES, vorticity=w)
    print(f"\ntuned response at {x.rpm:.1f} rpm, {f.size} frequencies {f[0]:.1f}-{f[-1]:.1f} Hz: "
          f"{1e3 * (time.perf_counter() - t0):.1f} ms; IBPA {tuned.ibpa_deg:+.2f} deg")
    for k, name in enumerate(("bending", "torsion")):
        print(f"  {name:8s} peak |q| {tuned.peak_amplitude[0, k]:.4e} at {tuned.peak_frequency_hz[0, k]:.2f} Hz, "
              f"phase {tuned.peak_phase_deg[0, k]:+.1f} deg; tuned p-k damping ratio "
              f"{100 * tuned.tuned_damping_ratio[k]:.3f} %")
    tip_pitch = np.abs(tuned.strip_motion[:, 0, -1, 1]).max()
    print(f"  largest tip pitch amplitude {np.rad2deg(tip_pitch):.4f} deg")
    plot.forced_response(tuned, mode=1, blades=[0], path=out / "forced_response_tuned.png")

    # 3. mistuned: 2 % stiffness mistuning, all blades coupled (dense) and 3 neighbours (sparse)
    eps = MISTUNING_STD * np.random.default_rng(2026).standard_normal(N_BLADES)
    t0 = time.perf_counter()
    mis = tf.forced.response(model, f, N_BLADES, engine_order=N_VANES, vorticity=w, stiffness_mistuning=eps)
    t_dense = time.perf_counter() - t0
    af = tf.forced.amplification_factor(mis, tuned)
    print(f"\nmistuned ({100 * MISTUNING_STD:g} % std): {t_dense:.2f} s ({mis.solver_used}), residual {mis.residual:.1e}; "
          f"amplification factor {af:.3f} (Whitehead bound {tf.forced.whitehead_bound(N_BLADES):.3f}); per mode "
          f"{np.array2string(tf.forced.amplification_factor_per_mode(mis, tuned), precision=3)}")
    worst = int(np.argmax(mis.peak_amplitude[:, 1]))
    print(f"  worst blade {worst} (d = {eps[worst]:+.4f}): torsion peak {mis.peak_amplitude[worst, 1]:.4e} at "
          f"{mis.peak_frequency_hz[worst, 1]:.2f} Hz")
    if tf.forced.sparse_available():
        sp = tf.forced.response(model, f, N_BLADES, engine_order=N_VANES, vorticity=w, stiffness_mistuning=eps,
                                coupling_neighbours=3)
        dev = np.abs(sp.modal_amplitude - mis.modal_amplitude).max() / np.abs(mis.modal_amplitude).max()
        print(f"  k = 3 neighbours ({sp.solver_used}): dropped coupling {100 * sp.coupling_dropped:.2f} %, "
              f"largest amplitude change {100 * dev:.2f} % of the peak")
    plot.forced_response(mis, mode=1, tuned=tuned, path=out / "forced_response_mistuned.png")

    # Monte Carlo of the amplification factor (seeded; independent of the thread count)
    t0 = time.perf_counter()
    mc = tf.forced.amplification_monte_carlo(model, f[::4], N_BLADES, std_dev=[0.005, 0.02], engine_order=N_VANES,
                                             vorticity=w, n_samples=40, seed=1, threads=2)
    print(f"\nMonte Carlo, 40 samples x 2 std devs on {f[::4].size} frequencies: {time.perf_counter() - t0:.2f} s")
    for s, m, mx in zip(mc.std_dev, mc.mean, mc.max):
        print(f"  std {100 * s:.1f} %: mean {m:.3f}, max {mx:.3f} (bound {mc.whitehead_bound:.3f})")
    plot.amplification_histogram(mc.amplification, N_BLADES, labels=[f"std {100 * s:.1f} %" for s in mc.std_dev],
                                 path=out / "forced_amplification.png")
    ok = bool(np.all(mc.amplification >= 1.0 - 1e-12) and np.all(mc.amplification <= mc.whitehead_bound))
    print("every amplification factor within [1, Whitehead's bound]: " + ("yes" if ok else "NO"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
