"""Ctrl-C during long calls, and values and inputs that were quietly wrong: a NaN
time, configuration text above the CLI's bound, paths that are not files."""
import os
import signal
import subprocess
import sys
import textwrap

import pytest

import twolink

# How long a child may take to answer SIGINT before the test fails: generous for a
# loaded machine, and far below the uninterrupted calls (minutes), so that a call
# that finishes first and raises only afterwards fails the test.
ANSWER_TIMEOUT = 10.0

# The paper example, jerk-limited: about 0.3-5 s a plan with the default grid.
JERK = """
import twolink
text = twolink.paper_example_yaml(61).replace("limits:", "limits:\\n  jerk: [2.0, 4.0]", 1)
config = twolink.parse_config(text)
config.method.method = twolink.Method.optimal
"""

# One plan of minutes: a jerk-limited grid of 4000 stages (checked between the
# interior point's iterations).
LONG_PLAN = JERK + textwrap.dedent("""
    config.method.optimal.min_stages = 4000
    print("started", flush=True)
    try:
        twolink.plan(config)
        print("finished")
    except KeyboardInterrupt:
        print("interrupted")
""")

# Thousands of configurations: 4000 jerk-limited plans, an hour or more on 2 threads.
LONG_PLAN_MANY = JERK + textwrap.dedent("""
    print("started", flush=True)
    try:
        twolink.plan_many([config] * 4000, threads=2)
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
