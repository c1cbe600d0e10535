# Two fillet welds on a workpiece in front of the paper's welding robot (hk6r).
#
# The torch approaches by PTP, welds the first seam (along y) by LIN at
# 10 mm/s, turns the torch about its tip by a LIN re-orientation, welds the
# second seam (along x) at 10 mm/s and retracts by PTP to the start.
# Seam targets are in the work frame (the workpiece corner), mm and degrees.
# Run it:  drake6r plan examples/jobs/weld_seam.yaml --html out/replay.html --plots out
robot: hk6r
description: two straight fillet welds with a torch re-orientation between them
start_deg: [0, 20, 100, 0, 60, 0]
work_frame:                  # workpiece corner in the robot base frame
  xyz_mm: [1000, 0, 300]
  rpy_deg: [0, 0, 0]
limits:
  velocity_scale: 0.8
  acceleration_scale: 0.8
sample_rate_hz: 50
moves:
  - type: ptp
    name: approach
    xyz_mm: [0, -100, 60]    # 60 mm above the start of seam 1
    rpy_deg: [180, -20, 0]
  - type: lin
    name: touch down
    xyz_mm: [0, -100, 0]
    speed_mm_s: 100
    dwell_s: 0.5             # arc ignition
  - type: lin
    name: seam 1
    xyz_mm: [0, 100, 0]
    speed_mm_s: 10
  - type: lin
    name: re-orient
    rpy_deg: [180, -20, 90]
    angular_speed_deg_s: 45
  - type: lin
    name: seam 2
    xyz_mm: [-150, 100, 0]
    speed_mm_s: 10
  - type: lin
    name: lift off
    xyz_mm: [-150, 100, 80]
    speed_mm_s: 100
  - type: ptp
    name: retract
    joints_deg: [0, 20, 100, 0, 60, 0]
