"""viewer.html in a real headless Chromium: the page of the paper example, of an
optimal plan and of a jerk-limited one loads from file:// without a console error, says the plan's duration
and sample count, shows exactly trajectory.csv's samples after seek(t) and the
motion in between, plays, steps, seeks on a click, and draws a non-blank frame;
a page with the optional entries (simulation, program marks, a cell) draws them.

Without Chromium or selenium the tests are skipped with the reason, except where
CI=true: there they fail, so that CI cannot pass without running them.
"""
import base64
import csv
import json
import math
import os
import pathlib
import struct
import subprocess
import sys
import time

import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import browser  # noqa: E402

SOURCE_DIR = pathlib.Path(os.environ.get("TWOLINK_SOURCE_DIR",
                                         pathlib.Path(__file__).resolve().parents[2]))
CLI = os.environ.get("TWOLINK_CLI", str(SOURCE_DIR / "build" / "twolink"))
PAPER = str(SOURCE_DIR / "data" / "paper-61.yaml")
JERK = str(SOURCE_DIR / "docs" / "jerk-h61" / "path-h-jerk.yaml")
CONVEYOR = str(SOURCE_DIR / "examples" / "cell" / "conveyor.yaml")

# A sample is shown as it is: only the last bits of the forward kinematics may differ.
SAMPLE_TOL = 1e-9  # [rad], [m]
# Between samples the quintic through two samples (position, velocity, acceleration)
# against the motion itself, sampled at twice the rate: the motions are piecewise
# polynomials of degree 3 to 5 whose pieces seldom start exactly at a sample.
BETWEEN_TOL = 1e-6  # [rad]


def run(*args):
    done = subprocess.run([CLI, *args], capture_output=True, text=True)
    assert done.returncode == 0, f"twolink {' '.join(args)}: {done.stderr}"
    return done


def read_trajectory(folder):
    with open(folder / "trajectory.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    return {name: [float(r[name]) if r[name] else math.nan for r in rows] for name in rows[0]}


@pytest.fixture(scope="module")
def driver():
    try:
        d = browser.start()
    except browser.Unavailable as e:
        if os.environ.get("CI") == "true":
            pytest.fail(f"CI runs the browser tests, but: {e}")
        pytest.skip(str(e))
    yield d
    d.quit()


@pytest.fixture(scope="module")
def plans(tmp_path_factory):
    if not os.path.exists(CLI):
        pytest.skip(f"the twolink CLI is not built: {CLI}")
    root = tmp_path_factory.mktemp("viewer")
    run("plan", PAPER, "-o", str(root / "paper"), "--view", "-q")
    run("plan", PAPER, "--set", "method=optimal", "-o", str(root / "optimal"), "-q")
    run("view", str(root / "optimal"))
    # The same plans at twice the rate: their odd samples lie between the others.
    run("plan", PAPER, "-o", str(root / "paper-200"), "--rate", "200", "-q")
    run("plan", PAPER, "--set", "method=optimal", "-o", str(root / "optimal-200"), "--rate",
        "200", "-q")
    # The third kind of plan: optimal with jerk limits.
    run("plan", JERK, "-o", str(root / "jerk"), "--view", "-q")
    run("plan", JERK, "-o", str(root / "jerk-200"), "--rate", "200", "-q")
    # A cell with a moving obstacle (optimal, with a wait for the part). Its 0.69 s
    # motion switches between torque limits often: sampled at 1 kHz, so that the
    # quintic between samples stays within BETWEEN_TOL of it.
    run("plan", CONVEYOR, "-o", str(root / "conveyor"), "--rate", "1000", "--view", "-q")
    run("plan", CONVEYOR, "-o", str(root / "conveyor-200"), "--rate", "2000", "-q")
    return root


class Page:
    def __init__(self, driver, folder):
        self.driver = driver
        self.folder = folder
        self.trajectory = read_trajectory(folder)
        self.summary = json.loads((folder / "summary.json").read_text())
        self.log = []
        browser.open_viewer(driver, folder / "viewer.html")
        self.collect_log()

    def collect_log(self):
        self.log += self.driver.get_log("browser")

    def js(self, script, *args):
        return self.driver.execute_script(script, *args)

    def seek(self, t):
        return self.js("window.twolink.seek(arguments[0]); return window.twolink.state();", t)

    def state(self):
        return self.js("return window.twolink.state();")

    def states(self, times):
        """state() after seek(t) for each of `times`, in one call."""
        return self.js("return arguments[0].map((t) => { window.twolink.seek(t); "
                       "return window.twolink.state(); });", times)


@pytest.fixture(scope="module", params=["paper", "optimal", "jerk", "conveyor"])
def page(request, driver, plans):
    return Page(driver, plans / request.param)


def test_duration_and_sample_count_are_the_plan_folders(page):
    assert page.js("return window.twolink.duration;") == page.summary["final"]["tf"]
    assert page.js("return window.twolink.sampleCount;") == len(page.trajectory["t"])


def test_seek_to_a_sample_shows_that_sample(page):
    n = len(page.trajectory["t"])
    rows = (0, n // 5, n // 2 + 1, 4 * n // 5 - 3, n - 1)
    for k, s in zip(rows, page.states([page.trajectory["t"][k] for k in rows])):
        assert s["t"] == page.trajectory["t"][k]
        for j in range(2):
            assert abs(s["phi"][j] - page.trajectory[f"phi{j + 1}"][k]) <= SAMPLE_TOL, (k, j)
        assert abs(s["tip"][0] - page.trajectory["y"][k]) <= SAMPLE_TOL, k
        assert abs(s["tip"][1] - page.trajectory["z"][k]) <= SAMPLE_TOL, k


def test_between_samples_the_page_follows_the_motion(page, plans):
    fine = read_trajectory(plans / f"{page.folder.name}-200")
    # Odd rows lie between two samples of the page; about a hundred of them.
    rows = range(1, len(fine["t"]) - 1, 2 * max(1, len(fine["t"]) // 200))
    worst = 0.0
    for k, s in zip(rows, page.states([fine["t"][k] for k in rows])):
        for j in range(2):
            worst = max(worst, abs(s["phi"][j] - fine[f"phi{j + 1}"][k]))
        # The tip follows the angles through the arm's kinematics (links of 1.6 m at most).
        assert math.hypot(s["tip"][0] - fine["y"][k], s["tip"][1] - fine["z"][k]) <= 4 * BETWEEN_TOL
    print(f"{page.folder.name}: largest angle error between samples {worst:.3g} rad")
    assert worst <= BETWEEN_TOL


def test_play_advances_time_and_pause_stops_it(page):
    page.seek(0.0)
    # A motion shorter than the test (the conveyor's 0.69 s) would end while it runs.
    slow = page.summary["final"]["tf"] < 5.0
    page.js(f"document.getElementById('speed').value = '{0.1 if slow else 1}';")
    page.driver.find_element("id", "play").click()
    time.sleep(0.25)
    first = page.state()
    assert first["playing"] and first["t"] > 0.0
    time.sleep(0.15)
    assert page.state()["t"] > first["t"]
    page.driver.find_element("id", "play").click()
    paused = page.state()
    assert not paused["playing"]
    time.sleep(0.15)
    assert page.state()["t"] == paused["t"]
    page.js("document.getElementById('speed').value = '1';")


def test_keys_step_one_sample_and_space_plays(page):
    from selenium.webdriver.common.keys import Keys
    t = page.trajectory["t"]
    page.seek(t[10])
    body = page.driver.find_element("tag name", "body")
    body.send_keys(Keys.ARROW_RIGHT)
    assert page.state()["t"] == t[11]
    body.send_keys(Keys.ARROW_LEFT, Keys.ARROW_LEFT)
    assert page.state()["t"] == t[9]
    body.send_keys(Keys.SPACE)
    assert page.state()["playing"]
    body.send_keys(Keys.SPACE)
    assert not page.state()["playing"]


def test_a_click_in_a_plot_seeks_there(page):
    from selenium.webdriver.common.action_chains import ActionChains
    page.seek(0.0)
    over = page.driver.find_element("css selector", '.plot[data-key="velocity"] .u-over')
    ActionChains(page.driver).move_to_element(over).click().perform()  # its middle
    duration = page.summary["final"]["tf"]
    assert abs(page.state()["t"] - duration / 2) < 0.02 * duration


def distinct_colors(png):
    from io import BytesIO
    import numpy
    from PIL import Image
    rgb = numpy.asarray(Image.open(BytesIO(png)).convert("RGB"), dtype=numpy.uint32)
    return len(numpy.unique(rgb[..., 0] << 16 | rgb[..., 1] << 8 | rgb[..., 2]))


def test_the_frame_is_not_blank(page):
    page.seek(page.summary["final"]["tf"] * 0.4)
    # Curves, text and the arm, anti-aliased: a blank or failed page has a handful.
    assert distinct_colors(page.driver.get_screenshot_as_png()) > 1000
    assert distinct_colors(page.driver.find_element("id", "plane").screenshot_as_png) > 100


def test_no_console_error_and_nothing_fetched(page):
    page.collect_log()
    assert [e for e in page.log if e["level"] in ("SEVERE", "WARNING")] == []
    # Nothing but the page itself was loaded.
    assert page.js("return performance.getEntriesByType('resource').length;") == 0


def column(values):
    return {"dtype": "float64",
            "base64": base64.b64encode(struct.pack(f"<{len(values)}d", *values)).decode()}


DATA_TAG = '<script id="twolink-data" type="application/json">'


def page_data(html):
    """The page's embedded data, and where it lies in `html`."""
    start = html.index(DATA_TAG) + len(DATA_TAG)
    end = html.index("</script>", start)
    return json.loads(html[start:end]), start, end


def rewrite_page(html, data, page_file):
    """`html` with its data replaced by `data`, written to `page_file`."""
    _, start, end = page_data(html)
    page_file.write_text(html[:start] + json.dumps(data).replace("/", "\\/") + html[end:])


def test_optional_entries_are_drawn(driver, plans, tmp_path):
    """A simulation (ghost arm), program marks and a cell with a clearance column, given
    in the page's data, are drawn without error; an obstacle moving at a velocity is
    where velocity * t puts it, and the arm is marked where the clearance column is
    below the required clearance."""
    html = (plans / "paper" / "viewer.html").read_text()
    data = page_data(html)[0]
    trajectory = read_trajectory(plans / "paper")
    t = trajectory["t"][::5]
    offset = 0.05  # [rad] the ghost lags visibly
    data["simulation"] = {"label": "simulated", "columns": {
        "t": column(t), "phi1": column([p + offset for p in trajectory["phi1"][::5]]),
        "phi2": column(trajectory["phi2"][::5])}}
    duration = data["duration"]
    data["moves"] = [{"name": "first", "kind": "move", "t_from": 0.0, "t_to": duration / 2},
                     {"name": "wait", "kind": "dwell", "t_from": duration / 2,
                      "t_to": duration / 2 + 1.0}]
    data["corners"] = [duration / 4]
    required = 0.2  # [m] met where sin(t) > -0.5 only
    clearance = [0.25 + 0.1 * math.sin(x) for x in trajectory["t"]]
    velocity = [-0.5 / duration, 0.25 / duration]  # [m/s]
    data["cell"] = {
        "link_radius": [0.1, 0.08], "tool_radius": 0.12, "clearance": required,
        "obstacles": [
            {"name": "box", "polygon": [[-2.5, -2.5], [-1.8, -2.5], [-1.8, -1.8], [-2.5, -1.8]]},
            {"name": "ball", "circle": {"center": [2.0, 2.0], "radius": 0.3},
             "motion": {"velocity": velocity}}],
        "min_clearance": {"distance": min(clearance), "obstacle": "ball", "body": "tool",
                          "t": 0.0, "s": 0.0},
        "waits": [{"t_start": duration / 3, "t_end": duration / 3 + 0.5, "s": 1.0}],
        "delay_s": 0.5}
    data["samples"]["columns"]["clearance"] = column(clearance)
    page_file = tmp_path / "viewer.html"
    rewrite_page(html, data, page_file)
    driver.get_log("browser")
    browser.open_viewer(driver, page_file)
    s = driver.execute_script("window.twolink.seek(arguments[0]); return window.twolink.state();",
                              t[20])
    assert abs(s["ghost"]["phi"][0] - (trajectory["phi1"][100] + offset)) <= SAMPLE_TOL
    assert driver.execute_script(
        "return document.querySelectorAll('.plot[data-key=\"clearance\"]').length;") == 1
    rows = range(0, len(clearance), 97)
    states = driver.execute_script("return arguments[0].map((t) => { window.twolink.seek(t); "
                                   "return window.twolink.state(); });",
                                   [trajectory["t"][k] for k in rows])
    assert {s["tooClose"] for s in states} == {True, False}  # both kinds of sample seen
    for k, s in zip(rows, states):
        assert s["clearance"] == clearance[k]
        assert s["tooClose"] == (clearance[k] < required)
        assert s["obstacles"][0] == {"name": "box", "offset": [0, 0]}
        ball = s["obstacles"][1]["offset"]
        for j in range(2):
            assert abs(ball[j] - velocity[j] * trajectory["t"][k]) <= 1e-12
    assert [e for e in driver.get_log("browser") if e["level"] in ("SEVERE", "WARNING")] == []


def offset_at(motion, t):
    """The obstacle's offset at t, as ObstacleMotion::offset_at in src/cell/cell.cpp."""
    if motion is None:
        return [0.0, 0.0]
    if "velocity" in motion:
        return [v * max(t, 0.0) for v in motion["velocity"]]
    w = motion["waypoints"]
    if t <= w[0][0]:
        return w[0][1:]
    if t >= w[-1][0]:
        return w[-1][1:]
    i = next(k for k in range(len(w)) if t < w[k][0])
    u = (t - w[i - 1][0]) / (w[i][0] - w[i - 1][0])
    return [w[i - 1][j] + u * (w[i][j] - w[i - 1][j]) for j in (1, 2)]


# The offset of a moving obstacle in the page against the C++ formula evaluated here
# in double precision: the same operations, at most a rounding apart.
OFFSET_TOL = 1e-12  # [m]


@pytest.fixture(scope="module")
def conveyor(driver, plans):
    return Page(driver, plans / "conveyor")


def test_a_moving_obstacle_is_where_its_motion_puts_it(conveyor):
    cell = conveyor.summary["cell"]
    part = next(o for o in cell["obstacles"] if o["name"] == "part")
    assert "waypoints" in part["motion"]
    duration = conveyor.summary["final"]["tf"]
    times = [0.0, 0.1234, 0.4, duration / 2, duration]
    for t, s in zip(times, conveyor.states(times)):
        assert [o["name"] for o in s["obstacles"]] == [o["name"] for o in cell["obstacles"]]
        for o, shown in zip(cell["obstacles"], s["obstacles"]):
            expected = offset_at(o.get("motion"), t)
            for j in range(2):
                assert abs(shown["offset"][j] - expected[j]) <= OFFSET_TOL, (o["name"], t)
    # The part rides up 0.5 m/s: 0.2 m at 0.4 s (a page that ignores the motion fails).
    assert abs(conveyor.seek(0.4)["obstacles"][1]["offset"][1] - 0.2) <= OFFSET_TOL


def test_the_clearance_shown_is_trajectory_csvs(conveyor):
    t = conveyor.trajectory["t"]
    c = conveyor.trajectory["clearance"]
    rows = list(range(0, len(t), 7)) + [len(t) - 1]
    for k, s in zip(rows, conveyor.states([t[k] for k in rows])):
        assert s["clearance"] == c[k], k
        assert not s["tooClose"]  # the plan keeps cell.clearance
    # Between two samples, the nearer sample's value.
    k = len(t) // 2
    assert conveyor.seek(t[k] + 0.25 * (t[k + 1] - t[k]))["clearance"] == c[k]
    assert conveyor.seek(t[k] + 0.75 * (t[k + 1] - t[k]))["clearance"] == c[k + 1]
    assert conveyor.js("return document.querySelectorAll("
                       "'.plot[data-key=\"clearance\"]').length;") == 1


def test_a_plan_without_a_cell_draws_none(driver, plans):
    page = Page(driver, plans / "optimal")
    s = page.seek(1.0)
    assert s["obstacles"] == [] and s["clearance"] is None and not s["tooClose"]
    assert page.js("return document.querySelectorAll('.plot[data-key=\"clearance\"]').length;") == 0
