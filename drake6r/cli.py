"""The ``drake6r`` command line: a thin layer over the API.

Commands: ``plan`` (a job file), ``fk`` and ``ik`` (the forward and inverse
experiments), ``show`` (jog the joints in Meshcat) and ``demo`` (the main
welding job).  Exit codes: 0 success, 1 a plan that is infeasible (or a pose
without IK solution), 2 bad input.  Meshcat listens on localhost only.
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

EXIT_OK = 0
EXIT_INFEASIBLE = 1
EXIT_BAD_INPUT = 2

#: The main job, ``make demo``: beside the package in a source checkout.
DEMO_JOB = Path(__file__).resolve().parents[1] / "examples" / "jobs" / "weld_seam.yaml"


def _format_pose(X) -> str:
    from drake6r.rpy import rpy

    p = X[:3, 3] * 1000.0
    r = np.degrees(rpy(X))
    return (f"x={p[0]:9.2f} y={p[1]:9.2f} z={p[2]:9.2f} mm   "
            f"roll={r[0]:8.3f} pitch={r[1]:8.3f} yaw={r[2]:8.3f} deg")


def _joints_arg(values, degrees: bool) -> np.ndarray:
    from drake6r.errors import InputError

    if len(values) != 6:
        raise InputError(f"Expected 6 joint values q1..q6 in {'degrees' if degrees else 'rad'}, "
                         f"got {len(values)}")
    q = np.array(values, dtype=float)
    return np.radians(q) if degrees else q


# -- output options: checked before any planning, and OSErrors while writing named ----------------


def _creatable(option: str, value, folder: Path) -> None:
    """Raise unless a file can be created in ``folder`` or in the nearest folder above that exists.

    A probe file is created and removed at once: permission bits alone do not
    say whether a folder takes new files (root, read-only or virtual file systems).
    """
    from drake6r.errors import InputError

    d = Path(os.path.abspath(folder))
    while not d.exists() and d != d.parent:
        d = d.parent
    if not d.is_dir():
        raise InputError(f"{option}: cannot write {value}: {d} is not a directory")
    try:
        with tempfile.TemporaryFile(dir=d):
            pass
    except OSError as exc:
        raise InputError(f"{option}: cannot write {value}: cannot create files in {d} "
                         f"({exc.strerror or exc})") from None


def _check_output_file(option: str, value) -> None:
    """A --csv / --html target: not an existing directory, in a folder that can be created/written."""
    from drake6r.errors import InputError

    path = Path(value)
    if path.is_dir():
        raise InputError(f"{option}: expected a file name, got the directory {value}")
    _creatable(option, value, path.parent)


def _check_output_dir(option: str, value) -> None:
    """A --plots / --out folder: an existing directory, or a path where one can be created."""
    from drake6r.errors import InputError

    path = Path(value)
    if path.exists() and not path.is_dir():
        raise InputError(f"{option}: expected a directory (existing or new), got the file {value}")
    _creatable(option, value, path if path.is_dir() else path.parent)


def _check_outputs(args) -> None:
    """Check every output option of the command before it does any work."""
    for option in ("csv", "html"):
        if getattr(args, option, None):
            _check_output_file(f"--{option}", getattr(args, option))
    for option in ("plots", "out"):
        if getattr(args, option, None):
            _check_output_dir(f"--{option}", getattr(args, option))


def _check_live_options(args) -> None:
    """Check --duration, --port and --time before any Meshcat server starts or any planning."""
    from drake6r.errors import InputError

    duration = getattr(args, "duration", None)
    if duration is not None and not (np.isfinite(duration) and duration >= 0):
        raise InputError(f"--duration: expected a finite time >= 0 s (leave it out to run until Ctrl-C), "
                         f"got {duration:g}")
    port = getattr(args, "port", None)
    if port is not None and not 0 < port < 65536:
        raise InputError(f"--port: expected a TCP port in 1..65535, got {port}")
    t = getattr(args, "time", None)
    if t is not None and not np.isfinite(t):
        raise InputError(f"--time: expected a finite time in s, got {t:g}")
    if args.command in ("plan", "fk", "ik") and not args.meshcat:
        # Only the live view uses them (--port also the Meshcat behind --html): say so, do not ignore.
        given = [o for o in ("duration", "time") if getattr(args, o, None) is not None]
        if port is not None and not args.html:
            given.append("port")
        if given:
            raise InputError(f"--{given[0]} needs --meshcat")


class _writing:
    """``with _writing("--csv"):`` turns an OSError while writing an output into an InputError."""

    def __init__(self, option: str):
        self.option = option

    def __enter__(self):
        return self

    def __exit__(self, exc_type, exc, tb):
        if exc_type is not None and issubclass(exc_type, OSError):
            from drake6r.errors import InputError

            where = f" {exc.filename}" if getattr(exc, "filename", None) else ""
            raise InputError(f"{self.option}: cannot write{where}: {exc.strerror or exc}") from None
        return False


# -- Meshcat helpers (drake6r.viz does the Meshcat work) ------------------------------------------


def _view(robot, args):
    from drake6r.viz import RobotView

    return RobotView(robot, port=getattr(args, "port", None))


TIME_SLIDER = "plan time (s)"


def _stop_on_sigterm() -> None:
    """Let SIGTERM end a live view like Ctrl-C does (a clean exit, status 0)."""
    import signal

    def handler(signum, frame):
        raise KeyboardInterrupt

    signal.signal(signal.SIGTERM, handler)


def _serve(view, args, trajectory=None) -> None:
    """Say where the live view is and keep it up until Ctrl-C or ``--duration``.

    With a trajectory, a "plan time" slider puts the robot at that instant
    (while the animation is paused).
    """
    meshcat = view.meshcat
    last = None
    if trajectory is not None:
        start = trajectory.t0 if getattr(args, "time", None) is None else args.time
        meshcat.AddSlider(TIME_SLIDER, trajectory.t0, trajectory.tf, 0.01, start)
        last = meshcat.GetSliderValue(TIME_SLIDER)
    print(f"Meshcat: {view.url}  (Ctrl-C to stop)", flush=True)
    deadline = None if args.duration is None else time.monotonic() + args.duration
    _stop_on_sigterm()
    try:
        while deadline is None or time.monotonic() < deadline:
            time.sleep(0.05)
            if trajectory is not None:
                t = meshcat.GetSliderValue(TIME_SLIDER)
                if t != last:
                    view.show(trajectory.at(t)[0])
                    last = t
    except KeyboardInterrupt:
        pass
    print("Meshcat stopped", flush=True)


def _decimate(points: np.ndarray, spacing: float) -> np.ndarray:
    """Keep points at least ``spacing`` (m) apart along a polyline, always the last one."""
    keep = [0]
    for i in range(1, len(points)):
        if np.linalg.norm(points[i] - points[keep[-1]]) >= spacing:
            keep.append(i)
    if keep[-1] != len(points) - 1:
        keep.append(len(points) - 1)
    return points[keep]


PLANNED_TRACE_COLOR = (0.10, 0.75, 0.30, 1.0)
SIMULATED_TRACE_COLOR = (0.85, 0.20, 0.75, 1.0)


def _job_scene(view, result, *, autoplay: bool = True, sim=None, exaggerate: float = 1.0) -> float:
    """Workpiece, seams, TCP traces, targets and the animation of a planned job; returns the duration (s).

    With a simulation ``sim`` its TCP trace is drawn beside the planned one,
    its deviation from the plan scaled by ``exaggerate``.
    """
    from drake6r.kinematics import fk

    tr = result.trajectory
    for box in result.job.workpiece:
        color = {} if box.color is None else {"color": box.color}
        view.box(f"workpiece/{box.name}", box.size, box.X_BO, **color)
    for k, (a, b) in enumerate(result.seams()):
        view.tube(f"seam_{k}", np.stack([a, b]), radius=0.006)
    p_trace = fk(result.robot, tr.q)[:, :3, 3]
    view.tube("tcp_trace", _decimate(p_trace, 0.002), radius=0.002, color=PLANNED_TRACE_COLOR)
    if sim is not None:
        view.tube("tcp_simulated", sim.tcp_trace(spacing=0.002, exaggerate=exaggerate), radius=0.002,
                  color=SIMULATED_TRACE_COLOR)
    view.points("targets", np.array([m.X_goal[:3, 3] for m in result.moves]))
    return view.animate(tr.t, tr.q, autoplay=autoplay)


# -- commands -------------------------------------------------------------------------------------


def cmd_fk(args) -> int:
    import drake6r

    robot = drake6r.load_robot(args.robot)
    q = _joints_arg(args.q, args.degrees)
    X = drake6r.fk(robot, q, frame=args.frame)
    print(f"{robot.name} {args.frame} pose in the base frame:")
    print(_format_pose(X))
    if not robot.within_limits(q):
        print("warning: q is outside the joint limits")
    if args.meshcat or args.html:
        view = _view(robot, args)
        view.show(q)
        if args.html:
            with _writing("--html"):
                path = view.save_html(args.html)
            print(f"wrote {path}")
        if args.meshcat:
            _serve(view, args)
    return EXIT_OK


#: Largest |x|, |y|, |z| (mm) and |roll|, |pitch|, |yaw| (degrees) ``drake6r ik`` takes.
IK_INPUT_BOUND = 1e6


def cmd_ik(args) -> int:
    import drake6r
    from drake6r.errors import InputError

    # drake6r.ik is both a module and its function: import the function from the module.
    from drake6r.ik import BRANCH_LABELS, SINGULARITIES, ik
    from drake6r.rpy import pose_from_xyz_rpy

    for name in ("x", "y", "z", "roll", "pitch", "yaw"):
        value, unit = getattr(args, name), "mm" if name in "xyz" else "degrees"
        if not np.isfinite(value):
            raise InputError(f"Expected a finite {name} ({unit}), got {value}")
        # Beyond any cell (1 km) or any turn that keeps precision: a typo, and squares overflow.
        if abs(value) > IK_INPUT_BOUND:
            raise InputError(f"Expected {name} within +-{IK_INPUT_BOUND:g} {unit}, got {value:g}")
    robot = drake6r.load_robot(args.robot)
    xyz = np.array([args.x, args.y, args.z]) / 1000.0
    rpy = np.radians([args.roll, args.pitch, args.yaw])
    X = pose_from_xyz_rpy(xyz, rpy)
    sol = ik(robot, X)
    print(f"{robot.name} TCP target in the base frame:")
    print(_format_pose(X))
    print(f"{'slot':>4} {'q1 .. q6 (deg)':<54} {'limits':<8} {'singular':<16} branch")
    for slot in range(8):
        if not sol.valid[slot]:
            print(f"{slot:>4} {'-- no solution --':<54} {'-':<8} {'-':<16} {BRANCH_LABELS[slot]}")
            continue
        values = " ".join(f"{v:8.3f}" for v in np.degrees(sol.q[slot]))
        lim = "ok" if sol.within_limits[slot] else "OUTSIDE"
        sing = ",".join(n for n, s in zip(SINGULARITIES, sol.singular[slot], strict=True) if s) or "-"
        print(f"{slot:>4} {values:<54} {lim:<8} {sing:<16} {BRANCH_LABELS[slot]}")
    n_ok = int(sol.feasible.sum())
    # reason() already counts the solutions when there are some; else it says why there are none.
    print(sol.reason() if sol.ok else f"{n_ok} solution(s) within the joint limits: {sol.reason()}")
    if args.meshcat or args.html:
        view = _view(robot, args)
        shown = [s for s in range(8) if sol.feasible[s]]
        if shown:
            view.show(sol.q[shown[0]])
            for s in shown[1:]:
                view.ghost(sol.q[s], name=f"slot_{s}")
        view.points("target", xyz[None], radius=0.015)
        if args.html:
            with _writing("--html"):
                path = view.save_html(args.html)
            print(f"wrote {path}")
        if args.meshcat:
            _serve(view, args)
    return EXIT_OK if sol.ok else EXIT_INFEASIBLE


def cmd_show(args) -> int:
    import drake6r
    from drake6r.viz import RobotView

    robot = drake6r.load_robot(args.robot)
    q = _joints_arg(args.q, True) if args.q is not None else None

    def readout(X):
        print(f"TCP {_format_pose(X)}", flush=True)

    view = RobotView(robot, port=args.port, sliders=True, on_tcp_pose=readout)
    print(f"Meshcat: {view.url}  (joint sliders; Stop jogging, Escape or Ctrl-C to end)", flush=True)
    _stop_on_sigterm()
    try:
        view.jog(timeout=args.duration, q=q)
    except KeyboardInterrupt:
        pass
    if view.jog_q is not None:
        print("final q (deg): " + " ".join(f"{v:.3f}" for v in np.degrees(view.jog_q) + 0.0))
    print("Meshcat stopped", flush=True)
    return EXIT_OK


def _plan(job_path, args) -> int:
    import planners

    job = planners.load_job(job_path)
    result = planners.run_job(job)
    print(result.summary())
    if not result.ok:
        print(f"error: {result.reason}", file=sys.stderr)
        return EXIT_INFEASIBLE
    tr = result.trajectory
    if getattr(args, "time", None) is not None and not tr.t0 <= args.time <= tr.tf:
        from drake6r.errors import InputError

        raise InputError(f"--time: expected a time in [{tr.t0:g}, {tr.tf:g}] s, got {args.time:g}")
    sim = _simulate(result, args) if getattr(args, "simulate", False) else None
    if args.csv:
        with _writing("--csv"):
            result.trajectory.to_csv(args.csv, joint_names=result.robot.joint_names)
        print(f"wrote {args.csv}")
    if args.plots:
        from planners.plots import save_plots

        with _writing("--plots"):
            written = list(save_plots(result, args.plots))
            if sim is not None:
                from planners.accuracy import plot_accuracy

                written += list(plot_accuracy(sim, args.plots))
        for p in written:
            print(f"wrote {p}")
    if args.html or args.meshcat:
        view = _view(result.robot, args)
        scene = {"sim": sim, "exaggerate": getattr(args, "exaggerate", 1.0)}
        duration = _job_scene(view, result, **scene)
        if args.html:
            with _writing("--html"):
                path = view.save_html(args.html)
            print(f"wrote {path} ({duration:.1f} s animation; open it offline in a browser, "
                  f"?t=SECONDS opens it paused at a time)")
        if args.meshcat:
            tr = result.trajectory
            if args.time is not None:
                # Open paused at --time: no autoplay, the robot where the plan is then.
                _job_scene(view, result, autoplay=False, **scene)
                view.show(tr.at(args.time)[0])
            _serve(view, args, trajectory=tr)
    return EXIT_OK


def _simulate(result, args):
    """Simulate a planned job on the robot's dynamics and print the accuracy table."""
    import planners
    from planners.accuracy import format_accuracy_table, seams_from

    sim = planners.simulate(result.robot, result.trajectory, seams=seams_from(result),
                            controller=args.controller, control_period=1.0 / args.control_rate,
                            payload_factor=args.payload_factor)
    print()
    print(format_accuracy_table(sim.accuracy))
    print(f"simulated {sim.t[-1] - sim.t[0]:.1f} s of motion in {sim.wall_time:.1f} s "
          f"({args.controller} controller at {args.control_rate:g} Hz, payload x{args.payload_factor:g})")
    if not sim.ok:
        print(f"warning: {sim.reason}", file=sys.stderr)
    return sim


#: The simulation options and their defaults; None on the parser, to tell "given" from "left out".
SIMULATION_DEFAULTS = {"controller": "inverse_dynamics", "control_rate": 1000.0, "payload_factor": 1.0,
                       "exaggerate": 1.0}


def _check_simulation_options(args) -> None:
    """Refuse simulation options without --simulate and bad values; then fill in the defaults."""
    from drake6r.errors import InputError

    if not hasattr(args, "simulate"):
        return
    given = [name for name in SIMULATION_DEFAULTS if getattr(args, name) is not None]
    if given and not args.simulate:
        raise InputError(f"--{given[0].replace('_', '-')} needs --simulate")
    if args.exaggerate is not None and not (getattr(args, "html", None) or getattr(args, "meshcat", False)
                                            or args.command == "demo"):
        raise InputError("--exaggerate needs --html or --meshcat "
                         "(it scales the simulated trace in the 3-D view)")
    for name in ("control_rate", "payload_factor", "exaggerate"):
        value = getattr(args, name)
        if value is not None and not (np.isfinite(value) and value > 0):
            raise InputError(f"--{name.replace('_', '-')}: expected a positive number, got {value:g}")
    for name, default in SIMULATION_DEFAULTS.items():
        if getattr(args, name) is None:
            setattr(args, name, default)


def _simulation_options(p):
    p.add_argument("--simulate", action="store_true",
                   help="simulate the plan on the robot's dynamics (Drake) and print the accuracy table")
    p.add_argument("--controller", choices=("inverse_dynamics", "pid"), default=None,
                   help="with --simulate: joint controller of the simulation (default inverse_dynamics)")
    p.add_argument("--control-rate", type=float, default=None,
                   help="with --simulate: controller rate, Hz (default 1000)")
    p.add_argument("--payload-factor", type=float, default=None,
                   help="with --simulate: simulated tool mass over the modelled one, e.g. 1.2 for a 20 %% "
                        "error (default 1)")
    p.add_argument("--exaggerate", type=float, default=None,
                   help="with --simulate and --html or --meshcat: scale the simulated trace's deviation "
                        "from the plan in the 3-D view, e.g. 100 (default 1)")


def cmd_plan(args) -> int:
    return _plan(args.job, args)


def cmd_demo(args) -> int:
    if not DEMO_JOB.is_file():
        from drake6r.errors import InputError

        raise InputError(f"The demo job {DEMO_JOB} is not there: run the demo from a source checkout")
    out = Path(args.out)
    args.html = str(out / "replay.html")
    args.plots = str(out)
    args.csv = str(out / "trajectory.csv")
    print(f"drake6r demo: the welding job {DEMO_JOB.name} on the paper's robot")
    code = _plan(DEMO_JOB, args)
    if code == EXIT_OK:
        print(f"open {(out / 'replay.html').resolve().as_uri()} in a browser to watch it "
              "(play, pause and speed under Open Controls > Animations)")
    return code


# -- the parser -------------------------------------------------------------------------------------


def _meshcat_options(p, *, live_default=False):
    if not live_default:
        p.add_argument("--meshcat", action="store_true",
                       help="serve the live Meshcat view (localhost) until Ctrl-C")
    p.add_argument("--port", type=int, default=None, help="Meshcat port (default: first free from 7000)")
    p.add_argument("--duration", type=float, default=None,
                   help="keep the live view up this many seconds, then exit (default: until Ctrl-C)")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="drake6r", description=__doc__.splitlines()[0],
        epilog="exit codes: 0 ok, 1 infeasible plan or unreachable pose, 2 bad input")
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("plan", help="plan a job file: summary table, and HTML / CSV / plots on request",
                       description="Plan a job file (YAML; schema in planners.jobs) and print a summary.")
    p.add_argument("job", help="job file (YAML)")
    p.add_argument("--html", help="write the replay as one self-contained HTML file")
    p.add_argument("--csv", help="write the trajectory samples as CSV "
                                 "(t_s, q rad, qd rad/s, qdd rad/s2, tau Nm)")
    p.add_argument("--plots", metavar="DIR", help="write joints.png and tcp_speed.png into DIR")
    _meshcat_options(p)
    p.add_argument("--time", type=float, default=None, metavar="SECONDS",
                   help="with --meshcat: open the live view paused at this time of the plan")
    _simulation_options(p)
    p.set_defaults(func=cmd_plan)

    p = sub.add_parser("fk", help="forward kinematics: pose and roll/pitch/yaw of a configuration")
    p.add_argument("robot", help="model name or path to a model YAML file")
    p.add_argument("q", nargs="+", type=float, metavar="q1..q6",
                   help="six joint values in degrees (--radians for rad)")
    p.add_argument("--radians", dest="degrees", action="store_false", help="q is in radians")
    p.add_argument("--frame", choices=("tcp", "flange"), default="tcp")
    p.add_argument("--html", help="write the pose as a self-contained HTML scene")
    _meshcat_options(p)
    p.set_defaults(func=cmd_fk)

    p = sub.add_parser("ik", help="inverse kinematics: every solution of a TCP pose",
                       description="Every closed-form IK solution of a TCP pose given in the base frame "
                                   "as x y z in mm and roll pitch yaw in degrees (Drake RollPitchYaw: "
                                   "R = Rz(yaw) Ry(pitch) Rx(roll)).")
    p.add_argument("robot", help="model name or path to a model YAML file")
    for name in ("x", "y", "z"):
        p.add_argument(name, type=float, help=f"TCP {name} in mm")
    for name in ("roll", "pitch", "yaw"):
        p.add_argument(name, type=float, help=f"TCP {name} in degrees")
    p.add_argument("--html", help="write every solution (translucent ghosts) as an HTML scene")
    _meshcat_options(p)
    p.set_defaults(func=cmd_ik)

    p = sub.add_parser("show", help="the robot in Meshcat with joint sliders and a live TCP read-out",
                       description="Jog the robot in Meshcat (localhost): a slider per joint (rad, 0.1 deg "
                                   "steps), keys Q W E R T Y / A S D F G H move joints 1-6 up / down, and "
                                   "the TCP pose (mm, deg) is read out in the control panel and printed.")
    p.add_argument("robot", help="model name or path to a model YAML file")
    p.add_argument("--q", nargs="+", type=float, default=None, metavar="DEG",
                   help="initial joint values, degrees")
    _meshcat_options(p, live_default=True)
    p.set_defaults(func=cmd_show)

    p = sub.add_parser("demo", help="the main job: plan the welding job, write out/replay.html and plots")
    p.add_argument("--out", default="out", help="output folder (default: out)")
    _simulation_options(p)
    p.set_defaults(func=cmd_demo, meshcat=False, port=None, duration=None, time=None)
    return parser


def main(argv=None) -> int:
    from drake6r.errors import Drake6rError

    args = build_parser().parse_args(argv)
    try:
        _check_live_options(args)
        _check_simulation_options(args)
        _check_outputs(args)
        return args.func(args)
    except Drake6rError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
