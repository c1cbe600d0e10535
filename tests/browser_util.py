"""Headless-Chromium screenshots of Meshcat pages, and pixel tests on them.

Browser tests skip with a reason when ``chromium`` is missing on a developer
machine, and fail when the environment variable ``CI`` is set (``.ci/run``
installs Chromium with ``make browser``).
"""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import numpy as np
import pytest

#: The arm's orange, drake6r.plant.LINK_COLOR, in 0..255.
LINK_RGB = np.array([237, 115, 26])

_FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--enable-unsafe-swiftshader",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--hide-scrollbars",
    "--window-size=1280,800",
]


def chromium() -> str:
    """Path of the Chromium binary; skips the test (fails under CI) when there is none."""
    for name in ("chromium", "chromium-browser"):
        path = shutil.which(name)
        if path:
            return path
    reason = "headless Chromium is not installed (Debian package `chromium`; `make browser` installs it)"
    if os.environ.get("CI"):
        pytest.fail(reason + " and CI is set: browser tests must run in CI")
    pytest.skip(reason)


def screenshot(url: str, png: Path, *, budget_ms: int = 10000, timeout: float = 120.0) -> np.ndarray:
    """Open ``url`` in headless Chromium and return the screenshot as (H, W, 3) uint8."""
    from matplotlib.image import imread

    exe = chromium()
    png = Path(png)
    with tempfile.TemporaryDirectory(prefix="drake6r-chromium-") as profile:
        cmd = [exe, *_FLAGS, f"--user-data-dir={profile}", f"--virtual-time-budget={budget_ms}",
               f"--screenshot={png}", url]
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    assert png.exists(), f"Chromium wrote no screenshot (exit {proc.returncode}): {proc.stderr[-2000:]}"
    image = imread(png)
    if image.dtype != np.uint8:
        image = np.round(image * 255).astype(np.uint8)
    return image[..., :3]


def robot_mask(image: np.ndarray, *, rgb=LINK_RGB, tol: float = 0.35) -> np.ndarray:
    """Pixels of the arm's orange, in any shading: same hue, not grey, not dark.

    Lighting scales the colour, so pixels are compared by direction in RGB
    (chromaticity) with a minimum saturation, not by exact value.
    """
    img = image.astype(float)
    norm = np.linalg.norm(img, axis=-1)
    ref = np.asarray(rgb, float) / np.linalg.norm(rgb)
    cos = (img @ ref) / np.maximum(norm, 1e-9)
    saturation = (img.max(-1) - img.min(-1)) / np.maximum(img.max(-1), 1e-9)
    hue_ok = (img[..., 0] > img[..., 1]) & (img[..., 1] > img[..., 2])
    return (cos > np.cos(tol)) & (saturation > 0.5) & (norm > 60) & hue_ok


def changed_fraction(a: np.ndarray, b: np.ndarray, region: np.ndarray | None = None,
                     threshold: int = 40) -> float:
    """Fraction of pixels (within ``region``) whose colour differs by more than ``threshold``."""
    diff = np.abs(a.astype(int) - b.astype(int)).max(-1) > threshold
    if region is not None:
        return float(diff[region].mean()) if region.any() else 0.0
    return float(diff.mean())
