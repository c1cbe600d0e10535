"""Tolerances and per-robot constants shared by the two closed-form IK solvers.

:mod:`drake6r.ik_scalar` (one pose, plain floats) and :mod:`drake6r.ik_batch`
(many poses, numpy) solve the same formulas with the same tolerances; this
module holds what they share.  The public API is :mod:`drake6r.ik`, which
re-exports the tolerances.
"""

from __future__ import annotations

import math

import numpy as np

from drake6r.errors import InputError, ModelError
from drake6r.robot import Robot
from drake6r.transforms import invert_pose

#: Per-pose status codes (index into ``drake6r.ik.STATUS_NAMES``).
STATUS_OK, STATUS_OUT_OF_REACH, STATUS_OUTSIDE_LIMITS = 0, 1, 2

#: Wrist centre closer than this (m) to axis 1 (b = 0): θ1 is taken from q_ref.
SHOULDER_TOL = 1e-10
#: ``|cos φ|`` up to ``1 + ELBOW_TOL`` is clamped to 1 (stretched/folded elbow).
ELBOW_TOL = 1e-10
#: ``|sin θ5|`` below this: θ4 is taken from q_ref.  The substitution moves the
#: pose by at most ``2 WRIST_TOL`` rad, inside the default rotation tolerance.
WRIST_TOL = 1e-10
#: A joint value this close (rad) outside a limit counts as at the limit and is snapped to it.
LIMIT_TOL = 1e-10
# Poses whose rotation block is orthonormal only to worse than this are
# projected onto SO(3) (nearest rotation) before solving and checking.
ORTHO_EXACT = 1e-12

PI = math.pi
TWO_PI = 2.0 * math.pi


class Consts:
    """Per-robot constants of the solver, as Python floats and small arrays."""

    def __init__(self, robot: Robot, frame: str):
        p = robot.opw
        if p is None:
            raise ModelError(
                f"robot {robot.name!r} is not an ortho-parallel arm with a spherical wrist: "
                "no closed-form IK (its model has no OPW parameters)"
            )
        self.robot = robot
        self.p = p
        self.a1, self.a2, self.b = p.a1, p.a2, p.b
        self.c1, self.c2, self.c3, self.c4 = p.c1, p.c2, p.c3, p.c4
        self.k2 = p.a2 * p.a2 + p.c3 * p.c3
        self.k = math.sqrt(self.k2)
        self.psi3 = math.atan2(p.a2, p.c3)
        self.offsets = np.array(p.offsets, dtype=float)
        self.signs = np.array(p.sign_corrections, dtype=float)
        self.off = [float(v) for v in p.offsets]
        self.sgn = [float(v) for v in p.sign_corrections]
        # X_BE = X_BT · X_TE, with X_TE = X_FT⁻¹ · X_FE (T is the flange for frame="flange").
        X_FT = robot.X_FT if frame == "tcp" else np.eye(4)
        X_TE = invert_pose(X_FT) @ robot.X_FE_opw
        X_ET = invert_pose(X_TE)
        self.R_TE = X_TE[:3, :3].copy()
        self.identity_TE = bool(np.abs(X_TE - np.eye(4)).max() < 1e-15)
        # The TCP seen from the wrist centre, in the end frame E: p_T = C + R_BE · w.
        self.w = X_ET[:3, 3] + np.array([0.0, 0.0, p.c4])
        self.lo = np.array(robot.q_lower, dtype=float)
        self.hi = np.array(robot.q_upper, dtype=float)
        self.lo_l = [float(v) for v in self.lo]
        self.hi_l = [float(v) for v in self.hi]
        # Joints whose range reaches outside [-π, π): a wrapped value may need a turn.
        self.lo_t = self.lo - LIMIT_TOL
        self.hi_t = self.hi + LIMIT_TOL
        self.lo_tl = [float(v) for v in self.lo_t]
        self.hi_tl = [float(v) for v in self.hi_t]
        self.R_TE_l = self.R_TE.tolist()
        self.w_l = [float(v) for v in self.w]
        # The TCP on the axis of joint 6 (no tool, or one along it): the position check
        # needs only the third column of the wrist rotation.
        self.w_axial = bool(self.w[0] == 0.0 and self.w[1] == 0.0)
        # The scalar solver's constants, unpacked in one go.
        self.scalars = (self.a1, self.b, self.c1, self.c2, self.c3, self.a2, self.k, self.psi3,
                        *self.off, *self.sgn, *self.lo_l, *self.hi_l)
        self.wrap_joints = [j for j in range(6)
                            if self.lo[j] < -PI + LIMIT_TOL or self.hi[j] > PI - LIMIT_TOL]


_CONSTS: dict = {}
FRAMES = ("tcp", "flange")


def consts_for(robot: Robot, frame: str = "tcp") -> Consts:
    """The solver constants of ``robot`` for poses of ``frame``, cached per robot object."""
    key = (id(robot), frame)
    c = _CONSTS.get(key)
    if c is not None and c.robot is robot:
        return c
    if frame not in FRAMES:
        raise InputError(f"Expected frame to be one of {FRAMES}, got {frame!r}")
    c = Consts(robot, frame)
    if len(_CONSTS) > 64:
        _CONSTS.clear()
    _CONSTS[key] = c
    return c
