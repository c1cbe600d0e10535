"""Headless Chromium looks at the Meshcat pages: the robot is there, and it moves.

One Chromium launch, driven over the DevTools protocol, opens the offline
``--html`` replay of the welding job, the live ``plan --meshcat`` page and
the live ``show`` page.  The animation is paused at chosen playback times
with Meshcat's own animator (``viewer.animator.seek``, what its time
scrubber calls) and screenshot there.  Skipped when Chromium is missing,
failed when ``CI`` is set.
"""

from __future__ import annotations

import os
import queue
import re
import signal
import subprocess
import threading
from pathlib import Path

import numpy as np
import pytest
from browser_util import MESHCAT_READY, MESHCAT_SEEK, Browser, changed_fraction, chromium, robot_mask
from test_cli import drake6r_command

pytestmark = [pytest.mark.browser, pytest.mark.slow]

ROOT = Path(__file__).resolve().parents[1]
WELD = ROOT / "examples" / "jobs" / "weld_seam.yaml"

#: A robot in view covers thousands of orange pixels at 1280×800; the empty
#: background (grey gradient, grid) has none.
MIN_ROBOT_PIXELS = 3000

# Slow joint moves so that the arm is far from where it started a few seconds in.
SWING_JOB = """\
robot: hk6r
start_deg: [0, 20, 100, 0, 60, 0]
limits:
  velocity_scale: 0.1
moves:
  - type: ptp
    name: swing
    joints_deg: [100, 0, 60, 0, 30, 0]
  - type: ptp
    name: back
    joints_deg: [0, 20, 100, 0, 60, 0]
"""


def assert_robot_visible(image: np.ndarray):
    mask = robot_mask(image)
    assert mask.sum() > MIN_ROBOT_PIXELS, f"only {mask.sum()} robot-coloured pixels"
    rows, cols = np.nonzero(mask)
    # An arm, not a speck: the orange spans a good part of the view ...
    assert np.ptp(rows) > 80 and np.ptp(cols) > 80
    # ... and stands near the middle of the picture, where the camera looks.
    h, w = mask.shape
    assert 0.2 * h < np.median(rows) < 0.8 * h and 0.2 * w < np.median(cols) < 0.8 * w
    # The background corners are free of it.
    assert not mask[:80, :80].any() and not mask[-80:, -80:].any()
    return mask


def assert_arm_moved(a: np.ndarray, b: np.ndarray):
    ma, mb = robot_mask(a), robot_mask(b)
    region = ma | mb
    moved = changed_fraction(a, b, region)
    # Where the arm is in either picture, a good share of pixels changed ...
    assert moved > 0.15, f"only {moved:.1%} of the arm's pixels changed"
    # ... and the arm's silhouette is not the same.
    overlap = (ma & mb).sum() / region.sum()
    assert overlap < 0.85, f"silhouettes overlap {overlap:.1%}"


@pytest.fixture(scope="module")
def browser():
    """One headless Chromium for every page of this module."""
    with Browser() as b:
        yield b


@pytest.fixture(scope="module")
def replay(tmp_path_factory):
    """The welding job's ``--html`` replay, written by the real command line."""
    chromium()
    out = tmp_path_factory.mktemp("replay")
    html = out / "replay.html"
    proc = subprocess.run([*drake6r_command(), "plan", str(WELD), "--html", str(html)],
                          capture_output=True, text=True, timeout=180)
    assert proc.returncode == 0, proc.stderr
    return html


def trace_masks(image: np.ndarray):
    """Pixels of the planned (green) and simulated (magenta) TCP traces, in any shading."""
    r, g, b = (image[..., k].astype(float) for k in range(3))
    magenta = (r > 120) & (b > 100) & (g < 0.7 * np.minimum(r, b))
    green = (g > 100) & (g > 1.4 * r) & (g > 1.2 * b)
    return green, magenta


@pytest.fixture(scope="module")
def simulated_replay(tmp_path_factory):
    """The welding job simulated with a PID controller, its deviation drawn 5x."""
    chromium()
    html = tmp_path_factory.mktemp("simulated") / "replay.html"
    proc = subprocess.run([*drake6r_command(), "plan", str(WELD), "--simulate", "--controller", "pid",
                           "--exaggerate", "5", "--html", str(html)],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    return html


def test_html_replay_shows_planned_and_simulated_traces(browser, replay, simulated_replay, tmp_path):
    shots = {}
    for name, html in (("planned only", replay), ("with simulation", simulated_replay)):
        page = browser.open(html.as_uri())
        browser.wait_for(page, MESHCAT_READY)
        shots[name] = seek_and_shoot(browser, page, 30.0, tmp_path / f"{name.replace(' ', '_')}.png")
    green, magenta = trace_masks(shots["with simulation"])
    assert green.sum() > 300, f"planned trace: only {green.sum()} green pixels"
    assert magenta.sum() > 300, f"simulated trace: only {magenta.sum()} magenta pixels"
    # Without --simulate there is no second trace: the magenta comes from the simulation.
    green_only, magenta_none = trace_masks(shots["planned only"])
    assert green_only.sum() > 300 and magenta_none.sum() < 20
    assert_robot_visible(shots["with simulation"])


def seek_and_shoot(browser, session, t, png):
    assert browser.evaluate(session, MESHCAT_SEEK.format(t=t)) > 0, "the page has no animation"
    return browser.screenshot(session, png)


def test_html_replay_shows_the_robot_and_it_moves(browser, replay, tmp_path):
    page = browser.open(replay.as_uri())
    browser.wait_for(page, MESHCAT_READY)
    start = seek_and_shoot(browser, page, 0.0, tmp_path / "t0.png")
    seam = seek_and_shoot(browser, page, 12.0, tmp_path / "t12.png")
    assert_robot_visible(start)
    assert_robot_visible(seam)
    assert_arm_moved(start, seam)
    # Offline: the file asks for nothing over the network (meshcat.js is inlined).
    assert browser.evaluate(page, "performance.getEntriesByType('resource')"
                                  ".filter(e => !e.name.startsWith('data:')).length") == 0
    # ``replay.html?t=12`` opens paused at 12 s: the same picture as seeking there.
    page_t = browser.open(replay.as_uri() + "?t=12")
    browser.wait_for(page_t, MESHCAT_READY + " && !viewer.animator.playing")
    browser.evaluate(page_t, "new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")
    at_12 = browser.screenshot(page_t, tmp_path / "query_t12.png")
    assert changed_fraction(at_12, seam, robot_mask(seam) | robot_mask(at_12)) < 0.02
    assert_arm_moved(start, at_12)


class LiveCommand:
    """A ``drake6r`` command serving Meshcat in a subprocess, its URL read from its output."""

    def __init__(self, *args):
        env = {**os.environ, "PYTHONUNBUFFERED": "1"}
        self.proc = subprocess.Popen([*drake6r_command(), *map(str, args)], stdout=subprocess.PIPE,
                                     stderr=subprocess.STDOUT, text=True, env=env)
        self.lines: queue.Queue[str] = queue.Queue()
        self.output: list[str] = []
        self._pump_thread = threading.Thread(target=self._pump, daemon=True)
        self._pump_thread.start()

    def _pump(self):
        for line in self.proc.stdout:
            self.lines.put(line)

    def url(self, timeout=120.0) -> str:
        while True:
            try:
                line = self.lines.get(timeout=timeout)
            except queue.Empty:
                pytest.fail(f"no Meshcat URL within {timeout} s; output: {''.join(self.output)}")
            self.output.append(line)
            found = re.search(r"Meshcat: (http://localhost:\d+)", line)
            if found:
                return found.group(1)
            if self.proc.poll() is not None and self.lines.empty():
                pytest.fail(f"exited with {self.proc.returncode}: {''.join(self.output)}")

    def stop(self) -> int:
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
        try:
            code = self.proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            code = self.proc.wait()
        self._pump_thread.join(timeout=10)
        while not self.lines.empty():
            self.output.append(self.lines.get())
        return code


def test_live_plan_page_shows_the_robot_and_it_moves(tmp_path, browser):
    job = tmp_path / "swing.yaml"
    job.write_text(SWING_JOB)
    live = LiveCommand("plan", job, "--meshcat", "--duration", 300)
    try:
        page = browser.open(live.url())
        browser.wait_for(page, MESHCAT_READY + " && viewer.animator.actions.length > 0")
        early = seek_and_shoot(browser, page, 0.5, tmp_path / "early.png")
        later = seek_and_shoot(browser, page, 6.0, tmp_path / "later.png")
    finally:
        code = live.stop()
    assert code == 0, "".join(live.output)
    assert_robot_visible(early)
    assert_robot_visible(later)
    assert_arm_moved(early, later)


def test_live_show_page_shows_the_robot_and_its_tcp(tmp_path, browser):
    import drake6r

    q_deg = [30, 10, 90, 0, 60, 0]
    live = LiveCommand("show", "hk6r", "--q", *q_deg, "--duration", 300)
    try:
        page = browser.open(live.url())
        browser.wait_for(page, MESHCAT_READY)
        # The read-out is in the control panel: Drake's joint sliders and the TCP labels.
        browser.wait_for(page, "document.body.innerText.includes('TCP ')")
        text = browser.evaluate(page, "document.body.innerText")
        browser.evaluate(page, "new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")
        image = browser.screenshot(page, tmp_path / "show.png")
        # Jog like the paper's buttons: joint 1 up ten steps of 0.1 deg with the Q key.
        robot = drake6r.load_robot("hk6r")
        p_jog = drake6r.fk(robot, np.radians(np.add(q_deg, [1.0, 0, 0, 0, 0, 0])))[:3, 3] * 1000
        expect = f"TCP {p_jog[0]:.1f}, {p_jog[1]:.1f}, {p_jog[2]:.1f} mm"
        for _ in range(10):
            for kind in ("keyDown", "keyUp"):
                browser.send(page, "Input.dispatchKeyEvent",
                             {"type": kind, "code": "KeyQ", "key": "q", "windowsVirtualKeyCode": 81})
        browser.wait_for(page, f"document.body.innerText.includes({expect!r})", timeout=60)
    finally:
        code = live.stop()
    assert code == 0, "".join(live.output)
    assert_robot_visible(image)
    X = drake6r.fk(robot, np.radians(q_deg))
    p = X[:3, 3] * 1000
    assert f"TCP {p[0]:.1f}, {p[1]:.1f}, {p[2]:.1f} mm" in text, text
    for j in range(1, 7):
        assert f"joint_{j}" in text
    assert "final q (deg): 31.000 10.000 90.000 0.000 60.000 0.000" in "".join(live.output)


def test_missing_chromium_skips_locally_and_fails_under_ci(monkeypatch):
    import browser_util

    monkeypatch.setattr(browser_util.shutil, "which", lambda name: None)
    monkeypatch.delenv("CI", raising=False)
    with pytest.raises(pytest.skip.Exception, match="not installed"):
        browser_util.chromium()
    monkeypatch.setenv("CI", "true")
    with pytest.raises(pytest.fail.Exception, match="CI is set"):
        browser_util.chromium()


def test_robot_mask_sees_link_orange_in_any_shading_only():
    from drake6r.plant import BASE_COLOR, HOUSING_COLOR, LINK_COLOR, TIP_COLOR, TOOL_COLOR
    from drake6r.viz import SEAM_COLOR, TRACE_COLOR, WAYPOINT_COLOR

    def pixels(color, shades=(0.45, 0.7, 1.0)):
        rgb = np.asarray(color[:3]) * 255
        return np.clip(np.array([[rgb * s for s in shades]]), 0, 255).astype(np.uint8)

    assert robot_mask(pixels(LINK_COLOR)).all()
    for other in (BASE_COLOR, HOUSING_COLOR, TOOL_COLOR, TIP_COLOR, SEAM_COLOR, TRACE_COLOR, WAYPOINT_COLOR,
                  (0.95, 0.95, 1.0), (0.32, 0.32, 0.35)):  # and Meshcat's background gradient
        assert not robot_mask(pixels(other)).any(), other
