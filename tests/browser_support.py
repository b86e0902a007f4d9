"""What the browser tests share (tests/report, tests/server): headless Chromium through Debian's
chromium-driver and python3-selenium, and a bounded wait on a script's value."""

import os
import time

try:
    from selenium import webdriver
    from selenium.webdriver.chrome.options import Options
    from selenium.webdriver.chrome.service import Service
except ImportError:
    webdriver = None

CHROMEDRIVER = "/usr/bin/chromedriver"


def missing(test_name):
    """Why headless Chromium cannot be driven here (None when it can)."""
    if webdriver is None:
        return "%s: python3-selenium is not installed (scripts/setup.sh installs it)" % test_name
    if not os.path.exists(CHROMEDRIVER):
        return "%s: %s is missing (scripts/setup.sh installs chromium-driver)" % (test_name, CHROMEDRIVER)
    return None


def headless_chrome(*arguments, browser_log=False):
    """A headless Chromium (1280x1600, no sandbox, no GPU) with `arguments` added."""
    options = Options()
    for argument in ("--headless=new", "--no-sandbox", "--disable-gpu", "--window-size=1280,1600") + arguments:
        options.add_argument(argument)
    if browser_log:
        options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    return webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)


def wait_for(driver, script, timeout_s, *args):
    """Runs `script` until it returns a truthy value or `timeout_s` passes; returns the last value."""
    deadline = time.monotonic() + timeout_s
    value = None
    while time.monotonic() < deadline:
        value = driver.execute_script(script, *args)
        if value:
            return value
        time.sleep(0.1)
    return value
