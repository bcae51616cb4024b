"""Work-cell paths from Python: corners blended or kept, polylines and points
files through load_config, the knot warning, moving ends and start states on
Problem, and optimal as the default method."""
import numpy as np
import pytest

import twolink

ARM = """
arm: {l1: 0.325, l2: 0.275, lc1: 0.16, lc2: 0.14, m1: 4.0, m2: 2.5, ma: 1.0, mb: 0.5,
      I1: 0.035, I2: 0.016, g: 0.0}
limits: {velocity: [3.0, 5.0], acceleration: [20.0, 40.0]}
"""
RECTANGLE = [[0.30, -0.10], [0.30, 0.10], [0.20, 0.10], [0.20, -0.10], [0.30, -0.10]]


def test_polyline_with_blend_matches_the_python_geometry():
    c = twolink.load_config(ARM + "path: {polyline: %s, corner: {blend: 0.005}}\n" % RECTANGLE)
    assert c.method.method == twolink.Method.optimal  # the default
    g = twolink.GeometricPath.polyline(RECTANGLE, blend=0.005)
    assert g.corners() == []
    assert len(twolink.GeometricPath.polyline(RECTANGLE).corners()) == 3
    np.testing.assert_allclose(c.problem.knots, g.knots, atol=1e-15)
    # The same with segments and one rule per join.
    segments = [{"line": {"to": p}} for p in RECTANGLE[1:]]
    s = twolink.GeometricPath.from_segments(RECTANGLE[0], segments, corners=[0.005, 0.0, 0.005])
    assert len(s.corners()) == 1
    result = twolink.plan(c)
    assert result.status.code == twolink.StatusCode.ok
    assert result.summary()["final"]["max_path_deviation"] <= 1e-4 * (1 + 1e-6)


def test_points_file_columns_unit_and_repeats(tmp_path):
    (tmp_path / "cad.csv").write_text("n,X,Y\n1,300,-100\n2,300,100\n3,300,100\n4,200,100\n")
    cfg = tmp_path / "c.yaml"
    cfg.write_text(ARM + "path: {polyline_file: cad.csv, columns: [X, Y], unit: mm}\n")
    c = twolink.load_config(str(cfg))
    assert c.repeated_points_dropped == 1
    np.testing.assert_allclose(c.problem.knots, [[0.3, -0.1], [0.3, 0.1], [0.2, 0.1]], atol=1e-15)


def test_sharp_knots_warn_and_report_their_chord_deviation():
    c = twolink.load_config(ARM + "path: {knots: %s}\n" % RECTANGLE)
    assert len(c.path_warnings) == 1 and "knot 2" in c.path_warnings[0]
    assert twolink.plan(c).summary()["final"]["max_chord_deviation"] > 0.01


def test_end_speeds_and_start_state_on_problem():
    line = ARM + "path: {start: [0.30, -0.20], segments: [{line: {to: [0.30, 0.05]}}]%s}\n"
    c = twolink.load_config(line % ", end_speed: 0.3")
    assert c.problem.end_speed == 0.3 and c.problem.start_speed == 0.0
    a = twolink.plan(c)
    assert a.status.code == twolink.StatusCode.ok
    assert a.tip_speed(a.duration) == pytest.approx(0.3, abs=1e-9)
    # Continue from the middle of a rest-to-rest plan.
    rest = twolink.load_config(line % "")
    r = twolink.plan(rest)
    t = 0.5 * r.duration
    state = r.state([t])
    phi, dphi = state["phi"][0], state["dphi"][0]
    tip = r.tip(t)
    p = rest.problem.copy()
    p.geometry = twolink.GeometricPath.from_segments(tip, [{"line": {"to": [0.30, 0.05]}}])
    p.start_state = twolink.StartState(phi, dphi)
    b = twolink.plan(p, twolink.Method.optimal)
    assert b.status.code == twolink.StatusCode.ok, b.status.message
    assert b.duration == pytest.approx(r.duration - t, rel=0.01)
    # Read from the configuration too.
    s = twolink.load_config(line % "" + "start_state: {phi: [0.1, 1.0], dphi: [0.0, 0.0]}\n")
    assert list(s.problem.start_state.phi) == [0.1, 1.0]
    # The paper method refuses a moving end by name.
    with pytest.raises(twolink.InputError, match="method 'paper'.*path.end_speed"):
        twolink.plan(c.problem, twolink.Method.paper)
