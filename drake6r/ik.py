"""Closed-form inverse kinematics of ortho-parallel spherical-wrist arms: every solution.

The OPW family (Brandstötter, Angerer & Hofbaur 2014; ``opw_kinematics``) has
up to eight solutions per pose.  :func:`ik` returns all of them in a fixed
``(..., 8, 6)`` array, NaN where a branch does not exist, each slot always the
same branch::

    slot = 4 * wrist + 2 * shoulder + elbow

    shoulder  0 front: the wrist centre lies ahead of axis 1 (arm-plane x > 0)
              1 back:  joint 1 turned half a turn, the arm reaching over backwards
    elbow     0 up:    φ = θ3 + atan2(a2, c3) > 0 in front, < 0 at the back: the
                       elbow above the line from axis 2 to the wrist centre
                       (when the centre lies farther out than axis 2)
              1 down
    wrist     0 no flip: θ5 >= 0 (the OPW arm angle, before sign and offset)
              1 flip:    θ5 <= 0, with θ4 and θ6 turned by half a turn

Every returned solution is checked by forward kinematics (``valid``): a
branch counts only if its FK reproduces the requested TCP pose to
``position_tol`` (m) and ``rotation_tol`` (rad).

Singularities are solved, flagged and measured, never crashed on:

* wrist (θ5 = 0 or π): only θ4 ± θ6 is fixed; θ4 is taken from ``q_ref``
  (or 0) once ``|sin θ5| < WRIST_TOL``;
* shoulder (wrist centre on axis 1, only possible with b = 0): θ1 is free and
  taken from ``q_ref`` (or 0) once the centre is within ``SHOULDER_TOL`` of it;
* elbow stretched or folded (the two elbow branches meet); ``cos φ`` is
  clamped to ±1 within ``ELBOW_TOL`` (poses a hair outside the reach); folded
  with c2 = √(a2² + c3²) the wrist centre sits on axis 2 and θ2 is free: taken
  from ``q_ref`` (or 0).

Joint values are wrapped into ``[-π, π)`` and then shifted by 2π where that
brings them inside the joint range; for joints whose range spans more than
2π the other turns are further solutions, listed by
:meth:`IKSolutions.solutions` and used by :meth:`IKSolutions.nearest`.

numpy only: no pydrake here.  A single pose (4, 4) goes through a scalar path
written with :mod:`math` (numpy's per-call overhead would dominate); batches
go through a vectorized path, in chunks that stay in cache.
"""

from __future__ import annotations

import math
import struct
from dataclasses import dataclass, field

import numpy as np

from drake6r.errors import InputError, ModelError
from drake6r.robot import Robot
from drake6r.transforms import ROTATION_TOLERANCE, check_joints, invert_pose

__all__ = [
    "BRANCHES",
    "BRANCH_LABELS",
    "ELBOW_TOL",
    "LIMIT_TOL",
    "IKSolutions",
    "Nearest",
    "SHOULDER_TOL",
    "SINGULARITIES",
    "SINGULAR_TOL",
    "STATUS_NAMES",
    "WRIST_TOL",
    "ik",
]

#: (shoulder, elbow, wrist) per slot: shoulder 0 front / 1 back, elbow 0 up /
#: 1 down, wrist 0 no flip / 1 flip.  Shape (8, 3).
BRANCHES = np.array([[(s >> 1) & 1, s & 1, s >> 2] for s in range(8)])
BRANCHES.flags.writeable = False
#: Human-readable branch of each slot, e.g. ``"front, elbow up, no flip"``.
BRANCH_LABELS = tuple(
    f"{('front', 'back')[sh]}, elbow {('up', 'down')[el]}, {('no flip', 'flip')[wr]}"
    for sh, el, wr in BRANCHES
)
#: Columns of :attr:`IKSolutions.singular` and :attr:`IKSolutions.singularity_distance`.
SINGULARITIES = ("shoulder", "elbow", "wrist")
#: Per-pose status codes, index = code.
STATUS_NAMES = ("ok", "out_of_reach", "outside_limits")
STATUS_OK, STATUS_OUT_OF_REACH, STATUS_OUTSIDE_LIMITS = 0, 1, 2

#: Wrist centre closer than this (m) to axis 1 (b = 0): θ1 is taken from q_ref.
SHOULDER_TOL = 1e-10
#: ``|cos φ|`` up to ``1 + ELBOW_TOL`` is clamped to 1 (stretched/folded elbow).
ELBOW_TOL = 1e-10
#: ``|sin θ5|`` below this: θ4 is taken from q_ref.  The substitution moves the
#: pose by at most ``2 WRIST_TOL`` rad, inside the default rotation tolerance.
WRIST_TOL = 1e-10
#: A joint value this close (rad) outside a limit counts as at the limit and is snapped to it.
LIMIT_TOL = 1e-10
#: Flag thresholds of :attr:`IKSolutions.singular`: shoulder (m), elbow (rad), wrist (rad).
SINGULAR_TOL = (1e-6, 1e-6, 1e-6)

_TWO_PI = 2.0 * math.pi
_PI = math.pi
# Poses whose rotation block is orthonormal only to worse than this are
# projected onto SO(3) (nearest rotation) before solving and checking.
_ORTHO_EXACT = 1e-12
_CHUNK = 4096
_SING_ARR = np.array(SINGULAR_TOL)
# Shoulder row (0 front, 1 back) of each arm branch, and of each slot.
_ARM_SHOULDER = np.array([0, 0, 1, 1])
_SLOT_SHOULDER = np.array([0, 0, 1, 1, 0, 0, 1, 1])


def _set_dict(obj, d):
    object.__setattr__(obj, "__dict__", d)


@dataclass(frozen=True)
class Nearest:
    """The solution nearest a reference configuration, per pose.

    Attributes
    ----------
    q : ndarray, shape (..., 6)
        The nearest feasible solution (NaN where a pose has none), rad, on the
        turn of each joint closest to the reference.
    slot : ndarray of int, shape (...)
        Its branch slot 0..7, -1 where there is none.
    distance : ndarray, shape (...)
        Weighted joint distance ``sqrt(Σ w_i (q_i − q_ref_i)²)``, rad; inf where none.
    found : ndarray of bool, shape (...)
    """

    q: np.ndarray
    slot: np.ndarray
    distance: np.ndarray
    found: np.ndarray


@dataclass(frozen=True, eq=False)
class IKSolutions:
    """Every closed-form IK solution of one or many poses.

    ``...`` below is the batch shape of the poses given to :func:`ik`.

    Attributes
    ----------
    q : ndarray, shape (..., 8, 6)
        Joint values in rad, slot ``4 * wrist + 2 * shoulder + elbow`` (see
        :data:`BRANCH_LABELS`), NaN where the branch does not exist.  Wrapped
        to ``[-π, π)``, then shifted by 2π where that fits the joint range.
    valid : ndarray of bool, shape (..., 8)
        The branch exists and its FK reproduces the pose to the tolerances.
    within_limits : ndarray of bool, shape (..., 8)
        ``q`` lies inside the model's joint range (False where NaN).
    singularity_distance : ndarray, shape (..., 8, 3)
        Shoulder: distance of the wrist centre from the plane through axis 1
        parallel to axis 2 (m; with b = 0, 0 means the centre is on axis 1).
        Elbow: ``min(|φ|, π − |φ|)``, rad (0 stretched or folded).
        Wrist: ``min(|θ5|, π − |θ5|)``, rad.  NaN where the branch does not exist.
    position_error, rotation_error : ndarray, shape (..., 8)
        FK residual of each solution against the TCP pose, m and rad (the
        rotation error is ``‖R_fk − R‖_F / √2``, the angle to 3rd order);
        NaN where the branch does not exist.
    status : ndarray of int8, shape (...)
        :data:`STATUS_NAMES` code: 0 ok (a valid solution within limits),
        1 out of reach (no valid solution), 2 outside limits (valid
        solutions, none within the joint range).  :meth:`reason` explains.
    wrist_centre : ndarray, shape (..., 3)
        The wrist centre (m, base frame) the pose asks for.
    q_ref : ndarray, shape (..., 6) or None
        The reference passed to :func:`ik` (default of :meth:`nearest`).
    robot : Robot
    """

    q: np.ndarray
    valid: np.ndarray
    within_limits: np.ndarray
    singularity_distance: np.ndarray
    position_error: np.ndarray
    rotation_error: np.ndarray
    status: np.ndarray
    wrist_centre: np.ndarray
    q_ref: np.ndarray | None
    robot: Robot = field(repr=False)
    position_tol: float = 1e-9
    rotation_tol: float = 1e-9

    labels = BRANCH_LABELS

    @classmethod
    def _fast(cls, q, valid, within_limits, singularity_distance, position_error, rotation_error, status,
              wrist_centre, q_ref, robot, position_tol, rotation_tol) -> IKSolutions:
        """Construct without the frozen dataclass's per-field ``object.__setattr__`` (µs on one pose)."""
        obj = object.__new__(cls)
        _set_dict(obj, {
            "q": q, "valid": valid, "within_limits": within_limits,
            "singularity_distance": singularity_distance, "position_error": position_error,
            "rotation_error": rotation_error, "status": status, "wrist_centre": wrist_centre,
            "q_ref": q_ref, "robot": robot, "position_tol": position_tol, "rotation_tol": rotation_tol,
        })
        return obj

    # --- shape and indexing --------------------------------------------------
    @property
    def shape(self) -> tuple:
        """Batch shape ``...`` of the poses."""
        return self.status.shape

    @property
    def singular(self) -> np.ndarray:
        """Near a shoulder / elbow / wrist singularity, (..., 8, 3) bool: the columns of
        :data:`SINGULARITIES`, ``singularity_distance <= SINGULAR_TOL`` (False where NaN)."""
        return self.singularity_distance <= _SING_ARR

    @property
    def feasible(self) -> np.ndarray:
        """``valid & within_limits``, shape (..., 8)."""
        return self.valid & self.within_limits

    @property
    def ok(self) -> np.ndarray:
        """Whether each pose has a feasible solution, shape (...)."""
        return self.status == STATUS_OK

    @property
    def status_name(self):
        """Status as text (:data:`STATUS_NAMES`): a str for one pose, else an array of str."""
        names = np.array(STATUS_NAMES)[self.status]
        return str(names) if names.ndim == 0 else names

    def __getitem__(self, index) -> IKSolutions:
        """The solutions of a sub-batch: ``index`` applies to the batch dimensions."""
        if not isinstance(index, tuple):
            index = (index,)
        if len(index) > len(self.shape):
            raise InputError(f"Expected at most {len(self.shape)} batch indices, got {index!r}")
        q_ref = None if self.q_ref is None else np.broadcast_to(self.q_ref, self.shape + (6,))[index]
        return IKSolutions(
            q=self.q[index],
            valid=self.valid[index],
            within_limits=self.within_limits[index],
            singularity_distance=self.singularity_distance[index],
            position_error=self.position_error[index],
            rotation_error=self.rotation_error[index],
            status=self.status[index],
            wrist_centre=self.wrist_centre[index],
            q_ref=q_ref,
            robot=self.robot,
            position_tol=self.position_tol,
            rotation_tol=self.rotation_tol,
        )

    def __len__(self) -> int:
        if not self.shape:
            raise TypeError("IKSolutions of a single pose has no len(); use solutions()")
        return self.shape[0]

    def _one(self, index) -> IKSolutions:
        sub = self[index] if index != () else self
        if sub.shape != ():
            raise InputError(
                f"Expected an index selecting one pose of the batch of shape {self.shape}, "
                f"got {index!r} (selects shape {sub.shape})"
            )
        return sub

    # --- helpers ----------------------------------------------------------------
    def solutions(self, index=(), *, turns: bool = True, within_limits: bool = True,
                  with_slots: bool = False) -> list:
        """The solutions of one pose as a plain list.

        Parameters
        ----------
        index : int or tuple
            Which pose of the batch (omit for a single pose).
        turns : bool
            Also list the other turns (q ± 2πk, within the joint range) of joints
            whose range spans more than 2π.
        within_limits : bool
            Only solutions inside the joint range (else every valid one).
        with_slots : bool
            Return ``(slot, q)`` pairs instead of bare ``q``.

        Returns
        -------
        list of ndarray (6,), rad, or of (int, ndarray) with ``with_slots``
            In slot order, the turns of a slot in increasing joint values.
        """
        one = self._one(index)
        mask = one.feasible if within_limits else one.valid
        out = []
        for slot in np.flatnonzero(mask):
            variants = _turn_variants(one.q[slot], self.robot) if turns and within_limits else [one.q[slot]]
            for q in variants:
                out.append((int(slot), q) if with_slots else q)
        return out

    def nearest(self, q_ref=None, *, weights=None, turns: bool = True) -> Nearest:
        """The feasible solution nearest ``q_ref`` for each pose.

        Parameters
        ----------
        q_ref : array_like, shape (..., 6) or (6,), optional
            Reference configuration, rad; defaults to the ``q_ref`` given to :func:`ik`.
        weights : array_like, shape (6,), optional
            Per-joint weights of the distance ``sqrt(Σ w_i (q_i − q_ref_i)²)``
            (e.g. larger on the heavy axes); default 1.
        turns : bool
            Move each joint by whole turns towards ``q_ref`` where the range allows.

        Returns
        -------
        Nearest
        """
        if q_ref is None:
            q_ref = self.q_ref
        if q_ref is None:
            raise InputError("Expected q_ref (shape (..., 6), rad): none was given here or to ik()")
        q_ref = check_joints(q_ref, name="q_ref")
        w = np.ones(6) if weights is None else np.asarray(weights, dtype=float)
        if w.shape != (6,) or not np.all(np.isfinite(w)) or np.any(w < 0):
            raise InputError(f"Expected 6 finite non-negative joint weights, got {weights!r}")
        try:
            ref = np.broadcast_to(q_ref[..., None, :], self.q.shape)
        except ValueError as exc:
            raise InputError(
                f"Expected q_ref of shape (6,) or {self.shape + (6,)}, got {q_ref.shape}"
            ) from exc
        q = self.q
        if turns:
            q = _shift_towards(q, ref, self.robot)
        mask = self.feasible
        d2 = np.where(mask, np.sum(w * (np.nan_to_num(q) - ref) ** 2, axis=-1), np.inf)
        slot = np.argmin(d2, axis=-1)
        found = np.take_along_axis(mask, slot[..., None], axis=-1)[..., 0]
        best = np.take_along_axis(q, slot[..., None, None], axis=-2)[..., 0, :]
        dist = np.sqrt(np.take_along_axis(d2, slot[..., None], axis=-1)[..., 0])
        return Nearest(
            q=np.where(found[..., None], best, np.nan),
            slot=np.where(found, slot, -1),
            distance=dist,
            found=found,
        )

    def reason(self, index=()) -> str:
        """Why a pose has no feasible solution (or ``"ok"``), in a sentence."""
        one = self._one(index)
        code = int(one.status)
        if code == STATUS_OK:
            return f"ok: {int(one.feasible.sum())} solution(s) within the joint limits"
        if code == STATUS_OUTSIDE_LIMITS:
            return _limits_reason(one, self.robot)
        return _reach_reason(one, self.robot)

    def __repr__(self) -> str:
        if self.shape == ():
            return (f"IKSolutions(robot={self.robot.name!r}, status={self.status_name!r}, "
                    f"valid={int(self.valid.sum())}, feasible={int(self.feasible.sum())})")
        n_ok = int(self.ok.sum())
        return f"IKSolutions(robot={self.robot.name!r}, shape={self.shape}, ok={n_ok}/{self.status.size})"


# The single-pose result: q (48), errors (16), distances (24), wrist centre (3), packed in one go.
_PACK91 = struct.Struct("91d").pack


# --- turns ------------------------------------------------------------------------


def _turn_variants(q: np.ndarray, robot: Robot) -> list:
    """Every 2π-shift of ``q`` (6,) that stays in the joint range, smallest first."""
    lo, hi = robot.q_lower, robot.q_upper
    options = []
    for j in range(6):
        kmin = math.ceil((lo[j] - q[j]) / _TWO_PI - 1e-12)
        kmax = math.floor((hi[j] - q[j]) / _TWO_PI + 1e-12)
        vals = [q[j] + _TWO_PI * k for k in range(kmin, kmax + 1)]
        vals = [v for v in vals if lo[j] <= v <= hi[j]] or [q[j]]
        options.append(vals)
    out = [np.array([])]
    for vals in options:
        out = [np.append(a, v) for a in out for v in vals]
    return out


def _shift_towards(q, ref, robot: Robot):
    """Shift each joint of ``q`` by whole turns towards ``ref``, staying in the range."""
    lo, hi = robot.q_lower, robot.q_upper
    with np.errstate(invalid="ignore"):
        k = np.round((ref - q) / _TWO_PI)
        kmin = np.ceil((lo - q) / _TWO_PI - 1e-12)
        kmax = np.floor((hi - q) / _TWO_PI + 1e-12)
        k = np.where(kmin <= kmax, np.clip(k, kmin, kmax), 0.0)
    shifted = q + _TWO_PI * k
    # Rounding at a limit: keep the original where the shift left the range.
    ok = (shifted >= lo) & (shifted <= hi)
    return np.where(ok, shifted, q)


# --- robot constants ----------------------------------------------------------------


class _Consts:
    """Per-robot constants of the solver, as Python floats and small arrays."""

    def __init__(self, robot: Robot, frame: str):
        p = robot.opw
        if p is None:
            raise ModelError(
                f"robot {robot.name!r} is not an ortho-parallel arm with a spherical wrist: "
                "no closed-form IK (its model has no OPW parameters)"
            )
        self.robot = robot
        self.p = p
        self.a1, self.a2, self.b = p.a1, p.a2, p.b
        self.c1, self.c2, self.c3, self.c4 = p.c1, p.c2, p.c3, p.c4
        self.k2 = p.a2 * p.a2 + p.c3 * p.c3
        self.k = math.sqrt(self.k2)
        self.psi3 = math.atan2(p.a2, p.c3)
        self.offsets = np.array(p.offsets, dtype=float)
        self.signs = np.array(p.sign_corrections, dtype=float)
        self.off = [float(v) for v in p.offsets]
        self.sgn = [float(v) for v in p.sign_corrections]
        # X_BE = X_BT · X_TE, with X_TE = X_FT⁻¹ · X_FE (T is the flange for frame="flange").
        X_FT = robot.X_FT if frame == "tcp" else np.eye(4)
        X_TE = invert_pose(X_FT) @ robot.X_FE_opw
        X_ET = invert_pose(X_TE)
        self.R_TE = X_TE[:3, :3].copy()
        self.identity_TE = bool(np.abs(X_TE - np.eye(4)).max() < 1e-15)
        # The TCP seen from the wrist centre, in the end frame E: p_T = C + R_BE · w.
        self.w = X_ET[:3, 3] + np.array([0.0, 0.0, p.c4])
        self.lo = np.array(robot.q_lower, dtype=float)
        self.hi = np.array(robot.q_upper, dtype=float)
        self.lo_l = [float(v) for v in self.lo]
        self.hi_l = [float(v) for v in self.hi]
        # Joints whose range reaches outside [-π, π): a wrapped value may need a turn.
        self.lo_t = self.lo - LIMIT_TOL
        self.hi_t = self.hi + LIMIT_TOL
        self.lo_tl = [float(v) for v in self.lo_t]
        self.hi_tl = [float(v) for v in self.hi_t]
        self.R_TE_l = self.R_TE.tolist()
        self.w_l = [float(v) for v in self.w]
        self.wrap_joints = [j for j in range(6)
                            if self.lo[j] < -_PI + LIMIT_TOL or self.hi[j] > _PI - LIMIT_TOL]


_CONSTS: dict = {}
_FRAMES = ("tcp", "flange")


def _consts(robot: Robot, frame: str = "tcp") -> _Consts:
    key = (id(robot), frame)
    c = _CONSTS.get(key)
    if c is not None and c.robot is robot:
        return c
    if frame not in _FRAMES:
        raise InputError(f"Expected frame to be one of {_FRAMES}, got {frame!r}")
    c = _Consts(robot, frame)
    if len(_CONSTS) > 64:
        _CONSTS.clear()
    _CONSTS[key] = c
    return c


# --- input checks -------------------------------------------------------------------


def _check_poses(X) -> np.ndarray:
    """Coerce ``X`` to float (..., 4, 4): shape, finiteness and last row (rotations: per chunk)."""
    try:
        X = np.asarray(X, dtype=float)
    except (TypeError, ValueError) as exc:
        raise InputError(f"Expected X as a (..., 4, 4) pose in metres, got {X!r}") from exc
    if X.ndim < 2 or X.shape[-2:] != (4, 4):
        raise InputError(f"Expected X of shape (..., 4, 4), got shape {X.shape}")
    if not np.isfinite(X).all():
        bad = np.argwhere(~np.isfinite(X))[0]
        where = tuple(int(i) for i in bad)
        raise InputError(f"Expected a finite pose X, got {X[tuple(bad)]} at index {where}")
    bottom_err = np.abs(X[..., 3, :] - [0.0, 0.0, 0.0, 1.0]).max(axis=-1)
    if np.any(bottom_err > ROTATION_TOLERANCE):
        i = np.unravel_index(np.argmax(bottom_err), bottom_err.shape)
        raise InputError(f"Expected the last row of X{_idx(i)} to be [0, 0, 0, 1], got {X[i][3]}")
    return X


def _idx(i) -> str:
    return "" if i == () else f"[{', '.join(str(int(v)) for v in i)}]"


# --- the vectorized solver ------------------------------------------------------------


def _rotation_rows(X: np.ndarray, start: int, shape: tuple):
    """Rotation entries of poses X (n, 4, 4) as 9 contiguous rows (r00, r01, …, r22), validated.

    Rotations off SO(3) by more than ``ROTATION_TOLERANCE`` raise; those off by
    more than 1e-12 are replaced by the nearest rotation.
    """
    r = np.ascontiguousarray(X[:, :3, :3].reshape(-1, 9).T)
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = r
    dev = np.abs(r00 * r00 + r10 * r10 + r20 * r20 - 1.0)
    for a, b in (((r01, r11, r21), (r01, r11, r21)), ((r02, r12, r22), (r02, r12, r22))):
        np.maximum(dev, np.abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] - 1.0), out=dev)
    for a, b in (((r00, r10, r20), (r01, r11, r21)), ((r00, r10, r20), (r02, r12, r22)),
                 ((r01, r11, r21), (r02, r12, r22))):
        np.maximum(dev, np.abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2]), out=dev)
    det = (r10 * r21 - r20 * r11) * r02 + (r20 * r01 - r00 * r21) * r12 + (r00 * r11 - r10 * r01) * r22
    np.maximum(dev, np.abs(det - 1.0), out=dev)
    worst = float(dev.max(initial=0.0))
    if worst > _ORTHO_EXACT:
        if worst > ROTATION_TOLERANCE:
            i = int(np.argmax(dev))
            where = np.unravel_index(start + i, shape) if shape else ()
            raise InputError(
                f"Expected the rotation block of X{_idx(where)} to be a rotation (|R^T R - I| and "
                f"|det R - 1| <= {ROTATION_TOLERANCE:g}), got a deviation of {worst:.3g}"
            )
        sloppy = dev > _ORTHO_EXACT
        U, _, Vt = np.linalg.svd(X[sloppy, :3, :3])
        r[:, sloppy] = (U @ Vt).reshape(-1, 9).T
    return r


def _wrap(v):
    """``v`` wrapped to [-π, π) (floor form: ~10x cheaper than np.remainder)."""
    return v - _TWO_PI * np.floor((v + _PI) * (1.0 / _TWO_PI))


def _joint(c: _Consts, j: int, theta):
    """Joint ``j`` values of arm angles ``theta``: wrapped, turned into the range, snapped.

    Returns ``(q, inband)``: ``inband`` marks values inside the (tolerant) range.
    """
    v = theta
    if c.offsets[j] != 0.0:
        v = v + c.offsets[j]
    if c.signs[j] < 0:
        v = -v
    v = _wrap(v)
    lo, hi, lo_t, hi_t = c.lo[j], c.hi[j], c.lo_t[j], c.hi_t[j]
    if j in c.wrap_joints:
        below = v < lo_t
        above = v > hi_t
        if below.any() or above.any():
            k = np.where(below, np.ceil((lo_t - v) * (1.0 / _TWO_PI)),
                         np.where(above, np.floor((hi_t - v) * (1.0 / _TWO_PI)), 0.0))
            shifted = v + _TWO_PI * k
            fits = (shifted >= lo_t) & (shifted <= hi_t)
            v = np.where(fits, shifted, v)
    inband = (v >= lo_t) & (v <= hi_t)
    snap = inband & ((v < lo) | (v > hi))
    if snap.any():
        v = np.where(snap, np.clip(v, lo, hi), v)
    return v, inband


def _cos_sin(x):
    """cos x and sin x from one tangent: t = tan(x/2), ((1 − t²), 2t) / (1 + t²).

    Both to within ~2 ulp of libm's (checked to 2.3e-16 on 10⁶ samples up to
    ±3π) at half the cost of two calls: float64 trigonometry is scalar libm on
    CPUs without AVX-512, and it dominates the FK check.
    """
    t = np.tan(0.5 * x)
    t2 = t * t
    inv = 1.0 / (1.0 + t2)
    return (1.0 - t2) * inv, (t + t) * inv


def _solve_chunk(c: _Consts, X: np.ndarray, th_ref, start: int, shape: tuple, out: dict):
    """Solve the TCP poses X (n, 4, 4) into the output slices ``out[name]`` (views of the result).

    Arrays are branch-major, (branches, n), so that per-pose values broadcast
    along the long, contiguous axis.
    """
    n = X.shape[0]
    r = _rotation_rows(X, start, shape)
    if not c.identity_TE:
        # End-frame rotation R_BE = R_BT R_TE, entry by entry.
        a = c.R_TE_l
        r = np.stack([r[3 * i] * a[0][j] + r[3 * i + 1] * a[1][j] + r[3 * i + 2] * a[2][j]
                      for i in range(3) for j in range(3)])
    r00, r01, r02, r10, r11, r12, r20, r21, r22 = r
    w0, w1, w2 = c.w_l
    Cx = X[:, 0, 3] - (r00 * w0 + r01 * w1 + r02 * w2)
    Cy = X[:, 1, 3] - (r10 * w0 + r11 * w1 + r12 * w2)
    Cz = X[:, 2, 3] - (r20 * w0 + r21 * w1 + r22 * w2)
    a1, b, c2, c3, a2, k = c.a1, c.b, c.c2, c.c3, c.a2, c.k

    # Shoulder: θ1 = atan2(Cy, Cx) − atan2(b, ±n), rows front, back.
    rho2 = Cx * Cx + Cy * Cy
    n2 = rho2 - b * b
    nn = np.sqrt(np.maximum(n2, 0.0))
    sh_exists = n2 >= -2.0 * abs(b) * SHOULDER_TOL
    base = np.arctan2(Cy, Cx)
    free = rho2 < SHOULDER_TOL * SHOULDER_TOL
    if free.any():
        base = np.where(free, 0.0 if th_ref is None else th_ref[:, 0], base)
    XS = np.stack([nn, -nn])
    t1 = base - np.arctan2(b, XS)
    x = XS - a1
    z = Cz - c.c1

    # Elbow: law of cosines; arm rows (front up, front down, back up, back down).
    D = (x * x + z * z - (c2 * c2 + c.k2)) * (1.0 / (2.0 * c2 * k))
    arm_exists2 = (np.abs(D) <= 1.0 + ELBOW_TOL) & sh_exists
    np.clip(D, -1.0, 1.0, out=D)
    sp = np.sqrt(1.0 - D * D)
    sphi = np.stack([sp[0], -sp[0], -sp[1], sp[1]])
    D4 = D[_ARM_SHOULDER]
    x4 = x[_ARM_SHOULDER]
    phi2 = np.arctan2(sp, D)  # atan2 is odd in y: the other elbow is −φ
    phi = np.stack([phi2[0], -phi2[0], -phi2[1], phi2[1]])
    t3 = phi - c.psi3
    # θ2 = atan2(x, z) − atan2(k sin φ, c2 + k cos φ), its sine and cosine by algebra.
    A = c2 + k * D4
    B = k * sphi
    s2 = x4 * x4 + z * z
    inv = 1.0 / s2
    cb = (z * A + x4 * B) * inv
    sb = (x4 * A - z * B) * inv
    t2 = np.arctan2(sb, cb)
    # Forearm direction γ = θ2 + θ3 + ψ3 from the centre seen from the elbow; θ23 = γ − ψ3.
    sg = (x4 - c2 * sb) * (1.0 / k)
    cg = (z - c2 * cb) * (1.0 / k)
    cp, spsi = math.cos(c.psi3), math.sin(c.psi3)
    c23 = cg * cp + sg * spsi
    s23 = sg * cp - cg * spsi
    degenerate = ~(s2 > 1e-24)  # wrist centre on axis 2 (c2 = k, folded): θ2 is free
    if degenerate.any():
        t2 = np.where(degenerate, 0.0 if th_ref is None else th_ref[:, 1], t2)
        c23 = np.where(degenerate, np.cos(t2 + t3), c23)
        s23 = np.where(degenerate, np.sin(t2 + t3), s23)

    # Wrist: R_ce = Ry(−θ23) Rz(−θ1) R, read as Rz(θ4) Ry(θ5) Rz(θ6).
    # cos θ1, sin θ1 from atan2's arguments: (Cx·x + Cy·b, Cy·x − Cx·b) / (ρ·|(x, b)|).
    den2 = rho2 * (XS * XS + b * b)
    if np.all(den2 > 1e-30):
        inv1 = 1.0 / np.sqrt(den2)
        c1 = ((Cx * XS + Cy * b) * inv1)[_ARM_SHOULDER]
        s1 = ((Cy * XS - Cx * b) * inv1)[_ARM_SHOULDER]
    else:  # the wrist centre on axis 1 somewhere in the chunk
        c1 = np.cos(t1)[_ARM_SHOULDER]
        s1 = np.sin(t1)[_ARM_SHOULDER]
    u00 = c1 * r00 + s1 * r10
    u02 = c1 * r02 + s1 * r12
    e02 = c23 * u02 - s23 * r22
    e12 = c1 * r12 - s1 * r02
    e22 = s23 * u02 + c23 * r22
    e00 = c23 * u00 - s23 * r20
    e10 = c1 * r10 - s1 * r00
    e20 = s23 * u00 + c23 * r20
    h = np.sqrt(e02 * e02 + e12 * e12)
    t5 = np.arctan2(h, e22)
    wsing = h < WRIST_TOL
    t4 = np.arctan2(e12, e02)
    any_sing = wsing.any()
    hinv = 1.0 / (np.where(wsing, 1.0, h) if any_sing else h)
    c4 = e02 * hinv
    s4 = e12 * hinv
    if any_sing:
        ref4 = 0.0 if th_ref is None else th_ref[:, 3]
        t4 = np.where(wsing, ref4, t4)
        c4 = np.where(wsing, np.cos(t4), c4)
        s4 = np.where(wsing, np.sin(t4), s4)
    aa = c4 * e00 + s4 * e10
    m10 = c4 * e10 - s4 * e00
    t6 = np.arctan2(m10, e22 * aa - h * e20)
    # Flip: (θ4 + π, −θ5, θ6 + π) (both atan2 arguments of θ6 change sign); at the
    # singularity keep θ4 and re-solve θ6.
    t4f = t4 + _PI
    t6f = t6 + _PI
    if any_sing:
        t4f = np.where(wsing, t4, t4f)
        t6f = np.where(wsing, np.arctan2(m10, e22 * aa + h * e20), t6f)

    # Joint values: q1 (2, n), q2 and q3 (4, n), q4..q6 (8, n).
    q1, in1 = _joint(c, 0, t1)
    q2, in2 = _joint(c, 1, t2)
    q3, in3 = _joint(c, 2, t3)
    q4, in4 = _joint(c, 3, np.concatenate([t4, t4f]))
    q5, in5 = _joint(c, 4, np.concatenate([t5, -t5]))
    q6, in6 = _joint(c, 5, np.concatenate([t6, t6f]))
    in_arm = in1[_ARM_SHOULDER] & in2 & in3
    within = np.concatenate([in_arm, in_arm]) & in4 & in5 & in6
    arm_exists = arm_exists2[_ARM_SHOULDER]
    exists = np.concatenate([arm_exists, arm_exists])

    # FK of the returned values: the arm once per arm branch, the wrist per slot.
    f1 = q1 * c.signs[0] - c.offsets[0]
    fc1, fs1 = _cos_sin(f1)
    fc1, fs1 = fc1[_ARM_SHOULDER], fs1[_ARM_SHOULDER]
    f2 = q2 * c.signs[1] - c.offsets[1]
    f23 = f2 + (q3 * c.signs[2] - c.offsets[2])
    fcb, fsb = _cos_sin(f2)
    fc23, fs23 = _cos_sin(f23)
    cx1 = c2 * fsb + c3 * fs23 + a2 * fc23 + a1
    dx = cx1 * fc1 - b * fs1 - Cx
    dy = cx1 * fs1 + b * fc1 - Cy
    dz = c2 * fcb + c3 * fc23 - a2 * fs23 + (c.c1 - Cz)
    uu = fc1 * dx + fs1 * dy
    ex0 = fc23 * uu - fs23 * dz
    ey0 = fc1 * dy - fs1 * dx
    ez0 = fs23 * uu + fc23 * dz
    f4 = q4 * c.signs[3] - c.offsets[3]
    f5 = q5 * c.signs[4] - c.offsets[4]
    f6 = q6 * c.signs[5] - c.offsets[5]
    if np.array_equal(f5[4:], -f5[:4]):
        # θ5 of the flip is bit for bit the negated one (usual without an offset on
        # joint 5): cos and sin are exactly even and odd, evaluate them once.
        c5h, s5h = _cos_sin(f5[:4])
        C5 = np.stack([c5h, c5h])
        S5 = np.stack([s5h, -s5h])
    else:
        C5, S5 = (g.reshape(2, 4, n) for g in _cos_sin(f5))
    C4, S4 = (g.reshape(2, 4, n) for g in _cos_sin(f4))
    C6, S6 = (g.reshape(2, 4, n) for g in _cos_sin(f6))
    C4C5, S4C5 = C4 * C5, S4 * C5
    # Position error (arm frame) = centre error + (R_ce − T) w, accumulated in place.
    acc = [np.broadcast_to(e, (2, 4, n)) for e in (ex0, ey0, ez0)]
    owned = [False, False, False]
    rot2 = np.zeros((2, 4, n))
    d = np.empty((2, 4, n))
    dd = np.empty((2, 4, n))
    for j, wj in enumerate((w0, w1, w2)):
        # Column j of R_ce(q4, q5, q6) against column j of T = R_0cᵀ R.
        if j == 0:
            E = (C4C5 * C6 - S4 * S6, S4C5 * C6 + C4 * S6, -S5 * C6)
        elif j == 1:
            E = (-C4C5 * S6 - S4 * C6, C4 * C6 - S4C5 * S6, S5 * S6)
        else:
            E = (C4 * S5, S4 * S5, C5)
        R0, R1, R2 = r[j], r[3 + j], r[6 + j]
        uj = fc1 * R0 + fs1 * R1
        T = (fc23 * uj - fs23 * R2, fc1 * R1 - fs1 * R0, fs23 * uj + fc23 * R2)
        for i in range(3):
            np.subtract(E[i], T[i], out=d)
            np.multiply(d, d, out=dd)
            rot2 += dd
            if wj != 0.0:
                d *= wj
                if owned[i]:
                    acc[i] += d
                else:
                    acc[i] = acc[i] + d
                    owned[i] = True
    ex, ey, ez = acc
    pos_err = np.broadcast_to(np.sqrt(ex * ex + ey * ey + ez * ez), (2, 4, n)).reshape(8, n)
    rot_err = np.sqrt(0.5 * rot2).reshape(8, n)

    # Write out (n, 8, ...); branches that do not exist become NaN.
    qo = out["q"]
    qo[:, :, 0] = q1[_SLOT_SHOULDER].T
    qo[:, :, 1] = np.concatenate([q2, q2]).T
    qo[:, :, 2] = np.concatenate([q3, q3]).T
    qo[:, :, 3] = q4.T
    qo[:, :, 4] = q5.T
    qo[:, :, 5] = q6.T
    dist = out["dist"]
    dist[:, :, 0] = nn[:, None]
    ephi = np.abs(phi)
    ephi = np.minimum(ephi, _PI - ephi).T
    dist[:, :4, 1] = ephi
    dist[:, 4:, 1] = ephi
    ew = np.minimum(t5, _PI - t5).T
    dist[:, :4, 2] = ew
    dist[:, 4:, 2] = ew
    out["pos_err"][:] = pos_err.T
    out["rot_err"][:] = rot_err.T
    out["within"][:] = (within & exists).T
    if not exists.all():
        gone = ~exists.T
        qo[gone] = np.nan
        dist[gone] = np.nan
        out["pos_err"][gone] = np.nan
        out["rot_err"][gone] = np.nan
    ce = out["centre"]
    ce[:, 0] = Cx
    ce[:, 1] = Cy
    ce[:, 2] = Cz


def _assemble(c: _Consts, q, within, pos_err, rot_err, dist, centre, q_ref, shape, pos_tol, rot_tol):
    valid = (pos_err <= pos_tol) & (rot_err <= rot_tol)  # NaN compares False, silently
    feasible = valid & within
    status = np.where(valid.any(axis=-1), STATUS_OUTSIDE_LIMITS, STATUS_OUT_OF_REACH)
    status = np.where(feasible.any(axis=-1), STATUS_OK, status).astype(np.int8)
    return IKSolutions._fast(
        q.reshape(shape + (8, 6)),
        valid.reshape(shape + (8,)),
        within.reshape(shape + (8,)),
        dist.reshape(shape + (8, 3)),
        pos_err.reshape(shape + (8,)),
        rot_err.reshape(shape + (8,)),
        status.reshape(shape),
        centre.reshape(shape + (3,)),
        q_ref,
        c.robot,
        pos_tol,
        rot_tol,
    )


def _ik_batch(c: _Consts, X: np.ndarray, q_ref, pos_tol, rot_tol) -> IKSolutions:
    shape = X.shape[:-2]
    Xf = X.reshape(-1, 4, 4)
    n = Xf.shape[0]
    th_ref = None
    if q_ref is not None:
        th_ref = np.broadcast_to(q_ref * c.signs - c.offsets, shape + (6,)).reshape(n, 6)
    res = {
        "q": np.empty((n, 8, 6)),
        "within": np.empty((n, 8), dtype=bool),
        "pos_err": np.empty((n, 8)),
        "rot_err": np.empty((n, 8)),
        "dist": np.empty((n, 8, 3)),
        "centre": np.empty((n, 3)),
    }
    with np.errstate(invalid="ignore", divide="ignore"):
        for s in range(0, n, _CHUNK):
            e = min(s + _CHUNK, n)
            _solve_chunk(c, Xf[s:e], None if th_ref is None else th_ref[s:e], s, shape,
                         {k: v[s:e] for k, v in res.items()})
    return _assemble(c, res["q"], res["within"], res["pos_err"], res["rot_err"], res["dist"], res["centre"],
                     q_ref, shape, pos_tol, rot_tol)


# --- the scalar solver (one pose) ---------------------------------------------------------

_NAN = math.nan


def _fit(v: float, j: int, c: _Consts):
    """A wrapped joint value outside the exact range: snap it if within ``LIMIT_TOL``,
    else shift it by turns if that fits (joints whose range leaves [-π, π)).

    Returns ``(value, inside)``, the same steps as :func:`_joint`.
    """
    lo_t, hi_t = c.lo_tl[j], c.hi_tl[j]
    if not lo_t <= v <= hi_t and j in c.wrap_joints:
        if v < lo_t:
            vv = v + _TWO_PI * math.ceil((lo_t - v) * (1.0 / _TWO_PI))
        else:
            vv = v + _TWO_PI * math.floor((hi_t - v) * (1.0 / _TWO_PI))
        if lo_t <= vv <= hi_t:
            v = vv
    if lo_t <= v <= hi_t:
        lo, hi = c.lo_l[j], c.hi_l[j]
        return (lo if v < lo else hi if v > hi else v), True
    return v, False


def _ik_single(c: _Consts, X: np.ndarray, q_ref, pos_tol: float, rot_tol: float):
    """One pose (4, 4) in plain floats: the formulas of the vectorized path, step by step.

    Returns None when the pose needs the general path (non-finite entries,
    a rotation to project or to reject), which raises or repairs.
    """
    (r00, r01, r02, px), (r10, r11, r12, py), (r20, r21, r22, pz), (l0, l1, l2, l3) = X.tolist()
    if not math.isfinite(r00 + r01 + r02 + px + r10 + r11 + r12 + py + r20 + r21 + r22 + pz):
        return None
    if l0 != 0.0 or l1 != 0.0 or l2 != 0.0 or l3 != 1.0:
        return None
    dev = max(
        abs(r00 * r00 + r10 * r10 + r20 * r20 - 1.0), abs(r01 * r01 + r11 * r11 + r21 * r21 - 1.0),
        abs(r02 * r02 + r12 * r12 + r22 * r22 - 1.0), abs(r00 * r01 + r10 * r11 + r20 * r21),
        abs(r00 * r02 + r10 * r12 + r20 * r22), abs(r01 * r02 + r11 * r12 + r21 * r22),
        abs((r10 * r21 - r20 * r11) * r02 + (r20 * r01 - r00 * r21) * r12
            + (r00 * r11 - r10 * r01) * r22 - 1.0),
    )
    if dev > _ORTHO_EXACT:
        return None
    if not c.identity_TE:
        (a00, a01, a02), (a10, a11, a12), (a20, a21, a22) = c.R_TE_l
        r00, r01, r02, r10, r11, r12, r20, r21, r22 = (
            r00 * a00 + r01 * a10 + r02 * a20, r00 * a01 + r01 * a11 + r02 * a21,
            r00 * a02 + r01 * a12 + r02 * a22,
            r10 * a00 + r11 * a10 + r12 * a20, r10 * a01 + r11 * a11 + r12 * a21,
            r10 * a02 + r11 * a12 + r12 * a22,
            r20 * a00 + r21 * a10 + r22 * a20, r20 * a01 + r21 * a11 + r22 * a21,
            r20 * a02 + r21 * a12 + r22 * a22,
        )
    w0, w1, w2 = c.w_l
    Cx = px - (r00 * w0 + r01 * w1 + r02 * w2)
    Cy = py - (r10 * w0 + r11 * w1 + r12 * w2)
    Cz = pz - (r20 * w0 + r21 * w1 + r22 * w2)

    a1, b, c1p, c2, c3, a2 = c.a1, c.b, c.c1, c.c2, c.c3, c.a2
    k, psi3 = c.k, c.psi3
    o0, o1, o2, o3, o4, o5 = c.off
    g0, g1, g2, g3, g4, g5 = c.sgn
    l0, l1, l2, l3, l4, l5 = c.lo_l
    h0, h1, h2, h3, h4, h5 = c.hi_l
    floor, INV_TWO_PI = math.floor, 1.0 / _TWO_PI
    atan2, cos, sin, sqrt = math.atan2, math.cos, math.sin, math.sqrt
    PI, TWO_PI = _PI, _TWO_PI

    rho2 = Cx * Cx + Cy * Cy
    n2 = rho2 - b * b
    nn = sqrt(n2) if n2 > 0.0 else 0.0
    sh_exists = n2 >= -2.0 * abs(b) * SHOULDER_TOL
    if rho2 < SHOULDER_TOL * SHOULDER_TOL:
        base = 0.0 if q_ref is None else g0 * float(q_ref[0]) - o0
    else:
        base = atan2(Cy, Cx)
    z = Cz - c1p
    denom = 2.0 * c2 * k
    cck = c2 * c2 + c.k2

    qs = [_NAN] * 48
    err = [_NAN] * 16  # position errors of slots 0..7, then rotation errors
    dist = [_NAN] * 24
    within = [False] * 8
    valid = [False] * 8
    for sh in (0, 1):
        xs = nn if sh == 0 else -nn
        t1 = base - atan2(b, xs)
        x = xs - a1
        D = (x * x + z * z - cck) / denom
        if not sh_exists or abs(D) > 1.0 + ELBOW_TOL:
            continue
        D = 1.0 if D > 1.0 else -1.0 if D < -1.0 else D
        sp = sqrt(1.0 - D * D)
        ct1, st1 = cos(t1), sin(t1)
        axz = atan2(x, z)
        # Arm rotation applied to the target: rows of Rz(−θ1) R (the third is R's own).
        u00, u02 = ct1 * r00 + st1 * r10, ct1 * r02 + st1 * r12
        e10, e12 = ct1 * r10 - st1 * r00, ct1 * r12 - st1 * r02
        # Joint 1 value and its FK trig, shared by both elbows and wrists.
        v = (t1 + o0) * g0
        if not -PI <= v < PI:
            v -= TWO_PI * floor((v + PI) * INV_TWO_PI)
        ok1 = l0 <= v <= h0
        if not ok1:
            v, ok1 = _fit(v, 0, c)
        q1 = v
        f1 = g0 * q1 - o0
        fc1, fs1 = cos(f1), sin(f1)
        for el in (0, 1):
            sphi = sp if sh == el else -sp
            phi = atan2(sphi, D)
            t3 = phi - psi3
            if x * x + z * z > 1e-24:
                t2 = axz - atan2(k * sphi, c2 + k * D)
            else:  # wrist centre on axis 2 (c2 = k, folded): θ2 is free
                t2 = 0.0 if q_ref is None else g1 * float(q_ref[1]) - o1
            t23 = t2 + t3
            c23, s23 = cos(t23), sin(t23)
            e02 = c23 * u02 - s23 * r22
            e22 = s23 * u02 + c23 * r22
            e00 = c23 * u00 - s23 * r20
            e20 = s23 * u00 + c23 * r20
            h = sqrt(e02 * e02 + e12 * e12)
            t5 = atan2(h, e22)
            if h < WRIST_TOL:
                t4 = 0.0 if q_ref is None else g3 * float(q_ref[3]) - o3
                cw4, sw4 = cos(t4), sin(t4)
                aa = cw4 * e00 + sw4 * e10
                m10 = cw4 * e10 - sw4 * e00
                t6 = atan2(m10, e22 * aa - h * e20)
                t4f, t6f = t4, atan2(m10, e22 * aa + h * e20)
            else:
                t4 = atan2(e12, e02)
                cw4, sw4 = e02 / h, e12 / h
                aa = cw4 * e00 + sw4 * e10
                m10 = cw4 * e10 - sw4 * e00
                t6 = atan2(m10, e22 * aa - h * e20)
                t4f, t6f = t4 + PI, t6 + PI
            aphi = abs(phi)
            ephi = aphi if aphi < PI - aphi else PI - aphi
            ew = t5 if t5 < PI - t5 else PI - t5

            # Joint values 2, 3 and the arm's FK (shared by both wrist slots).
            v = (t2 + o1) * g1
            if not -PI <= v < PI:
                v -= TWO_PI * floor((v + PI) * INV_TWO_PI)
            ok = l1 <= v <= h1
            if not ok:
                v, ok = _fit(v, 1, c)
            q2, ok_arm = v, ok1 and ok
            v = (t3 + o2) * g2
            if not -PI <= v < PI:
                v -= TWO_PI * floor((v + PI) * INV_TWO_PI)
            ok = l2 <= v <= h2
            if not ok:
                v, ok = _fit(v, 2, c)
            q3, ok_arm = v, ok_arm and ok
            f2 = g1 * q2 - o1
            g23 = f2 + (g2 * q3 - o2)
            fcb, fsb = cos(f2), sin(f2)
            fc23, fs23 = cos(g23), sin(g23)
            cx1 = c2 * fsb + c3 * fs23 + a2 * fc23 + a1
            dx = cx1 * fc1 - b * fs1 - Cx
            dy = cx1 * fs1 + b * fc1 - Cy
            dz = c2 * fcb + c3 * fc23 - a2 * fs23 + c1p - Cz
            uu = fc1 * dx + fs1 * dy
            ex0 = fc23 * uu - fs23 * dz
            ey0 = fc1 * dy - fs1 * dx
            ez0 = fs23 * uu + fc23 * dz
            # T = R_0cᵀ R of the returned arm angles.
            uj = fc1 * r00 + fs1 * r10
            T00, T10, T20 = fc23 * uj - fs23 * r20, fc1 * r10 - fs1 * r00, fs23 * uj + fc23 * r20
            uj = fc1 * r01 + fs1 * r11
            T01, T11, T21 = fc23 * uj - fs23 * r21, fc1 * r11 - fs1 * r01, fs23 * uj + fc23 * r21
            uj = fc1 * r02 + fs1 * r12
            T02, T12, T22 = fc23 * uj - fs23 * r22, fc1 * r12 - fs1 * r02, fs23 * uj + fc23 * r22

            arm = 2 * sh + el
            for slot, a4, a5, a6 in ((arm, t4, t5, t6), (arm + 4, t4f, -t5, t6f)):
                v = (a4 + o3) * g3
                if not -PI <= v < PI:
                    v -= TWO_PI * floor((v + PI) * INV_TWO_PI)
                ok = l3 <= v <= h3
                if not ok:
                    v, ok = _fit(v, 3, c)
                q4, ok_all = v, ok_arm and ok
                v = (a5 + o4) * g4
                if not -PI <= v < PI:
                    v -= TWO_PI * floor((v + PI) * INV_TWO_PI)
                ok = l4 <= v <= h4
                if not ok:
                    v, ok = _fit(v, 4, c)
                q5, ok_all = v, ok_all and ok
                v = (a6 + o5) * g5
                if not -PI <= v < PI:
                    v -= TWO_PI * floor((v + PI) * INV_TWO_PI)
                ok = l5 <= v <= h5
                if not ok:
                    v, ok = _fit(v, 5, c)
                q6, ok_all = v, ok_all and ok
                i6 = 6 * slot
                qs[i6:i6 + 6] = q1, q2, q3, q4, q5, q6
                i3 = 3 * slot
                dist[i3:i3 + 3] = nn, ephi, ew
                within[slot] = ok_all
                # FK of the wrist of the returned values, against T.
                f4, f5, f6 = g3 * q4 - o3, g4 * q5 - o4, g5 * q6 - o5
                c4_, s4_, c5_, s5_, c6_, s6_ = cos(f4), sin(f4), cos(f5), sin(f5), cos(f6), sin(f6)
                c4c5, s4c5 = c4_ * c5_, s4_ * c5_
                d00 = c4c5 * c6_ - s4_ * s6_ - T00
                d10 = s4c5 * c6_ + c4_ * s6_ - T10
                d20 = -s5_ * c6_ - T20
                d01 = -c4c5 * s6_ - s4_ * c6_ - T01
                d11 = c4_ * c6_ - s4c5 * s6_ - T11
                d21 = s5_ * s6_ - T21
                d02 = c4_ * s5_ - T02
                d12 = s4_ * s5_ - T12
                d22 = c5_ - T22
                ex = ex0 + d00 * w0 + d01 * w1 + d02 * w2
                ey = ey0 + d10 * w0 + d11 * w1 + d12 * w2
                ez = ez0 + d20 * w0 + d21 * w1 + d22 * w2
                perr = sqrt(ex * ex + ey * ey + ez * ez)
                rerr = sqrt(0.5 * (d00 * d00 + d10 * d10 + d20 * d20 + d01 * d01 + d11 * d11 + d21 * d21
                                   + d02 * d02 + d12 * d12 + d22 * d22))
                err[slot] = perr
                err[slot + 8] = rerr
                valid[slot] = perr <= pos_tol and rerr <= rot_tol

    status = STATUS_OUT_OF_REACH
    for s in range(8):
        if valid[s]:
            if within[s]:
                status = STATUS_OK
                break
            status = STATUS_OUTSIDE_LIMITS
    floats = np.frombuffer(bytearray(_PACK91(*qs, *err, *dist, Cx, Cy, Cz)))
    flags = np.array(valid + within)
    return IKSolutions._fast(
        floats[:48].reshape(8, 6), flags[:8], flags[8:], floats[64:88].reshape(8, 3), floats[48:56],
        floats[56:64], np.array(status, dtype=np.int8), floats[88:], q_ref, c.robot, pos_tol, rot_tol,
    )


# --- reasons ----------------------------------------------------------------------------


def _reach_reason(one: IKSolutions, robot: Robot) -> str:
    p = robot.opw
    C = one.wrist_centre
    rho = math.hypot(C[0], C[1])
    if rho < abs(p.b) - SHOULDER_TOL:
        return (f"out of reach: the wrist centre {np.round(C, 6).tolist()} m is {rho:.6g} m from axis 1, "
                f"closer than the lateral offset |b| = {abs(p.b):.6g} m")
    n = math.sqrt(max(rho * rho - p.b * p.b, 0.0))
    k = math.hypot(p.a2, p.c3)
    lo, hi = abs(p.c2 - k), p.c2 + k
    dists = [math.hypot(sx * n - p.a1, C[2] - p.c1) for sx in (1.0, -1.0)]
    if np.any(np.isfinite(one.position_error)):
        i = int(np.nanargmin(one.position_error))
        return (f"out of reach: the closest branch ({BRANCH_LABELS[i]}) misses the pose by "
                f"{one.position_error[i]:.3g} m / {one.rotation_error[i]:.3g} rad "
                f"(tolerance {one.position_tol:g} m / {one.rotation_tol:g} rad); the wrist centre is at "
                f"the edge of the workspace")
    if min(dists) > hi:
        return (f"out of reach: the wrist centre {np.round(C, 6).tolist()} m is {min(dists):.6g} m from "
                f"axis 2, beyond the stretched arm ({hi:.6g} m) by {min(dists) - hi:.3g} m")
    return (f"out of reach: the wrist centre {np.round(C, 6).tolist()} m is {max(dists):.6g} m from "
            f"axis 2, inside the folded arm ({lo:.6g} m)")


def _limits_reason(one: IKSolutions, robot: Robot) -> str:
    parts = []
    lo, hi = robot.q_lower, robot.q_upper
    for slot in np.flatnonzero(one.valid):
        q = one.q[slot]
        bad = [j for j in range(6) if not lo[j] <= q[j] <= hi[j]]
        j = bad[0]
        parts.append(f"{BRANCH_LABELS[slot]}: {robot.joint_names[j]} = {math.degrees(q[j]):.4g} deg "
                     f"outside [{math.degrees(lo[j]):.4g}, {math.degrees(hi[j]):.4g}] deg")
    return f"outside joint limits: {len(parts)} valid solution(s), none within the range ({'; '.join(parts)})"


# --- public entry point -------------------------------------------------------------------


def ik(robot: Robot, X, q_ref=None, *, frame: str = "tcp", position_tol: float = 1e-9,
       rotation_tol: float = 1e-9) -> IKSolutions:
    """Every closed-form inverse kinematics solution of an OPW robot.

    Parameters
    ----------
    robot : Robot
        A robot of the ortho-parallel spherical-wrist family (``robot.opw`` set).
    X : array_like, shape (..., 4, 4)
        TCP pose ``X_BT`` in the robot base frame B (not the world), exactly as
        :func:`drake6r.fk` returns it (the flange when the robot has no tool),
        metres.  The rotation block must be orthonormal to within
        ``ROTATION_TOLERANCE`` (1e-6); deviations above 1e-12 are projected onto
        the nearest rotation first.
    q_ref : array_like, shape (6,) or (..., 6), optional
        Reference configuration, rad: at a wrist singularity θ4 is taken from it
        and at a shoulder singularity θ1 (else 0); the default of
        :meth:`IKSolutions.nearest`.
    frame : {"tcp", "flange"}
        What ``X`` locates, as in :func:`drake6r.fk`.
    position_tol, rotation_tol : float
        FK residual (m, rad) under which a solution counts as valid.

    Returns
    -------
    IKSolutions
        ``q`` of shape (..., 8, 6), masks, singularity flags, status per pose.

    Raises
    ------
    ModelError
        If the robot has no OPW parameters.
    InputError
        On a malformed pose or ``q_ref`` (shape, NaN/inf, not a rotation).
    """
    c = _consts(robot, frame)
    for name, tol in (("position_tol", position_tol), ("rotation_tol", rotation_tol)):
        if not (isinstance(tol, (int, float)) and math.isfinite(tol) and tol > 0):
            raise InputError(f"Expected {name} as a positive number, got {tol!r}")
    if q_ref is not None:
        q_ref = check_joints(q_ref, name="q_ref")
    if type(X) is np.ndarray and X.shape == (4, 4) and X.dtype == np.float64 and (
            q_ref is None or q_ref.shape == (6,)):
        out = _ik_single(c, X, q_ref, position_tol, rotation_tol)
        if out is not None:
            return out
    X = _check_poses(X)
    if q_ref is not None:
        try:
            fits = np.broadcast_shapes(q_ref.shape[:-1], X.shape[:-2]) == X.shape[:-2]
        except ValueError:
            fits = False
        if not fits:
            raise InputError(
                f"Expected q_ref of shape (6,) or {X.shape[:-2] + (6,)} to match the poses, got {q_ref.shape}"
            )
    return _ik_batch(c, X, q_ref, position_tol, rotation_tol)
