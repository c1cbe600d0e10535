"""LIN + TOPP-RA on every model: random seeded seams, dense checks of path and trajectory."""

import numpy as np
import pytest

import drake6r
from planners.cartesian import line
from planners.timing import retime
from planners.verify import check_motion, dense_times

SLACK = 1.005


def _random_seams(robot, rng, n):
    """Seams of 50-300 mm in random directions from random configurations away from the wrist singularity."""
    out = []
    while len(out) < n:
        q = rng.uniform(0.8 * robot.q_lower, 0.8 * robot.q_upper)
        if abs(np.sin(q[4])) < 0.3:
            continue
        X0 = drake6r.fk(robot, q)
        d = rng.normal(size=3)
        X1 = X0.copy()
        X1[:3, 3] += rng.uniform(0.05, 0.3) * d / np.linalg.norm(d)
        out.append((q, X0, X1))
    return out


def test_random_seams_follow_the_line_and_limits(robot, rng):
    n_ok = 0
    for q, X0, X1 in _random_seams(robot, rng, 12):
        path = line(robot, X0, X1, q)
        if not path.ok:
            # A failure always says what and where.
            assert path.failure is not None and path.reason
            assert 0.0 <= path.failure.s <= path.segment.s_end + 1e-12
            continue
        n_ok += 1
        # Samples are exact IK solutions on the segment.
        np.testing.assert_allclose(path.tcp(robot, path.s), path.X_BT, atol=1e-8)
        np.testing.assert_allclose(path.X_BT, path.segment.pose_at(path.s), atol=1e-12)
        # Between samples (10 per interval) the spline stays within the tolerance.
        s = dense_times(path.s, 10)
        dp, dth = path.segment.deviation(path.tcp(robot, s), s)
        assert np.max(dp) <= 1e-4 and np.max(dth) <= np.radians(0.1)
        # No joint jumps between samples.
        assert np.max(np.abs(np.diff(path.q, axis=0))) <= np.radians(5.0) + 1e-12
        res = retime(robot, path, tcp_speed=0.05, velocity_scale=0.8)
        assert res.ok, res.reason
        chk = check_motion(
            robot,
            res.trajectory,
            per_interval=10,
            tcp_speed=0.05,
            velocity_limits=0.8 * robot.limits.velocity,
            segment=path.segment,
        )
        assert chk.worst <= SLACK
        assert chk.position_deviation <= 1e-4 and chk.orientation_deviation <= np.radians(0.1)
    assert n_ok >= 3, f"only {n_ok} of 12 random seams feasible on {robot.name}"


@pytest.mark.parametrize("branch", ["keep", "min_motion"])
def test_min_motion_never_worse_than_keep(hk6r, rng, branch):
    q, X0, X1 = _random_seams(hk6r, rng, 1)[0]
    keep = line(hk6r, X0, X1, q)
    other = line(hk6r, X0, X1, q, branch=branch)
    if keep.ok:
        assert other.ok

        def motion(p):
            return float(np.sum(np.abs(np.diff(p(np.linspace(0, p.s_end, 500)), axis=0))))

        assert motion(other) <= motion(keep) * (1 + 1e-9) + 1e-9
