"""The Python module against the CLI: the same configuration gives the same
summary.json, trajectory.csv and joint_trajectory.yaml."""
import csv
import json
import math
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest
import yaml

import twolink

CONFIGS = ["data/paper-61.yaml", "data/paper-121.yaml"]
SMALL = ("path: {knots: [[1.0, 1.0], [1.5, 1.5], [2.0, 1.0]]}\n"
         "limits: {velocity: [0.35, 0.5], acceleration: [0.4, 0.8]}\n")


def with_method(text, method):
    """The configuration with its method set (replacing a `method:` line it has)."""
    lines = [line for line in text.splitlines(True) if not line.startswith("method:")]
    return "method: %s\n%s" % (method, "".join(lines))


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def test_import_names():
    for name in ["Problem", "ArmParams", "JointLimits", "SpeedProfile", "Method", "PaperOptions",
                 "OptimalOptions", "MethodOptions", "Status", "StatusCode", "Result", "Config",
                 "paper_problem", "paper_example", "load_config", "plan", "plan_many", "InputError"]:
        assert hasattr(twolink, name), name
    assert issubclass(twolink.InputError, ValueError)
    assert twolink.__version__


def test_load_config_from_path_and_text(source_dir):
    path = source_dir / "data" / "paper-61.yaml"
    from_path = twolink.load_config(str(path))
    from_pathlike = twolink.load_config(path)
    from_text = twolink.load_config(path.read_text())
    for c in (from_path, from_pathlike, from_text):
        assert c.problem.knots.shape == (61, 2)
        assert c.output.rate == 100.0
        assert c.method.method == twolink.Method.paper
        assert c.joints == ["joint1", "joint2"]
    np.testing.assert_array_equal(from_path.problem.knots, from_text.problem.knots)
    assert twolink.plan(from_path).duration == twolink.plan(from_text).duration


def test_relative_knots_file_resolved_like_the_cli(tmp_path, source_dir):
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "knots.csv").write_text((source_dir / "tests" / "data" / "knots-61.csv").read_text())
    cfg = tmp_path / "sub" / "c.yaml"
    cfg.write_text("path: {knots_file: knots.csv}\n"
                   "limits: {velocity: [0.35, 0.5], acceleration: [0.4, 0.8]}\n")
    c = twolink.load_config(str(cfg))
    assert c.problem.knots.shape == (61, 2)


def test_input_error_is_a_value_error_with_the_cli_message(tmp_path, run_cli):
    bad = "path: {knots: [[1.0, 1.0], [9.0, 1.5]]}\nlimits: {velocity: [0.35, 0.5], acceleration: [0.4, 0.8]}\n"
    cfg = tmp_path / "bad.yaml"
    cfg.write_text(bad)
    proc = run_cli(cfg, tmp_path / "out")
    assert proc.returncode == 2
    assert proc.stderr.startswith("error: ")
    cli_message = proc.stderr[len("error: "):].rstrip("\n")
    with pytest.raises(twolink.InputError) as e:
        twolink.plan(twolink.load_config(str(cfg)))
    assert isinstance(e.value, ValueError)
    assert str(e.value) == cli_message
    assert "out of reach" in cli_message
    # Missing file: the CLI's message as well.
    missing = str(tmp_path / "missing.yaml")
    proc = run_cli(missing, tmp_path / "out")
    with pytest.raises(ValueError) as e:
        twolink.load_config(missing)
    assert str(e.value) == proc.stderr[len("error: "):].rstrip("\n")


def cli_plan(run_cli, tmp_path, config_text, name, *extra):
    cfg = tmp_path / (name + ".yaml")
    cfg.write_text(config_text)
    out = tmp_path / name
    proc = run_cli(cfg, out, *extra)
    assert proc.returncode in (0, 3), proc.stderr
    return cfg, out


def cases(source_dir):
    out = []
    for rel in CONFIGS:
        text = (source_dir / rel).read_text()
        for method in ("paper", "optimal"):
            out.append((pathlib.Path(rel).stem + "-" + method, with_method(text, method)))
    for method in ("paper", "optimal"):
        out.append(("small-" + method, with_method(SMALL + "output: {rate: 50}\n", method)))
    return out


@pytest.mark.parametrize("index", range(6))
def test_summary_sample_and_joint_trajectory_equal_the_cli(index, tmp_path, source_dir, run_cli):
    name, text = cases(source_dir)[index]
    cfg, out = cli_plan(run_cli, tmp_path, text + "joints: [shoulder, elbow]\n", name, "--ros")
    result = twolink.plan(twolink.load_config(str(cfg)))
    assert result.status.ok
    assert result.checks.all_hold()
    # summary.json: the same dict, floats exactly equal.
    with open(out / "summary.json") as f:
        assert result.summary() == json.load(f)
    # trajectory.csv: every column, every value as written.
    header, rows = read_csv(out / "trajectory.csv")
    samples = result.sample()
    has_profile = result.problem.profile is not None
    expected = [c for c in header if has_profile or c != "profile_speed"]
    assert list(samples) == expected
    for k, col in enumerate(header):
        if col not in samples:
            assert all(r[k] == "" for r in rows)
            continue
        values = samples[col]
        assert values.dtype == np.float64 and values.shape == (len(rows),)
        assert [float(r[k]) for r in rows] == values.tolist(), col
    # joint_trajectory.yaml: the same message, names from the configuration.
    with open(out / "joint_trajectory.yaml") as f:
        cli_msg = yaml.safe_load(f)
    msg = result.joint_trajectory()
    assert msg == cli_msg
    assert msg["joint_names"] == ["shoulder", "elbow"]
    assert yaml.safe_load(result.joint_trajectory_yaml()) == cli_msg
    for p in msg["points"]:
        assert set(p) == {"positions", "velocities", "accelerations", "effort", "time_from_start"}
        assert all(isinstance(v, float) for k in ("positions", "velocities", "accelerations", "effort")
                   for v in p[k])
        assert isinstance(p["time_from_start"]["sec"], int)
        assert 0 <= p["time_from_start"]["nanosec"] < 10**9
    # waypoints.csv: the same points.
    header, rows = read_csv(out / "waypoints.csv")
    w = result.waypoints()
    assert len(rows) == len(msg["points"]) == len(w["t"])
    assert [float(r[1]) for r in rows] == w["positions"][:, 0].tolist()
    assert [float(r[6]) for r in rows] == w["accelerations"][:, 1].tolist()


def test_joint_trajectory_quintic_holds_the_plan():
    for method in (twolink.Method.paper, twolink.Method.optimal):
        c = twolink.paper_example(61)
        c.problem.profile = None  # bang-bang on the joint limits for optimal
        c.method.method = method
        r = twolink.plan(c)
        check = twolink.joint_trajectory_points_check(r, 32)
        assert check["max_deviation"] < 1e-4
        assert max(check["velocity_ratio"]) <= 1.001
        assert max(check["acceleration_ratio"]) <= 1.001
        w = r.waypoints()
        assert w["t"][0] == 0.0 and w["nanoseconds"][-1] == round(r.duration * 1e9)
        assert np.all(np.diff(w["nanoseconds"]) > 0)


def test_plan_problem_and_options():
    c = twolink.paper_example(61)
    a = twolink.plan(c)
    b = twolink.plan(c.problem, c.method)
    assert a.duration == b.duration
    o = twolink.plan(c.problem, twolink.Method.optimal)
    assert o.method == twolink.Method.optimal and o.method.name == "optimal"
    assert o.report()["summary"]["optimal"]["grid_points"] == o.law.t.shape[0]
    p = twolink.paper_problem(c.problem.knots)
    assert p.arm.l1 == 1.6 and p.profile is None
    r = twolink.plan(p)
    assert r.status.code == twolink.StatusCode.ok


def test_jerk_solve_report():
    o = twolink.plan(twolink.paper_example(61).problem, twolink.Method.optimal)
    assert "jerk" not in o.report()["summary"]["optimal"]
    path_h = pathlib.Path(__file__).resolve().parents[2] / "docs" / "jerk-h61" / "path-h-jerk.yaml"
    r = twolink.plan(twolink.load_config(path_h))
    j = r.report()["summary"]["optimal"]["jerk"]
    assert j == r.summary()["optimal"]["jerk"]  # the report is what summary.json shows
    assert j["solver"] in ("interior_point", "ipopt") and j["converged"]
    assert j["iterations"] == (j["interior_point_iterations"] if j["solver"] == "interior_point"
                               else j["ipopt_iterations"]) > 0
    assert j["solve_time_s"] > 0.0
    # A time limit shorter than the jerk-free pass ends the plan at its first solve.
    c = twolink.load_config(path_h)
    assert c.method.optimal.jerk_time_limit == 2.0
    c.method.optimal.jerk_time_limit = 1e-6
    stopped = twolink.plan(c)
    assert stopped.status.code == twolink.StatusCode.not_converged
    assert "optimal.jerk.time_limit (1e-06 s) reached" in stopped.status.message


def test_result_vocabulary():
    r = twolink.plan(twolink.paper_example(61))
    assert r.knot_times.shape == (61,) and r.knot_angles.shape == (61, 2)
    assert r.knot_times[-1] == r.duration
    s = r.state(1.0)
    assert s.phi.shape == (2,)
    many = r.state(np.linspace(0.0, r.duration, 11))
    assert many["phi"].shape == (11, 2)
    np.testing.assert_array_equal(many["phi"][0], r.state(0.0).phi)
    assert r.torque(np.array([0.0, 1.0])).shape == (2, 2)
    assert r.tip_speed(np.array([0.0, 1.0])).shape == (2,)
    assert r.profile_speed(0.0) == 0.0
    report = r.report()
    fit = report["summary"]["speed_fit"]
    assert len(fit["history"]) == 31 and fit["best_iteration"] == 30
    assert report["summary"]["linear_scaling"]["lambda"] > 1.0
    assert report["tables"]["iterations.csv"]["rows"].shape == (31, 4)
    assert report["lines"][0].startswith("twolink plan: 61 knots")
    assert report["summary"] == {k: v for k, v in r.summary().items() if k in report["summary"]}
    assert r.maxima.velocity[0] <= 0.35 * (1 + 1e-9)
    assert r.checks.holds(twolink.LimitKind.velocity) and r.checks.torque_ratio is None
    assert r.law.sdot.tolist() == [1.0] * 61  # the paper's motion is already in time
    assert r.knot_speed_error.error.shape == (61,)
    o = twolink.plan(r.problem, twolink.Method.optimal)
    law = o.law
    assert law.t[0] == 0.0 and law.t[-1] == o.duration and law.sddot.shape == (law.t.shape[0] - 1,)


def test_configs_are_editable_and_copyable():
    c = twolink.paper_example(61)
    d = c.copy()
    d.problem.arm.mb = 8.0
    d.problem.limits.velocity = [0.3, 0.4]
    assert c.problem.arm.mb == 4.0 and d.problem.arm.mb == 8.0
    assert list(d.problem.limits.velocity) == [0.3, 0.4]
    import copy
    e = copy.deepcopy(d)
    e.problem.arm.mb = 1.0
    assert d.problem.arm.mb == 8.0


def test_plan_many_keeps_the_order_and_equals_plan():
    configs = []
    for k in range(12):
        c = twolink.paper_example(61)
        c.problem.arm.mb = 1.0 + k
        c.method.method = twolink.Method.optimal if k % 2 else twolink.Method.paper
        configs.append(c)
    many = twolink.plan_many(configs, threads=2)
    assert len(many) == len(configs)
    for c, r in zip(configs, many):
        one = twolink.plan(c)
        assert r.method == c.method.method
        assert r.duration == one.duration
        assert r.summary() == one.summary()
    assert [r.duration for r in twolink.plan_many(configs)] == [r.duration for r in many]


def test_plan_many_reports_invalid_input():
    good = twolink.paper_example(61)
    bad = good.copy()
    bad.problem.limits.velocity = [0.0, 0.5]
    with pytest.raises(twolink.InputError) as e:
        twolink.plan_many([good, bad, good], threads=2)
    assert str(e.value).startswith("configs[1]: ")
    results = twolink.plan_many([good, bad], errors="status")
    assert results[0].status.ok
    assert results[1].status.code == twolink.StatusCode.invalid_input
    with pytest.raises(twolink.InputError):
        results[1].summary()


def test_import_without_numpy(tmp_path):
    # The module must import where numpy cannot be: a stub that refuses it.
    blocker = tmp_path / "numpy"
    blocker.mkdir()
    (blocker / "__init__.py").write_text("raise ImportError('numpy blocked for this test')\n")
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(tmp_path), env.get("PYTHONPATH", "")])
    code = ("import twolink\n"
            "r = twolink.plan(twolink.paper_example(61))\n"
            "print(r.duration, r.status.ok, len(r.summary()))\n")
    proc = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.startswith("31.9")
