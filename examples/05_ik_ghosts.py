"""05 — every IK solution at once: the robot and translucent "ghost" arms in one HTML scene.

    python examples/05_ik_ghosts.py [OUT_DIR]

Add ``--meshcat`` to serve the scene live on localhost for 30 s instead.
"""

import sys
import time
from pathlib import Path

import numpy as np

import drake6r
from drake6r.ik import BRANCH_LABELS, ik
from drake6r.rpy import pose_from_xyz_rpy
from drake6r.viz import RobotView

args = [a for a in sys.argv[1:] if not a.startswith("--")]
out = Path(args[0] if args else "out")
robot = drake6r.load_robot("kuka_kr6_r700_sixx")
X_BT = pose_from_xyz_rpy([0.45, 0.1, 0.4], np.radians([180, 0, 0]))

solutions = ik(robot, X_BT)
feasible = [s for s in range(8) if solutions.feasible[s]]
print(f"{robot.name}: {len(feasible)} solutions within the joint limits")

view = RobotView(robot)
view.show(solutions.q[feasible[0]])                # the robot itself in the first solution
for slot in feasible[1:]:
    view.ghost(solutions.q[slot], name=f"slot_{slot}")
    print(f"  ghost {slot}: {BRANCH_LABELS[slot]}")
view.points("target", X_BT[:3, 3][None], radius=0.02)

if "--meshcat" in sys.argv:
    print(f"Meshcat: {view.url} (30 s)")
    time.sleep(30)
else:
    print(f"wrote {view.save_html(out / 'ik_ghosts.html')}")
