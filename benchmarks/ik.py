"""IK speed: drake6r.ik (batched and single pose) against EAIK, py-opw-kinematics and Drake.

One run, the same seeded poses for every solver (random configurations within
the joint limits, through drake6r.fk).  Every solver's answers are checked
against drake6r.fk, so a fast wrong answer does not count.  Times are per pose;
ratios are the other solver's time over ours (> 1: ours is faster).

    python benchmarks/ik.py                 # N = 100,000, abb_irb2400_10
    python benchmarks/ik.py --quick         # a short run
    python benchmarks/ik.py --robot hk6r

EAIK and py-opw-kinematics come with the optional ``bench`` extra; a missing
one is reported and skipped.
"""

from __future__ import annotations

import argparse
import platform
import sys
import time
from pathlib import Path

# Run as a script from a checkout: the repository root first on the path.
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np  # noqa: E402

import drake6r  # noqa: E402
from drake6r.transforms import pose_error  # noqa: E402

TOL = 1e-9


def best_of(fn, repeat):
    """Smallest wall time of ``repeat`` calls, s, and the last result."""
    best, out = np.inf, None
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t)
    return best, out


def check(robot, X, Q):
    """Existing solutions of Q (n, 8, 6) that reproduce X by drake6r.fk: (count per pose, max error)."""
    ok = ~np.isnan(Q).any(axis=-1)
    dp, dth = pose_error(drake6r.fk(robot, np.nan_to_num(Q)), X[:, None])
    good = ok & (dp <= TOL) & (dth <= TOL)
    worst = max(float(dp[ok].max(initial=0.0)), float(dth[ok].max(initial=0.0)))
    return good.sum(axis=-1), worst


def eaik_robot(robot):
    """EAIK robot from drake6r's chain: joint axes and positions at q = 0, in the base frame."""
    import eaik.pybindings.EAIK as EAIK

    from drake6r.chain import chain_body_poses

    ch = robot.chain
    X0 = chain_body_poses(ch, np.zeros(6))
    pts = X0[1:7, :3, 3]
    # A joint turns by signs_i * q_i about its axis: fold the sign into H so EAIK's q is ours.
    H = np.stack([X0[i + 1, :3, :3] @ ch.axes[i] * ch.signs[i] for i in range(6)])
    P = np.zeros((7, 3))
    P[0] = pts[0]
    P[1:6] = pts[1:] - pts[:-1]
    X_BT0 = X0[7] @ robot.X_FT
    P[6] = X_BT0[:3, 3] - pts[5]
    return EAIK.Robot(H.T, P.T, X_BT0[:3, :3], [], True)


def py_opw_robot(robot):
    from py_opw_kinematics import KinematicModel
    from py_opw_kinematics import Robot as OPWRobot

    p = robot.opw
    km = KinematicModel(a1=p.a1, a2=p.a2, b=p.b, c1=p.c1, c2=p.c2, c3=p.c3, c4=p.c4, offsets=tuple(p.offsets),
                        flip_axes=tuple(bool(s < 0) for s in p.sign_corrections))
    return OPWRobot(km, degrees=False)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--robot", default="abb_irb2400_10", help="bundled model name or YAML path")
    ap.add_argument("--n", type=int, default=None, help="poses for the batched solvers (default 100,000)")
    ap.add_argument("--quick", action="store_true", help="a short run (10,000 poses, few Drake solves)")
    ap.add_argument("--seed", type=int, default=20261213)
    args = ap.parse_args(argv)
    n = args.n or (10_000 if args.quick else 100_000)
    n_single = 1_000 if args.quick else 5_000
    n_drake_seeded = 10 if args.quick else 50
    n_drake_multi, n_starts = (3, 8) if args.quick else (10, 8)
    repeat = 2 if args.quick else 4

    robot = drake6r.load_robot(args.robot)
    rng = np.random.default_rng(args.seed)
    q = rng.uniform(robot.q_lower, robot.q_upper, size=(n, 6))
    X = drake6r.fk(robot, q)
    print(f"drake6r IK benchmark: {robot.name}, {n:,} seeded poses (random configurations in the limits)")
    print(f"machine: {platform.machine()} {_cpu()}, {_cores()} cores, python {platform.python_version()}, "
          f"numpy {np.__version__}")
    print(f"CPython here: {_py_op_ns():.0f} ns per float multiply-add (a quiet desktop: ~10-20 ns)")
    rows = []

    # The compiled peers, built and warmed up; a missing one is reported and skipped.
    Xs = [X[i].copy() for i in range(n_single)]
    contenders = {}
    try:
        er = eaik_robot(robot)
        poses = [X[i] for i in range(n)]
        er.calculate_IK_batched(poses[:100], 1)
        contenders["eaik batch"] = lambda: er.calculate_IK_batched(poses, 1)
        contenders["eaik single"] = lambda: [er.calculate_IK(x) for x in Xs]
    except ImportError as exc:
        rows.append(("EAIK", None, None, None, f"not installed ({exc})"))
    try:
        from scipy.spatial.transform import RigidTransform

        pr = py_opw_robot(robot)
        # py-opw-kinematics solves for the OPW end frame: hand it X_BE.
        X_opw = X @ drake6r.transforms.invert_pose(robot.X_FT) @ robot.X_FE_opw
        rt = RigidTransform.from_matrix(X_opw)
        rts = [RigidTransform.from_matrix(v) for v in X_opw[:n_single]]
        contenders["opw batch"] = lambda: pr.reach(rt, threads=1)
        contenders["opw single"] = lambda: [pr.inverse(x) for x in rts]
    except ImportError as exc:
        rows.append(("py-opw-kinematics", None, None, None, f"not installed ({exc})"))

    def single():
        for x in Xs:
            drake6r.ik(robot, x)

    runs = {"ours batch": lambda: drake6r.ik(robot, X), "ours single": single, **contenders}
    drake6r.ik(robot, X[:100])
    drake6r.ik(robot, Xs[0])
    # Interleaved rounds, best of each: the machine may be shared, and a busy
    # moment should not favour whichever solver happened to run in a quiet one.
    times = {k: np.inf for k in runs}
    results = {}
    for _ in range(repeat):
        for k, fn in runs.items():
            t0 = time.perf_counter()
            results[k] = fn()
            times[k] = min(times[k], time.perf_counter() - t0)

    sol = results["ours batch"]
    ours = times["ours batch"] / n
    n_ok, err = check(robot, X, np.where(sol.valid[..., None], sol.q, np.nan))
    gap = np.abs(np.angle(np.exp(1j * (np.nan_to_num(sol.q) - q[:, None])))).max(-1)
    found = np.any(sol.valid & (gap < 1e-7), axis=-1)
    rows.insert(0, ("drake6r.ik batched (8 branches, FK-checked)", ours, n_ok.mean(), err,
                    f"original found {found.mean():.0%}"))
    rows.insert(1, ("drake6r.ik single pose (per call)", times["ours single"] / n_single, None, None,
                    f"{n_single:,} calls"))
    if "eaik batch" in results:
        Q = np.full((n, 8, 6), np.nan)
        for i, s in enumerate(results["eaik batch"]):
            keep = ~np.asarray(s.is_LS, dtype=bool)
            Qi = np.asarray(s.Q)[keep][:8]
            Q[i, :len(Qi)] = Qi
        n_ok, err = check(robot, X, Q)
        rows.append(("EAIK IK_batched, 1 thread (no FK check)", times["eaik batch"] / n, n_ok.mean(), err,
                     er.get_kinematic_family()))
        rows.append(("EAIK calculate_IK single pose", times["eaik single"] / n_single, None, None, ""))
    if "opw batch" in results:
        n_ok, err = check(robot, X, results["opw batch"].joints)
        rows.append(("py-opw-kinematics Robot.reach, 1 thread", times["opw batch"] / n, n_ok.mean(), err,
                     "8 branches"))
        rows.append(("py-opw-kinematics Robot.inverse single pose", times["opw single"] / n_single, None,
                     None, "ranked solutions"))

    # Drake numerical IK (SNOPT + Newton polish), seeded and multi-start, on fewer poses.
    from drake6r.numerical_ik import drake_ik

    drake_ik(robot, X[0], q_seed=q[0])
    noise = rng.normal(0.0, 0.05, size=(n_drake_seeded, 6))
    t0 = time.perf_counter()
    seeded = [drake_ik(robot, X[i], q_seed=np.clip(q[i] + noise[i], robot.q_lower, robot.q_upper))
              for i in range(n_drake_seeded)]
    t = (time.perf_counter() - t0) / n_drake_seeded
    rows.append(("Drake InverseKinematics, seeded (1 solve)", t, np.mean([r.success for r in seeded]), None,
                 f"{n_drake_seeded} poses, seed = q + N(0, 0.05); SNOPT is_success() on "
                 f"{sum(r.n_drake_success for r in seeded)}"))
    t0 = time.perf_counter()
    multi = [drake_ik(robot, X[i], n_starts=n_starts, rng=rng) for i in range(n_drake_multi)]
    t = (time.perf_counter() - t0) / n_drake_multi
    ours_count = np.mean([len(sol[i].solutions()) for i in range(n_drake_multi)])
    rows.append((f"Drake InverseKinematics, multi-start ({n_starts} starts)", t,
                 np.mean([len(r.q) for r in multi]), None,
                 f"{n_drake_multi} poses; ours: {ours_count:.1f} solutions in limits; converged "
                 f"{sum(r.n_converged for r in multi)}/{n_drake_multi * n_starts} starts, SNOPT is_success() "
                 f"{sum(r.n_drake_success for r in multi)}"))

    ours_single = times["ours single"] / n_single
    print()
    print(f"{'solver':<50} {'per pose':>12} {'vs ours':>9} {'sol/pose':>9} {'max err':>9}  note")
    for name, t, count, err, note in rows:
        if t is None:
            print(f"{name:<50} {'-':>12} {'':>9} {'':>9} {'':>9}  {note}")
            continue
        # Batch rows against our batch, one-pose rows (and Drake) against our single-pose call.
        ratio = t / (ours if ("batch" in name or "reach" in name) else ours_single)
        cnt = "" if count is None else f"{count:.2f}"
        e = "" if err is None else f"{err:.1e}"
        print(f"{name:<50} {_fmt(t):>12} {ratio:>8.1f}x {cnt:>9} {e:>9}  {note}")
    print()
    print("vs ours: time over ours, batched rows against drake6r.ik batched, the rest against the "
          "drake6r.ik single-pose call (> 1: ours is faster).")
    print("sol/pose: solutions that reproduce the pose to 1e-9 m / rad by drake6r.fk (EAIK: non-LS ones; "
          "Drake seeded: success rate; multi-start: distinct solutions in the limits).")


def _fmt(t):
    return f"{t * 1e3:.2f} ms" if t >= 1e-3 else f"{t * 1e6:.2f} us"


def _py_op_ns():
    """Interpreter speed: ns per ``x = x * a + b`` on Python floats (calibrates the single-pose figure)."""
    def loop(n, a=0.999999, b=1e-6):
        x = 1.0
        for _ in range(n):
            x = x * a + b
            x = x * a + b
            x = x * a + b
            x = x * a + b
        return x

    t, _ = best_of(lambda: loop(50_000), 3)
    return t / 200_000 * 1e9


def _cores():
    import os

    return os.cpu_count()


def _cpu():
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return ""


if __name__ == "__main__":
    main()
