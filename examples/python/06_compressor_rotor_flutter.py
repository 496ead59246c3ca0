"""p-k flutter eigenvalues of the 24-blade compressor rotor of Table 6.1 (theory chapter 6).

The rotor (NASA/TM-2004-212978 as used in chapter 6): 24 blades, 16926 rpm, chord 0.0254 m,
hub 0.0862 m to tip 0.10778 m, stagger 41.9 -> 47.06 deg, axial inflow Mach 0.495 at 301.67 K and
0.9461 kg/m^3; rotating bending 822 Hz and torsion 1882 Hz.  Ten strips of equal width, each a
LINSUB cascade (Smith's theory) with its own velocity and Mach number from eq. 6.3-6.6.

The theory gives no mode shapes.  This example uses, as an assumption of its own, the first
bending and first torsion mode of a uniform clamped-free blade (hub clamped), whose mass
distribution is the blade's own: a flat titanium plate (4428.785 kg/m^3, 0.26 mm thick, Table 6.1)
with its centre of mass at mid-chord, which is also the pitch axis; the modal masses are
integrated over the strips and the modal stiffnesses set from the reported 822 and 1882 Hz.
Table 6.2 was computed with other (FE) mode shapes, so the comparison below is of trend and
magnitude, and every difference is printed.

Writes ``rotor_damping_vs_ibpa.png`` (damping ratio vs IBPA, Fig. 6.3 style) and
``rotor_root_locus.png`` (complex plane with Table 6.2 overlaid, Fig. 6.4 style).

With ``--rpm-sweep N`` it also sweeps N speeds from 12000 to 22000 rpm (structure held at the
16926-rpm frequencies, the only ones the theory gives; strips rebuilt by eq. 6.3-6.6 at each
speed), reports every zero crossing of Re s and writes ``rotor_stability_map.png`` (slow: about
N times the single-speed run).

Run:  python examples/python/06_compressor_rotor_flutter.py [output_dir] [--rpm-sweep N]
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

# Table 6.1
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

# Table 6.2: IBPA [deg], bending s, torsion s  [1/s]
TABLE_6_2 = np.array([
    (-180, -496.22 + 5399.1j, -1332.8 + 11104j), (-165, -456.86 + 5414j, -1267.7 + 11087j),
    (-150, -412.28 + 5420.2j, -1243.6 + 11125j), (-135, -364.9 + 5417.2j, -1229.8 + 11181j),
    (-120, -316.9 + 5405.7j, -1214.5 + 11245j), (-105, -270.11 + 5386.4j, -1193.4 + 11310j),
    (-90, -226.1 + 5360.6j, -1167.4 + 11373j), (-75, -186.36 + 5329.1j, -1144.1 + 11438j),
    (-60, -152.73 + 5292.9j, -1146 + 11530j), (-45, -128.34 + 5253j, -1095 + 12011j),
    (-30, -119.64 + 5214.7j, -564.63 + 11730j), (-15, -74.735 + 5150.8j, -519.84 + 11610j),
    (0, -146.27 + 5131.9j, -469.13 + 11531j), (15, -182.22 + 5137.3j, -427.54 + 11466j),
    (30, -213.67 + 5156.5j, -397.34 + 11410j), (45, -242.27 + 5190.2j, -379.62 + 11365j),
    (60, -247.71 + 5250.6j, -375.17 + 11331j), (75, -343.62 + 5385j, -384.4 + 11312j),
    (90, -542.93 + 5331.2j, -407.04 + 11309j), (105, -561.52 + 5293.7j, -440.5 + 11330j),
    (120, -566.54 + 5301j, -490.14 + 11400j), (135, -563.3 + 5323.2j, -605.58 + 11517j),
    (150, -550.64 + 5350.4j, -760.12 + 11694j), (165, -528.06 + 5377j, -1063.2 + 11607j),
])


def output_dir(argv):
    args = [a for a in argv[1:] if not a.startswith("--") and not a.isdigit()]
    d = pathlib.Path(args[0] if args else os.environ.get("TURBOFLUTTER_OUTPUT_DIR", "."))
    d.mkdir(parents=True, exist_ok=True)
    return d


def rotor_model(rpm=RPM):
    """The Table 6.1 blade as a BladeModel (cantilever modes, the blade's own mass)."""
    dr = (TIP - HUB) / N_STRIPS
    radius = HUB + (np.arange(N_STRIPS) + 0.5) * dr
    xi = (radius - HUB) / (TIP - HUB)
    stagger = np.linspace(STAGGER_HUB_DEG, STAGGER_TIP_DEG, N_STRIPS)
    shapes = np.zeros((N_STRIPS, 2, 2))
    shapes[:, 0, 0] = fl.cantilever_bending_shape(xi)  # plunge [m] per unit q_1 (1 at the tip)
    shapes[:, 1, 1] = fl.cantilever_torsion_shape(xi)  # pitch [rad] per unit q_2 (1 at the tip)
    strips = fl.rotor_strips(radius=radius, span=np.full(N_STRIPS, dr), chord=CHORD, stagger_deg=stagger,
                             n_blades=N_BLADES, inflow_mach=INFLOW_MACH, temperature=TEMPERATURE,
                             density=DENSITY, rpm=rpm, mode_shapes=shapes, pitch_axis=PITCH_AXIS)
    section = fl.flat_plate_section(RHO_TI, THICKNESS, CHORD, PITCH_AXIS)
    mass = fl.modal_mass(strips, [section] * N_STRIPS)
    omega = 2.0 * np.pi * np.array([F_BENDING, F_TORSION])
    stiffness = np.diag(np.diag(mass) * omega**2)
    return fl.BladeModel(mass=mass, stiffness=stiffness, strips=strips)


def main(argv):
    out = output_dir(argv)
    model = rotor_model()
    print(f"turboflutter {tf.__version__}: Table 6.1 compressor rotor, {N_BLADES} blades, {RPM:g} rpm, "
          f"{N_STRIPS} strips")
    print(f"modal masses (cantilever shapes, flat Ti plate {THICKNESS * 1e3:g} mm): "
          f"bending {model.mass[0, 0]:.4e} kg, torsion {model.mass[1, 1]:.4e} kg m^2")
    print("  strip  radius[m]  V[m/s]   M      s/c    stagger  incidence  lambda_b  lambda_t")
    for j, s in enumerate(model.strips):
        lb = 2 * np.pi * F_BENDING * s.chord / s.velocity
        lt = 2 * np.pi * F_TORSION * s.chord / s.velocity
        print(f"  {j:5d}  {s.radius:.5f}  {s.velocity:7.2f}  {s.mach:.4f}  {s.gap_chord:.4f}  {s.stagger_deg:6.2f}"
              f"   {s.incidence_deg:+6.2f}    {lb:.4f}    {lt:.4f}")

    ibpa = TABLE_6_2[:, 0].real
    t0 = time.perf_counter()
    res = fl.pk(model, ibpa_deg=ibpa, tol=1e-8, threads=2)
    elapsed = time.perf_counter() - t0
    print(f"p-k over {ibpa.size} IBPAs x 2 modes x {N_STRIPS} strips: {elapsed:.2f} s on 2 threads, "
          f"max {res.iterations.max()} eigen-solves per root, all converged: {res.all_converged}")
    if not res.all_converged:
        print("  " + res.message)

    ref = TABLE_6_2[:, 1:]
    print("\n  IBPA    bending s (p-k)        Table 6.2           torsion s (p-k)         Table 6.2")
    for i, s in enumerate(ibpa):
        b, t = res.eigenvalues[i]
        print(f"  {s:5.0f}  {b.real:8.2f}{b.imag:+10.1f}i  {ref[i, 0].real:8.2f}{ref[i, 0].imag:+10.1f}i   "
              f"{t.real:8.2f}{t.imag:+10.1f}i  {ref[i, 1].real:8.2f}{ref[i, 1].imag:+10.1f}i")
    print("\nComparison with Table 6.2 (different mode shapes there: trend and magnitude only):")
    for k, name in enumerate(("bending", "torsion")):
        e, r = res.eigenvalues[:, k], ref[:, k]
        dre = e.real - r.real
        dim = (e.imag - r.imag) / r.imag
        corr = np.corrcoef(e.real, r.real)[0, 1]
        print(f"  {name}: Re s differs by {np.abs(dre).mean():.1f} 1/s on average (max {np.abs(dre).max():.1f} "
              f"at IBPA {ibpa[np.argmax(np.abs(dre))]:g}), Im s by {100 * np.abs(dim).mean():.2f} % "
              f"(max {100 * np.abs(dim).max():.2f} %); correlation of Re s over IBPA {corr:.3f}")
        print(f"           least damped IBPA: {ibpa[np.argmax(e.real)]:g} deg (zeta "
              f"{100 * res.damping_ratio[np.argmax(e.real), k]:.2f} %), Table 6.2: {ibpa[np.argmax(r.real)]:g} deg "
              f"(zeta {100 * (-r.real / np.abs(r)).min():.2f} %)")
    stable = bool((res.eigenvalues.real < 0).all())
    print(f"\nrotor {'stable at every IBPA' if stable else 'UNSTABLE at some IBPA'} at {RPM:g} rpm "
          f"(smallest damping ratio {100 * np.nanmin(res.damping_ratio):.2f} %); Table 6.2 is stable too")

    reference = {"ibpa_deg": ibpa, "eigenvalues": ref}
    p1 = out / "rotor_damping_vs_ibpa.png"
    p2 = out / "rotor_root_locus.png"
    fig = plot.damping_ratio_vs_ibpa(res, mode_labels=["bending", "torsion"], reference=reference,
                                     reference_label="Table 6.2", strips=model,
                                     title="Table 6.1 rotor, 16926 rpm: p-k damping ratio vs IBPA")
    fig.savefig(p1, dpi=120)
    fig = plot.root_locus(res, mode_labels=["bending", "torsion"], reference=reference,
                          reference_label="Table 6.2", annotate_every=3, separate_modes=True)
    fig.suptitle("Table 6.1 rotor, 16926 rpm: eigenvalues (labels: IBPA in deg)")
    fig.savefig(p2, dpi=120)
    print(f"wrote {p1}\nwrote {p2}")

    if "--rpm-sweep" in argv:
        n = int(argv[argv.index("--rpm-sweep") + 1])
        rpm = np.linspace(12000.0, 22000.0, n)
        t0 = time.perf_counter()
        b = fl.flutter_boundary(rotor_model, rpm, ibpa_deg=ibpa, threads=2)
        print(f"rpm sweep, {n} speeds x {ibpa.size} IBPAs: {time.perf_counter() - t0:.1f} s, "
              f"{len(b.crossings)} zero crossings of Re s, converged: {b.converged}")
        for c in b.crossings:
            print(f"  rpm {c.parameter:.1f}  IBPA {c.ibpa_deg:g} deg  mode {c.mode}  {c.frequency_hz:.1f} Hz  "
                  f"{'destabilising' if c.direction > 0 else 'stabilising'}")
        p3 = out / "rotor_stability_map.png"
        plot.stability_map(b.parameter, b.sweep, path=p3, crossings=b.crossings, parameter_label="rpm")
        print(f"wrote {p3}")
    return 0 if res.all_converged and np.isfinite(res.eigenvalues).all() else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
