#!/usr/bin/env python3
"""Screenshot of a viewer.html in headless Chromium, at a chosen time of the plan.

  /usr/bin/python3 tools/viewer_screenshot.py PAGE OUT.png [--time T] [--size 1400x900]

PAGE is a page written by `twolink view DIR` or `twolink plan ... --view`; T [s] the
time shown (default: 40 % of the duration). Needs Debian chromium, chromium-driver
and python3-selenium (tests/browser/browser.py starts the browser). Exit code 2
when no browser can be started.
"""
import argparse
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "tests" / "browser"))
import browser  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("page", type=pathlib.Path)
    parser.add_argument("out", type=pathlib.Path)
    parser.add_argument("--time", type=float, help="time shown [s]")
    parser.add_argument("--size", default="1400x900", help="window size, WIDTHxHEIGHT [px]")
    args = parser.parse_args()
    width, height = (int(v) for v in args.size.split("x"))
    try:
        driver = browser.start(width, height)
    except browser.Unavailable as e:
        print(f"viewer_screenshot.py: {e}", file=sys.stderr)
        return 2
    try:
        browser.open_viewer(driver, args.page)
        duration = driver.execute_script("return window.twolink.duration;")
        t = 0.4 * duration if args.time is None else args.time
        driver.execute_script("window.twolink.seek(arguments[0]);", t)
        # The seek draws at the next frame.
        driver.execute_script("return new Promise((done) => requestAnimationFrame(() => "
                              "requestAnimationFrame(done)));")
        driver.save_screenshot(str(args.out))
        errors = [e for e in driver.get_log("browser") if e["level"] == "SEVERE"]
        if errors:
            print(f"viewer_screenshot.py: the page logged errors: {errors}", file=sys.stderr)
            return 1
    finally:
        driver.quit()
    print(f"wrote {args.out} (t = {t:.3f} s of {duration:.3f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
