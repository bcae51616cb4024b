"""The YAML's keys from Python: geometric paths, tolerance, tip-speed cap, profile
by arc length, jerk and position limits, the automatic elbow; statuses; sweeps of
any configuration; write_plan_folder's folder rules."""
import json

import pytest

import twolink

OWN_ARM = """
arm: {l1: 0.4, l2: 0.3, lc1: 0.2, lc2: 0.15, m1: 5.0, m2: 3.0, ma: 2.0, mb: 1.0,
      I1: 0.0667, I2: 0.0225, g: 0.0}
elbow: auto
path:
  start: [0.45, 0.10]
  segments:
    - line: {to: [0.45, 0.30]}
    - arc: {center: [0.30, 0.30], sweep_deg: 180}
    - line: {to: [0.15, 0.18]}
  tolerance: 1.0e-4
limits:
  velocity: [3.0, 5.0]
  acceleration: [10.0, 20.0]
  position: [[-2.6, 2.6], [-2.6, 2.6]]
speed_limit: 0.5
speed_profile: {arc_length: [[0.0, 0.0], [0.05, 0.4], [0.74, 0.4], [0.7912, 0.0]]}
method: optimal
"""


def test_every_task_key_is_a_problem_field_and_plans_the_same():
    yaml_config = twolink.load_config(OWN_ARM)
    p = twolink.Problem()
    p.arm = yaml_config.problem.arm
    p.elbow = twolink.Elbow.automatic
    p.geometry = twolink.GeometricPath.from_segments(
        [0.45, 0.10], [{"line": {"to": [0.45, 0.30]}},
                       {"arc": {"center": [0.30, 0.30], "sweep_deg": 180}},
                       {"line": {"to": [0.15, 0.18]}}])
    assert p.knots.shape[0] == yaml_config.problem.knots.shape[0]
    p.tolerance = 1e-4
    p.limits = twolink.JointLimits([3.0, 5.0], [10.0, 20.0])
    p.limits.position = ([-2.6, 2.6], [-2.6, 2.6])
    p.speed_limit = 0.5
    p.arc_length_profile = [(0.0, 0.0), (0.05, 0.4), (0.74, 0.4), (0.7912, 0.0)]
    assert yaml_config.problem.speed_limit == 0.5
    # Jerk limits (planned by the slower jerk-limited solve: read and set only).
    jerk = twolink.load_config(OWN_ARM.replace("speed_limit:", "  jerk: [2000.0, 4000.0]\nspeed_limit:"))
    assert list(jerk.problem.limits.jerk) == [2000.0, 4000.0]
    p.limits.jerk = [1.0, 2.0]
    assert list(p.limits.jerk) == [1.0, 2.0]
    p.limits.jerk = None
    assert yaml_config.problem.arc_length_profile == p.arc_length_profile
    assert yaml_config.problem.elbow == twolink.Elbow.automatic
    mine = twolink.plan(p, twolink.Method.optimal)
    theirs = twolink.plan(yaml_config)
    assert mine.status.code == theirs.status.code
    assert mine.duration == pytest.approx(theirs.duration, rel=1e-12)
    deviation = mine.summary()["final"]["max_path_deviation"]
    assert deviation == pytest.approx(theirs.summary()["final"]["max_path_deviation"], rel=1e-9)
    assert deviation <= 1e-4
    with pytest.raises(twolink.InputError, match=r"segments\[0\]"):
        twolink.GeometricPath.from_segments([0, 0], [{"curve": {}}])


def test_payload_range_from_yaml_and_as_a_problem_field(source_dir):
    text = (source_dir / "examples/vertical-lift/vertical-lift.yaml").read_text()
    ranged = twolink.load_config(text.replace("mb: 2.0", "mb: [0.0, 5.0]"))
    assert ranged.problem.payload_range == (0.0, 5.0)
    assert ranged.problem.arm.mb == 5.0
    r = twolink.plan(ranged)
    assert r.status.code == twolink.StatusCode.ok
    light, heavy = r.max_torque_at(0.0), r.max_torque_at(5.0)
    assert list(r.max_torque()) == pytest.approx([max(a, b) for a, b in zip(light, heavy)])
    ends = r.summary()["final"]["max_torque_at_payload"]
    assert [e["payload"] for e in ends] == [0.0, 5.0]
    # The same range set on the Problem plans the same; None is one payload again.
    p = twolink.load_config(text).problem
    p.arm.mb = 5.0
    p.payload_range = (0.0, 5.0)
    assert twolink.plan(p, twolink.Method.optimal).duration == pytest.approx(r.duration, rel=1e-12)
    p.payload_range = None
    p.arm.mb = 0.0  # the lightest alone plans faster (and breaks a limit at 5 kg)
    assert twolink.plan(p, twolink.Method.optimal).duration < r.duration
    p.payload_range = (3.0, 1.0)
    with pytest.raises(twolink.InputError, match="lightest <= heaviest"):
        p.validate()


def test_status_codes_include_not_converged():
    names = {c.name for c in twolink.StatusCode.__members__.values()}
    assert names == {"ok", "invalid_input", "limits_exceeded", "infeasible", "not_converged",
                     "cancelled"}


def test_sweep_any_configuration_over_any_keys(source_dir):
    path = source_dir / "examples" / "vertical-lift" / "vertical-lift.yaml"
    rows = twolink.sweep(str(path), {"arm.mb": [0.0, 2.0, 5.0], "arm.l1": [0.5, 0.55]})
    assert len(rows) == 6
    assert [(r["arm.mb"], r["arm.l1"]) for r in rows][:2] == [(0.0, 0.5), (0.0, 0.55)]
    for r in rows:
        one = twolink.load_config(str(path))
        one.problem.arm.mb, one.problem.arm.l1 = r["arm.mb"], r["arm.l1"]
        alone = twolink.plan(one)
        assert r["status"] == alone.status.name
        if r["duration"] is not None:
            assert r["duration"] == alone.duration
    # A Config and attribute paths; YAML text and a key the Problem does not have.
    base = twolink.load_config(str(path))
    by_config = twolink.sweep(base, {"arm.mb": [2.0], "limits.torque": [[90.0, 30.0], [60.0, 30.0]]})
    assert by_config[0]["duration"] == rows[2]["duration"]
    assert by_config[1]["duration"] > by_config[0]["duration"]
    text = path.read_text()
    by_text = twolink.sweep(text, {"speed_limit": [0.3]})
    assert by_text[0]["result"].summary()["speed_limit"] == 0.3
    with pytest.raises(twolink.InputError, match="sweep: 'arm.zz'"):
        twolink.sweep(base, {"arm.zz": [1.0]})


def test_write_plan_folder_follows_the_cli_folder_rules(tmp_path):
    result = twolink.plan(twolink.paper_example(61))
    nested = tmp_path / "a" / "b" / "plan"
    result.write_plan_folder(str(nested))  # parents created
    assert json.loads((nested / "summary.json").read_text())["method"] == "paper"
    result.write_plan_folder(str(nested))  # twolink's own folder: replaced
    foreign = tmp_path / "thesis"
    foreign.mkdir()
    (foreign / "thesis.tex").write_text("keep me")
    with pytest.raises(twolink.InputError):
        result.write_plan_folder(str(foreign))
    assert (foreign / "thesis.tex").read_text() == "keep me"
    assert not (foreign / "summary.json").exists()


def test_plan_many_errors_status_returns_the_invalid_input():
    good = twolink.paper_example(61)
    bad = twolink.paper_example(61)
    bad.problem.arm.l1 = -1.0
    with pytest.raises(twolink.InputError, match=r"configs\[1\]"):
        twolink.plan_many([good, bad])
    results = twolink.plan_many([good, bad], errors="status")
    assert results[0].status.code == twolink.StatusCode.ok
    assert results[1].status.code == twolink.StatusCode.invalid_input
