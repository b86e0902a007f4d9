#!/usr/bin/python3
"""The report page in a real browser: `kecra report` of the fixture results database, opened from
the file system in headless Chromium (Debian's chromium, chromium-driver and python3-selenium).
Checks that Table 1, every plot and the checkpoint images render, that a video reaches a playable
state, that nothing was fetched from the network, and writes screenshots as test artefacts.
Exit status 0 when every check holds, 1 otherwise (each failed check on its own line)."""

import argparse
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from browser_support import headless_chrome, missing, wait_for  # noqa: E402

HAVE_CURRENT_DATA = 2  # HTMLMediaElement.readyState: a frame can be shown


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--kecra", required=True)
    parser.add_argument("--results", required=True)
    parser.add_argument("--artifacts", required=True)
    args = parser.parse_args()

    os.makedirs(args.artifacts, exist_ok=True)
    page = os.path.join(os.path.abspath(args.artifacts), "report.html")
    label = "long_horizon/lh_01_green_on_blue_then_left_of_purple/v0/t0"
    made = subprocess.run([args.kecra, "report", args.results, "-o", page, "--trial", label],
                          capture_output=True, text=True, timeout=120)
    if made.returncode != 0:
        print("kecra report failed (%d): %s%s" % (made.returncode, made.stdout, made.stderr))
        return 1
    print(made.stdout.strip())
    if missing("report_browser_test"):
        print(missing("report_browser_test"))
        return 1

    driver = headless_chrome("--autoplay-policy=no-user-gesture-required")
    failures = []

    def check(condition, message):
        if not condition:
            failures.append(message)

    try:
        driver.get("file://" + page)
        wait_for(driver, "return document.readyState === 'complete'", 20)

        # Table 1: a row per mode in the success and the steps tables.
        rows = driver.execute_script(
            "return ['table1-success', 'table1-steps'].map(id => {"
            " const t = document.getElementById(id); return t ? t.tBodies[0].rows.length : -1; })")
        check(rows == [3, 3], "Table 1 rows (success, steps): %s, expected [3, 3]" % rows)
        header = driver.execute_script(
            "const t = document.getElementById('table1-success'); return t ? t.tHead.innerText : ''")
        check("Single-arm" in header and "paper" in header, "Table 1 header: %r" % header)

        # Every plot: an image that decoded to its size.
        plots = wait_for(driver,
                         "const p = [...document.querySelectorAll('img.plot')];"
                         " return p.every(i => i.complete) ? p.map(i => [i.alt, i.naturalWidth, i.naturalHeight]) : null",
                         20)
        check(plots is not None and len(plots) == 8, "plots: %s, expected 8" % (len(plots) if plots else plots))
        for alt, width, height in plots or []:
            check(width > 100 and height > 100, "plot '%s' did not render (%dx%d)" % (alt, width, height))

        # The checkpoint images of the trial asked for.
        images = driver.execute_script(
            "return [...document.querySelectorAll('img.checkpoint')].map(i => i.complete ? i.naturalWidth : 0)")
        check(len(images) >= 2 and all(w > 0 for w in images), "checkpoint images: %s" % images)

        # Videos: present, and the first plays (H.264 in MP4 from the media folder beside the page).
        count = driver.execute_script("return document.querySelectorAll('video').length")
        check(count >= 1, "videos on the page: %d" % count)
        if count:
            driver.execute_script("const d = document.querySelector('details.trial'); if (d) d.open = true;"
                                  "const v = document.querySelector('video'); v.scrollIntoView();"
                                  "v.muted = true; v.play().catch(() => {});")
            state = wait_for(driver,
                             "const v = document.querySelector('video');"
                             " if (v.error) return 'error ' + v.error.code;"
                             " return v.readyState >= %d ? [v.readyState, v.videoWidth, v.duration] : null" % HAVE_CURRENT_DATA,
                             30)
            check(isinstance(state, list) and state[1] > 0 and state[2] > 0,
                  "the first video did not reach a playable state: %s" % state)
            print("video: readyState %s, width %s, duration %s s" % tuple(state) if isinstance(state, list) else state)
            driver.save_screenshot(os.path.join(args.artifacts, "report_video.png"))

        # Nothing from the network: every resource is a data URI or a file.
        remote = driver.execute_script(
            "return performance.getEntriesByType('resource').map(e => e.name)"
            ".filter(n => !n.startsWith('data:') && !n.startsWith('file:'))")
        check(remote == [], "resources fetched from elsewhere: %s" % remote)

        driver.execute_script("window.scrollTo(0, 0)")
        driver.save_screenshot(os.path.join(args.artifacts, "report_top.png"))
        height = driver.execute_script("return document.body.scrollHeight")
        driver.set_window_size(1280, min(height + 40, 16000))
        time.sleep(0.3)
        driver.save_screenshot(os.path.join(args.artifacts, "report_screenshot.png"))
    finally:
        driver.quit()

    for failure in failures:
        print("FAILED: " + failure)
    print("screenshots in " + args.artifacts)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
