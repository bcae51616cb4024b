"""Headless Chromium for the viewer's tests and screenshots (Debian `chromium`,
`chromium-driver`, `python3-selenium`).

start() returns a WebDriver, or raises Unavailable saying what is missing;
open_viewer() loads a viewer.html from file:// and waits for its first frame.
"""
import os
import pathlib
import shutil
import sys
import time

CHROMEDRIVER = "/usr/bin/chromedriver"
# What a page gets to draw its first frame before the test gives up [s].
READY_TIMEOUT = 20.0


class Unavailable(Exception):
    """No browser here: the reason, with what to install."""


def start(width=1400, height=900):
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service
    except ImportError as e:
        raise Unavailable(
            f"selenium is not importable by {sys.executable} ({e}): install python3-selenium "
            "and run the tests with /usr/bin/python3") from e
    driver_path = CHROMEDRIVER if os.path.exists(CHROMEDRIVER) else shutil.which("chromedriver")
    if not driver_path:
        raise Unavailable("chromedriver not found: install chromium and chromium-driver")
    options = webdriver.ChromeOptions()
    # As root Chromium needs --no-sandbox; a fixed window size keeps screenshots alike.
    for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                f"--window-size={width},{height}", "--hide-scrollbars"):
        options.add_argument(arg)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    try:
        return webdriver.Chrome(service=Service(driver_path), options=options)
    except Exception as e:  # a driver without its browser, or one that cannot start
        raise Unavailable(f"headless Chromium does not start: {e}".splitlines()[0]) from e


def open_viewer(driver, page):
    """Loads `page` (a path) and waits until the page says its first frame is drawn."""
    driver.get(pathlib.Path(page).resolve().as_uri())
    deadline = time.monotonic() + READY_TIMEOUT
    while driver.execute_script("return document.documentElement.dataset.ready") != "true":
        if time.monotonic() > deadline:
            raise AssertionError(f"{page}: not ready after {READY_TIMEOUT} s; console: "
                                 f"{driver.get_log('browser')}")
        time.sleep(0.02)
