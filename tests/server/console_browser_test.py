#!/usr/bin/python3
"""The operator console in a real browser: `kecra serve default --token T` on a free port with a
fresh checkpoint database, knowledge graph and image folder, driven through the page only in
headless Chromium (Debian's chromium, chromium-driver and python3-selenium), as an operator would:
open /?token=T once (the cookie carries the token from then on), type the instruction and start,
correct the sub-tasks once in words, approve, watch the execution, approve the executed poses,
check the steps and the goal; then rewind to the first task review in the history panel, take the
other branch (approve there), and check the history holds both branches. Also checks a refused
instruction's error, that the scene image changes with the execution and with "show detections",
that nothing was fetched from another origin, that the page logged no errors, the results page
(with --results DB, else its "started without --results"), and that the thread is all there after
the server restarts. Writes a screenshot of each stage and the server's output into --artifacts.
Exit status 0 when every check holds, 1 otherwise (each failed check on its own line)."""

import argparse
import os
import queue
import re
import secrets
import shutil
import subprocess
import sys
import tempfile
import threading
import time
import urllib.error
import urllib.request

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from browser_support import headless_chrome, missing, wait_for  # noqa: E402

if missing("console_browser_test"):
    print(missing("console_browser_test"))
    sys.exit(1)
from selenium.common.exceptions import StaleElementReferenceException  # noqa: E402
from selenium.webdriver.common.by import By  # noqa: E402
from selenium.webdriver.support.ui import Select  # noqa: E402

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
INSTRUCTION = "put the red cube on top of the blue cube"
# The scenario asks for the right arm only; the reference planner reads this as an arm request
# and keeps (re-plans) the pick and the place with the right arm: a second task round, same plan.
CORRECTION = "please use the right arm for the red cube"
STEP_WAIT_S = 120   # one agent step (an execution takes up to ~60 s on a slow machine)
START_WAIT_S = 60   # the server's listening line

# The scene image: [checkpoint, src, width, height, hash of its pixels] once it has loaded for the
# checkpoint the page shows (and its src holds arguments[0], when given), else null.
IMAGE_SCRIPT = """
const img = document.getElementById('scene-image');
const cp = document.getElementById('thread-checkpoint').textContent;
if (!img || !img.complete || !img.naturalWidth || img.dataset.checkpoint !== cp) return null;
if (arguments[0] && !img.getAttribute('src').includes(arguments[0])) return null;
const canvas = document.createElement('canvas');
canvas.width = img.naturalWidth;
canvas.height = img.naturalHeight;
const g = canvas.getContext('2d');
g.drawImage(img, 0, 0);
const pixels = g.getImageData(0, 0, canvas.width, canvas.height).data;
let h = 2166136261;
for (let i = 0; i < pixels.length; i++) { h ^= pixels[i]; h = Math.imul(h, 16777619) >>> 0; }
return [cp, img.getAttribute('src'), img.naturalWidth, img.naturalHeight, h];
"""


class Fatal(Exception):
    """A check the rest of the test depends on failed."""


def click(driver, by, value, attempts=5):
    """Clicks an element the page may re-render at any moment (the thread list, the history)."""
    for attempt in range(attempts):
        try:
            driver.find_element(by, value).click()
            return
        except StaleElementReferenceException:
            if attempt == attempts - 1:
                raise
            time.sleep(0.1)


class Server:
    """`kecra serve` in its own process group; its output is kept (and written to server.log)."""

    def __init__(self, command, log_path):
        self.lines = []
        self.log_path = log_path
        self.found = queue.Queue()
        self.process = subprocess.Popen(command, cwd=REPO, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                        stdin=subprocess.DEVNULL, text=True, bufsize=1, start_new_session=True)
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self):
        for line in self.process.stdout:
            self.lines.append(line.rstrip("\n"))
            match = re.search(r"listening on (http://\S+)", line)
            if match:
                self.found.put(match.group(1))
        self.found.put(None)  # the output ended

    def url(self, timeout_s):
        """The URL of the listening line, or None when the server ended or said nothing in time."""
        try:
            return self.found.get(timeout=timeout_s)
        except queue.Empty:
            return None

    def stop(self):
        if self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait(timeout=10)
        with open(self.log_path, "w") as log:
            log.write("\n".join(self.lines) + "\n")

    def tail(self, n=20):
        return "\n".join(self.lines[-n:])


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--kecra", required=True)
    parser.add_argument("--artifacts", required=True)
    parser.add_argument("--results", help="a results database: the server gets --results and the results page is checked")
    args = parser.parse_args()

    os.makedirs(args.artifacts, exist_ok=True)
    stale = os.path.join(args.artifacts, "failure.png")
    if os.path.exists(stale):
        os.remove(stale)
    os.environ.setdefault("KECRA_DATA_DIR", REPO)
    work = tempfile.mkdtemp(prefix="kecra_console_test_")
    # A token: the page must work with the cookie that opening /?token=T sets.
    token = secrets.token_hex(16)
    command = [args.kecra, "serve", "default", "--port", "0", "--checkpoints", os.path.join(work, "cp.db"),
               "--kg", os.path.join(work, "kg.db"), "--images", os.path.join(work, "images"), "--token", token]
    if args.results:
        command += ["--results", args.results]
    began = time.monotonic()
    servers = []  # every server started, the running one last
    driver = None
    failures = []

    def start_server(log_name):
        """Starts `kecra serve` on the test's databases; returns its origin (http://127.0.0.1:PORT)."""
        servers.append(Server(command, os.path.join(args.artifacts, log_name)))
        url = servers[-1].url(START_WAIT_S)
        if not url:
            raise Fatal("kecra serve printed no 'listening on http://...' line (exit %s):\n%s"
                        % (servers[-1].process.poll(), servers[-1].tail()))
        print("server: " + url)
        return re.match(r"http://[^/?#]+", url).group(0)

    def check(condition, message):
        if not condition:
            failures.append(message)
        return condition

    try:
        origin = start_server("server.log")

        driver = headless_chrome(browser_log=True)
        stage = Stages(driver, args.artifacts)

        check(http_status(origin + "/api/info") == 401, "api/info without the token did not answer 401")

        # 1. The page (opened once with the token, which sets the cookie): the scenario and mode
        # selects are filled from api/info.
        driver.get(origin + "/?token=" + token)
        ready = wait_for(driver, "return document.readyState === 'complete'"
                                 " && document.getElementById('scenario').options.length > 0"
                                 " && document.getElementById('mode').options.length > 0", 20)
        if not ready:
            raise Fatal("the console did not load api/info (scenario and mode selects are empty)")
        scenarios = [o.get_attribute("value") for o in Select(driver.find_element(By.ID, "scenario")).options]
        check("default" in scenarios, "scenarios offered: %s, expected 'default' among them" % scenarios)
        stage.shot("01_start")

        # An instruction that names nothing on the table is refused, and the page says why.
        driver.find_element(By.ID, "instruction").send_keys("make me a sandwich")
        driver.find_element(By.ID, "start").click()
        refused = wait_for(driver, "const e = document.getElementById('error');"
                                   " return !e.hidden && !document.getElementById('start').disabled ? e.textContent : null", 30)
        check(refused and refused.startswith("400"), "starting a thread for 'make me a sandwich': the error area shows %r" % refused)
        driver.find_element(By.ID, "instruction").clear()

        # 2. Start a thread by typing the instruction: it waits at the task review.
        driver.find_element(By.ID, "instruction").send_keys(INSTRUCTION)
        if "default" in scenarios:
            Select(driver.find_element(By.ID, "scenario")).select_by_value("default")
        Select(driver.find_element(By.ID, "mode")).select_by_value("kecra")
        driver.find_element(By.ID, "start").click()
        stage.wait_status("awaiting_tasks")
        check(stage.text("review-kind").startswith("(tasks, round 0"), "first review: %r" % stage.text("review-kind"))
        tasks = stage.table("tasks-table")
        check(len(tasks) >= 2, "sub-tasks shown at the first review: %s" % tasks)
        check(all(row[3] == "right" for row in tasks), "the sub-tasks' arms: %s, expected the right arm" % tasks)
        check(any(row[1] == "place" and row[5] == "blue cube" for row in tasks),
              "no place onto the blue cube among the sub-tasks: %s" % tasks)
        check(stage.text("environment").count("cube") >= 2, "the environment text: %r" % stage.text("environment"))
        thread_id = stage.text("thread-id")
        check(wait_for(driver, "return [...document.querySelectorAll('#threads button.thread')]"
                               ".some(b => b.dataset.id === arguments[0])", 10, thread_id),
              "the new thread %r is not in the thread list" % thread_id)
        before = wait_for(driver, IMAGE_SCRIPT, 60, "")
        if not check(before, "the scene image of the task review did not load"):
            before = [None] * 5
        print("task review: checkpoint %s, image %s %dx%d" % (before[0], before[1], before[2] or 0, before[3] or 0))
        stage.shot("02_tasks")

        # 3. One correction in words: a second task round.
        driver.find_element(By.ID, "correction").send_keys(CORRECTION)
        driver.find_element(By.ID, "send-correction").click()
        stage.wait("the second task review",
                   "return document.getElementById('thread-status').textContent === 'awaiting_tasks'"
                   " && document.getElementById('review-kind').textContent.startsWith('(tasks, round 1')"
                   " && !document.getElementById('approve').disabled")
        tasks = stage.table("tasks-table")
        check(len(tasks) >= 2 and all(row[3] == "right" for row in tasks),
              "sub-tasks after the correction: %s, expected the right arm throughout" % tasks)
        check(any(row[7] == CORRECTION for row in stage.table("history")),
              "the correction is not in the history as the answer that left a checkpoint")
        stage.shot("03_tasks_corrected")

        # 4. Approve: poses are generated and executed; the activity shows the progress.
        driver.find_element(By.ID, "approve").click()
        activities = stage.wait_status("awaiting_poses", watch="activity")
        busy = [a for a in activities if a and a != "idle"]
        print("activity seen: %s" % busy)
        check(any("pose" in a for a in busy), "no execution progress shown in #activity: %s" % activities)
        poses = stage.table("poses-table")
        check(len(poses) >= 3, "executed poses shown: %d rows" % len(poses))
        check(all(re.fullmatch(r"-?\d+\.\d{3}", cell) for row in poses for cell in row[1:7]),
              "pose numbers not shown with 3 decimals: %s" % poses[:2])
        check(stage.text("execution-status") == "completed", "execution status: %r" % stage.text("execution-status"))
        after = wait_for(driver, IMAGE_SCRIPT, 60, "")
        if check(after, "the scene image of the pose review did not load"):
            check(after[0] != before[0] and after[1] != before[1],
                  "the scene image did not move to the new checkpoint: %s -> %s" % (before[:2], after[:2]))
            check(after[4] != before[4], "the scene image's pixels did not change with the execution")
        stage.shot("04_poses")

        # "show detections": the same checkpoint with perception's detections drawn on it.
        driver.find_element(By.ID, "detections").click()
        overlay = wait_for(driver, IMAGE_SCRIPT, 60, "detections=1")
        if check(overlay, "the scene image with detections did not load") and after:
            check(overlay[0] == after[0] and overlay[4] != after[4],
                  "the detections image: checkpoint %s, same pixels as without: %s" % (overlay[0], overlay[4] == after[4]))
        stage.shot("04b_detections")
        driver.find_element(By.ID, "detections").click()

        # 5. Approve the executed poses: the episode ends with the goal met.
        driver.find_element(By.ID, "approve").click()
        stage.wait_status("ended")
        check(stage.text("steps") == "6", "steps after a correction and two approvals: %r, expected 6" % stage.text("steps"))
        stage.wait("the outcome", "return !document.getElementById('outcome').hidden")
        check(stage.text("goal").startswith("goal holds"), "goal: %r" % stage.text("goal"))
        verdicts = stage.table("goal-verdicts")
        check(len(verdicts) >= 1 and all(row[1] == "yes" for row in verdicts), "goal verdicts: %s" % verdicts)
        stage.shot("05_ended")

        # 6. Rewind to the first task review in the history panel; approve there (the other branch).
        first = driver.execute_script(
            "const b = [...document.querySelectorAll('#history button.rewind-here')]"
            ".sort((x, y) => x.dataset.checkpoint - y.dataset.checkpoint)[0]; return b ? b.dataset.checkpoint : null")
        if not first:
            raise Fatal("no 'rewind here' control in the history panel")
        click(driver, By.ID, "rewind-" + first)
        stage.wait("the rewind panel", "return !document.getElementById('rewind-panel').hidden"
                                       " && document.querySelectorAll('#rewind-tasks-table tbody tr').length > 0")
        check(len(stage.table("rewind-tasks-table")) >= 2, "the rewound review shows no sub-tasks")
        stage.shot("06_rewind")
        driver.find_element(By.ID, "rewind-approve").click()
        stage.wait_status("awaiting_poses")
        stage.shot("07_branch_poses")
        driver.find_element(By.ID, "approve").click()
        stage.wait_status("ended")
        check(stage.text("steps") == "4", "steps on the approved branch: %r, expected 4" % stage.text("steps"))
        stage.wait("the outcome", "return !document.getElementById('outcome').hidden")
        check(stage.text("goal").startswith("goal holds"), "goal on the second branch: %r" % stage.text("goal"))

        # Both branches in the history: two ends, one on the current branch, and a branch split at `first`.
        history = driver.execute_script(
            "return [...document.querySelectorAll('#history tbody tr')].map(r => [r.dataset.checkpoint,"
            " r.dataset.branch, r.dataset.onBranch, r.cells[3].textContent, r.cells[8].textContent])")
        ends = [row for row in history if row[3] == "__end__"]
        check(len(ends) == 2 and sorted(row[2] for row in ends) == ["false", "true"],
              "history ends (checkpoint, branch, on branch): %s, expected one on and one off the current branch"
              % [row[:3] for row in ends])
        check(len({row[1] for row in history}) >= 2, "history shows one branch only")
        children = [row for row in history if row[4] == first]
        check(len(children) == 2, "checkpoint %s has %d children in the history, expected 2" % (first, len(children)))
        check(any(row[2] == "false" for row in history) and any(row[2] == "true" for row in history),
              "history does not mark current and other branches")
        stage.shot("08_branches", full=True)

        # Followed live through the event stream (the page polls only when the stream fails).
        check(stage.text("live") == "live: following the event stream", "the page fell back to %r" % stage.text("live"))

        # Nothing from elsewhere, no page errors.
        remote = driver.execute_script("return performance.getEntriesByType('resource').map(e => e.name)"
                                       ".filter(n => !n.startsWith(arguments[0] + '/'))", origin)
        check(remote == [], "resources fetched from another origin: %s" % remote)
        check(driver.find_element(By.ID, "error").get_attribute("hidden") is not None,
              "the page shows an error: %r" % stage.text("error"))
        # The refused start above is logged as a failed request; nothing else may be.
        refusal = origin + "/api/threads - Failed to load resource: the server responded with a status of 400"
        errors = [e["message"] for e in driver.get_log("browser") if e["level"] == "SEVERE"
                  and "favicon.ico" not in e["message"] and not e["message"].startswith(refusal)]
        check(errors == [], "browser console errors: %s" % errors)

        check_results_page(driver, origin, args, check)

        # A restarted server loses nothing: the thread is in the list, with both branches.
        servers[-1].stop()
        origin = start_server("server_restarted.log")
        driver.get(origin + "/?token=" + token)
        if not wait_for(driver, "return [...document.querySelectorAll('#threads button.thread')]"
                                ".some(b => b.dataset.id === arguments[0])", 20, thread_id):
            raise Fatal("after a restart the thread list lacks %r" % thread_id)
        click(driver, By.CSS_SELECTOR, "#threads button.thread[data-id='%s']" % thread_id)
        stage.wait_status("ended")
        rows = stage.table("history")
        check(len(rows) == len(history) and stage.text("steps") == "4",
              "after a restart: %d history rows (expected %d), %r steps (expected 4)" % (len(rows), len(history), stage.text("steps")))
        stage.wait("the outcome after the restart", "return !document.getElementById('outcome').hidden")
        check(stage.text("goal").startswith("goal holds"), "goal after the restart: %r" % stage.text("goal"))
        stage.shot("10_restarted")
    except Fatal as fatal:
        failures.append(str(fatal))
    except Exception as error:  # the browser or the page broke: report it like a failed check
        failures.append("%s: %s" % (type(error).__name__, str(error).splitlines()[0] if str(error) else ""))
    finally:
        if driver is not None:
            if failures:
                try:
                    driver.save_screenshot(os.path.join(args.artifacts, "failure.png"))
                    failures.append("page error area: %r; status %r" % (
                        driver.execute_script("return document.getElementById('error').textContent"),
                        driver.execute_script("const s = document.getElementById('thread-status');"
                                              " return s ? s.textContent : null")))
                except Exception as e:  # the browser itself failed; report what we have
                    failures.append("no failure screenshot: %s" % e)
            driver.quit()
        for server in servers:
            server.stop()
        shutil.rmtree(work, ignore_errors=True)

    for failure in failures:
        print("FAILED: " + failure)
    if failures and servers:
        print("server output (last lines):\n" + servers[-1].tail())
    print("screenshots in %s; %.1f s" % (args.artifacts, time.monotonic() - began))
    return 1 if failures else 0


def http_status(url):
    """The HTTP status of a GET of `url` (without any token)."""
    try:
        with urllib.request.urlopen(url, timeout=10) as response:
            return response.status
    except urllib.error.HTTPError as error:
        return error.code


def check_results_page(driver, origin, args, check):
    """/results: without --results it says so; with it, runs, Table 1, trials and one trial's
    images and video."""
    driver.get(origin + "/results")
    loaded = wait_for(driver, "return document.readyState === 'complete' && (!document.getElementById('no-results').hidden"
                              " || document.querySelectorAll('#trials-table tbody tr').length > 0)", 20)
    if not args.results:
        shown = driver.execute_script("const p = document.getElementById('no-results'); return p.hidden ? '' : p.textContent")
        check(loaded and "started without --results" in shown, "the results page without --results: %r" % shown)
        driver.save_screenshot(os.path.join(args.artifacts, "09_results.png"))
        return
    if not check(loaded, "the results page listed no trials"):
        return
    counts = driver.execute_script("return ['runs-table', 'table1', 'trials-table'].map(id =>"
                                   " document.querySelectorAll('#' + id + ' tbody tr').length)")
    check(all(n > 0 for n in counts), "results rows (runs, Table 1, trials): %s" % counts)
    rate = driver.execute_script("const r = document.querySelector('#table1 tbody tr'); return r ? r.cells[6].textContent : ''")
    check(re.fullmatch(r"[\d.]+ % \[[\d.]+, [\d.]+\]", rate or ""), "Table 1's rate cell: %r" % rate)
    click(driver, By.CSS_SELECTOR, "#trials-table tbody tr")
    images = wait_for(driver, "const i = [...document.querySelectorAll('#trial-images img')];"
                              " return !document.getElementById('trial').hidden && i.length && i.every(x => x.complete)"
                              " ? i.map(x => x.naturalWidth) : null", 20)
    check(images and all(w > 0 for w in images), "the trial's images: %s" % images)
    if driver.execute_script("return !document.getElementById('trial-video-box').hidden"):
        driver.execute_script("const v = document.getElementById('trial-video'); v.muted = true; v.play().catch(() => {})")
        state = wait_for(driver, "const v = document.getElementById('trial-video');"
                                 " return v.error ? 'error ' + v.error.code : (v.readyState >= 2 ? v.readyState : null)", 30)
        check(state == 2 or state == 3 or state == 4, "the trial's video did not become playable: %s" % state)
    driver.save_screenshot(os.path.join(args.artifacts, "09_results.png"))
    remote = driver.execute_script("return performance.getEntriesByType('resource').map(e => e.name)"
                                   ".filter(n => !n.startsWith(arguments[0] + '/'))", origin)
    check(remote == [], "the results page fetched from another origin: %s" % remote)


class Stages:
    """Waits on the page's status and writes the stage screenshots."""

    def __init__(self, driver, artifacts):
        self.driver = driver
        self.artifacts = artifacts

    def text(self, element_id):
        return self.driver.execute_script(
            "const e = document.getElementById(arguments[0]); return e ? e.textContent.trim() : null", element_id)

    def table(self, element_id):
        """The cells' texts of a table's body rows."""
        return self.driver.execute_script(
            "const t = document.getElementById(arguments[0]); if (!t) return [];"
            " return [...t.tBodies[0].rows].map(r => [...r.cells].map(c => c.textContent.trim()))", element_id)

    def wait(self, what, script, timeout_s=STEP_WAIT_S):
        if not wait_for(self.driver, script, timeout_s):
            raise Fatal("waited %d s for %s; the status is %r, the activity %r" % (
                timeout_s, what, self.text("thread-status"), self.text("activity")))

    def wait_status(self, status, watch=None):
        """Waits until #thread-status reads `status` and the answer controls match it; returns the
        distinct texts the element `watch` showed meanwhile, in order."""
        seen = []
        waiting = status in ("awaiting_tasks", "awaiting_poses")
        deadline = time.monotonic() + STEP_WAIT_S
        while time.monotonic() < deadline:
            shown, controls, watched = self.driver.execute_script(
                "const w = arguments[0] ? document.getElementById(arguments[0]) : null;"
                " return [document.getElementById('thread-status').textContent,"
                " !document.getElementById('answer-controls').hidden && !document.getElementById('approve').disabled,"
                " w ? w.textContent : null]", watch)
            if watch and (not seen or seen[-1] != watched):
                seen.append(watched)
            if shown == status and controls == waiting:
                return seen
            time.sleep(0.05)
        raise Fatal("waited %d s for status %s; it is %r (activity %r, error %r)" % (
            STEP_WAIT_S, status, self.text("thread-status"), self.text("activity"), self.text("error")))

    def shot(self, name, full=False):
        if full:  # the whole page, history panel included
            height = self.driver.execute_script("return document.body.scrollHeight")
            self.driver.set_window_size(1280, min(max(height + 40, 1600), 8000))
            time.sleep(0.3)
        self.driver.save_screenshot(os.path.join(self.artifacts, name + ".png"))
        print("stage %s" % name)


if __name__ == "__main__":
    sys.exit(main())
