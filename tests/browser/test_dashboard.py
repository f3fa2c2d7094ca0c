"""The live dashboard of `harness monitor`, end to end in a real headless browser.

A stream goes into the monitor's standard input; the page it serves is opened in Chromium,
and every figure the page shows (as its elements' `data-value`, the number before rounding)
must equal the one the monitor's JSON line of the same update gives, bit for bit. A second
batch of samples must reach the open page live. A screenshot of the page as a cab tablet
shows it is saved for a person to look at (target/dashboard.png, or DASHBOARD_SCREENSHOT).
"""

import json
import math
import os
import queue
import re
import shutil
import subprocess
import tempfile
import threading
import time
from pathlib import Path

import pytest
from selenium import webdriver
from selenium.webdriver.chrome.options import Options
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.by import By

ROOT = Path(__file__).resolve().parents[2]
RATE = 200


def harness_binary():
    binary = os.environ.get("HARNESS_BIN") or str(ROOT / "target" / "debug" / "harness")
    if not Path(binary).is_file():
        pytest.fail(f"no harness at {binary}: build it (cargo build -p harness) or set HARNESS_BIN")
    return binary


def browser_paths():
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    driver = shutil.which("chromedriver")
    if not chromium or not driver:
        pytest.fail("no chromium and chromedriver: scripts/bootstrap.sh installs them")
    return chromium, driver


def samples(start, count):
    """Three axes of a seat on rough ground: a few tones with a slow swell, deterministic."""
    lines = []
    for k in range(start, start + count):
        t = k / RATE
        swell = 1.0 + 0.5 * math.sin(2 * math.pi * t / 40.0)
        x = 0.35 * swell * math.sin(2 * math.pi * 1.6 * t)
        y = 0.25 * swell * math.sin(2 * math.pi * 2.3 * t + 0.4)
        z = 0.9 * swell * math.sin(2 * math.pi * 4.5 * t) + 0.2 * math.sin(2 * math.pi * 11 * t)
        lines.append(f"{t!r},{x!r},{y!r},{z!r}\n")
    return "".join(lines)


class Monitor:
    def __init__(self):
        self.process = subprocess.Popen(
            [harness_binary(), "monitor", "-", "--rate", str(RATE), "--json",
             "--serve", "127.0.0.1:0"],
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        )
        self.updates = queue.Queue()
        self.said = queue.Queue()
        threading.Thread(target=self._read, args=(self.process.stdout, self.updates), daemon=True).start()
        threading.Thread(target=self._read, args=(self.process.stderr, self.said), daemon=True).start()

    @staticmethod
    def _read(stream, into):
        for line in stream:
            into.put(line.rstrip("\n"))

    def address(self):
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline:
            try:
                line = self.said.get(timeout=1)
            except queue.Empty:
                continue
            match = re.match(r"dashboard: (http://\S+)", line)
            if match:
                return match.group(1)
        pytest.fail("the monitor did not say where its dashboard is")

    def send(self, text):
        self.process.stdin.write(text)
        self.process.stdin.flush()

    def last_update(self, sequence):
        """The JSON update with this sequence number, waiting for it."""
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            try:
                event = json.loads(self.updates.get(timeout=1))
            except queue.Empty:
                continue
            if event.get("event") == "update" and event["sequence"] == sequence:
                return event
        pytest.fail(f"no update {sequence} came")

    def stop(self):
        if self.process.poll() is None:
            self.process.stdin.close()
            try:
                self.process.wait(timeout=30)
            except subprocess.TimeoutExpired:
                self.process.kill()


@pytest.fixture
def browser():
    chromium, driver = browser_paths()
    profile = tempfile.mkdtemp(prefix="dashboard-browser-")
    options = Options()
    options.binary_location = chromium
    for flag in ["--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                 "--disable-quic", "--no-first-run", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--window-size=1280,900",
                 f"--user-data-dir={profile}"]:
        options.add_argument(flag)
    session = webdriver.Chrome(service=Service(driver), options=options)
    session.set_page_load_timeout(30)
    try:
        yield session
    finally:
        session.quit()
        shutil.rmtree(profile, ignore_errors=True)


def wait_for_sequence(browser, sequence):
    deadline = time.monotonic() + 30
    shown = None
    while time.monotonic() < deadline:
        shown = browser.find_element(By.TAG_NAME, "body").get_attribute("data-sequence")
        if shown == str(sequence):
            return
        time.sleep(0.1)
    pytest.fail(f"the page shows update {shown}, not {sequence}")


def shown_value(browser, element_id):
    text = browser.find_element(By.ID, element_id).get_attribute("data-value")
    return None if text == "" else float(text)


def assert_page_shows(browser, update):
    for axis, figures in update["axes"].items():
        assert shown_value(browser, f"rms-{axis}") == figures["running_rms"], axis
        assert shown_value(browser, f"mtvv-{axis}") == figures["mtvv"], axis
        assert shown_value(browser, f"present-{axis}") == figures["present_a_w"], axis
    for measure in ["a8", "vdv"]:
        assert shown_value(browser, f"{measure}-so-far") == update[measure]
        assert shown_value(browser, f"{measure}-projected") == update[f"{measure}_projected"]
        assert shown_value(browser, f"{measure}-action-in") == update[f"hours_to_{measure}_action"]
        assert shown_value(browser, f"{measure}-limit-in") == update[f"hours_to_{measure}_limit"]
        assert shown_value(browser, f"{measure}-action") == update["thresholds"][f"{measure}_action"]
        assert shown_value(browser, f"{measure}-limit") == update["thresholds"][f"{measure}_limit"]
    status = browser.find_element(By.ID, "status")
    assert status.get_attribute("data-value") == update["status"]
    assert update["status"] in status.text
    colour = {"limit": "bad", "action": "warn", "below": ""}[update["status_level"]]
    assert status.get_attribute("class") == colour


def test_the_dashboard_shows_what_the_json_stream_gives_and_follows_it_live(browser):
    monitor = Monitor()
    try:
        address = monitor.address()
        browser.get(address)
        assert browser.title, "the page has a title"
        # No asset from elsewhere: everything the page loads comes from the monitor.
        loaded = browser.execute_script(
            "return performance.getEntriesByType('resource').map(e => e.name)")
        assert all(name.startswith(address) for name in loaded), loaded

        monitor.send("time,x [m/s2],y [m/s2],z [m/s2]\n" + samples(0, 90 * RATE))
        first = monitor.last_update(90)
        wait_for_sequence(browser, 90)
        assert_page_shows(browser, first)
        trend = browser.find_elements(By.CSS_SELECTOR, "#trend polyline")
        assert len(trend) == 3, "a line per axis in the trend"

        # More samples reach the open page without a reload.
        monitor.send(samples(90 * RATE, 60 * RATE))
        second = monitor.last_update(150)
        wait_for_sequence(browser, 150)
        assert_page_shows(browser, second)
        assert second["axes"]["z"]["mtvv"] >= first["axes"]["z"]["mtvv"]

        screenshot = Path(os.environ.get("DASHBOARD_SCREENSHOT",
                                         ROOT / "target" / "dashboard.png"))
        screenshot.parent.mkdir(parents=True, exist_ok=True)
        height = browser.execute_script("return document.body.scrollHeight")
        browser.set_window_size(1280, max(900, height + 40))
        assert browser.save_screenshot(str(screenshot))
    finally:
        monitor.stop()
