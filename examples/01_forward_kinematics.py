"""01 — forward kinematics: the paper's "forward experiment".

Pose and roll/pitch/yaw of the welding robot at a few configurations, by the
numpy DH product, checked against the same robot as a Drake MultibodyPlant.

    python examples/01_forward_kinematics.py
"""

import numpy as np

import drake6r
from drake6r.rpy import rpy

robot = drake6r.load_robot("hk6r")
print(f"{robot.name}: {robot.kinematics.upper()} model, tool {robot.tool.name!r}")

configurations_deg = {
    "zero": [0, 0, 0, 0, 0, 0],
    "welding ready": [0, 20, 100, 0, 60, 0],
    "mixed": [30, -20, 60, 45, -30, 90],
}
q = np.radians(list(configurations_deg.values()))  # (3, 6): fk is batched
X_BT = drake6r.fk(robot, q)                          # (3, 4, 4) TCP poses in the base frame

plant = drake6r.build_plant(robot)
context = plant.plant.CreateDefaultContext()
for name, qk, Xk in zip(configurations_deg, q, X_BT, strict=True):
    p_mm = " ".join(f"{v:8.1f}" for v in 1000 * Xk[:3, 3] + 0.0)
    r_deg = " ".join(f"{v:8.2f}" for v in np.degrees(rpy(Xk)) + 0.0)
    plant.set_positions(context, qk)
    gap = np.abs(plant.tcp_pose(context) - Xk).max()
    print(f"{name:<14} p = {p_mm} mm   rpy = {r_deg} deg   |Drake - fk| = {gap:.1e}")
    assert gap < 1e-9
