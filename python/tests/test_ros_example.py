"""examples/ros/publish_trajectory.py: its reading part (no ROS needed) against the
files `twolink plan --ros --ros-goal` writes, joint conventions and bound included."""
import csv
import importlib.util
import math

import pytest

yaml = pytest.importorskip("yaml")


@pytest.fixture(scope="module")
def publisher(source_dir):
    spec = importlib.util.spec_from_file_location(
        "publish_trajectory", source_dir / "examples" / "ros" / "publish_trajectory.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)  # imports no ROS package
    return module


CONFIG_TAIL = """
joints: [{name: "shoulder\\tjoint", offset: 1.5708, direction: -1}, {name: elbow, offset: -0.5}]
ros: {max_points: 60}
"""


def test_reads_the_message_and_the_goal_the_cli_writes(publisher, source_dir, run_cli, tmp_path):
    config = tmp_path / "lift.yaml"
    config.write_text((source_dir / "examples" / "vertical-lift" / "vertical-lift.yaml").read_text()
                      .replace("joints: [shoulder, elbow]\n", "") + CONFIG_TAIL)
    out = tmp_path / "plan"
    done = run_cli(config, out, "--ros", "--ros-goal", "--quiet")
    assert done.returncode == 0, done.stderr
    message = publisher.load_trajectory(out / "joint_trajectory.yaml")
    goal = publisher.load_trajectory(out / "follow_joint_trajectory_goal.yaml")
    assert message == goal
    # A name with a tab reads back exactly.
    assert message["joint_names"] == ["shoulder\tjoint", "elbow"]
    # The same points as waypoints.csv, in the arm's frame.
    with open(out / "waypoints.csv") as f:
        rows = list(csv.reader(f))[1:]
    assert len(rows) == len(message["points"])
    summary = __import__("json").loads((out / "summary.json").read_text())
    assert summary["ros"]["points"] == len(rows)
    assert summary["ros"]["points"] <= 60 + summary["ros"]["points_added"]
    for row, p in zip(rows, message["points"]):
        ns = p["time_from_start"]["sec"] * 10**9 + p["time_from_start"]["nanosec"]
        assert math.isclose(float(row[0]), ns * 1e-9, rel_tol=0, abs_tol=1e-12)
        assert [float(row[1]), float(row[2])] == p["positions"]
        assert [float(row[3]), float(row[4])] == p["velocities"]
    # q = direction * phi + offset against the model's angles in trajectory.csv.
    with open(out / "trajectory.csv") as f:
        first = list(csv.reader(f))[1]
    assert math.isclose(message["points"][0]["positions"][0], -float(first[1]) + 1.5708, abs_tol=1e-12)
    assert math.isclose(message["points"][0]["positions"][1], float(first[2]) - 0.5, abs_tol=1e-12)


def test_a_malformed_file_names_the_item(publisher, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("joint_names: [a, b]\npoints:\n  - positions: [1.0]\n    velocities: [0.0, 0.0]\n"
                   "    accelerations: [0.0, 0.0]\n    effort: [0.0, 0.0]\n"
                   "    time_from_start: {sec: 0, nanosec: 0}\n")
    with pytest.raises(publisher.TrajectoryFileError, match=r"points\[0\]\.positions must be 2"):
        publisher.load_trajectory(bad)
    assert publisher.main([str(bad)]) == 2
