"""Closed-loop simulation: controllers, model mismatch, saturation, against independent references."""

import dataclasses

import numpy as np
import pytest

import drake6r
from drake6r.errors import InputError
from planners.accuracy import Seam, seams_from
from planners.dynamics import gravity_torques, torques
from planners.simulation import Gains, Mismatch, SimulationResult, default_gains, simulate
from planners.trajectory import Trajectory

Q_MID = np.array([0.1, 0.3, 1.0, 0.2, 0.6, 0.0])


def swing(duration=3.0, amplitude=(0.2, 0.15, -0.15, 0.3, 0.3, 0.4), q0=Q_MID, t0=0.0, n=751):
    """A rest-to-rest joint swing q0 + a (1 − cos(2π t / T)) / 2 … and back, analytic derivatives."""
    t = np.linspace(0.0, duration, n)[:, None]
    a = np.asarray(amplitude)
    w = 2 * np.pi / duration
    q = q0 + 0.5 * a * (1 - np.cos(w * t))
    qd = 0.5 * a * w * np.sin(w * t)
    qdd = 0.5 * a * w**2 * np.cos(w * t)
    return Trajectory(t0 + t[:, 0], q, qd, qdd)


def hold(q=Q_MID, duration=2.0):
    z = np.zeros((2, 6))
    return Trajectory([0.0, duration], [q, q], z, z)


@pytest.fixture(scope="module")
def hk6r_robot():
    return drake6r.load_robot("hk6r")


def test_result_arrays_and_clock(hk6r_robot):
    traj = swing(duration=1.0, t0=5.0, n=251)
    res = simulate(hk6r_robot, traj, control_period=0.004)
    assert isinstance(res, SimulationResult)
    n = res.t.size
    assert n == 251  # one sample every 4 ms over 1 s, on the trajectory's own clock
    np.testing.assert_allclose(res.t[[0, -1]], [5.0, 6.0])
    for name in ("q", "qd", "tau", "tau_demand", "q_ref", "qd_ref"):
        assert getattr(res, name).shape == (n, 6), name
    assert res.X_BT.shape == (n, 4, 4) and res.tcp_positions.shape == (n, 3)
    np.testing.assert_allclose(res.q_ref, traj.at(res.t)[0], atol=1e-12)
    np.testing.assert_allclose(res.X_BT, drake6r.fk(hk6r_robot, res.q), atol=1e-12)
    assert res.wall_time > 0


def test_inverse_dynamics_control_with_exact_model_tracks_the_plan(hk6r_robot):
    traj = swing()
    res = simulate(hk6r_robot, traj)
    assert res.accuracy.path_max < 0.05e-3, res.accuracy.path_max
    assert res.accuracy.orientation_max < 1e-4
    # The commanded torque is, to the small feedback correction, the plan's own inverse dynamics,
    # sample by sample (which also pins the torque log to the right sample time).
    tau_plan = torques(hk6r_robot, Trajectory(res.t, *traj.at(res.t)))
    scale = np.abs(tau_plan).max(axis=0)
    assert np.all(np.abs(res.tau - tau_plan).max(axis=0) < 2e-3 * scale + 1e-3)


def test_pid_steady_state_error_balances_the_unmodelled_payload(hk6r_robot):
    """P-D control (no integral) holding a pose with the payload 20 % heavier than modelled.

    At rest the spring of the P term carries exactly the gravity the feed-forward
    misses: ``kp (q_ref − q) = τ_g,nominal(q) − τ_g,actual(q)``, the difference
    computed independently by inverse dynamics on the two robots.
    """
    g = default_gains(hk6r_robot, "pid", Q_MID)
    pd = Gains(g.kp, np.zeros(6), g.kd)
    res = simulate(hk6r_robot, hold(), controller="pid", gains=pd, payload_factor=1.2)
    q_end = res.q[-1]
    heavy = Mismatch(payload_factor=1.2).apply(hk6r_robot)
    assert heavy.tool.mass == pytest.approx(1.2 * hk6r_robot.tool.mass)
    missing = gravity_torques(heavy, q_end) - gravity_torques(hk6r_robot, q_end)
    np.testing.assert_allclose(pd.kp * (Q_MID - q_end), missing, rtol=1e-6, atol=1e-6)
    assert np.abs(missing[1]) > 1.0  # a real effect: ~0.5 kg a metre and more from the shoulder
    # The integral term removes it.
    res_i = simulate(hk6r_robot, hold(), controller="pid", gains=g, payload_factor=1.2, settle_time=2.0)
    assert np.abs(res_i.q[-1] - Q_MID).max() < 1e-3 * np.abs(Q_MID - q_end).max()


def test_pid_deviation_with_payload_error_grows_as_the_gains_fall(hk6r_robot):
    traj = swing()
    base = default_gains(hk6r_robot, "pid", traj.q[0])
    devs = []
    for f in (1.0, 0.5, 0.25):
        res = simulate(hk6r_robot, traj, controller="pid", gains=base.scaled(f), payload_factor=1.2)
        devs.append(res.accuracy.path_max)
    assert devs[0] < devs[1] < devs[2], devs
    exact = simulate(hk6r_robot, traj, controller="pid", gains=base)
    assert exact.accuracy.path_max < devs[0]
    assert "payload ×1.2" in res.accuracy.label


def test_friction_mismatch_degrades_tracking(hk6r_robot):
    traj = swing(duration=2.0, n=501)
    exact = simulate(hk6r_robot, traj, controller="pid")
    rough = simulate(hk6r_robot, traj, controller="pid",
                     viscous_friction=[20, 20, 10, 1, 1, 0.5], coulomb_friction=[15, 15, 8, 1, 1, 0.5])
    assert rough.accuracy.path_max > 2 * exact.accuracy.path_max
    assert "friction" in rough.accuracy.label


def test_link_mass_mismatch_changes_the_simulated_plant_only(hk6r_robot):
    m = Mismatch(link_mass_factor=[1, 1.3, 1, 1, 1, 1])
    heavy = m.apply(hk6r_robot)
    np.testing.assert_allclose(heavy.link_masses[1], 1.3 * hk6r_robot.link_masses[1])
    g = default_gains(hk6r_robot, "pid", Q_MID)
    pd = Gains(g.kp, np.zeros(6), g.kd)
    res = simulate(hk6r_robot, hold(), controller="pid", gains=pd, mismatch=m)
    q_end = res.q[-1]
    missing = gravity_torques(heavy, q_end) - gravity_torques(hk6r_robot, q_end)
    np.testing.assert_allclose(pd.kp * (Q_MID - q_end), missing, rtol=1e-6, atol=1e-6)


def test_saturation_clips_at_the_effort_limits_and_is_timed(hk6r_robot):
    need = np.abs(gravity_torques(hk6r_robot, Q_MID))
    effort = np.array(hk6r_robot.limits.effort)
    effort[1] = 0.8 * need[1]  # joint 2 cannot hold the arm
    weak = dataclasses.replace(hk6r_robot, limits=dataclasses.replace(hk6r_robot.limits, effort=effort))
    res = simulate(weak, hold(duration=0.3), controller="pid")
    assert np.all(np.abs(res.tau) <= effort + 1e-9)
    assert np.abs(res.tau_demand[:, 1]).max() > effort[1]
    sat = res.accuracy.saturation_time
    assert sat[1] > 0.25 and np.all(sat[[0, 2, 3, 4, 5]] == 0)
    assert res.accuracy.path_max > 1e-3  # the arm sags
    free = simulate(weak, hold(duration=0.3), controller="pid", saturate=False)
    assert np.abs(free.tau[:, 1]).max() > effort[1]
    assert free.accuracy.path_max < res.accuracy.path_max


def test_seam_windows_are_reported(hk6r_robot):
    traj = swing()
    p = drake6r.fk(hk6r_robot, traj.at(np.array([0.5, 1.4]))[0])[:, :3, 3]
    seam = Seam(p[0], p[1], 0.5, 1.4, name="chord")
    res = simulate(hk6r_robot, traj, seams=[seam], control_period=0.002)
    (s,) = res.accuracy.seams
    assert s.name == "chord" and s.n_samples == 451
    # The swing is not straight: the planned TCP itself leaves the chord, the simulated one with it.
    assert s.line_max_planned > 1e-3
    assert abs(s.line_max - s.line_max_planned) < 0.05e-3
    assert s.path_max < 0.05e-3


def test_bad_options_raise_input_error(hk6r_robot):
    traj = hold(duration=0.1)
    with pytest.raises(InputError, match="controller"):
        simulate(hk6r_robot, traj, controller="lqr")
    with pytest.raises(InputError, match="control_period"):
        simulate(hk6r_robot, traj, control_period=0.0)
    with pytest.raises(InputError, match="payload_factor"):
        simulate(hk6r_robot.with_tool(None), traj, payload_factor=1.2)
    with pytest.raises(InputError, match="viscous_friction"):
        simulate(hk6r_robot, traj, viscous_friction=[1, 2, 3])
    with pytest.raises(InputError, match="unknown key 'kv'"):
        simulate(hk6r_robot, traj, gains={"kv": 1.0})
    with pytest.raises(InputError, match="Trajectory"):
        simulate(hk6r_robot, np.zeros((3, 6)))


@pytest.fixture(scope="module")
def weld_seam(hk6r_robot):
    """A 100 mm LIN seam of hk6r at 10 mm/s (planners.line + retime), and its Seam."""
    cartesian = pytest.importorskip("planners.cartesian")
    from planners.timing import retime

    q0 = np.radians([0.0, 20.0, 60.0, 0.0, 60.0, 0.0])
    X0 = drake6r.fk(hk6r_robot, q0)
    X1 = X0.copy()
    X1[:3, 3] += [0.0, 0.1, 0.0]
    path = cartesian.line(hk6r_robot, X0, X1, q0)
    assert path.ok, path.reason
    timing = retime(hk6r_robot, path, tcp_speed=0.010, dt=0.004)
    assert timing.ok, timing.reason
    traj = timing.trajectory
    (seam,) = seams_from(timing)  # the LIN move's exact segment over its time window
    np.testing.assert_allclose([seam.t_start, seam.t_end], [traj.t0, traj.tf])
    np.testing.assert_allclose(seam.p_end - seam.p_start, [0.0, 0.1, 0.0], atol=1e-12)
    assert seam.speed == 0.010
    return traj, seam


def test_weld_seam_is_followed_within_0_05_mm_with_exact_model(hk6r_robot, weld_seam):
    traj, seam = weld_seam
    res = simulate(hk6r_robot, traj, seams=[seam], control_period=1e-3, accuracy=1e-8)
    (s,) = res.accuracy.seams
    assert s.path_max < 0.05e-3, s.path_max
    assert s.line_max < s.line_max_planned + 0.05e-3
    assert s.speed_planned == pytest.approx(s.speed_simulated, rel=1e-3)
    assert res.accuracy.path_max < 0.05e-3


def test_weld_seam_with_payload_error_and_pid_deviates_more_with_softer_gains(hk6r_robot, weld_seam):
    traj, seam = weld_seam
    base = default_gains(hk6r_robot, "pid", traj.q[0])
    line = []
    for f in (1.0, 0.4):
        res = simulate(hk6r_robot, traj, seams=[seam], controller="pid", gains=base.scaled(f),
                       payload_factor=1.2)
        line.append(res.accuracy.seams[0].line_max)
    assert line[0] > 0.05e-3  # the mismatch is visible on the seam
    assert line[1] > line[0], line


def test_tcp_trace_thins_and_exaggerates(hk6r_robot):
    traj = swing(duration=1.0, n=251)
    res = simulate(hk6r_robot, traj, controller="pid", payload_factor=1.5)
    trace = res.tcp_trace(spacing=0.005)
    assert 3 <= len(trace) < len(res.t)
    np.testing.assert_allclose(trace[[0, -1]], res.tcp_positions[[0, -1]])
    assert np.all(np.linalg.norm(np.diff(trace[:-1], axis=0), axis=1) >= 0.005)
    big = res.tcp_trace(spacing=0.0, exaggerate=10.0)
    p_ref = res.X_BT_ref[:, :3, 3]
    np.testing.assert_allclose(big - p_ref, 10.0 * (res.tcp_positions - p_ref), atol=1e-12)
    moved = hk6r_robot.with_base(np.array([[1, 0, 0, 2.0], [0, 1, 0, 0], [0, 0, 1, 0.5], [0, 0, 0, 1]]))
    res_w = simulate(moved, traj, control_period=0.004)
    np.testing.assert_allclose(res_w.tcp_trace(spacing=0, world=True), res_w.tcp_positions + [2.0, 0, 0.5])
    np.testing.assert_allclose(res_w.tcp_positions_world, res_w.tcp_positions + [2.0, 0, 0.5])


def test_demo_job_seams_are_followed_within_0_05_mm(hk6r_robot):
    """The demo job (examples/jobs/weld_seam.yaml), inverse-dynamics control at 1 kHz, exact model."""
    from pathlib import Path

    jobs = pytest.importorskip("planners.jobs")
    job_file = Path(__file__).resolve().parent.parent / "examples" / "jobs" / "weld_seam.yaml"
    if not job_file.exists():
        pytest.skip("demo job file not present")
    plan = jobs.run_job(jobs.load_job(job_file))
    assert plan.ok, plan.reason
    seams = seams_from(plan)
    assert {"seam 1", "seam 2"} <= {s.name for s in seams}
    res = simulate(plan.robot, plan.trajectory, seams=seams)
    for s in res.accuracy.seams:
        assert s.path_max < 0.05e-3, (s.name, s.path_max)
        assert s.line_max < s.line_max_planned + 0.05e-3, s.name
    welds = [s for s in res.accuracy.seams if s.name.startswith("seam")]
    for s in welds:
        assert s.speed_commanded == pytest.approx(0.010)
        assert s.speed_simulated == pytest.approx(s.speed_planned, rel=1e-3)


def test_an_unstable_loop_is_reported_not_raised(hk6r_robot):
    """Gains 100× too stiff for a 10 ms controller: the loop goes unstable and the simulation says where."""
    g = default_gains(hk6r_robot, "pid", Q_MID)
    late = Seam(np.zeros(3), np.ones(3), 2.0, 3.0, name="late")
    res = simulate(hk6r_robot, swing(), controller="pid", gains=g.scaled(100.0), control_period=0.01,
                   seams=[late])
    assert res.status == "diverged" and not res.ok
    assert res.accuracy.seams == ()  # never reached
    assert "joint_" in res.reason and "t = " in res.reason
    assert 0 < res.t.size < 300 and res.q.shape == (res.t.size, 6) and res.tau.shape == (res.t.size, 6)
    assert np.all(np.isfinite(res.q))
    assert simulate(hk6r_robot, swing(duration=1.0, n=251), control_period=0.004).ok


def test_discrete_plant_agrees_with_the_continuous_one(hk6r_robot):
    """Drake's discrete (SAP) plant at a fine step against the continuous plant + Runge–Kutta."""
    kw = dict(controller="pid", payload_factor=1.2, viscous_friction=5.0)
    cont = simulate(hk6r_robot, swing(), **kw)
    disc = simulate(hk6r_robot, swing(), plant_time_step=2e-4, **kw)
    assert disc.ok and cont.ok
    assert disc.accuracy.path_max == pytest.approx(cont.accuracy.path_max, rel=0.02)
    np.testing.assert_allclose(disc.q, cont.q, atol=0.02 * np.abs(cont.q - cont.q_ref).max())
