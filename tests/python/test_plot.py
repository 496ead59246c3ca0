"""Tests of turboflutter.plot: every IBPA given is drawn (wrapped, or against the nodal diameter),
failed roots are marked, acoustic resonances of the strips are marked."""

from types import SimpleNamespace

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

import turboflutter as tf  # noqa: E402
import turboflutter.flutter as fl  # noqa: E402
from turboflutter import plot  # noqa: E402


def _wrap(x):
    """(-180, 180], written out independently of the module."""
    x = np.asarray(x, dtype=float) % 360.0
    return np.where(x > 180.0, x - 360.0, x)


def _result(ibpa, P=2, nan_at=(), loose_at=(), M=1, lam=0.5):
    ibpa = np.asarray(ibpa, dtype=float)
    n = ibpa.size
    zeta = 0.01 + 0.005 * np.cos(np.deg2rad(ibpa))[:, None] * np.arange(1, P + 1)
    ev = -zeta * 1000.0 + 1j * 1000.0
    conv = np.ones((n, P), dtype=bool)
    for i, k in nan_at:
        zeta[i, k] = np.nan
        ev[i, k] = np.nan
        conv[i, k] = False
    for i, k in loose_at:
        conv[i, k] = False
    return SimpleNamespace(ibpa_deg=ibpa, damping_ratio=zeta, eigenvalues=ev, converged=conv,
                           reduced_frequency=np.full((n, P, M), lam))


def _points(ax, label):
    """x data of every marker line of one mode (filled, open and failed)."""
    xs = []
    for ln in ax.get_lines():
        lab = ln.get_label()
        if lab.startswith(label + " (p-k)") or lab.startswith(label + ": not converged") or \
                lab.startswith(label + ": failed"):
            xs.extend(np.asarray(ln.get_xdata(), dtype=float).tolist())
    return np.sort(xs)


def _vlines(ax):
    return sorted(float(ln.get_xdata()[0]) for ln in ax.get_lines()
                  if ln.get_linestyle() == "--" and len(ln.get_xdata()) == 2
                  and ln.get_xdata()[0] == ln.get_xdata()[1])


@pytest.mark.parametrize("ibpa", [np.arange(0.0, 360.0, 15.0), np.array([-540.0, 190.0, 720.0, 30.0, -180.0, 180.0])])
def test_damping_ratio_vs_ibpa_draws_every_ibpa(ibpa):
    r = _result(ibpa, nan_at=[(1, 0)], loose_at=[(2, 1)])
    fig = plot.damping_ratio_vs_ibpa(r, mode_labels=["b", "t"])
    ax = fig.axes[0]
    for lab in ("b", "t"):
        np.testing.assert_allclose(_points(ax, lab), np.sort(_wrap(ibpa)), atol=1e-12)
    assert any(ln.get_label() == "b: failed (1)" for ln in ax.get_lines())
    assert any(ln.get_label() == "t: not converged (1)" for ln in ax.get_lines())
    lo, hi = ax.get_xlim()
    assert lo <= -180.0 + 1e-9 and hi >= 180.0 - 1e-9
    assert np.all((_points(ax, "b") > -180.0) & (_points(ax, "b") <= 180.0))
    # the 0-360 axis
    fig = plot.damping_ratio_vs_ibpa(r, mode_labels=["b", "t"], ibpa_range="positive")
    ax = fig.axes[0]
    np.testing.assert_allclose(_points(ax, "t"), np.sort(np.asarray(ibpa) % 360.0), atol=1e-12)
    assert ax.get_xlim() == (0.0, 360.0)


def test_against_nodal_diameter():
    N = 24
    ibpa = 360.0 * np.arange(N) / N
    fig = plot.damping_ratio_vs_ibpa(_result(ibpa), xaxis="nodal_diameter", n_blades=N)
    ax = fig.axes[0]
    nd = _wrap(ibpa) * N / 360.0
    np.testing.assert_allclose(_points(ax, "mode 0"), np.sort(nd), atol=1e-12)
    np.testing.assert_allclose(np.sort(nd), np.arange(-11, 13), atol=1e-12)   # integers, -11 ... 12
    assert "nodal diameter" in ax.get_xlabel()
    with pytest.raises(ValueError, match="n_blades must be an integer >= 1"):
        plot.damping_ratio_vs_ibpa(_result(ibpa), xaxis="nodal_diameter")
    with pytest.raises(ValueError, match="ibpa_range must be one of"):
        plot.damping_ratio_vs_ibpa(_result(ibpa), ibpa_range="full")
    with pytest.raises(ValueError, match="xaxis must be"):
        plot.damping_ratio_vs_ibpa(_result(ibpa), xaxis="rpm")


def test_strip_resonances_marked():
    strips = [fl.Strip(chord=0.05, span=0.01, gap_chord=g, stagger_deg=st, mach=m, velocity=150.0, density=1.2,
                       mode_shape=np.eye(2)) for g, st, m in ((0.8, 40.0, 0.5), (1.1, 50.0, 0.7))]
    ibpa = np.arange(-180.0, 180.0, 30.0)
    lam = 0.6
    r = _result(ibpa, P=1, M=2, lam=lam)
    fig = plot.damping_ratio_vs_ibpa(r, strips=strips)
    expected = []
    for st in strips:
        expected.extend(tf.resonance_ibpa_deg(st.gap_chord, st.stagger_deg, st.mach, lam))
    np.testing.assert_allclose(_vlines(fig.axes[0]), np.sort(_wrap(expected)), atol=1e-9)
    assert any("acoustic resonances of the strips" in ln.get_label() for ln in fig.axes[0].get_lines())
    # as positive angles on the 0-360 axis
    fig = plot.damping_ratio_vs_ibpa(r, strips=strips, ibpa_range="positive")
    np.testing.assert_allclose(_vlines(fig.axes[0]), np.sort(np.asarray(expected) % 360.0), atol=1e-9)
    with pytest.raises(ValueError, match=r"reduced_frequency must have shape \(n_ibpa, 1, 3\)"):
        plot.damping_ratio_vs_ibpa(r, strips=strips + strips[:1])


def test_damping_vs_ibpa_wraps_and_marks_nan():
    s = np.array([0.0, 90.0, 200.0, 270.0, 350.0])
    y = np.array([0.1, np.nan, -0.2, 0.3, 0.0])
    fig = plot.damping_vs_ibpa(s, y, label="x", ibpa_range="symmetric", resonance_ibpa_deg=(-60.0, 300.0))
    ax = fig.axes[0]
    data = [ln for ln in ax.get_lines() if ln.get_label() == "x"][0]
    np.testing.assert_allclose(np.sort(data.get_xdata()), np.sort(_wrap(s)))
    failed = [ln for ln in ax.get_lines() if ln.get_label() == "x: not finite (1)"]
    assert len(failed) == 1 and failed[0].get_xdata()[0] == 90.0
    np.testing.assert_allclose(_vlines(ax), [-60.0, -60.0])       # 300 deg is -60 deg
    # unwrapped (as given): the axis spans the data, resonances at +-360 copies inside it
    fig = plot.damping_vs_ibpa(s, np.nan_to_num(y), resonance_ibpa_deg=(-60.0,))
    assert fig.axes[0].get_xlim() == (0.0, 350.0)
    np.testing.assert_allclose(_vlines(fig.axes[0]), [300.0])


def test_root_locus_and_stability_map_account_for_every_point(tmp_path):
    ibpa = np.arange(0.0, 360.0, 45.0)
    r = _result(ibpa, nan_at=[(3, 1)])
    fig = plot.root_locus(r, mode_labels=["b", "t"], annotate_every=1)
    labels = [ln.get_label() for ln in fig.axes[0].get_lines()]
    assert "t (p-k); 1 failed, not drawn" in labels
    ann = sorted(float(t.get_text()) for t in fig.axes[0].texts)
    assert len(ann) == 2 * ibpa.size - 1
    rs = [_result(ibpa), r, _result(ibpa)]
    fig = plot.stability_map([1.0, 2.0, 3.0], rs, path=tmp_path / "m.png")
    ax = fig.axes[0]
    failed = [ln for ln in ax.get_lines() if ln.get_label() == "failed (1)"]
    assert len(failed) == 1
    assert failed[0].get_xdata()[0] == 2.0 and failed[0].get_ydata()[0] == _wrap(ibpa[3])
    assert (tmp_path / "m.png").stat().st_size > 0
    fig = plot.stability_map([1.0, 2.0, 3.0], rs, yaxis="nodal_diameter", n_blades=8)
    failed = [ln for ln in fig.axes[0].get_lines() if ln.get_label() == "failed (1)"]
    assert failed[0].get_ydata()[0] == _wrap(ibpa[3]) * 8 / 360.0
    with pytest.raises(ValueError, match=r"results\[1\] has other IBPAs"):
        plot.stability_map([1.0, 2.0], [_result(ibpa), _result(ibpa + 1.0)])
    with pytest.raises(ValueError, match=r"mode must be in \[0, 1\]"):
        plot.stability_map([1.0], [_result(ibpa)], mode=2)



def test_stability_map_cells_fill_the_wrapped_ibpa_axis():
    # 0..315 deg wraps to -135..180: the 180 deg cell also covers the axis just above -180 (periodic),
    # so no band of the map is left blank
    ibpa = np.arange(0.0, 360.0, 45.0)
    fig = plot.stability_map([1.0, 2.0], [_result(ibpa), _result(ibpa)])
    ax = fig.axes[0]
    mesh = [c for c in ax.collections if hasattr(c, "get_coordinates")][0]
    ys = mesh.get_coordinates()[:, 0, 1]  # cell edges along the IBPA axis
    assert ys.min() <= -180.0 and ys.max() >= 180.0
    assert ax.get_ylim() == (-180.0, 180.0)
    z = np.asarray(mesh.get_array()).reshape(len(ys) - 1, 2)
    np.testing.assert_array_equal(z[0], z[-2])  # the copy below -135 deg is the 180 deg row


def test_periodic_spline_interpolates_and_converges_at_fourth_order():
    # a periodic cubic spline through samples of a smooth periodic function: exact at the nodes,
    # and its error falls by about 2^4 when the spacing halves (uneven nodes, one period of 360)
    from turboflutter.plot import _periodic_spline

    f = lambda t: np.sin(np.radians(t)) + 0.3 * np.cos(np.radians(2 * t) + 0.5)
    t = np.linspace(-180.0, 540.0, 2001)
    errs = []
    for n in (12, 24, 48):
        x = (np.arange(n) + 0.2 * np.sin(np.arange(n))) * 360.0 / n
        got = _periodic_spline(x, f(x), 360.0, x)
        assert np.allclose(got, f(x), rtol=0, atol=1e-12)
        errs.append(np.abs(_periodic_spline(x, f(x), 360.0, t) - f(t)).max())
    assert 12 < errs[0] / errs[1] < 20 and 12 < errs[1] / errs[2] < 20
    # periodic: across the first node (where the last interval wraps onto the first) the slope and
    # the second difference are continuous, as at an interior node
    x = np.arange(10) * 36.0 + 5.0 * np.sin(np.arange(10))
    y = np.cos(np.radians(x)) + 0.2 * np.sin(np.radians(3 * x))
    e = 1e-4
    for knot in (x[0], x[4]):
        left, mid, right = _periodic_spline(x, y, 360.0, np.array([knot - e, knot, knot + e]))
        assert abs((mid - left) / e - (right - mid) / e) < 1e-6  # slopes of the two sides agree
    # the check detects a slope jump: a piecewise-linear interpolant of the same points fails it
    lin = lambda t: np.interp(t, np.append(x, x[0] + 360.0), np.append(y, y[0]), period=360.0)
    left, mid, right = lin(np.array([x[0] - e, x[0], x[0] + e]))
    assert abs((mid - left) / e - (right - mid) / e) > 1e-3
