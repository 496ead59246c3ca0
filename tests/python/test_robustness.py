"""Hostile input and hard corners (issue 19 items 1, 2, 4; the interrupt contract; caller-sized
limits) and sweeps that keep going (issue 15).  The reproducers that used to kill the interpreter
(a segmentation fault; LAPACK's xerbla exiting with status 0) or hang run in a subprocess, so that
a regression fails this test instead of ending the test run."""

import os
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

import turboflutter.flutter as fl
import turboflutter.rotor as rot

from test_flutter import rotor_blade_with_table
from test_validation import blade
import turboflutter.statespace as ss

HEADER = textwrap.dedent("""
    import numpy as np, turboflutter as tf, turboflutter.flutter as fl, turboflutter.rotor as rot
    def blade(rho=1.2, n=1):
        s = fl.Strip(chord=0.1, span=0.05, stagger_deg=40.0, mach=0.5, velocity=170.0, density=rho,
                     mode_shape=np.eye(2), gap_chord=0.9, pitch_axis=0.5)
        m = np.diag([0.5, 2e-4]); k = np.diag(m.diagonal() * (2*np.pi*np.array([80.0, 250.0]))**2)
        return fl.BladeModel(mass=m, stiffness=k, strips=[s]*n)
""")


def run_script(body, timeout=120):
    """Run HEADER + body in a fresh interpreter; returns the CompletedProcess."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(p for p in sys.path if p)
    return subprocess.run([sys.executable, "-c", HEADER + textwrap.dedent(body)], capture_output=True, text=True,
                          timeout=timeout, env=env)


def expect_value_error(call, *names, parameter=None):
    """The subprocess must print 'VALUE_ERROR: <message>' (a ValueError, not an exit from LAPACK);
    every name must be in the message, and `parameter` (when given) the error's .parameter."""
    r = run_script(f"""
        try:
            {call}
        except ValueError as e:
            print("PARAMETER:", getattr(e, "parameter", None))
            print("VALUE_ERROR:", str(e).replace(chr(10), " "))
        else:
            print("NO_ERROR")
        """, timeout=60)
    assert r.returncode == 0, r.stderr
    assert "On entry to" not in r.stdout + r.stderr
    assert "VALUE_ERROR:" in r.stdout, r.stdout + r.stderr
    msg = r.stdout.split("VALUE_ERROR:", 1)[1]
    for name in names:
        assert name in msg, msg
    if parameter is not None:
        assert f"PARAMETER: {parameter}\n" in r.stdout, r.stdout
    return msg


# ---- item 1: flutter_boundary where a root stops converging (was exit 139) ----------------------

@pytest.mark.parametrize("call", [
    'fl.flutter_boundary(blade(), [1.0, 100.0], [0.0], parameter="density_scale")',
    'fl.flutter_boundary(lambda v: blade(1.2*v), [1.0, 100.0], [0.0])',
])
def test_boundary_where_a_root_goes_non_oscillatory_does_not_crash(call):
    r = run_script(f"""
        b = {call}
        conv = np.array([s.converged for s in b.sweep])
        # every root either converged with a finite eigenvalue, or flagged
        for s in b.sweep:
            assert np.all(np.isfinite(s.eigenvalues[s.converged]))
            assert all(m for m, c in zip(np.ravel(s.messages), np.ravel(s.converged)) if not c)
        for c in b.crossings:
            assert c.bracket[0] <= c.parameter <= c.bracket[1]
            assert c.converged or (c.message and not b.converged)
        print("OK", b.converged, len(b.crossings))
        """)
    assert r.returncode == 0, f"exit {r.returncode}: {r.stderr[-2000:]}"
    assert r.stdout.startswith("OK"), r.stdout + r.stderr


# ---- item 2: derived quantities checked before LAPACK / Eigen ----------------------------------

def test_standing_wave_tiny_mass_is_a_value_error():
    # the mass is to blame (1e4 is in range; 1e4 / 1e-306 is not)
    expect_value_error("rot.standing_wave_eigenvalues(1e-306, 1e4, np.arange(8)*(1+1j))", "mass_blade",
                       "stiffness_blade", parameter="mass_blade")


def test_monte_carlo_overflowing_stiffness_is_a_value_error():
    # the stiffness is to blame (beyond 1e300 before any scaling by the mass)
    expect_value_error("rot.monte_carlo(1.0, 1.7e308, np.zeros((8, 8)), 0.5, 3)", "stiffness_blade", "mass_blade",
                       parameter="stiffness_blade")


def test_frozen_eigenvalues_denormal_mass_is_a_value_error():
    expect_value_error("rot.frozen_eigenvalues(np.full(8, 5e-324), np.full(8, 1e4), "
                       "rot.influence_coefficients(np.linspace(1, 8, 8)*(1+0.5j)))", "mass", parameter="mass")


def test_frozen_eigenvalues_huge_aero_does_not_hang():
    # used to hang in the balancing loop
    msg = expect_value_error("rot.frozen_eigenvalues(np.ones(8), np.full(8, 1e4), np.full((8, 8), 1.7e308+0j))",
                             "aero_stiffness")
    assert "rescale" in msg


def test_travelling_wave_tiny_mass_no_nan_flagged_converged():
    r = run_script("""
        try:
            w = rot.travelling_wave_eigenvalues(1e-306, 1e4, np.arange(8)*(1+1j))
        except ValueError as e:
            print("VALUE_ERROR:", e)
        else:
            bad = ~np.isfinite(w.s)
            print("FLAGS", bool(np.any(bad)), bool(w.converged))
            assert not (np.any(bad) and w.converged)
        """, timeout=60)
    assert r.returncode == 0, r.stderr
    assert "VALUE_ERROR:" in r.stdout and "mass_blade" in r.stdout, r.stdout + r.stderr


def test_eigensolver_range_keeps_ordinary_scalings():
    # the range check must not refuse small or large but representable systems: a 1-DOF rotor
    # with w^2 = k/m = 1e-200 and 1e200 still gives s = i sqrt(k/m) (aero zero)
    for k in (1e-200, 1e200):
        s = rot.frozen_eigenvalues(np.ones(4), np.full(4, k), np.zeros((4, 4), complex))
        np.testing.assert_allclose(s.imag, np.sqrt(k), rtol=1e-12)
        np.testing.assert_allclose(s.real, 0.0, atol=1e-12 * np.sqrt(k))


# ---- item 4: misleading results ------------------------------------------------------------------

def roger_samples():
    lam = np.array([0.0, 0.1, 0.3, 0.6, 1.0])
    H = [np.array([[1.0 + 0.5j * l - 0.2 * l * l + 0.3 / (0.4 + 1j * l)]]) for l in lam]
    return lam, H


def test_roger_fit_huge_zero_weight_is_refused():
    lam, H = roger_samples()
    with pytest.raises(ValueError, match=r"zero_weight.*\[1, 1e6\]"):
        ss.roger_fit(lam, H, zero_weight=1e300)
    fit = ss.roger_fit(lam, H, zero_weight=1e6)  # the largest accepted weight: finite, honest
    assert np.isfinite(fit.residual)
    assert fit.converged


def test_boundary_unrefined_crossing_is_not_reported_at_a_bracket_end():
    # two strips over density scale 10..30 used to report critical_parameter = 10, a bracket end
    # where max Re s is -16; every unconverged crossing is now an estimate strictly inside its
    # bracket, with no root, and the critical parameter says whether it is refined
    b = fl.flutter_boundary(blade(n=2), [10.0, 30.0], [-90.0, 135.0], parameter="density_scale")
    assert b.crossings
    for c in b.crossings:
        if c.converged:
            assert abs(c.eigenvalue.real) <= 1e-6 * abs(c.eigenvalue)
        else:
            assert c.bracket[0] < c.parameter < c.bracket[1]
            assert np.isnan(c.eigenvalue.real) and "bracket" in c.message
    crit = [c for c in b.crossings if c.direction > 0 and c.parameter == b.critical_parameter]
    assert crit and b.critical_converged == crit[0].converged
    assert b.critical_parameter != 10.0


def test_unconverged_pk_roots_are_nan_and_flagged():
    # PkResult documents NaN for an unconverged root (not its last iterate), with a message that
    # keeps the last iterate; max_iter = 1 cannot converge (the first solve only measures the
    # distance from the structural start)
    r = fl.pk(blade(), [0.0, 90.0], max_iter=1, aero="theodorsen")
    assert not r.all_converged and not np.any(r.converged)
    assert np.all(np.isnan(r.eigenvalues)) and np.all(np.isnan(r.frequency_hz))
    assert np.all(np.isnan(r.damping_ratio)) and np.all(np.isnan(r.eigenvectors))
    assert np.all(np.isnan(r.reduced_frequency))
    assert np.all(np.isfinite(r.residual)) and np.all(r.iterations == 1)
    msgs = [str(m) for m in np.ravel(np.array(r.messages, dtype=object))]
    assert all("max_iter = 1" in m and "last iterate" in m for m in msgs), msgs
    # the same model with the default budget converges: NaN marks the budget, not the model
    ok = fl.pk(blade(), [0.0, 90.0], aero="theodorsen")
    assert ok.all_converged and np.all(np.isfinite(ok.eigenvalues))


# ---- issue 15: a boundary sweep keeps going -------------------------------------------------------

def test_boundary_point_outside_the_structural_table_is_flagged_others_computed():
    blade_r = rotor_blade_with_table()[0]  # structural table over 10000-20000 rpm
    values = [11000.0, 15000.0, 19000.0, 21000.0]  # 21000 rpm is outside the table
    b = fl.flutter_boundary(blade_r, values, ibpa_deg=[0.0, 90.0], parameter="rpm", aero="theodorsen")
    assert b.point_failed.tolist() == [False, False, False, True]
    assert "21000" in b.point_messages[3] and "rpm" in b.point_messages[3]
    assert not b.converged and "sweep point 3 failed" in b.message
    assert np.all(np.isnan(b.sweep[3].eigenvalues)) and not np.any(b.sweep[3].converged)
    for j in range(3):  # the others equal independent p-k solves at those rpm
        ref = fl.pk(blade_r.model(rpm=values[j]), [0.0, 90.0], aero="theodorsen")
        assert b.sweep[j].all_converged
        np.testing.assert_allclose(np.sort_complex(b.sweep[j].eigenvalues.ravel()),
                                   np.sort_complex(ref.eigenvalues.ravel()), rtol=1e-6)


def test_boundary_message_is_bounded():
    def builder(v):
        if v > 2.5:
            raise ValueError(f"no model at {v}")
        return blade()

    b = fl.flutter_boundary(builder, np.arange(1.0, 31.0), [0.0], aero="theodorsen")
    assert int(np.sum(b.point_failed)) == 28
    lines = b.message.splitlines()
    assert len(lines) == 11 and "and 18 more failed sweep points (28 in all)" in lines[-1]
    assert all("\n" not in m for m in b.point_messages)


# ---- caller-sized limits ----------------------------------------------------------------------------

def test_caller_sized_limits():
    with pytest.raises(ValueError, match=r"n_samples \* n_blades"):
        rot.monte_carlo(1.0, 1e4, np.zeros((8, 8), complex), 0.01, 20_000_000)
    with pytest.raises(ValueError, match="values"):
        fl.flutter_boundary(blade(), np.linspace(1.0, 2.0, 100_001), [0.0], parameter="density_scale",
                            aero="theodorsen")


# ---- Ctrl-C: KeyboardInterrupt promptly -------------------------------------------------------------

INTERRUPT_BODY = {
    "boundary": """
        vals = np.linspace(1.0, 3.0, 4000)
        call = lambda: fl.flutter_boundary(blade(), vals, np.arange(0.0, 360.0, 30.0), parameter="density_scale",
                                           threads={threads})
        """,
    "monte_carlo": """
        A = rot.influence_coefficients(np.linspace(1, 64, 64)*(1+0.5j))
        call = lambda: rot.monte_carlo(1.0, 1e4, A, 0.05, 200_000, threads={threads})
        """,
}


@pytest.mark.parametrize("work", sorted(INTERRUPT_BODY))
@pytest.mark.parametrize("threads", [1, 2])
def test_sigint_interrupts_long_work_promptly(work, threads):
    body = textwrap.dedent(INTERRUPT_BODY[work].format(threads=threads)) + textwrap.dedent("""
        import signal, sys, time
        # Ctrl-C as on a terminal (a test runner started in the background ignores SIGINT, and a child
        # process inherits that)
        signal.signal(signal.SIGINT, signal.default_int_handler)
        print("START", flush=True)
        t0 = time.monotonic()
        try:
            call()
            print("FINISHED", flush=True)
        except KeyboardInterrupt:
            print("INTERRUPTED %.3f" % (time.monotonic() - t0), flush=True)
        # the library works again after an interruption
        r = fl.pk(blade(), [0.0], aero="theodorsen")
        print("AFTER", r.all_converged, flush=True)
        """)
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(p for p in sys.path if p)
    p = subprocess.Popen([sys.executable, "-c", HEADER + textwrap.dedent(body)], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, env=env)
    try:
        assert p.stdout.readline().strip() == "START"
        time.sleep(1.0)  # inside the C++ work
        t_sig = time.monotonic()
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=30)
        elapsed = time.monotonic() - t_sig
    finally:
        if p.poll() is None:
            p.kill()
            p.communicate()
    assert p.returncode == 0, err
    assert "INTERRUPTED" in out, out + err
    assert "AFTER True" in out, out + err
    # promptly: well under the work's own duration (minutes); generous for a loaded 2-vCPU machine
    assert elapsed < 10.0, elapsed


# ---- state space: no inf returned as a response ------------------------------------------------

def test_free_response_of_a_growing_model_names_the_time_where_it_overflows():
    # one mode m q'' + c q' + k q = 0 with c < 0 (structural damping of any sign is accepted):
    # q(t) = exp(g t) cos(w t) - (g / w) exp(g t) sin(w t) from q(0) = 1, q'(0) = 0, with
    # g = -c / (2 m), w = sqrt(k / m - g^2)
    m, c, k = 1.0, -2.0, 400.0
    s = fl.Strip(chord=0.1, span=0.05, stagger_deg=40.0, mach=0.5, velocity=170.0, density=1.2,
                 mode_shape=np.eye(2)[:, :1], gap_chord=0.9, pitch_axis=0.5)
    model = fl.BladeModel(mass=[[m]], stiffness=[[k]], damping=[[c]], strips=[s])
    fits = ss.fit_strips(model, 0.0, np.linspace(0.05, 1.0, 5), n_lags=0, aero="none")
    sm = ss.state_space(model, fits)
    g, w = -c / (2 * m), np.sqrt(k / m - (c / (2 * m)) ** 2)
    t = np.linspace(0.0, 2.0, 9)
    q = ss.free_response(sm, [1.0, 0.0], t)
    exact = np.exp(g * t) * (np.cos(w * t) - g / w * np.sin(w * t))
    np.testing.assert_allclose(q[0], exact, rtol=1e-9, atol=1e-9 * np.exp(g * t).max())
    # exp(g t) overflows near t = 710: refused, the time named
    with pytest.raises(ValueError, match=r"times\[2\].*overflow"):
        ss.free_response(sm, [1.0, 0.0], [0.0, 1.0, 1000.0])


def test_boundary_eight_ibpas_two_strips_is_honest():
    # the third reproducer of item 1 (two strips, density scale 10..30, eight IBPAs)
    b = fl.flutter_boundary(blade(n=2), [10.0, 30.0], np.arange(-180.0, 180.0, 45.0), parameter="density_scale")
    for s in b.sweep:
        assert np.all(np.isfinite(s.eigenvalues[s.converged]))
        assert np.all(np.isnan(s.eigenvalues[~s.converged]))
    for c in b.crossings:
        assert c.bracket[0] <= c.parameter <= c.bracket[1]
        if c.converged:
            assert abs(c.eigenvalue.real) <= 1e-6 * abs(c.eigenvalue)
        else:
            assert c.bracket[0] < c.parameter < c.bracket[1] and np.isnan(c.frequency_hz)
    assert b.critical_parameter > 10.0 and not b.converged
