"""Plots of a planned job as PNG files (matplotlib, Agg backend).

- ``joints.png``: joint positions (deg), velocities (deg/s), accelerations
  (deg/s²) and torques (N·m) over time, with the move boundaries;
- ``tcp_speed.png``: the TCP speed along the path (mm/s) against the
  commanded travel speed of every LIN move.

Files are written through a temporary file and a rename, so a failed run
never leaves a partial PNG.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from drake6r.errors import InputError
from drake6r.files import atomic_path


def _figure(nrows: int, height: float):
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.figure import Figure

    # A bare Figure (no pyplot) keeps no global state between calls.
    fig = Figure(figsize=(10, height), layout="constrained")
    axes = fig.subplots(nrows, 1, sharex=True, squeeze=False)[:, 0]
    return fig, axes


def _save(fig, path: Path) -> Path:
    with atomic_path(path, suffix=".png") as tmp:
        fig.savefig(tmp, dpi=110, format="png")
    return path


def _boundaries(ax, result):
    for m in result.moves:
        if np.isfinite(m.t_start):
            ax.axvline(m.t_start, color="0.7", lw=0.6, zorder=0)


def plot_joints(result, path) -> Path:
    """Joint q, q̇, q̈ and τ over time; returns the PNG path.

    Parameters
    ----------
    result : JobResult
        An ok result of :func:`planners.run_job`.
    path : str or os.PathLike
        PNG file to write.
    """
    tr = _trajectory(result)
    names = result.robot.joint_names
    panels = [("position (deg)", np.degrees(tr.q)), ("velocity (deg/s)", np.degrees(tr.qd)),
              ("acceleration (deg/s²)", np.degrees(tr.qdd))]
    if tr.tau is not None:
        panels.append(("torque (N·m)", tr.tau))
    fig, axes = _figure(len(panels), 2.3 * len(panels))
    for ax, (label, data) in zip(axes, panels, strict=True):
        _boundaries(ax, result)
        for j in range(6):
            ax.plot(tr.t, data[:, j], lw=1.0, label=names[j])
        ax.set_ylabel(label)
        ax.grid(True, lw=0.3)
    axes[0].legend(ncol=6, fontsize="small", loc="upper right")
    axes[0].set_title(f"{result.robot.name}: {Path(result.job.source).name}, joints")
    axes[-1].set_xlabel("time (s)")
    return _save(fig, Path(path))


def tcp_speed(result) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """TCP speed of the planned motion and the commanded speed at each sample.

    Returns
    -------
    t : ndarray, shape (n,)
        s.
    speed : ndarray, shape (n,)
        ‖v_BT‖, m/s.
    commanded : ndarray, shape (n,)
        The LIN travel speed in force, m/s; NaN outside LIN moves with a speed.
    """
    from planners.tcp import tcp_twist

    tr = _trajectory(result)
    _, v = tcp_twist(result.robot, tr.q, tr.qd)
    speed = np.linalg.norm(v, axis=-1)
    commanded = np.full(len(tr), np.nan)
    for m in result.moves:
        if m.commanded_speed is not None and np.isfinite(m.duration):
            inside = (tr.t >= m.t_start) & (tr.t <= m.t_start + m.duration)
            commanded[inside] = m.commanded_speed
    return tr.t, speed, commanded


def plot_tcp_speed(result, path) -> Path:
    """TCP speed against the commanded speed over time; returns the PNG path."""
    t, speed, commanded = tcp_speed(result)
    fig, axes = _figure(2, 5.5)
    for ax, top in zip(axes, (None, 3.0), strict=True):
        _boundaries(ax, result)
        ax.plot(t, 1000 * speed, lw=1.0, label="TCP speed")
        ax.plot(t, 1000 * commanded, "--", lw=1.2, color="tab:red", label="commanded (LIN)")
        ax.set_ylabel("TCP speed (mm/s)")
        ax.grid(True, lw=0.3)
        if top is not None:
            # Zoom on the weld speeds, which the fast PTP moves dwarf in the first panel.
            finite = commanded[np.isfinite(commanded)]
            ax.set_ylim(0, top * 1000 * (finite.min() if finite.size else 0.01))
    axes[0].legend(loc="upper right")
    axes[0].set_title(f"{result.robot.name}: {Path(result.job.source).name}, TCP speed")
    axes[-1].set_xlabel("time (s)")
    return _save(fig, Path(path))


def save_plots(result, directory) -> list[Path]:
    """Write ``joints.png`` and ``tcp_speed.png`` into ``directory``; returns their paths."""
    directory = Path(directory)
    return [plot_joints(result, directory / "joints.png"),
            plot_tcp_speed(result, directory / "tcp_speed.png")]


def _trajectory(result):
    tr = getattr(result, "trajectory", None)
    if tr is None:
        raise InputError(f"Expected an ok job result with a trajectory to plot, got status "
                         f"{getattr(result, 'status', '?')!r}")
    return tr
