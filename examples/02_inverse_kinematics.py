"""02 — inverse kinematics: every solution of a TCP pose (the paper's "inverse experiment").

The closed-form OPW solver returns all 8 branches in fixed slots (NaN where a
branch does not exist), with limit and singularity flags; each solution is
checked by forward kinematics, and the one nearest the current joints picked.

    python examples/02_inverse_kinematics.py
"""

import numpy as np

import drake6r
from drake6r.ik import BRANCH_LABELS, ik
from drake6r.rpy import pose_from_xyz_rpy

robot = drake6r.load_robot("hk6r")
# The torch pointing down, tilted 20 deg, 300 mm above the floor, 1 m in front of the robot.
X_BT = pose_from_xyz_rpy([1.0, 0.0, 0.3], np.radians([180, -20, 0]))

solutions = ik(robot, X_BT)
print(solutions.reason())
for slot in range(8):
    if not solutions.valid[slot]:
        print(f"  {slot} {BRANCH_LABELS[slot]:<28} no solution")
        continue
    q = solutions.q[slot]
    err = np.abs(drake6r.fk(robot, q) - X_BT).max()
    flag = "within limits" if solutions.within_limits[slot] else "outside limits"
    q_deg = np.round(np.degrees(q), 2)
    print(f"  {slot} {BRANCH_LABELS[slot]:<28} q = {q_deg} deg  {flag}, fk error {err:.1e}")
    assert err < 1e-9

q_now = np.radians([0, 20, 100, 0, 60, 0])
nearest = solutions.nearest(q_now)
print(f"nearest to {np.degrees(q_now)} deg: slot {int(nearest.slot)} "
      f"({BRANCH_LABELS[int(nearest.slot)]}), q = {np.round(np.degrees(nearest.q), 2)} deg")
