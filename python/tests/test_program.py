"""Work cycles from Python: `moves:` through load_config/parse_config, and
Program / Move objects planned into one Result with its move records."""

import numpy as np
import pytest

import twolink

ARM = """
method: optimal
arm: {l1: 0.325, l2: 0.275, lc1: 0.16, lc2: 0.14, m1: 4.0, m2: 2.5, ma: 1.5, mb: 0.2,
      I1: 0.035, I2: 0.016, g: 0.0}
limits: {velocity: [3.0, 5.0], acceleration: [10.0, 20.0], torque: [20.0, 8.0]}
"""

PROGRAM = ARM + """
moves:
  - path: {start: [0.30, -0.20], segments: [{line: {to: [0.30, 0.05]}}]}
    dwell: 0.15
    payload: 0.0
  - path: {segments: [{line: {to: [0.10, 0.15]}}]}
    payload: 1.2
"""


def test_moves_through_parse_config():
    config = twolink.parse_config(PROGRAM)
    assert len(config.program.moves) == 2
    assert config.program.moves[1].problem.arm.mb == 1.2
    result = twolink.plan(config)
    assert result.status.ok
    moves = result.moves
    assert [m.index for m in moves] == [0, 1]
    assert moves[1].t_start == pytest.approx(moves[0].t_end + 0.15, abs=1e-12)
    assert moves[1].payload == 1.2
    assert result.duration == pytest.approx(moves[1].t_end, abs=1e-12)
    # At rest through the dwell.
    mid = moves[0].t_end + 0.075
    assert result.tip_speed(mid) <= 1e-9


def test_program_objects_plan_like_the_configuration():
    config = twolink.parse_config(PROGRAM)
    moves = [twolink.Move(m.problem, m.dwell) for m in config.program.moves]
    program = twolink.Program(moves)
    program.validate()
    result = twolink.plan(program, config.method)
    same = twolink.plan(config)
    assert result.duration == pytest.approx(same.duration, rel=1e-12)
    assert [m.payload for m in result.moves] == [0.0, 1.2]


def test_a_move_that_does_not_start_where_the_last_ended_is_named():
    config = twolink.parse_config(PROGRAM)
    second = config.program.moves[1]
    second.problem.knots = np.array([[0.31, 0.05], [0.10, 0.15]])
    second.problem.geometry = None
    program = twolink.Program([config.program.moves[0], second])
    with pytest.raises(twolink.InputError, match=r"moves\[1\]\.path starts at"):
        twolink.plan(program, config.method)


BLENDED = ARM + """
moves:
  - path: {start: [0.30, -0.20], segments: [{line: {to: [0.30, 0.05]}}]}
    blend: 0.005
  - path: {segments: [{line: {to: [0.10, 0.15]}}]}
"""


def test_a_blend_goes_on_into_the_next_move():
    config = twolink.parse_config(BLENDED)
    assert config.program.moves[0].blend == 0.005
    result = twolink.plan(config)
    assert result.status.ok
    first, second = result.moves
    assert first.t_end == second.t_start
    assert first.dwell == 0.0
    assert result.tip_speed(first.t_end) > 0.05
    corner = np.array([0.30, 0.05])
    assert np.linalg.norm(np.asarray(result.tip(first.t_end)) - corner) <= 0.005
    # The same from Move objects with the blend given.
    moves = [twolink.Move(m.problem, m.dwell, m.blend) for m in config.program.moves]
    again = twolink.plan(twolink.Program(moves), config.method)
    assert again.duration == pytest.approx(result.duration, rel=1e-12)
