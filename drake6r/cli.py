"""The ``drake6r`` command line: a thin layer over the API.

Exit codes: 0 success, 1 a plan that is infeasible, 2 bad input.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

EXIT_OK = 0
EXIT_INFEASIBLE = 1
EXIT_BAD_INPUT = 2


def _format_pose(X) -> str:
    from drake6r.rpy import rpy

    p = X[:3, 3] * 1000.0
    r = np.degrees(rpy(X))
    return (f"x={p[0]:9.2f} y={p[1]:9.2f} z={p[2]:9.2f} mm   "
            f"roll={r[0]:8.3f} pitch={r[1]:8.3f} yaw={r[2]:8.3f} deg")


def cmd_fk(args) -> int:
    import drake6r

    robot = drake6r.load_robot(args.robot)
    q = np.radians(np.array(args.q, dtype=float)) if args.degrees else np.array(args.q, dtype=float)
    X = drake6r.fk(robot, q, frame=args.frame)
    print(f"{robot.name} {args.frame} pose in the base frame:")
    print(_format_pose(X))
    if not robot.within_limits(q):
        print("warning: q is outside the joint limits")
    return EXIT_OK


def cmd_demo(args) -> int:
    import drake6r

    robot = drake6r.load_robot("hk6r")
    print(f"Robot {robot.name}: {robot.kinematics.upper()} model, "
          f"OPW-equivalent {robot.opw is not None}, tool: {robot.tool.name if robot.tool else '-'}")
    configs = {
        "zero": np.zeros(6),
        "joint 2 +45": np.radians([0, 45, 0, 0, 0, 0]),
        "joint 3 +90": np.radians([0, 0, 90, 0, 0, 0]),
        "mixed": np.radians([30, -20, 60, 45, -30, 90]),
    }
    print(f"{'configuration':<14} flange pose")
    for name, q in configs.items():
        print(f"{name:<14} {_format_pose(drake6r.fk(robot, q, frame='flange'))}")
    rp = drake6r.build_plant(robot)
    ctx = rp.plant.CreateDefaultContext()
    rp.set_positions(ctx, configs["mixed"])
    err = np.abs(rp.tcp_pose(ctx) - drake6r.fk(robot, configs["mixed"])).max()
    print(f"Drake plant: {rp.plant.num_bodies() - 1} bodies, {rp.plant.num_joints()} joints, "
          f"{rp.plant.num_actuators()} actuators; TCP agrees with fk to {err:.1e}")
    return EXIT_OK


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="drake6r", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("fk", help="forward kinematics: pose and roll/pitch/yaw of a configuration")
    p.add_argument("robot", help="model name or path to a model YAML file")
    p.add_argument("q", nargs=6, type=float, help="six joint values (degrees; --radians for rad)")
    p.add_argument("--radians", dest="degrees", action="store_false", help="q is in radians")
    p.add_argument("--frame", choices=("tcp", "flange"), default="tcp")
    p.set_defaults(func=cmd_fk)

    p = sub.add_parser("demo", help="the main job")
    p.set_defaults(func=cmd_demo)
    return parser


def main(argv=None) -> int:
    from drake6r.errors import Drake6rError

    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except Drake6rError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
