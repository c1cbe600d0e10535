"""Closed-loop simulation of a planned trajectory on the robot's Drake plant.

The diagram, all Drake systems::

    reference (q, q̇) ─┐                                        ┌──────────────┐
    reference q̈ ──────┤ controller ─ ZeroOrderHold ─ Saturation ─┤ plant (sim)  │─ state ─┐
                       └──────────────── state ◄───────────────────└──────────────┘         │
                                                       friction (optional) ◄────────────────┘

- **reference**: ``TrajectorySource``\\ s of a cubic Hermite spline through the
  trajectory's (q, q̇) on the controller's sample grid and a first-order hold
  of its q̈, both evaluated with ``Trajectory.at`` (the exact motion retiming
  checked) at the sample times;
- **controller**, sampled at ``control_period`` by the zero-order hold:
  ``"inverse_dynamics"`` — Drake's ``InverseDynamicsController``
  (computed torque, ``τ = M(q)(q̈_d + Kp e + Kd ė + Ki ∫e) + C q̇ − τ_g``), or
  ``"pid"`` — Drake's ``PidController`` on each joint plus gravity
  feed-forward from ``InverseDynamics`` in gravity-compensation mode.  Both
  use the *nominal* robot model;
- **saturation** at the effort limits (Drake ``Saturation``);
- **plant**: a second ``MultibodyPlant`` built from the robot with the model
  mismatch applied (payload or link masses off by a factor, joint friction),
  continuous time, integrated with an error-controlled Runge–Kutta scheme
  whose steps never cross a controller sample.

The simulated TCP pose is forward kinematics of the simulated q.  The result
carries the planned motion on the same time grid, so accuracy is a
comparison of arrays (:mod:`planners.accuracy`).
"""

from __future__ import annotations

import dataclasses
import logging
import time as _time
from dataclasses import dataclass, field
from types import SimpleNamespace

import numpy as np

from drake6r.errors import InputError
from drake6r.robot import Robot
from planners.accuracy import AccuracyReport, Seam, analyse, as_seams
from planners.dynamics import _motion_arrays

log = logging.getLogger(__name__)

CONTROLLERS = ("inverse_dynamics", "pid")
# Drake schemes without error control: they step at the controller period.
_FIXED_STEP = ("explicit_euler", "semi_explicit_euler", "runge_kutta2")
#: Default closed-loop bandwidth, Hz, of each controller's joint loops.
DEFAULT_BANDWIDTH_HZ = {"inverse_dynamics": 10.0, "pid": 5.0}


def _vector(value, name: str, *, positive: bool = False, nonneg: bool = False) -> np.ndarray:
    a = np.asarray(value, dtype=float)
    if a.ndim == 0:
        a = np.full(6, float(a))
    if a.shape != (6,) or not np.all(np.isfinite(a)):
        raise InputError(f"Expected {name} a finite number or 6 numbers (one per joint), got {value!r}")
    if positive and np.any(a <= 0):
        j = int(np.argmax(a <= 0))
        raise InputError(f"Expected {name} > 0 for every joint, got {a[j]:g} for joint {j + 1}")
    if nonneg and np.any(a < 0):
        j = int(np.argmax(a < 0))
        raise InputError(f"Expected {name} >= 0 for every joint, got {a[j]:g} for joint {j + 1}")
    return a


@dataclass(frozen=True)
class Gains:
    """Joint-loop gains, each (6,).

    For ``"inverse_dynamics"`` they act on acceleration (``kp`` 1/s², ``ki``
    1/s³, ``kd`` 1/s); for ``"pid"`` on torque (``kp`` N·m/rad, ``ki``
    N·m/(rad·s), ``kd`` N·m·s/rad).
    """

    kp: np.ndarray
    ki: np.ndarray
    kd: np.ndarray

    def __post_init__(self):
        for name in ("kp", "ki", "kd"):
            object.__setattr__(self, name, _vector(getattr(self, name), f"gains.{name}", nonneg=True))

    def scaled(self, factor: float) -> Gains:
        """All gains times ``factor`` (a stiffer or softer loop with the same shape)."""
        return Gains(self.kp * factor, self.ki * factor, self.kd * factor)


def default_gains(robot: Robot, controller: str = "inverse_dynamics", q=None, *,
                  bandwidth_hz: float | None = None, damping_ratio: float = 1.0) -> Gains:
    """Gains that give each joint loop a natural frequency ``bandwidth_hz``.

    ``"inverse_dynamics"``: ``kp = ω²``, ``kd = 2ζω``, ``ki = 0`` (the model
    cancels the dynamics).  ``"pid"``: the same loop shaped for the joint's own
    inertia ``m_j = M_jj(q)`` of the nominal model, ``kp = m_j ω²``,
    ``kd = 2ζ m_j ω``, ``ki = kp ω / 10``.

    Parameters
    ----------
    robot : Robot
    controller : {"inverse_dynamics", "pid"}
    q : array_like, shape (6,), optional
        Configuration for the joint inertias (rad); the middle of the joint
        ranges by default.
    bandwidth_hz : float, optional
        Default :data:`DEFAULT_BANDWIDTH_HZ`.
    damping_ratio : float
    """
    if controller not in CONTROLLERS:
        raise InputError(f"Expected controller one of {CONTROLLERS}, got {controller!r}")
    f = DEFAULT_BANDWIDTH_HZ[controller] if bandwidth_hz is None else float(bandwidth_hz)
    if not f > 0:
        raise InputError(f"Expected bandwidth_hz > 0, got {bandwidth_hz!r}")
    w, z = 2 * np.pi * f, float(damping_ratio)
    if controller == "inverse_dynamics":
        return Gains(np.full(6, w * w), np.zeros(6), np.full(6, 2 * z * w))
    from drake6r.plant import build_plant

    q = 0.5 * (robot.q_lower + robot.q_upper) if q is None else np.asarray(q, dtype=float)
    rp = build_plant(robot, collision=False)
    ctx = rp.plant.CreateDefaultContext()
    rp.set_positions(ctx, q)
    m = np.diag(rp.plant.CalcMassMatrix(ctx)).copy()
    kp = m * w * w
    return Gains(kp, kp * w / 10.0, 2 * z * m * w)


def _as_gains(gains, robot, controller, q0) -> Gains:
    if gains is None:
        return default_gains(robot, controller, q0)
    if isinstance(gains, Gains):
        return gains
    if isinstance(gains, dict):
        unknown = sorted(set(gains) - {"kp", "ki", "kd"})
        if unknown:
            raise InputError(f"gains: unknown key {unknown[0]!r}; expected kp, ki, kd")
        base = default_gains(robot, controller, q0)
        return Gains(gains.get("kp", base.kp), gains.get("ki", base.ki), gains.get("kd", base.kd))
    raise InputError(f"Expected gains a Gains, a dict with kp/ki/kd or None, got {type(gains).__name__}")


@dataclass(frozen=True)
class Mismatch:
    """How the simulated robot differs from the model the controller uses.

    Attributes
    ----------
    payload_factor : float
        The tool (payload) mass is this times the nominal (1.2 = 20 % heavier);
        its inertia scales with it.
    link_mass_factor : ndarray, shape (6,)
        Each link's mass times this factor.
    viscous_friction : ndarray, shape (6,)
        Joint viscous friction, N·m·s/rad.
    coulomb_friction : ndarray, shape (6,)
        Joint Coulomb friction, N·m (smoothed over ±``stiction_speed``).
    stiction_speed : float
        rad/s; the Coulomb term is ``τc · sat(q̇ / stiction_speed)``, linear
        below this speed (a smaller value makes the ODE stiffer).
    """

    payload_factor: float = 1.0
    link_mass_factor: np.ndarray = field(default_factory=lambda: np.ones(6))
    viscous_friction: np.ndarray = field(default_factory=lambda: np.zeros(6))
    coulomb_friction: np.ndarray = field(default_factory=lambda: np.zeros(6))
    stiction_speed: float = 0.01

    def __post_init__(self):
        pf = float(self.payload_factor)
        if not (np.isfinite(pf) and pf >= 0):
            raise InputError(f"Expected payload_factor >= 0, got {self.payload_factor!r}")
        object.__setattr__(self, "payload_factor", pf)
        object.__setattr__(self, "link_mass_factor",
                           _vector(self.link_mass_factor, "link_mass_factor", positive=True))
        object.__setattr__(self, "viscous_friction",
                           _vector(self.viscous_friction, "viscous_friction", nonneg=True))
        object.__setattr__(self, "coulomb_friction",
                           _vector(self.coulomb_friction, "coulomb_friction", nonneg=True))
        if not float(self.stiction_speed) > 0:
            raise InputError(f"Expected stiction_speed > 0 rad/s, got {self.stiction_speed!r}")

    @property
    def exact(self) -> bool:
        """True when the simulated robot is the nominal one."""
        return (self.payload_factor == 1.0 and np.all(self.link_mass_factor == 1.0)
                and not np.any(self.viscous_friction) and not np.any(self.coulomb_friction))

    @property
    def has_friction(self) -> bool:
        return bool(np.any(self.viscous_friction) or np.any(self.coulomb_friction))

    def apply(self, robot: Robot) -> Robot:
        """The simulated robot: masses changed (friction lives in the diagram)."""
        if self.payload_factor != 1.0 and (robot.tool is None or robot.tool.mass == 0):
            raise InputError(f"payload_factor {self.payload_factor:g} needs a robot with a tool of "
                             f"non-zero mass; {robot.name} has none")
        tool = robot.tool
        if tool is not None and self.payload_factor != 1.0:
            tool = dataclasses.replace(tool, mass=tool.mass * self.payload_factor)
        return dataclasses.replace(robot, tool=tool,
                                   link_masses=np.asarray(robot.link_masses) * self.link_mass_factor)

    def describe(self) -> str:
        parts = []
        if self.payload_factor != 1.0:
            parts.append(f"payload ×{self.payload_factor:g}")
        if np.any(self.link_mass_factor != 1.0):
            f = self.link_mass_factor
            parts.append(f"link masses ×{f[0]:g}" if np.all(f == f[0]) else
                         "link masses ×[" + ", ".join(f"{x:g}" for x in f) + "]")
        if np.any(self.viscous_friction):
            parts.append("viscous friction")
        if np.any(self.coulomb_friction):
            parts.append("Coulomb friction")
        return ", ".join(parts) if parts else "model exact"


@dataclass(frozen=True, eq=False)
class SimulationResult:
    """A closed-loop simulation of a trajectory, with the planned motion on the same grid.

    Attributes
    ----------
    t : ndarray, shape (n,)
        Times, s (the trajectory's clock), one per controller sample.
    q, qd : ndarray, shape (n, 6)
        Simulated joint positions (rad) and velocities (rad/s).
    tau : ndarray, shape (n, 6)
        Torques applied over ``[t_k, t_k+1)`` (after saturation), N·m.
    tau_demand : ndarray, shape (n, 6)
        The controller's torque before saturation, N·m.
    q_ref, qd_ref : ndarray, shape (n, 6)
        Planned motion at ``t``.
    X_BT, X_BT_ref : ndarray, shape (n, 4, 4)
        Simulated and planned TCP pose in the base frame.
    v_BT, v_BT_ref : ndarray, shape (n, 3)
        Simulated and planned TCP velocity in the base frame, m/s.
    effort_limit : ndarray, shape (6,)
        N·m (inf without saturation).
    controller : str
    gains : Gains
    mismatch : Mismatch
    control_period : float
        s.
    wall_time : float
        Seconds of computing the simulation took (diagram build + run).
    seams : tuple of Seam
    accuracy : AccuracyReport
    robot : Robot
        The nominal robot.
    joint_names : tuple of str
    status : {"ok", "diverged"}
        ``"diverged"``: a joint ran far out of its range or speed (an unstable
        loop); the arrays end there and ``reason`` says which joint and when.
    reason : str
    """

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    tau: np.ndarray
    tau_demand: np.ndarray
    q_ref: np.ndarray
    qd_ref: np.ndarray
    X_BT: np.ndarray
    X_BT_ref: np.ndarray
    v_BT: np.ndarray
    v_BT_ref: np.ndarray
    effort_limit: np.ndarray
    controller: str
    gains: Gains
    mismatch: Mismatch
    control_period: float
    wall_time: float
    seams: tuple
    accuracy: AccuracyReport
    robot: Robot = field(repr=False)
    joint_names: tuple = ()
    status: str = "ok"
    reason: str = ""

    @property
    def ok(self) -> bool:
        """True when the simulation ran to the end without losing the trajectory."""
        return self.status == "ok"

    @property
    def tcp_positions(self) -> np.ndarray:
        """Simulated TCP positions (n, 3) in the base frame, m."""
        return self.X_BT[:, :3, 3]

    @property
    def tcp_positions_world(self) -> np.ndarray:
        """Simulated TCP positions (n, 3) in the world frame (``X_WB`` applied), m — for a Meshcat trace."""
        X_WB = np.asarray(self.robot.X_WB)
        return self.tcp_positions @ X_WB[:3, :3].T + X_WB[:3, 3]

    def tcp_trace(self, *, spacing: float = 0.002, exaggerate: float = 1.0,
                  world: bool = False) -> np.ndarray:
        """Simulated TCP positions thinned for drawing (e.g. a Meshcat tube beside the planned one).

        Parameters
        ----------
        spacing : float
            Keep a point once the TCP has moved this far (m) from the last kept one;
            the first and last points are always kept.
        exaggerate : float
            Draw ``p_planned + exaggerate · (p_simulated − p_planned)``: deviations
            of micrometres become visible at 1000.
        world : bool
            World frame (``X_WB`` applied) instead of the base frame.

        Returns
        -------
        ndarray, shape (m, 3)
            m.
        """
        p_ref = self.X_BT_ref[:, :3, 3]
        p = p_ref + float(exaggerate) * (self.tcp_positions - p_ref)
        keep = [0]
        for k in range(1, len(p) - 1):
            if np.linalg.norm(p[k] - p[keep[-1]]) >= spacing:
                keep.append(k)
        if len(p) > 1:
            keep.append(len(p) - 1)
        p = p[keep]
        if world:
            X_WB = np.asarray(self.robot.X_WB)
            p = p @ X_WB[:3, :3].T + X_WB[:3, 3]
        return p

    @property
    def label(self) -> str:
        return self.accuracy.label

    def __repr__(self) -> str:
        return (f"SimulationResult(controller={self.controller!r}, n={self.t.size}, "
                f"duration={self.t[-1] - self.t[0]:.3f} s, path_max={self.accuracy.path_max * 1e3:.4f} mm, "
                f"{self.mismatch.describe()})")


def _add_friction(builder, plant, mismatch: Mismatch) -> None:
    """Joint friction ``−b q̇ − τc sat(q̇ / v_s)`` into the plant's applied generalized force.

    Drake primitives only (``MatrixGain``, ``Saturation``, ``Adder``), so the
    integrator's many evaluations stay in C++.  The Coulomb term is linear
    within ±``stiction_speed`` (a smoothed sign that keeps the ODE Lipschitz).
    """
    from pydrake.systems.primitives import Adder, MatrixGain, Saturation

    select_v = np.hstack([np.zeros((6, 6)), np.eye(6)])
    viscous = builder.AddSystem(MatrixGain(-np.diag(mismatch.viscous_friction) @ select_v))
    slope = builder.AddSystem(MatrixGain(
        -np.diag(mismatch.coulomb_friction / mismatch.stiction_speed) @ select_v))
    coulomb = builder.AddSystem(Saturation(-mismatch.coulomb_friction, mismatch.coulomb_friction))
    total = builder.AddSystem(Adder(2, 6))
    builder.Connect(plant.get_state_output_port(), viscous.get_input_port())
    builder.Connect(plant.get_state_output_port(), slope.get_input_port())
    builder.Connect(slope.get_output_port(), coulomb.get_input_port())
    builder.Connect(viscous.get_output_port(), total.get_input_port(0))
    builder.Connect(coulomb.get_output_port(), total.get_input_port(1))
    builder.Connect(total.get_output_port(), plant.get_applied_generalized_force_input_port())


def _tcp_velocity(robot: Robot, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
    """TCP linear velocity (n, 3), m/s: the directional derivative of FK along q̇ (central difference)."""
    from drake6r.kinematics import flange_pose

    h = 1e-6
    scale = np.maximum(np.max(np.abs(qd), axis=-1, keepdims=True), 1e-300)
    step = h * qd / scale
    X_FT = robot.X_FT
    pp = (flange_pose(robot, q + step) @ X_FT)[:, :3, 3]
    pm = (flange_pose(robot, q - step) @ X_FT)[:, :3, 3]
    return (pp - pm) / (2 * h) * scale


def simulate(
    robot: Robot,
    trajectory,
    *,
    controller: str = "inverse_dynamics",
    gains=None,
    control_period: float = 1e-3,
    payload_factor: float = 1.0,
    link_mass_factor=1.0,
    viscous_friction=0.0,
    coulomb_friction=0.0,
    mismatch: Mismatch | None = None,
    saturate: bool = True,
    seams=None,
    settle_time: float = 0.0,
    accuracy: float = 1e-6,
    integrator: str = "runge_kutta3",
    plant_time_step: float = 0.0,
    q0=None,
) -> SimulationResult:
    """Simulate a controller tracking a planned trajectory on the robot's dynamics.

    Parameters
    ----------
    robot : Robot
        The nominal model: the controller's, and (without mismatch) the plant's.
    trajectory : Trajectory
        The planned motion (``t``, ``q``, ``qd``, ``qdd``; ``at(t)`` is used when present).
    controller : {"inverse_dynamics", "pid"}
        Drake's ``InverseDynamicsController`` (computed torque with the nominal
        model) or a per-joint ``PidController`` with gravity feed-forward.
    gains : Gains or dict, optional
        ``kp``, ``ki``, ``kd`` (6,) or scalars; missing ones from
        :func:`default_gains` (10 Hz loops for inverse dynamics, 5 Hz for PID).
    control_period : float
        Controller sample period, s (1e-3 = 1 kHz; 0.004 matches a 4 ms
        trajectory).  Torques are held between samples.
    payload_factor, link_mass_factor, viscous_friction, coulomb_friction
        Model mismatch of the simulated robot (see :class:`Mismatch`); or pass
        ``mismatch`` itself.
    mismatch : Mismatch, optional
        Overrides the four keywords above.
    saturate : bool
        Clip the commanded torques at the effort limits (the drives' reality);
        False lets the plant take any torque.
    seams : sequence of Seam, or a planning result, optional
        LIN seams to report accuracy on: Seam objects (see
        :func:`planners.accuracy.as_seams`) or the TimingResult / ChainResult /
        job result the trajectory came from (:func:`planners.accuracy.seams_from`);
        by default those the trajectory carries as ``trajectory.seams``, if any.
    settle_time : float
        Extra simulated time after the trajectory ends, holding its end, s.
    accuracy : float
        Integrator target accuracy (relative).
    integrator : str
        A Drake integration scheme (``runge_kutta3``, ``runge_kutta5``, ``radau3``, …).
    plant_time_step : float
        0 (default): a continuous plant, integrated with ``integrator`` in steps
        that never cross a controller sample.  > 0: a discrete plant (Drake's
        SAP solver) stepping at this period, s; it samples the held torque at
        the start of each of its steps, so a step equal to the control period
        adds one period of delay.
    q0 : array_like, shape (6,), optional
        Initial joint positions (rad); the trajectory's start by default (at
        rest or moving with its start velocity).

    Returns
    -------
    SimulationResult
        With ``accuracy`` (:class:`planners.accuracy.AccuracyReport`).
    """
    from pydrake.systems.analysis import ResetIntegratorFromFlags, Simulator
    from pydrake.systems.controllers import InverseDynamics, InverseDynamicsController, PidController
    from pydrake.systems.framework import DiagramBuilder
    from pydrake.systems.primitives import Adder, LogVectorOutput, Saturation, TrajectorySource, ZeroOrderHold
    from pydrake.trajectories import PiecewisePolynomial

    from drake6r.kinematics import fk
    from drake6r.plant import build_plant

    wall0 = _time.perf_counter()
    if controller not in CONTROLLERS:
        raise InputError(f"Expected controller one of {CONTROLLERS}, got {controller!r}")
    t_traj, q_traj, qd_traj, _ = _motion_arrays(trajectory)
    dt = float(control_period)
    if not (np.isfinite(dt) and 0 < dt <= 0.1):
        raise InputError(f"Expected control_period in (0, 0.1] s, got {control_period!r}")
    settle = float(settle_time)
    if not (np.isfinite(settle) and settle >= 0):
        raise InputError(f"Expected settle_time >= 0 s, got {settle_time!r}")
    if mismatch is None:
        mismatch = Mismatch(payload_factor, link_mass_factor, viscous_friction, coulomb_friction)
    if seams is None:
        seams = getattr(trajectory, "seams", None)
    seams = as_seams(seams)

    t0 = float(t_traj[0])
    duration = float(t_traj[-1] - t0) + settle
    # The controller's sample grid, in simulation time τ = t − t0.
    n = max(int(np.floor(duration / dt + 1e-9)), 1) + 1
    if duration - dt * (n - 1) > 1e-9:
        n += 1  # cover the end: the last sample may lie up to one period past it (holding the end)
    tau_grid = dt * np.arange(n)  # k·dt, as Drake times its periodic events
    q_ref, qd_ref, qdd_ref = _reference(trajectory, t0 + tau_grid)
    for name, a in (("q", q_ref), ("qd", qd_ref), ("qdd", qdd_ref)):
        if a.shape != (tau_grid.size, 6) or not np.all(np.isfinite(a)):
            raise InputError(f"trajectory.at gave {name} of shape {a.shape} with non-finite values or the "
                             f"wrong shape; expected finite ({tau_grid.size}, 6)")

    q_start = q_ref[0] if q0 is None else np.asarray(q0, dtype=float)
    gains = _as_gains(gains, robot, controller, q_start)

    sim_robot = mismatch.apply(robot)
    effort = np.asarray(robot.limits.effort, dtype=float)
    if not saturate:
        # The plant clips actuation at its actuators' limits: lift them to let any torque through.
        effort = np.full(6, np.inf)
        limits = dataclasses.replace(sim_robot.limits, effort=effort)
        sim_robot = dataclasses.replace(sim_robot, limits=limits)

    builder = DiagramBuilder()
    sim = build_plant(sim_robot, builder=builder, collision=False, time_step=float(plant_time_step))
    plant = sim.plant
    # The controller's model: a separate plant of the nominal robot, kept alive with the diagram below.
    ctrl = build_plant(robot, collision=False)

    state_ref = builder.AddSystem(TrajectorySource(
        PiecewisePolynomial.CubicHermite(tau_grid, q_ref.T, qd_ref.T), output_derivative_order=1))
    if controller == "inverse_dynamics":
        law = builder.AddSystem(InverseDynamicsController(ctrl.plant, gains.kp, gains.ki, gains.kd, True))
        acc_ref = builder.AddSystem(TrajectorySource(PiecewisePolynomial.FirstOrderHold(tau_grid, qdd_ref.T)))
        builder.Connect(plant.get_state_output_port(), law.get_input_port_estimated_state())
        builder.Connect(state_ref.get_output_port(), law.get_input_port_desired_state())
        builder.Connect(acc_ref.get_output_port(), law.get_input_port_desired_acceleration())
        command = law.get_output_port_control()
    else:
        pid = builder.AddSystem(PidController(gains.kp, gains.ki, gains.kd))
        gravity = builder.AddSystem(InverseDynamics(
            ctrl.plant, InverseDynamics.InverseDynamicsMode.kGravityCompensation))
        add = builder.AddSystem(Adder(2, 6))
        builder.Connect(plant.get_state_output_port(), pid.get_input_port_estimated_state())
        builder.Connect(state_ref.get_output_port(), pid.get_input_port_desired_state())
        builder.Connect(plant.get_state_output_port(), gravity.get_input_port_estimated_state())
        builder.Connect(pid.get_output_port_control(), add.get_input_port(0))
        builder.Connect(gravity.get_output_port_generalized_force(), add.get_input_port(1))
        command = add.get_output_port()
    hold = builder.AddSystem(ZeroOrderHold(dt, 6))
    builder.Connect(command, hold.get_input_port())
    if saturate:
        clip = builder.AddSystem(Saturation(-effort, effort))
        builder.Connect(hold.get_output_port(), clip.get_input_port())
        builder.Connect(clip.get_output_port(), plant.get_actuation_input_port())
    else:
        builder.Connect(hold.get_output_port(), plant.get_actuation_input_port())
    if mismatch.has_friction:
        _add_friction(builder, plant, mismatch)
    state_log = LogVectorOutput(plant.get_state_output_port(), builder, dt)
    command_log = LogVectorOutput(hold.get_output_port(), builder, dt)
    diagram = builder.Build()

    context = diagram.CreateDefaultContext()
    plant_context = plant.GetMyMutableContextFromRoot(context)
    sim.set_positions(plant_context, q_start)
    plant.SetVelocities(plant_context, sim.model_instance, qd_ref[0])
    simulator = Simulator(diagram, context)
    ResetIntegratorFromFlags(simulator, integrator, dt)
    integ = simulator.get_mutable_integrator()
    if integrator not in _FIXED_STEP:
        integ.set_target_accuracy(float(accuracy))
    lost = _watch_for_divergence(simulator, diagram, plant, robot)
    simulator.Initialize()
    try:
        # A hair past the last sample so that its log entry is surely published.
        simulator.AdvanceTo(float(tau_grid[-1]) + 1e-6 * dt)
    except RuntimeError as exc:  # e.g. the integrator cannot meet its accuracy any more
        lost.setdefault("t", context.get_time())
        lost.setdefault("why", f"the integrator failed ({exc})")
    wall = _time.perf_counter() - wall0

    xlog = state_log.FindLog(context)
    ulog = command_log.FindLog(context)
    x = xlog.data().T
    m = min(x.shape[0], tau_grid.size)
    x = x[:m]
    if lost:
        # Keep the samples up to where the robot left the trajectory.
        tau_grid, q_ref, qd_ref = tau_grid[:m], q_ref[:m], qd_ref[:m]
        keep = np.all(np.isfinite(x), axis=1)
        m = int(np.argmin(keep)) if not keep.all() else m
        x, tau_grid, q_ref, qd_ref = x[:m], tau_grid[:m], q_ref[:m], qd_ref[:m]
    if m < 1 or m != tau_grid.size or not np.allclose(xlog.sample_times()[:m], tau_grid, atol=1e-9):
        raise RuntimeError(f"simulation log has {x.shape[0]} samples, expected {tau_grid.size}")
    # The log at t_k records the hold's value *before* its update at t_k, i.e. the torque of
    # [t_k−1, t_k): shift by one so that row k is the torque applied from t_k on.
    u = ulog.data().T[: m + 1]
    demand = np.vstack([u[1:], u[-1:]])[:m]
    applied = np.clip(demand, -effort, effort)
    q_sim, qd_sim = x[:, :6], x[:, 6:]
    status, reason = "ok", ""
    if lost:
        status = "diverged"
        reason = (f"the robot left the planned motion at t = {t0 + lost['t']:.3f} s: {lost['why']}; "
                  f"results up to t = {t0 + tau_grid[-1]:.3f} s")
        log.warning("simulation %s", reason)

    X_BT = fk(robot, q_sim)
    X_BT_ref = fk(robot, q_ref)
    result = dict(
        t=t0 + tau_grid, q=q_sim, qd=qd_sim, tau=applied, tau_demand=demand, q_ref=q_ref, qd_ref=qd_ref,
        X_BT=X_BT, X_BT_ref=X_BT_ref, v_BT=_tcp_velocity(robot, q_sim, qd_sim),
        v_BT_ref=_tcp_velocity(robot, q_ref, qd_ref), effort_limit=effort,
        joint_names=tuple(robot.joint_names),
    )
    label = (f"{controller.replace('_', ' ')} control at {1 / dt:g} Hz, {mismatch.describe()}"
             + ("" if saturate else ", no saturation"))
    # A run stopped early reports on the seams it reached.
    reached = tuple(sm for sm in seams if sm.t_start <= result["t"][-1] + 1e-9) if lost else seams
    # analyse reads the arrays by name before the result exists.
    report = analyse(SimpleNamespace(**result), reached, label=label)
    log.info("simulated %.2f s of %s in %.2f s wall: TCP path max %.4f mm", duration, controller, wall,
             1e3 * report.path_max)
    return SimulationResult(**result, controller=controller, gains=gains, mismatch=mismatch,
                            control_period=dt, wall_time=wall, seams=seams, accuracy=report, robot=robot,
                            status=status, reason=reason)


#: Beyond its position range by this much (rad), or faster than this many times its speed limit,
#: a joint has lost the trajectory: the simulation stops there.
DIVERGENCE_MARGIN = 0.2
DIVERGENCE_SPEED_FACTOR = 3.0
MONITOR_EVERY = 10  # integrator steps between checks


def _watch_for_divergence(simulator, diagram, plant, robot: Robot) -> dict:
    """Stop the simulation when a joint runs far out of range or too fast; fills the returned dict."""
    from pydrake.systems.framework import EventStatus

    lo = np.asarray(robot.q_lower) - DIVERGENCE_MARGIN
    hi = np.asarray(robot.q_upper) + DIVERGENCE_MARGIN
    v_max = DIVERGENCE_SPEED_FACTOR * np.asarray(robot.limits.velocity)
    lost: dict = {}
    names = robot.joint_names
    steps = [0]

    def monitor(root_context):
        # Called after every integrator step: look every few steps only, it costs Python time.
        steps[0] += 1
        if steps[0] % MONITOR_EVERY:
            return None
        x = plant.GetPositionsAndVelocities(plant.GetMyContextFromRoot(root_context))
        q, v = x[:6], x[6:]
        bad = ~np.isfinite(q) | ~np.isfinite(v) | (q < lo) | (q > hi) | (np.abs(v) > v_max)
        if not bad.any():
            return None
        j = int(np.argmax(bad))
        lost["t"] = root_context.get_time()
        if not (lo[j] <= q[j] <= hi[j]):
            lost["why"] = (f"{names[j]} at {np.degrees(q[j]):.1f}° is more than "
                           f"{np.degrees(DIVERGENCE_MARGIN):.0f}° outside its range")
        else:
            lost["why"] = (f"{names[j]} turns at {np.degrees(v[j]):.0f}°/s, over "
                           f"{DIVERGENCE_SPEED_FACTOR:g}× its speed limit")
        lost["why"] += " (an unstable loop? lower the gains or raise the control rate)"
        return EventStatus.ReachedTermination(diagram, lost["why"])

    simulator.set_monitor(monitor)
    return lost


def _reference(trajectory, times: np.ndarray):
    """Planned (q, qd, qdd) (m, 6) at ``times``, holding the end state after the trajectory ends."""
    if hasattr(trajectory, "at"):
        q, qd, qdd = trajectory.at(times)
        q, qd, qdd = (np.array(a, dtype=float) for a in (q, qd, qdd))
    else:
        t, q_s, qd_s, qdd_s = _motion_arrays(trajectory)
        q = np.stack([np.interp(times, t, q_s[:, j]) for j in range(6)], axis=1)
        qd = np.stack([np.interp(times, t, qd_s[:, j]) for j in range(6)], axis=1)
        qdd = np.stack([np.interp(times, t, qdd_s[:, j]) for j in range(6)], axis=1)
    after = times > float(np.asarray(trajectory.t)[-1]) + 1e-12
    qd[after] = 0.0
    qdd[after] = 0.0
    return q, qd, qdd


__all__ = ["CONTROLLERS", "Gains", "Mismatch", "Seam", "SimulationResult", "default_gains", "simulate"]
