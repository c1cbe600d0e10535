"""LIN: the TCP on a straight segment, orientation by slerp, as a joint path q(s).

Method
------
1. Sample the segment (``step`` m / ``angle_step`` rad) and solve the
   closed-form IK at every sample: all eight branches at once.
2. Choose a branch along the samples:

   - ``branch="keep"`` (default): the branch (IK slot) of ``q_start`` is kept;
   - ``branch="min_motion"``: a ladder-graph dynamic programme over every
     feasible solution at every sample, minimising the total (weighted) joint
     motion, starting from ``q_start`` — it may change branch where branches
     meet without a jump (a change that proves to be a jump under refinement
     falls back to ``"keep"``);
   - an int 0..7: that slot (``q_start`` must be on it).

3. Refine until the splined path is continuous and accurate: an interval
   whose joint step exceeds ``max_joint_step`` is bisected, and an interval
   whose spline midpoint, by forward kinematics, lies farther than the
   tolerance (default 0.1 mm, 0.1°) from the exact pose at that s gets a new
   IK sample.  A step that does not shrink under bisection is a jump: it is
   never passed; the result says where and why (singularity, joint limit,
   branch change).

Path parameter: arc length of the TCP (m), or the rotation angle (rad) for a
pure re-orientation.  Outcomes (unreachable goal, infeasible line, zero-length
move) are statuses of the returned :class:`~planners.paths.JointPath`.
"""

from __future__ import annotations

import dataclasses
import logging

import numpy as np

from drake6r.errors import InputError
from drake6r.kinematics import tcp_pose
from drake6r.transforms import check_joints, check_pose, pose_error
from planners.paths import (
    POSITION_TOLERANCE,
    JointPath,
    LineSegment,
    PathFailure,
    check_count,
    check_real,
    joint_label,
)

log = logging.getLogger(__name__)

TWO_PI = 2.0 * np.pi
# Singularity distances (rad for elbow/wrist, m for shoulder) below which a
# jump is attributed to that singularity.
_SINGULAR_NEAR = (0.02, 0.05, 0.05)
_NEAR_WARN = np.radians(5.0)


def _best_turn(q_cand: np.ndarray, q_ref: np.ndarray, robot) -> np.ndarray:
    """Shift joints of q_cand (…, 6) by whole turns towards q_ref where the range allows."""
    out = q_cand.copy()
    for k in (-1.0, 1.0):
        alt = q_cand + k * TWO_PI
        ok = (alt >= robot.q_lower) & (alt <= robot.q_upper) & (np.abs(alt - q_ref) < np.abs(out - q_ref))
        out = np.where(ok, alt, out)
    return out


class _Solver:
    """IK at path parameters, cached per s, with the branch bookkeeping."""

    def __init__(self, robot, segment):
        from drake6r.ik import ik

        self._ik = ik
        self.robot = robot
        self.segment = segment

    def solve(self, s: np.ndarray):
        X = self.segment.pose_at(np.asarray(s, dtype=float))
        return X, self._ik(self.robot, X)


class _Lazy:
    """One pose of an IKSolutions batch, sliced only when needed."""

    __slots__ = ("batch", "k")

    def __init__(self, batch, k):
        self.batch, self.k = batch, k

    def get(self):
        return self.batch[self.k]


def _sing(x, slot):
    if isinstance(x, _Lazy):
        return x.batch.singularity_distance[x.k, slot]
    return x.singularity_distance[slot]


def _one(x):
    return x.get() if isinstance(x, _Lazy) else x


def _jump_failure(robot, sol_l, sol_r, q_l, q_r, slot_l, slot_r, s, p) -> PathFailure:
    dq = q_r - q_l
    j = int(np.argmax(np.abs(dq)))
    label, name = joint_label(robot, j), robot.joint_names[j]
    if abs(abs(dq[j]) - TWO_PI) < 0.2 or abs(abs(dq[j]) - 2 * TWO_PI) < 0.2:
        # A whole-turn step: the continuous value lies beyond the range end.
        lo, hi = np.degrees(robot.q_lower[j]), np.degrees(robot.q_upper[j])
        detail = f"{label} would have to pass an end of its range [{lo:.1f}, {hi:.1f}]°"
        return PathFailure("joint_limit", s, p, j, detail, name)
    dist = np.nanmin(
        np.stack([sol_l.singularity_distance[slot_l], sol_r.singularity_distance[slot_r]]), axis=0
    )
    names = ("shoulder", "elbow", "wrist")
    near = [k for k in range(3) if np.isfinite(dist[k]) and dist[k] < _SINGULAR_NEAR[k]]
    if near:
        k = min(near, key=lambda k: dist[k] / _SINGULAR_NEAR[k])
        return PathFailure(
            "singularity", s, p, j, f"{names[k]} singularity: {label} jumps {np.degrees(dq[j]):.1f}°", name
        )
    if slot_l != slot_r:
        detail = f"IK branch changes from slot {slot_l} to {slot_r}"
        return PathFailure("branch_change", s, p, j, detail, name)
    return PathFailure("joint_jump", s, p, j, f"{label} jumps {np.degrees(dq[j]):.1f}°", name)


def _point_failure(robot, sol, slot, s, p, q_prev) -> PathFailure:
    """Why sample ``sol`` (one pose) has no usable solution on ``slot`` (or any, slot None)."""
    if not np.any(sol.valid):
        return PathFailure("out_of_reach", s, p, None, sol.reason())
    slots = [slot] if slot is not None and sol.valid[slot] else list(np.flatnonzero(sol.valid))
    q = sol.q[slots]
    best = q[np.argmin(np.sum((q - q_prev) ** 2, axis=-1))]
    best = _best_turn(best, q_prev, robot)
    below, above = best < robot.q_lower, best > robot.q_upper
    if np.any(below | above):
        j = int(np.argmax(below | above))
        lim = robot.q_lower[j] if below[j] else robot.q_upper[j]
        return PathFailure(
            "joint_limit",
            s,
            p,
            j,
            f"{joint_label(robot, j)} needs {np.degrees(best[j]):.1f}° beyond {np.degrees(lim):.1f}°",
            robot.joint_names[j],
        )
    return PathFailure("branch_change", s, p, None, "the branch of the start configuration ends here")


def line(
    robot,
    X_start,
    X_goal,
    q_start,
    *,
    tolerance: float = 1e-4,
    angle_tolerance: float = np.radians(0.1),
    branch="keep",
    step: float = 0.01,
    angle_step: float = np.radians(2.0),
    max_joint_step: float = np.radians(5.0),
    weights=None,
    max_refinements: int = 40,
) -> JointPath:
    """Plan a Cartesian straight line (LIN) of the TCP as a joint path.

    Parameters
    ----------
    robot : Robot
    X_start, X_goal : array_like, shape (4, 4)
        TCP poses ``X_BT`` in the robot base frame, m.
    q_start : array_like, shape (6,)
        Start configuration, rad; its FK must give ``X_start`` within the
        tolerances.
    tolerance : float
        Largest TCP position deviation of the interpolated path from the exact
        line, m (default 0.1 mm).  > 0.
    angle_tolerance : float
        Largest orientation deviation from the slerp orientation, rad
        (default 0.1°).  > 0.
    branch : {"keep", "min_motion"} or int
        Branch rule (module docstring).  ``"min_motion"`` is never worse than
        ``"keep"``: when its branch sequence proves not continuous under
        refinement, the path keeps q_start's branch (and says so in
        ``warnings``).
    step, angle_step : float
        Initial sampling: at most ``step`` m of travel and ``angle_step`` rad
        of rotation between samples (adaptive refinement adds samples).
    max_joint_step : float
        Largest joint change between neighbouring samples, rad; larger steps
        are bisected, and a step that does not shrink is a jump (failure).
    weights : array_like (6,), optional
        Joint weights of the motion cost for ``"min_motion"`` (default 1).
    max_refinements : int
        Refinement passes at most.

    Returns
    -------
    JointPath
        ``kind="line"``, with ``segment``, ``tolerance``, ``X_BT`` (exact
        target pose per sample) and ``branch`` (IK slot per sample).  Status
        ``"ok"``; ``"unreachable"`` (goal without IK solution within limits);
        ``"line_infeasible"`` (``failure`` says which: out_of_reach,
        joint_limit, singularity, branch_change, joint_jump — with s, TCP
        position and joint; the samples up to there are kept);
        ``"zero_length"``.

    Raises
    ------
    InputError
        NaN / malformed poses or q_start, q_start outside the joint limits or
        not at X_start, non-positive tolerances or steps, unknown branch rule.
    """
    opts = dict(
        tolerance=tolerance,
        angle_tolerance=angle_tolerance,
        step=step,
        angle_step=angle_step,
        max_joint_step=max_joint_step,
        weights=weights,
        max_refinements=max_refinements,
    )
    path = _line(robot, X_start, X_goal, q_start, branch=branch, **opts)
    if branch == "min_motion" and path.status == "line_infeasible":
        # The ladder may pick a branch change that looks cheap at the initial samples but proves
        # to be a jump under refinement (branches that come close without meeting, e.g. near the
        # shoulder singularity).  Keeping q_start's branch is then the least motion found.
        keep = _line(robot, X_start, X_goal, q_start, branch="keep", **opts)
        if keep.ok:
            note = (
                f"min_motion: its branch sequence cannot be followed ({path.reason}); "
                "q_start's branch kept"
            )
            log.info("line: %s", note)
            return dataclasses.replace(keep, warnings=keep.warnings + (note,))
    return path


def _line(
    robot,
    X_start,
    X_goal,
    q_start,
    *,
    tolerance,
    angle_tolerance,
    branch,
    step,
    angle_step,
    max_joint_step,
    weights,
    max_refinements,
) -> JointPath:
    X0 = check_pose(X_start, name="X_start")
    X1 = check_pose(X_goal, name="X_goal")
    if X0.shape != (4, 4) or X1.shape != (4, 4):
        raise InputError(f"line: expected single poses (4, 4), got {X0.shape} and {X1.shape}")
    q0 = check_joints(q_start, name="q_start")
    if q0.shape != (6,):
        raise InputError(f"line: expected q_start of shape (6,), got {q0.shape}")
    for name, v in (
        ("tolerance", tolerance),
        ("angle_tolerance", angle_tolerance),
        ("step", step),
        ("angle_step", angle_step),
        ("max_joint_step", max_joint_step),
    ):
        check_real("line", v, f"{name} > 0", lambda x: x > 0)
    max_refinements = check_count("line", max_refinements, "max_refinements", 0)
    if not (branch in ("keep", "min_motion") or (isinstance(branch, int | np.integer) and 0 <= branch < 8)):
        raise InputError(f"line: expected branch 'keep', 'min_motion' or a slot 0..7, got {branch!r}")
    bad = (q0 < robot.q_lower - POSITION_TOLERANCE) | (q0 > robot.q_upper + POSITION_TOLERANCE)
    if bad.any():
        j = int(np.argmax(bad))
        raise InputError(
            f"line: q_start {joint_label(robot, j)} = {np.degrees(q0[j]):.3f}° is outside its range "
            f"[{np.degrees(robot.q_lower[j]):.1f}, {np.degrees(robot.q_upper[j]):.1f}]°"
        )
    dp, dth = pose_error(tcp_pose(robot, q0), X0)
    if dp > tolerance or dth > angle_tolerance:
        raise InputError(
            f"line: q_start does not put the TCP at X_start: {1000 * dp:.4f} mm and "
            f"{np.degrees(dth):.4f}° off (tolerance {1000 * tolerance:.4g} mm, "
            f"{np.degrees(angle_tolerance):.4g}°)"
        )
    w = np.ones(6) if weights is None else _weights(robot, weights)
    seg = LineSegment(X0, X1)
    common = dict(kind="line", segment=seg, tolerance=(float(tolerance), float(angle_tolerance)))

    if seg.length < 1e-9 and seg.angle < 1e-9:
        fail = PathFailure("zero_length", 0.0, X0[:3, 3].copy(), None, "start and goal poses coincide")
        return JointPath(
            [0.0],
            q0[None],
            status="zero_length",
            reason="zero-length move: " + fail.describe(),
            failure=fail,
            X_BT=X0[None],
            **common,
        )
    if seg.length < 1e-9:
        seg = LineSegment(X0, _with_position_of(X0, X1))  # rotation only: s is the angle
        common["segment"] = seg

    solver = _Solver(robot, seg)
    # The goal first: an unreachable goal is its own status.
    sol_goal = solver.solve(np.array(seg.s_end))[1]
    if not sol_goal.ok:
        fail = _point_failure(robot, sol_goal, None, seg.s_end, X1[:3, 3].copy(), q0)
        fail = PathFailure(
            "out_of_reach" if not np.any(sol_goal.valid) else fail.kind,
            fail.s,
            fail.p_BT,
            fail.joint,
            sol_goal.reason(),
            fail.joint_name,
        )
        return JointPath(
            [0.0],
            q0[None],
            status="unreachable",
            reason="goal unreachable: " + fail.describe(),
            failure=fail,
            X_BT=X0[None],
            **common,
        )

    # Slot of q_start.
    sol0 = solver.solve(np.array(0.0))[1]
    cand = np.where(sol0.valid[:, None], sol0.q, np.nan)
    cand = _best_turn(np.nan_to_num(cand), q0, robot)
    d0 = np.where(sol0.valid, np.max(np.abs(cand - q0), axis=-1), np.inf)
    slot0 = int(np.argmin(d0))
    if not np.isfinite(d0[slot0]) or d0[slot0] > 1e-3:
        raise InputError(f"line: no IK branch matches q_start (closest {np.degrees(d0[slot0]):.3g}° away)")
    if isinstance(branch, int | np.integer) and branch != slot0:
        raise InputError(f"line: q_start is on IK slot {slot0}, not the requested slot {branch}")

    # Initial samples and the branch per sample.
    n = int(max(np.ceil(seg.length / step), np.ceil(seg.angle / angle_step), 1)) + 1
    s = np.linspace(0.0, seg.s_end, n)
    X, sols = solver.solve(s)
    if branch == "min_motion":
        slots, q, fail_i = _ladder(robot, sols, q0, slot0, w)
    else:
        slots, q, fail_i = _follow(robot, sols, q0, slot0)
    if fail_i is not None:
        i = fail_i
        fail = _point_failure(
            robot,
            sols[i],
            slots[i - 1] if branch != "min_motion" else None,
            float(s[i]),
            X[i][:3, 3].copy(),
            q[i - 1],
        )
        return _failed(seg, s[:i], q[:i], X[:i], slots[:i], fail, common)

    # Refinement: continuity (bisect big steps) and accuracy (FK at spline midpoints).
    samples = {
        float(si): (Xi, qi, int(b), _Lazy(sols, k))
        for k, (si, Xi, qi, b) in enumerate(zip(s, X, q, slots, strict=True))
    }
    def failed_after(ss, qq, k, fail):
        # The samples of this round up to and including ss[k], with the failure that stopped it there.
        keep = ss <= ss[k]
        return _failed(seg, ss[keep], qq[keep], np.array([samples[x][0] for x in ss[keep]]),
                       np.array([samples[x][2] for x in ss[keep]]), fail, common)

    for _ in range(max_refinements):
        ss = np.array(sorted(samples))
        qq = np.array([samples[x][1] for x in ss])
        dq = np.max(np.abs(np.diff(qq, axis=0)), axis=1)
        big = np.flatnonzero(dq > max_joint_step)
        path = JointPath(ss, qq)
        mids = 0.5 * (ss[:-1] + ss[1:])
        X_mid = seg.pose_at(mids)
        dp, dth = pose_error(path.tcp(robot, mids), X_mid)
        bad = np.flatnonzero((dp > tolerance) | (dth > angle_tolerance))
        todo = np.union1d(big, bad)
        if todo.size == 0:
            break
        # An interval too short to refine further holds a jump.
        tiny = (ss[todo + 1] - ss[todo]) < 1e-7 * max(seg.s_end, 1e-3)
        if np.any(tiny):
            # Blame the biggest step among the intervals that cannot be refined further
            # (a jump makes the spline ring in its neighbours too).
            cand = todo[tiny]
            k = int(cand[np.argmax(dq[cand])])
            a, b = samples[ss[k]], samples[ss[k + 1]]
            fail = _jump_failure(
                robot, _one(a[3]), _one(b[3]), a[1], b[1], a[2], b[2], float(ss[k + 1]), b[0][:3, 3].copy()
            )
            return failed_after(ss, qq, k, fail)
        Xn, soln = solver.solve(mids[todo])
        for m, k in enumerate(todo):
            left, right = samples[ss[k]], samples[ss[k + 1]]
            allowed = [left[2]] if branch != "min_motion" else sorted({left[2], right[2]})
            chord = 0.5 * (left[1] + right[1])
            best, best_d, best_slot = None, np.inf, None
            for b in allowed:
                if not soln.feasible[m, b]:
                    continue
                qb = _best_turn(soln.q[m, b], left[1], robot)
                d = np.max(np.abs(qb - chord))
                if d < best_d:
                    best, best_d, best_slot = qb, d, b
            if best is None:
                fail = _point_failure(robot, soln[m], left[2], float(mids[k]), Xn[m][:3, 3].copy(), left[1])
                return failed_after(ss, qq, k, fail)
            samples[float(mids[k])] = (Xn[m], best, best_slot, soln[m])
    else:
        log.warning("line: refinement stopped after %d passes", max_refinements)

    ss = np.array(sorted(samples))
    qq = np.array([samples[x][1] for x in ss])
    XX = np.array([samples[x][0] for x in ss])
    bb = np.array([samples[x][2] for x in ss])
    warnings = []
    dist = np.array([_sing(samples[x][3], samples[x][2]) for x in ss])  # (n, 3)
    for k, name in enumerate(("shoulder", "elbow", "wrist")):
        lim = _NEAR_WARN if k else 0.05
        if np.nanmin(dist[:, k]) < lim:
            i = int(np.nanargmin(dist[:, k]))
            unit = "m" if k == 0 else "°"
            val = dist[i, k] if k == 0 else np.degrees(dist[i, k])
            warnings.append(f"passes {val:.3g} {unit} from the {name} singularity at s = {ss[i]:.4g}")
    return JointPath(ss, qq, X_BT=XX, branch=bb, warnings=tuple(warnings), **common)


def _weights(robot, weights) -> np.ndarray:
    """Joint weights (6,) of the min_motion cost: finite and ≥ 0; InputError naming the joint otherwise."""
    try:
        w = np.array(weights, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"line: expected weights as 6 numbers ≥ 0, got {weights!r}") from None
    if w.shape != (6,):
        raise InputError(f"line: expected weights of shape (6,), got shape {w.shape}")
    bad = np.flatnonzero(~(np.isfinite(w) & (w >= 0)))
    if bad.size:
        j = int(bad[0])
        raise InputError(
            f"line: expected weights ≥ 0 for every joint, got {w[j]} for {joint_label(robot, j)}"
        )
    return w


def _with_position_of(X0, X1):
    """X1 with exactly X0's position (a rotation-only move)."""
    X = np.array(X1, dtype=float)
    X[:3, 3] = X0[:3, 3]
    return X


def _failed(seg, s, q, X, slots, fail, common) -> JointPath:
    return JointPath(
        np.asarray(s),
        np.asarray(q),
        status="line_infeasible",
        reason="line cannot be followed: " + fail.describe(),
        failure=fail,
        X_BT=np.asarray(X),
        branch=np.asarray(slots),
        **common,
    )


def _follow(robot, sols, q0, slot0):
    """Keep slot0 along the samples; (slots, q, first failing index or None)."""
    n = sols.q.shape[0]
    q = np.zeros((n, 6))
    q[0] = q0
    slots = np.full(n, slot0)
    bad = np.flatnonzero(~sols.feasible[1:, slot0])
    last = int(bad[0]) + 1 if bad.size else n
    q[1:last] = sols.q[1:last, slot0]
    if robot.q_upper.max() - robot.q_lower.min() > np.pi:
        # Whole turns towards the previous sample where the range allows (vectorized unwrap).
        unwrapped = np.unwrap(q[:last], axis=0)
        ok = (unwrapped >= robot.q_lower) & (unwrapped <= robot.q_upper)
        q[:last] = np.where(ok, unwrapped, q[:last])
    return slots, q, (last if bad.size else None)


def _ladder(robot, sols, q0, slot0, w):
    """Ladder-graph DP: minimum total weighted joint motion over all branches.

    Nodes are the feasible IK solutions (8 slots) at each sample; an edge
    costs ``Σ w_j |Δq_j|``, each candidate shifted by whole turns towards the
    predecessor where the joint range allows (joints with more than a turn of
    range, e.g. a ±400° wrist, and a ``q_start`` outside (−π, π]); steps over
    half a turn in any joint are not edges (they cannot be continuous at the
    initial sampling).
    """
    n = sols.q.shape[0]
    feas = sols.feasible.copy()
    Q = np.where(feas[..., None], sols.q, 0.0)
    Q[0] = q0  # the start is q_start itself, on its slot
    feas[0] = False
    feas[0, slot0] = True
    cost = np.where(feas[0], 0.0, np.inf)
    back = np.zeros((n, 8), dtype=int)
    # Qsel[i, c]: the value of node (i, c) on its best path, turns chosen along it.
    Qsel = Q.copy()

    def backtrack(last, slot_last):
        slots = np.zeros(n, dtype=int)
        slots[last] = slot_last
        for i in range(last, 0, -1):
            slots[i - 1] = back[i, slots[i]]
        return slots, Qsel[np.arange(n), slots]

    for i in range(1, n):
        # Every candidate shifted towards every predecessor: (8 prev, 8 cur, 6).
        cand = _best_turn(np.broadcast_to(Q[i][None, :, :], (8, 8, 6)), Qsel[i - 1][:, None, :], robot)
        diff = np.abs(cand - Qsel[i - 1][:, None, :])
        step_cost = np.sum(w * diff, axis=-1)
        step_cost[np.max(diff, axis=-1) > np.pi / 2] = np.inf
        total = cost[:, None] + step_cost
        total[:, ~feas[i]] = np.inf
        back[i] = np.argmin(total, axis=0)
        new_cost = total[back[i], np.arange(8)]
        if not np.any(np.isfinite(new_cost)):
            # The best partial path, to report where it stops.
            slots, q = backtrack(i - 1, int(np.argmin(cost)))
            return slots, q, i
        Qsel[i] = cand[back[i], np.arange(8)]
        cost = new_cost
    slots, q = backtrack(n - 1, int(np.argmin(cost)))
    return slots, q, None
