"""Ctrl-C during long calls, and values and inputs that were quietly wrong: a NaN
time, configuration text above the CLI's bound, paths that are not files."""
import os
import signal
import subprocess
import sys
import textwrap

import pytest

import twolink

# How long a child may take to answer SIGINT before the test fails: generous for
# a loaded machine, far below the uninterrupted call (tens of seconds).
ANSWER_TIMEOUT = 20.0

# A paper plan of about a minute: 1000 knots, a profile, 10000 speed-fit iterations
# (checked between iterations).
LONG_PLAN = textwrap.dedent("""
    import numpy as np, twolink
    config = twolink.paper_example(61)
    theta = np.linspace(0.2, 1.4, 1000)
    config.problem.knots = np.column_stack([2.0 * np.cos(theta), 2.0 * np.sin(theta)])
    profile = twolink.SpeedProfile()
    profile.breakpoints = [(1, 0.0), (500, 0.2), (1000, 0.0)]
    config.problem.profile = profile
    config.method.paper.speed_fit.iterations = 10000
    print("started", flush=True)
    try:
        twolink.plan(config)
        print("finished")
    except KeyboardInterrupt:
        print("interrupted")
""")

# 20000 torque-limited optimal plans of about 1 ms each: tens of seconds.
LONG_PLAN_MANY = textwrap.dedent("""
    import twolink
    config = twolink.paper_example(61)
    config.method.method = twolink.Method.optimal
    config.problem.limits.torque = [200.0, 100.0]
    print("started", flush=True)
    try:
        twolink.plan_many([config] * 20000, threads=2)
        print("finished")
    except KeyboardInterrupt:
        print("interrupted")
""")


def _interrupt(script):
    """Runs `script` in a child, sends SIGINT once it started, returns its output."""
    child = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True, env=os.environ.copy())
    assert child.stdout.readline().strip() == "started"
    # Into the call: the interpreter is past the print when the signal comes.
    try:
        child.wait(timeout=1.0)
    except subprocess.TimeoutExpired:
        pass
    child.send_signal(signal.SIGINT)
    try:
        out, err = child.communicate(timeout=ANSWER_TIMEOUT)
    except subprocess.TimeoutExpired:
        child.kill()
        child.communicate()
        pytest.fail("still running %.0f s after SIGINT" % ANSWER_TIMEOUT)
    return out, err


def test_ctrl_c_interrupts_a_long_plan():
    out, err = _interrupt(LONG_PLAN)
    assert out.strip() == "interrupted", err


def test_ctrl_c_stops_plan_many_and_raises():
    out, err = _interrupt(LONG_PLAN_MANY)
    assert out.strip() == "interrupted", err


def test_state_of_nan_raises():
    result = twolink.plan(twolink.paper_example(61))
    with pytest.raises(twolink.InputError, match="got nan"):
        result.state(float("nan"))
    np = pytest.importorskip("numpy")
    with pytest.raises(twolink.InputError, match=r"times\[1\] is nan"):
        result.state(np.array([0.0, float("nan")]))
    assert result.state(0.5).phi is not None


def test_load_config_refuses_devices_folders_and_text_beyond_the_bound(tmp_path):
    with pytest.raises(twolink.InputError, match="/dev/zero' is not a regular file"):
        twolink.load_config("/dev/zero")
    with pytest.raises(twolink.InputError, match="is a folder"):
        twolink.load_config(str(tmp_path))
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    with pytest.raises(twolink.InputError, match="not a regular file"):
        twolink.load_config(str(fifo))
    big = twolink.paper_example_yaml(61) + "#" * (17 * 1024 * 1024) + "\n"
    with pytest.raises(twolink.InputError,
                       match=r"<text> is \d+ bytes, more than the 16777216 bytes \(16 MiB\)"):
        twolink.load_config(big)
