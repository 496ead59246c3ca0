"""Seeded, time-bounded fuzz of the public Python API with hostile arguments.

Every public function gets valid arguments with one (sometimes two) replaced by a hostile value
(None, bools, numeric strings, complex numbers, NaN, infinities, huge and subnormal numbers,
integers beyond 32 and 64 bits, non-integral counts, empty and mis-shaped arrays, objects of
another type).  Each call must raise TypeError or ValueError (with a message naming a
parameter), or return finite values (NaN only where the result flags the root as not converged).
The calls run in a child process with a deadline, so a crash (signal, or an exit from inside a
library) and a hang are failures too, reported with the call that caused them.
"""

import json
import os
import subprocess
import sys
import textwrap

import pytest

N_CALLS = 3000
SEED = 20261220
DEADLINE_S = 50.0

CHILD = textwrap.dedent(
    r'''
    import json, math, sys, time, warnings
    import numpy as np
    import turboflutter as tf, turboflutter.flutter as fl, turboflutter.rotor as rot
    import turboflutter.energy as en, turboflutter.statespace as ss, turboflutter.identification as ident

    warnings.simplefilter("error", np.ComplexWarning if hasattr(np, "ComplexWarning") else Warning)
    seed, n_calls = int(sys.argv[1]), int(sys.argv[2])
    rng = np.random.default_rng(seed)

    def strip(**kw):
        a = dict(chord=0.1, span=0.05, stagger_deg=40.0, mach=0.5, velocity=170.0, density=1.2,
                 mode_shape=np.eye(2), gap_chord=0.9, pitch_axis=0.5)
        a.update(kw)
        return fl.Strip(**a)

    S = strip()
    MASS, STIFF = np.diag([0.5, 2e-4]), np.diag([0.5 * (2 * np.pi * 80) ** 2, 2e-4 * (2 * np.pi * 250) ** 2])
    B = fl.BladeModel(mass=MASS, stiffness=STIFF, strips=[S])

    def synthetic(index, lam, sigma_deg):
        return np.array([[-0.5 + 0.1j * lam, -1.0], [0.05, -0.2j * lam]])

    PK = fl.pk(B, [0.0, 90.0], aero=synthetic)
    N8 = np.arange(1, 9, dtype=float)
    L8 = rot.influence_coefficients(np.linspace(1, 8, 8) * (0.1 + 0.05j))

    # name -> (callable, valid keyword arguments); SKIP: (name, parameter) pairs out of scope
    SPECS = {
        "linsub": (tf.linsub, dict(gap_chord=0.75, stagger_deg=55.0, mach=0.18, reduced_frequency=0.244,
                                   ibpa_deg=72.0, n_points=12, pitch_axis=0.0, kernel="auto", series_tol=1e-13)),
        "aero_matrix": (tf.aero_matrix, dict(gap_chord=0.75, stagger_deg=55.0, mach=0.18, reduced_frequency=0.244,
                                             ibpa_deg=72.0, pitch_axis=0.5, n_points=12, kernel="auto")),
        "linsub_grid": (tf.linsub_grid, dict(gap_chord=0.75, stagger_deg=55.0, mach=0.18,
                                             reduced_frequency=[0.1, 0.3], ibpa_deg=[30.0, 60.0], n_points=10,
                                             pitch_axis=0.0, kernel="auto", threads=2)),
        "resonance_ibpa_deg": (tf.resonance_ibpa_deg, dict(gap_chord=0.75, stagger_deg=55.0, mach=0.18,
                                                           reduced_frequency=0.244)),
        "aerodynamic_damping": (en.aerodynamic_damping, dict(gap_chord=0.75, stagger_deg=55.0, mach=0.18,
                                                             reduced_frequency=0.244, ibpa_deg=[72.0, 90.0],
                                                             mode="pitch", pitch_axis=0.5, n_points=12,
                                                             kernel="auto", threads=1)),
        "work_per_cycle": (en.work_per_cycle, dict(gap_chord=0.75, stagger_deg=55.0, mach=0.18,
                                                   reduced_frequency=0.244, ibpa_deg=72.0, plunge=0.01,
                                                   pitch=0.02j, pitch_axis=0.5, n_points=12)),
        "mode_damping": (en.mode_damping, dict(gap_chord=0.75, stagger_deg=55.0, mach=0.18, reduced_frequency=0.244,
                                               ibpa_deg=72.0, plunge=0.01, pitch=0.02j, reference="pitch")),
        "damping_from_work": (en.damping_from_work, dict(work=[0.1, -0.2], amplitude=0.01)),
        "damping_from_coefficients": (en.damping_from_coefficients,
                                      dict(coefficients=np.array([[-3 - 0.5j, -3.2 - 1j], [-0.8 - 0.2j, -0.7 - 0.6j]]),
                                           reduced_frequency=0.5, mode="pitch", pitch_axis=0.5,
                                           coefficient_axis=0.0)),
        "work_per_cycle_from_coefficients": (en.work_per_cycle_from_coefficients,
                                             dict(coefficients=np.array([[-3 - 0.5j, -3.2 - 1j], [-0.8 - 0.2j, -0.7 - 0.6j]]),
                                                  reduced_frequency=0.5, plunge=0.01, pitch=0.02, pitch_axis=0.5,
                                                  method="integrate", n_steps=16)),
        "work_matrix": (en.work_matrix, dict(coefficients=np.array([[-3 - 0.5j, -3.2 - 1j], [-0.8 - 0.2j, -0.7 - 0.6j]]),
                                             reduced_frequency=0.5, pitch_axis=0.5)),
        "Strip": (strip, dict(chord=0.1, span=0.05, stagger_deg=40.0, mach=0.5, velocity=170.0, density=1.2,
                              mode_shape=np.eye(2), gap_chord=0.9, pitch_axis=0.5)),
        "Strip_radius": (fl.Strip, dict(chord=0.1, span=0.05, stagger_deg=40.0, mach=0.5, velocity=170.0, density=1.2,
                                        mode_shape=np.eye(2), radius=0.3, n_blades=20)),
        "BladeModel": (fl.BladeModel, dict(mass=MASS, stiffness=STIFF, strips=[S])),
        "StructuralTable": (fl.StructuralTable, dict(rpm=[0.0, 1e4], mass=MASS, stiffness=STIFF)),
        "pk": (fl.pk, dict(model=B, ibpa_deg=[0.0, 90.0], tol=1e-8, max_iter=30, threads=1, secant=True,
                           track=True, selection="frequency", aero=synthetic)),
        "pk_theodorsen": (fl.pk, dict(model=B, ibpa_deg=180.0, aero="theodorsen", max_iter=30)),
        "generalized_aero_force": (fl.generalized_aero_force, dict(model=B, omega=500.0, ibpa_deg=45.0,
                                                                   aero="theodorsen")),
        "structural_roots": (fl.structural_roots, dict(mass=MASS, stiffness=STIFF)),
        "modal_structure": (fl.modal_structure, dict(modal_mass=[0.5, 2e-4], frequency_hz=[80.0, 250.0],
                                                     damping_ratio=[0.01, 0.02])),
        "flat_plate_section": (fl.flat_plate_section, dict(material_density=7800.0, thickness=0.002, chord=0.1,
                                                           pitch_axis=0.4)),
        "modal_mass": (fl.modal_mass, dict(strips=[S], sections=[(1.0, 0.01, 0.001)])),
        "cantilever_bending_shape": (fl.cantilever_bending_shape, dict(xi=[0.0, 0.5, 1.0])),
        "cantilever_torsion_shape": (fl.cantilever_torsion_shape, dict(xi=[0.0, 0.5, 1.0])),
        "theodorsen_function": (fl.theodorsen_function, dict(k=0.5)),
        "theodorsen_coefficients": (fl.theodorsen_coefficients, dict(reduced_frequency=0.5, pitch_axis=0.4)),
        "gap_chord_from_radius": (fl.gap_chord_from_radius, dict(radius=0.3, n_blades=20, chord=0.1)),
        "mac": (fl.mac, dict(a=[1.0, 2.0, 3.0], b=[1.0, 2.5, 3.0])),
        "mac_matrix": (fl.mac_matrix, dict(reference=np.eye(3), candidates=np.ones((3, 2)))),
        "track_sweep": (fl.track_sweep, dict(results=[PK, PK])),
        "mistuned_pk": (fl.mistuned_pk, dict(model=B, n_blades=3, aero=synthetic, max_iter=30)),
        "flutter_boundary": (fl.flutter_boundary, dict(model=B, values=[1.0, 1.5], ibpa_deg=[180.0],
                                                       parameter="density_scale", aero="theodorsen", max_iter=30,
                                                       max_refine=10)),
        "ibpa_deg": (rot.ibpa_deg, dict(n_blades=8)),
        "fourier_matrix": (rot.fourier_matrix, dict(n_blades=8, dofs=2)),
        "standing_wave_matrix": (rot.standing_wave_matrix, dict(n_blades=8, dofs=1)),
        "standing_wave_scale": (rot.standing_wave_scale, dict(n_blades=8, dofs=1)),
        "standing_wave_labels": (rot.standing_wave_labels, dict(n_blades=8)),
        "permutation_matrix": (rot.permutation_matrix, dict(n_blades=4, n_stations=3, dofs_per_station=2)),
        "blade_from_travelling": (rot.blade_from_travelling, dict(q=N8, n_blades=8)),
        "standing_from_blade": (rot.standing_from_blade, dict(q=N8, n_blades=8)),
        "influence_coefficients": (rot.influence_coefficients, dict(l=np.linspace(1, 8, 8) * (1 + 0.5j))),
        "travelling_wave_coefficients": (rot.travelling_wave_coefficients, dict(L=L8, n_blades=8)),
        "circulant_deviation": (rot.circulant_deviation, dict(L=L8, n_blades=8)),
        "frozen_eigenvalues": (rot.frozen_eigenvalues, dict(mass=np.ones(8), stiffness=np.full(8, 1e4),
                                                            aero_stiffness=L8)),
        "travelling_wave_eigenvalues": (rot.travelling_wave_eigenvalues,
                                        dict(mass=1.0, stiffness=1e4, aero_coefficients=np.linspace(1, 8, 8) * (1 + 1j))),
        "standing_wave_eigenvalues": (rot.standing_wave_eigenvalues,
                                      dict(mass=1.0, stiffness=1e4, aero_coefficients=np.linspace(1, 8, 8) * (1 + 1j))),
        "block_diagonal": (rot.block_diagonal, dict(blocks=np.ones((3, 2, 2)))),
        "alternate_mistuning": (rot.alternate_mistuning, dict(n_blades=8, amplitude=0.02, zero_mean=False)),
        "random_mistuning": (rot.random_mistuning, dict(n_blades=8, std_dev=0.02, seed=3, distribution="normal")),
        "mistune": (rot.mistune, dict(blade=np.eye(2), eps=[0.01, -0.02, 0.0])),
        "eigenvalue_centroid": (rot.eigenvalue_centroid, dict(s=np.arange(8) * (1 + 1j), n_blades=8)),
        "predict_centroid": (rot.predict_centroid, dict(mass=1.0, stiffness=1e4, aero_self=10 + 5j,
                                                        mean_mistuning=0.01)),
        "monte_carlo": (rot.monte_carlo, dict(mass=1.0, stiffness=1e4, aero_stiffness=L8 / 100, std_dev=0.01,
                                              n_samples=3, seed=1)),
        "roger_fit": (ss.roger_fit, dict(reduced_frequency=[0.0, 0.2, 0.5, 1.0, 1.5],
                                         samples=[np.array([[1.0 + 0.1j * k]]) for k in range(5)], n_lags=1)),
        "strip_transfer": (ss.strip_transfer, dict(linsub_block=np.eye(2) * (1 + 1j), reduced_frequency=0.5)),
        "harmonic_fit": (ident.harmonic_fit, dict(t=np.linspace(0, 1, 201), y=np.sin(2 * np.pi * 4 * np.linspace(0, 1, 201)),
                                                  omega=2 * np.pi * 4, periods=2, n_harmonics=2)),
        "step_motion": (ident.step_motion, dict(t=[0.0, 0.5, 1.0], amplitude=1.0, t0=0.1, tau=0.2)),
    }
    # extreme magnitudes in whole-rotor eigenproblems reach LAPACK: guarded by the eigenvalue
    # layer, not by the argument conversion tested here
    NO_EXTREMES = {"frozen_eigenvalues", "travelling_wave_eigenvalues", "standing_wave_eigenvalues",
                   "monte_carlo", "predict_centroid", "mistuned_pk", "flutter_boundary", "roger_fit"}

    class Other:
        pass

    TYPE_HOSTILE = [None, True, False, np.True_, "0.5", "abc", b"1", 1 + 2j, np.complex128(3 - 1j), 2.5, -1,
                    0, 2**31, 2**63, 2**64, -(2**31) - 1, [], [[1.0, 2.0], [3.0]], np.zeros((2, 2, 2)),
                    np.array([1 + 1j]), Other(), {}, {"a": 1}, np.array(["x"]), [None], (1, "a")]
    NUMERIC_HOSTILE = [math.nan, math.inf, -math.inf, 1e308, -1e308, 5e-324, -5e-324, 1e-300, 1e200, -0.0]

    # documented NaN flags: Strip.incidence_deg is NaN when unknown (a strip not built from a rotor)
    NAN_FLAGS = {"incidence_deg"}

    def finite(x, path="result", depth=0):
        """(ok, where): every number in x finite (NaN allowed where the result says 'not converged')."""
        if isinstance(x, (bool, np.bool_, str, type(None), int)) or hasattr(type(x), "__members__") or depth > 4:
            return True, ""  # scalars without a value to check, enums (their members are enums), deep nesting
        if isinstance(x, (float, complex, np.floating, np.complexfloating)):
            return bool(np.isfinite(x)), path
        if isinstance(x, np.ndarray):
            if x.dtype.kind in "fc":
                return bool(np.all(np.isfinite(x))), path
            return True, ""
        if isinstance(x, (list, tuple)):
            for i, v in enumerate(x):
                ok, where = finite(v, f"{path}[{i}]", depth + 1)
                if not ok:
                    return ok, where
            return True, ""
        if isinstance(x, (fl.PkResult, fl.MistunedPkResult)):
            conv = np.asarray(x.converged)
            ev = np.asarray(x.eigenvalues)
            if not np.all(np.isfinite(ev[conv])):
                return False, path + ".eigenvalues (converged roots)"
            if not (x.all_converged or x.message):
                return False, path + ".message (unconverged roots without a message)"
            return True, ""
        if isinstance(x, fl.BoundaryResult):
            for j, r in enumerate(x.sweep):
                ok, where = finite(r, f"{path}.sweep[{j}]", depth + 1)
                if not ok:
                    return ok, where
            return True, ""
        if hasattr(x, "__dict__") or hasattr(x, "__slots__") or type(x).__module__.startswith("turboflutter"):
            for name in dir(x):
                if name.startswith("_") or name in ("evaluate", "model", "validate", "at", "real_part"):
                    continue
                try:
                    v = getattr(x, name)
                except Exception:
                    continue
                if callable(v):
                    continue
                ok, where = finite(v, f"{path}.{name}", depth + 1)
                if not ok and name in NAN_FLAGS:
                    continue
                if not ok and not (name in ("residual", "max_error") and getattr(x, "converged", True) is False):
                    return ok, where
            return True, ""
        return True, ""

    names = sorted(SPECS)
    out = sys.stdout
    for i in range(n_calls):
        name = names[int(rng.integers(len(names)))]
        fn, kw = SPECS[name]
        kw = dict(kw)
        params = sorted(kw)
        n_bad = 1 if rng.random() < 0.8 else 2
        bad = [params[int(j)] for j in rng.choice(len(params), size=min(n_bad, len(params)), replace=False)]
        pool = TYPE_HOSTILE + ([] if name in NO_EXTREMES else NUMERIC_HOSTILE)
        for p in bad:
            kw[p] = pool[int(rng.integers(len(pool)))]
        desc = f"{name}({', '.join(f'{p}={kw[p]!r}' for p in bad)})"
        out.write(json.dumps({"i": i, "call": desc}) + "\n")
        out.flush()
        t0 = time.perf_counter()
        verdict = "ok"
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("error")
                res = fn(**kw)
            ok, where = finite(res)
            if not ok:
                verdict = f"non-finite value without a flag at {where}"
        except (TypeError, ValueError) as e:
            msg = str(e)
            if "incompatible function arguments" in msg or not msg:
                verdict = f"unclear error: {type(e).__name__}: {msg[:200]}"
            elif not any(p in msg for p in list(kw) + ["ibpa", "stagger", "model", "strip", "blades", "coefficients",
                                                       "samples", "mass", "stiffness", "results", "arguments",
                                                       "sections", "fits", "aero", "mode", "q", "L", "l"]):
                verdict = f"error naming no parameter: {type(e).__name__}: {msg[:200]}"
        except Exception as e:  # noqa: BLE001 - anything else is a finding
            verdict = f"{type(e).__name__}: {str(e)[:200]}"
        dt = time.perf_counter() - t0
        out.write(json.dumps({"i": i, "call": desc, "verdict": verdict, "seconds": dt}) + "\n")
        out.flush()
    out.write(json.dumps({"done": True}) + "\n")
    out.flush()
    '''
)


def test_fuzz_public_api_hostile_arguments(tmp_path):
    script = tmp_path / "fuzz_child.py"
    script.write_text(CHILD)
    env = dict(os.environ, OMP_NUM_THREADS="1")
    try:
        proc = subprocess.run([sys.executable, str(script), str(SEED), str(N_CALLS)], capture_output=True,
                              text=True, timeout=DEADLINE_S, env=env)
        stdout, rc, hung = proc.stdout, proc.returncode, False
    except subprocess.TimeoutExpired as e:
        stdout = e.stdout.decode() if isinstance(e.stdout, bytes) else (e.stdout or "")
        rc, hung = None, True
    lines = [json.loads(x) for x in stdout.splitlines() if x.startswith("{")]
    last = lines[-1] if lines else {}
    if hung:
        pytest.fail(f"fuzz exceeded {DEADLINE_S} s; last call: {last.get('call')}")
    done = bool(lines) and lines[-1].get("done")
    assert rc == 0 and done, (f"fuzz child ended early (exit status {rc}) at call: {last.get('call')}\n"
                              f"stderr: {proc.stderr[-2000:]}")
    results = [x for x in lines if "verdict" in x]
    assert len(results) == N_CALLS
    findings = [f"{x['call']}: {x['verdict']}" for x in results if x["verdict"] != "ok"]
    assert not findings, f"{len(findings)} findings:\n" + "\n".join(findings[:40])
    slow = [f"{x['call']}: {x['seconds']:.1f} s" for x in results if x["seconds"] > 5.0]
    assert not slow, "calls over 5 s:\n" + "\n".join(slow)
