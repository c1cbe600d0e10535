# Pick and place with a KUKA KR6 R700 sixx and a 120 mm gripper: PTP above the
# part, LIN down, grip (dwell), LIN up, PTP across, LIN down, release, retract.
robot: kuka_kr6_r700_sixx
description: pick and place, PTP between the stations, LIN for the last 100 mm
tool:
  name: parallel gripper
  xyz_mm: [0, 0, 120]
  rpy_deg: [0, 0, 0]
  mass_kg: 1.2
  com_mm: [0, 0, 60]
start_deg: [0, -90, 90, 0, 45, 0]
limits:
  velocity_scale: 0.5
  acceleration_scale: 0.5
  torque_limits: true
sample_rate_hz: 100
moves:
  - type: ptp
    name: above pick
    xyz_mm: [450, -200, 250]
    rpy_deg: [180, 0, 0]
    branch: front, elbow up, no flip
  - type: lin
    name: down to pick
    xyz_mm: [450, -200, 150]
    speed_mm_s: 250
    dwell_s: 0.3
  - type: lin
    name: lift
    xyz_mm: [450, -200, 250]
    speed_mm_s: 250
  - type: ptp
    name: above place
    xyz_mm: [400, 250, 250]
    rpy_deg: [180, 0, 90]
  - type: lin
    name: down to place
    xyz_mm: [400, 250, 150]
    speed_mm_s: 250
    dwell_s: 0.3
  - type: lin
    name: retreat
    xyz_mm: [400, 250, 250]
    speed_mm_s: 250
  - type: ptp
    name: home
    joints_deg: [0, -90, 90, 0, 45, 0]
