"""The cell from Python: the `cell:` keys through load_config, Cell and Obstacle
on a Problem, the distance at one pose, and a plan's least distance."""

import math
import pathlib

import pytest

import twolink

SCARA = """
method: optimal
arm: {l1: 0.325, l2: 0.275, lc1: 0.16, lc2: 0.14, m1: 5.0, m2: 3.0, g: 0.0}
elbow: auto
path: {knots: [[0.352, 0.296], [0.432, 0.157], [0.46, 0.0], [0.432, -0.157], [0.352, -0.296]]}
limits: {velocity: [3.0, 3.0], acceleration: [10.0, 10.0]}
cell:
  link_radius: [0.03, 0.025]
  tool_radius: 0.04
  clearance: 0.01
  obstacles:
    - {name: fixture, circle: {center: [0.17, -0.2], radius: 0.05}}
    - {name: wall, polygon: [[0.56, -0.2], [0.6, -0.2], [0.6, 0.2], [0.56, 0.2]]}
"""


def test_cell_keys_through_load_config():
    config = twolink.load_config(SCARA)
    cell = config.problem.cell
    assert list(cell.link_radius) == [0.03, 0.025]
    assert cell.tool() == 0.04
    assert cell.clearance == 0.01
    names = [o.name for o in cell.obstacles]
    assert names == ["fixture", "wall"]
    assert cell.obstacles[0].kind == "circle" and cell.obstacles[0].radius == 0.05
    assert cell.obstacles[1].points.shape == (4, 2)
    result = twolink.plan(config)
    assert result.status.ok
    assert "took the negative branch" in result.elbow_choice
    mc = result.min_clearance
    assert mc.distance >= 0.01
    assert cell.obstacles[mc.obstacle].name in names
    assert 0.0 <= mc.t <= result.duration


def test_obstacles_built_in_python_plan_the_same():
    config = twolink.load_config(SCARA)
    p = config.problem.copy()
    c = twolink.Cell()
    c.link_radius = [0.03, 0.025]
    c.tool_radius = 0.04
    c.clearance = 0.01
    c.obstacles = [twolink.Obstacle.circle("fixture", [0.17, -0.2], 0.05),
                   twolink.Obstacle.polygon("wall", [[0.56, -0.2], [0.6, -0.2], [0.6, 0.2],
                                                     [0.56, 0.2]])]
    p.cell = c
    p.elbow = twolink.Elbow.positive
    positive = twolink.plan(p, config.method)
    assert positive.status.code == twolink.StatusCode.infeasible
    assert "obstacle 'fixture'" in positive.status.message
    p.elbow = twolink.Elbow.negative
    negative = twolink.plan(p, config.method)
    assert negative.min_clearance.distance == pytest.approx(
        twolink.plan(config).min_clearance.distance, abs=1e-12)


def test_clearance_at_one_pose():
    # Link 1 along +y (radius 0.03) and a circle of radius 0.05 centred 0.08 above
    # its middle: tangent.
    arm = twolink.load_config(SCARA).problem.arm
    c = twolink.Cell()
    c.link_radius = [0.03, 0.025]
    c.tool_radius = 0.0
    c.obstacles = [twolink.Obstacle.circle("disc", [0.15, 0.08], 0.05)]
    distance, name, body = twolink.clearance(arm, c, [0.0, 0.0])
    assert distance == pytest.approx(0.0, abs=1e-12)
    assert name == "disc" and body == twolink.Body.link1
    moving = twolink.Obstacle.circle("part", [0.5, -0.3], 0.04, velocity=[0.0, 0.2])
    assert moving.moves
    assert list(moving.offset_at(1.5)) == pytest.approx([0.0, 0.3])
    c.obstacles = []
    distance, name, _ = twolink.clearance(arm, c, [0.0, 0.0])
    assert math.isinf(distance) and name == ""


def test_bad_obstacles_raise_input_error():
    with pytest.raises(twolink.InputError, match="obstacle 'bowtie' polygon is not a simple"):
        twolink.load_config(SCARA.replace(
            "{name: wall, polygon: [[0.56, -0.2], [0.6, -0.2], [0.6, 0.2], [0.56, 0.2]]}",
            "{name: bowtie, polygon: [[0.5, 0], [0.6, 0.1], [0.6, 0], [0.5, 0.1]]}"))
    arm = twolink.load_config(SCARA).problem.arm
    c = twolink.Cell()
    c.obstacles = [twolink.Obstacle.circle("post", [0.3, 0.0], -0.1)]
    with pytest.raises(twolink.InputError, match="circle.radius must be non-negative"):
        twolink.clearance(arm, c, [0.0, 0.0])


def test_moving_part_waits_and_delay():
    """The conveyor example with its feeder: the arm rests on the path while
    the part passes; the delay is the duration against the same plan with the
    moving obstacles removed."""
    root = pathlib.Path(__file__).resolve().parents[2]
    text = (root / "examples" / "cell" / "conveyor_feeder.yaml").read_text()
    result = twolink.plan(twolink.load_config(text))
    assert result.status.ok
    waits = result.cell_waits
    assert len(waits) >= 1
    for w in waits:
        assert 0.0 <= w.t_start < w.t_end <= result.duration
        assert w.s > 0.0
    # The same file without the moving obstacles: no waits, the free duration.
    free_text = text.split("    - {name: feeder,")[0]
    free = twolink.plan(twolink.load_config(free_text))
    assert free.status.ok and free.cell_waits == [] and free.cell_delay == 0.0
    assert result.cell_delay == pytest.approx(result.duration - free.duration, abs=1e-9)
    assert result.cell_delay > 0.0
