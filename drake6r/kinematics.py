"""Forward kinematics in numpy, batched over leading dimensions.

No pydrake import: this is the core that vectorizes and tests alone.
"""

from __future__ import annotations

import numpy as np

from drake6r.errors import InputError
from drake6r.robot import DHTable, Robot
from drake6r.transforms import check_joints

FRAMES = ("tcp", "flange")


def dh_forward(dh: DHTable, q) -> np.ndarray:
    """The paper's A-matrix product ``T_6 = A_1 A_2 … A_6``.

    ``A_n = Rot(z, θ_n) Trans(0, 0, d_n) Trans(a_n, 0, 0) Rot(x, α_n)`` with
    ``θ_n = q_n + theta_offset_n``.

    Parameters
    ----------
    dh : DHTable
    q : array_like, shape (..., 6)
        Joint angles, rad.

    Returns
    -------
    ndarray, shape (..., 4, 4)
        Flange pose in the base frame.
    """
    theta = np.asarray(q, dtype=float) + dh.theta_offset
    ct, st = np.cos(theta), np.sin(theta)
    ca, sa = np.cos(dh.alpha), np.sin(dh.alpha)
    A = np.zeros(theta.shape + (4, 4))
    A[..., 0, 0] = ct
    A[..., 0, 1] = -st * ca
    A[..., 0, 2] = st * sa
    A[..., 0, 3] = dh.a * ct
    A[..., 1, 0] = st
    A[..., 1, 1] = ct * ca
    A[..., 1, 2] = -ct * sa
    A[..., 1, 3] = dh.a * st
    A[..., 2, 1] = sa
    A[..., 2, 2] = ca
    A[..., 2, 3] = dh.d
    A[..., 3, 3] = 1.0
    T = A[..., 0, :, :]
    for i in range(1, 6):
        T = T @ A[..., i, :, :]
    return T


def flange_pose(robot: Robot, q) -> np.ndarray:
    """Flange pose ``X_BF`` (..., 4, 4) from validated ``q`` (..., 6), no checks."""
    if robot.kinematics == "dh":
        return dh_forward(robot.dh, q)
    from drake6r.opw import opw_forward

    return opw_forward(robot.opw, q)


def fk(robot: Robot, q, *, frame: str = "tcp") -> np.ndarray:
    """Forward kinematics: the tool (or flange) pose in the robot base frame.

    Parameters
    ----------
    robot : Robot
    q : array_like, shape (..., 6)
        Joint angles in radians; any leading dimensions.
    frame : {"tcp", "flange"}
        ``"tcp"`` gives ``X_BT`` (the flange when the robot has no tool),
        ``"flange"`` gives ``X_BF``.

    Returns
    -------
    ndarray, shape (..., 4, 4)
        Pose in the base frame B, metres.

    Raises
    ------
    InputError
        If ``q`` has the wrong shape or holds NaN/inf, or ``frame`` is unknown.
    """
    if frame not in FRAMES:
        raise InputError(f"Expected frame to be one of {FRAMES}, got {frame!r}")
    q = check_joints(q)
    X_BF = flange_pose(robot, q)
    if frame == "tcp" and robot.tool is not None:
        return X_BF @ robot.tool.X_FT
    return X_BF
