"""Closed-form inverse kinematics of ortho-parallel spherical-wrist arms: every solution.

The OPW family (Brandstötter, Angerer & Hofbaur 2014; ``opw_kinematics``) has
up to eight solutions per pose.  :func:`ik` returns all of them in a fixed
``(..., 8, 6)`` array, NaN where a branch does not exist, each slot always the
same branch::

    slot = 4 * wrist + 2 * shoulder + elbow

    shoulder  0 front: the wrist centre lies ahead of axis 1 (arm-plane x > 0)
              1 back:  joint 1 turned half a turn, the arm reaching over backwards
    elbow     0 up:    the elbow lies above the line from axis 2 to the wrist
                       centre (φ = θ3 + atan2(a2, c3) > 0 in front, < 0 at the back)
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
  clamped to ±1 within ``ELBOW_TOL`` (poses a hair outside the reach).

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
from dataclasses import dataclass, field

import numpy as np

from drake6r.errors import InputError, ModelError
from drake6r.robot import Robot
from drake6r.transforms import ROTATION_TOLERANCE, invert_pose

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
    singular : ndarray of bool, shape (..., 8, 3)
        Near a shoulder / elbow / wrist singularity (columns
        :data:`SINGULARITIES`): ``singularity_distance <= SINGULAR_TOL``.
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
    singular: np.ndarray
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

    # --- shape and indexing --------------------------------------------------
    @property
    def shape(self) -> tuple:
        """Batch shape ``...`` of the poses."""
        return self.status.shape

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
            singular=self.singular[index],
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
        from drake6r.transforms import check_joints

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


def _wrap_into_limits(q, robot: Robot, wrap_joints):
    """Wrap ``q`` (..., 6) to [-π, π) in place, then shift into the range where a turn fits."""
    q += _PI
    np.remainder(q, _TWO_PI, out=q)
    q -= _PI
    # Tolerant limits: a value a rounding error past -π may wrap to +π, and back.
    lo, hi = robot.q_lower - LIMIT_TOL, robot.q_upper + LIMIT_TOL
    for j in wrap_joints:
        col = q[..., j]
        with np.errstate(invalid="ignore"):
            k = np.ceil((lo[j] - col) / _TWO_PI)
            k = np.where(k < 0.0, 0.0, k)  # the wrapped value never needs a negative turn to go up
            down = col > hi[j]
            k = np.where(down, np.floor((hi[j] - col) / _TWO_PI), k)
            shifted = col + _TWO_PI * k
            fits = (shifted >= lo[j]) & (shifted <= hi[j])
        q[..., j] = np.where(fits, shifted, col)
    return q


# --- robot constants ----------------------------------------------------------------


class _Consts:
    """Per-robot constants of the solver, as Python floats and small arrays."""

    def __init__(self, robot: Robot):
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
        # X_BE = X_BT · X_TE, with X_TE = X_FT⁻¹ · X_FE.
        X_TE = invert_pose(robot.X_FT) @ robot.X_FE_opw
        X_ET = invert_pose(X_TE)
        self.X_TE = X_TE
        self.R_TE = X_TE[:3, :3].copy()
        self.p_TE = X_TE[:3, 3].copy()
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
        self.wrap_joints = [j for j in range(6)
                            if self.lo[j] < -_PI + LIMIT_TOL or self.hi[j] > _PI - LIMIT_TOL]


_CONSTS: dict = {}


def _consts(robot: Robot) -> _Consts:
    c = _CONSTS.get(id(robot))
    if c is not None and c.robot is robot:
        return c
    c = _Consts(robot)
    if len(_CONSTS) > 64:
        _CONSTS.clear()
    _CONSTS[id(robot)] = c
    return c


# --- input checks -------------------------------------------------------------------


def _check_poses(X) -> np.ndarray:
    """Validate ``X`` (..., 4, 4); return it as float, rotations projected onto SO(3) if needed."""
    try:
        X = np.asarray(X, dtype=float)
    except (TypeError, ValueError) as exc:
        raise InputError(f"Expected X as a (..., 4, 4) pose in metres, got {X!r}") from exc
    if X.ndim < 2 or X.shape[-2:] != (4, 4):
        raise InputError(f"Expected X of shape (..., 4, 4), got shape {X.shape}")
    if not np.all(np.isfinite(X)):
        bad = np.argwhere(~np.isfinite(X))[0]
        where = tuple(int(i) for i in bad)
        raise InputError(f"Expected a finite pose X, got {X[tuple(bad)]} at index {where}")
    bottom_err = np.abs(X[..., 3, :] - [0.0, 0.0, 0.0, 1.0]).max(axis=-1)
    R = X[..., :3, :3]
    x, y, z = R[..., 0], R[..., 1], R[..., 2]  # columns
    dev = np.maximum.reduce([
        np.abs(np.sum(x * x, axis=-1) - 1.0),
        np.abs(np.sum(y * y, axis=-1) - 1.0),
        np.abs(np.sum(z * z, axis=-1) - 1.0),
        np.abs(np.sum(x * y, axis=-1)),
        np.abs(np.sum(x * z, axis=-1)),
        np.abs(np.sum(y * z, axis=-1)),
    ])
    det = np.sum(np.cross(x, y) * z, axis=-1)
    worst = np.maximum(dev, np.abs(det - 1.0))
    if np.any(bottom_err > ROTATION_TOLERANCE):
        i = np.unravel_index(np.argmax(bottom_err), bottom_err.shape)
        raise InputError(f"Expected the last row of X{_idx(i)} to be [0, 0, 0, 1], got {X[i][3]}")
    if np.any(worst > ROTATION_TOLERANCE):
        i = np.unravel_index(np.argmax(worst), worst.shape)
        raise InputError(
            f"Expected the rotation block of X{_idx(i)} to be a rotation (|R^T R - I| and "
            f"|det R - 1| <= {ROTATION_TOLERANCE:g}), got a deviation of {float(worst[i]):.3g}"
        )
    sloppy = worst > _ORTHO_EXACT
    if np.any(sloppy):
        X = X.copy()
        U, _, Vt = np.linalg.svd(X[sloppy][:, :3, :3])
        X[sloppy, :3, :3] = U @ Vt
        X[..., 3, :] = [0.0, 0.0, 0.0, 1.0]
    return X


def _idx(i) -> str:
    return "" if i == () else f"[{', '.join(str(int(v)) for v in i)}]"


# --- the vectorized solver ------------------------------------------------------------


def _solve_chunk(c: _Consts, X: np.ndarray, th_ref, pos_tol: float, rot_tol: float):
    """Solve ``n`` TCP poses X (n, 4, 4); returns q (n, 8, 6), errors, distances, centres."""
    n = X.shape[0]
    # End-frame rotation R = R_BT R_TE and wrist centre C = p_T − R w.
    if c.identity_TE:
        R = X[:, :3, :3]
    else:
        R = X[:, :3, :3] @ c.R_TE
    R = np.ascontiguousarray(R.reshape(n, 9).T)  # rows r00 r01 r02 r10 ... r22
    pT = X[:, :3, 3]
    w0, w1, w2 = c.w
    Cx = pT[:, 0] - (R[0] * w0 + R[1] * w1 + R[2] * w2)
    Cy = pT[:, 1] - (R[3] * w0 + R[4] * w1 + R[5] * w2)
    Cz = pT[:, 2] - (R[6] * w0 + R[7] * w1 + R[8] * w2)

    # Shoulder: two branches θ1 = atan2(Cy, Cx) − atan2(b, ±n).
    rho2 = Cx * Cx + Cy * Cy
    n2 = rho2 - c.b * c.b
    nn = np.sqrt(np.maximum(n2, 0.0))
    # Outside the cylinder of radius |b| around axis 1 (beyond rounding): unreachable.
    sh_exists = n2 >= -2.0 * abs(c.b) * SHOULDER_TOL
    base = np.arctan2(Cy, Cx)
    free = rho2 < SHOULDER_TOL * SHOULDER_TOL
    if np.any(free):
        base = np.where(free, 0.0 if th_ref is None else th_ref[:, 0], base)
    t1 = np.empty((n, 4))
    x = np.empty((n, 4))
    t1f = base - np.arctan2(c.b, nn)
    t1b = base - np.arctan2(c.b, -nn)
    t1[:, 0] = t1f
    t1[:, 1] = t1f
    t1[:, 2] = t1b
    t1[:, 3] = t1b
    x[:, 0] = nn - c.a1
    x[:, 1] = x[:, 0]
    x[:, 2] = -nn - c.a1
    x[:, 3] = x[:, 2]
    z = (Cz - c.c1)[:, None]

    # Elbow: law of cosines in the arm plane.
    D = (x * x + z * z - (c.c2 * c.c2 + c.k2)) / (2.0 * c.c2 * c.k)
    arm_exists = (np.abs(D) <= 1.0 + ELBOW_TOL) & sh_exists[:, None]
    np.clip(D, -1.0, 1.0, out=D)
    sphi = np.sqrt(1.0 - D * D)
    sphi[:, 1] *= -1.0  # front, elbow down
    sphi[:, 2] *= -1.0  # back, elbow up
    phi = np.arctan2(sphi, D)
    t3 = phi - c.psi3
    t2 = np.arctan2(x, z) - np.arctan2(c.k * sphi, c.c2 + c.k * D)

    # Wrist: R_ce = Ry(−θ23) Rz(−θ1) R, read as Rz(θ4) Ry(θ5) Rz(θ6).
    c1, s1 = np.cos(t1), np.sin(t1)
    t23 = t2 + t3
    c23, s23 = np.cos(t23), np.sin(t23)
    r = [v[:, None] for v in R]
    u00 = c1 * r[0] + s1 * r[3]
    u02 = c1 * r[2] + s1 * r[5]
    e02 = c23 * u02 - s23 * r[8]
    e12 = c1 * r[5] - s1 * r[2]
    e22 = s23 * u02 + c23 * r[8]
    e00 = c23 * u00 - s23 * r[6]
    e10 = c1 * r[3] - s1 * r[0]
    e20 = s23 * u00 + c23 * r[6]
    h = np.hypot(e02, e12)
    t5 = np.arctan2(h, e22)
    wsing = h < WRIST_TOL
    t4 = np.arctan2(e12, e02)
    hs = np.where(wsing, 1.0, h)
    c4 = e02 / hs
    s4 = e12 / hs
    if np.any(wsing):
        ref4 = 0.0 if th_ref is None else np.broadcast_to(th_ref[:, 3:4], wsing.shape)
        t4 = np.where(wsing, ref4, t4)
        c4 = np.where(wsing, np.cos(t4), c4)
        s4 = np.where(wsing, np.sin(t4), s4)
    a = c4 * e00 + s4 * e10
    m10 = c4 * e10 - s4 * e00
    t6 = np.arctan2(m10, e22 * a - h * e20)
    # Flip: (θ4 + π, −θ5, θ6 + π); at the singularity keep θ4 and re-solve θ6.
    fs = np.where(wsing, 1.0, -1.0)
    t4f = np.where(wsing, t4, t4 + _PI)
    t6f = np.arctan2(fs * m10, fs * e22 * a + h * e20)

    theta = np.empty((n, 8, 6))
    for wr, (a4, a5, a6) in enumerate(((t4, t5, t6), (t4f, -t5, t6f))):
        sl = slice(4 * wr, 4 * wr + 4)
        theta[:, sl, 0] = t1
        theta[:, sl, 1] = t2
        theta[:, sl, 2] = t3
        theta[:, sl, 3] = a4
        theta[:, sl, 4] = a5
        theta[:, sl, 5] = a6
    exists = np.concatenate([arm_exists, arm_exists], axis=1)
    theta[~exists] = np.nan

    q = (theta + c.offsets) * c.signs
    _wrap_into_limits(q, c.robot, c.wrap_joints)
    with np.errstate(invalid="ignore"):
        within = np.all((q >= c.lo_t) & (q <= c.hi_t), axis=-1)
    if np.any(within):
        # Values a rounding error outside a limit are the limit itself.
        q[within] = np.clip(q[within], c.lo, c.hi)

    dist = np.empty((n, 8, 3))
    dist[:, :, 0] = np.tile(nn[:, None], (1, 8))
    ephi = np.minimum(np.abs(phi), _PI - np.abs(phi))
    dist[:, :4, 1] = ephi
    dist[:, 4:, 1] = ephi
    ew = np.minimum(t5, _PI - t5)
    dist[:, :4, 2] = ew
    dist[:, 4:, 2] = ew
    dist[~exists] = np.nan

    pos_err, rot_err = _fk_residual(c, q, R, Cx, Cy, Cz)
    centre = np.stack([Cx, Cy, Cz], axis=-1)
    return q, within, pos_err, rot_err, dist, centre


def _fk_residual(c: _Consts, q, R, Cx, Cy, Cz):
    """FK of every returned ``q`` (n, 8, 6) against the target: TCP position and rotation error.

    The arm (θ1..θ3) of slot ``i`` and ``i + 4`` is the same, so its part of
    the forward map is evaluated once; errors are measured in the arm frame
    (a rotation of the base-frame errors, same norms).
    """
    th = q * c.signs - c.offsets  # the FK's own angles, from the returned values
    t1 = th[:, :4, 0]
    t2 = th[:, :4, 1]
    t23 = t2 + th[:, :4, 2]
    c1, s1 = np.cos(t1), np.sin(t1)
    cb, sb = np.cos(t2), np.sin(t2)
    c23, s23 = np.cos(t23), np.sin(t23)
    cx1 = c.c2 * sb + c.c3 * s23 + c.a2 * c23 + c.a1
    cz1 = c.c2 * cb + c.c3 * c23 - c.a2 * s23 + c.c1
    # Centre error in the base frame, then in the arm frame R_0c = Rz(θ1) Ry(θ23).
    dx = cx1 * c1 - c.b * s1 - Cx[:, None]
    dy = cx1 * s1 + c.b * c1 - Cy[:, None]
    dz = cz1 - Cz[:, None]
    u = c1 * dx + s1 * dy
    ec0 = c23 * u - s23 * dz
    ec1 = c1 * dy - s1 * dx
    ec2 = s23 * u + c23 * dz
    # T = R_0cᵀ R, all nine entries.
    T = []
    for j in range(3):
        r0, r1, r2 = R[j][:, None], R[3 + j][:, None], R[6 + j][:, None]
        uj = c1 * r0 + s1 * r1
        T.append((c23 * uj - s23 * r2, c1 * r1 - s1 * r0, s23 * uj + c23 * r2))
    # T[j][i] is entry (i, j).
    t4, t5, t6 = th[:, :, 3], th[:, :, 4], th[:, :, 5]
    c4, s4 = np.cos(t4), np.sin(t4)
    c5, s5 = np.cos(t5), np.sin(t5)
    c6, s6 = np.cos(t6), np.sin(t6)
    c4c5 = c4 * c5
    s4c5 = s4 * c5
    E = (
        (c4c5 * c6 - s4 * s6, s4c5 * c6 + c4 * s6, -s5 * c6),   # column 0
        (-c4c5 * s6 - s4 * c6, c4 * c6 - s4c5 * s6, s5 * s6),   # column 1
        (c4 * s5, s4 * s5, c5),                                 # column 2
    )
    w = c.w
    rot2 = np.zeros(q.shape[:2])
    err = [np.tile(ec, (1, 2)) for ec in (ec0, ec1, ec2)]
    for j in range(3):
        for i in range(3):
            d = E[j][i] - np.tile(T[j][i], (1, 2))
            rot2 += d * d
            err[i] += d * w[j]
    pos_err = np.sqrt(err[0] ** 2 + err[1] ** 2 + err[2] ** 2)
    rot_err = np.sqrt(0.5 * rot2)
    return pos_err, rot_err


def _assemble(c: _Consts, q, within, pos_err, rot_err, dist, centre, q_ref, shape, pos_tol, rot_tol):
    with np.errstate(invalid="ignore"):
        valid = (pos_err <= pos_tol) & (rot_err <= rot_tol)
        singular = dist <= np.asarray(SINGULAR_TOL)
    feasible = valid & within
    status = np.where(valid.any(axis=-1), STATUS_OUTSIDE_LIMITS, STATUS_OUT_OF_REACH)
    status = np.where(feasible.any(axis=-1), STATUS_OK, status).astype(np.int8)
    return IKSolutions(
        q=q.reshape(shape + (8, 6)),
        valid=valid.reshape(shape + (8,)),
        within_limits=within.reshape(shape + (8,)),
        singular=singular.reshape(shape + (8, 3)),
        singularity_distance=dist.reshape(shape + (8, 3)),
        position_error=pos_err.reshape(shape + (8,)),
        rotation_error=rot_err.reshape(shape + (8,)),
        status=status.reshape(shape),
        wrist_centre=centre.reshape(shape + (3,)),
        q_ref=q_ref,
        robot=c.robot,
        position_tol=pos_tol,
        rotation_tol=rot_tol,
    )


def _ik_batch(c: _Consts, X: np.ndarray, q_ref, pos_tol, rot_tol) -> IKSolutions:
    shape = X.shape[:-2]
    Xf = X.reshape(-1, 4, 4)
    n = Xf.shape[0]
    th_ref = None
    if q_ref is not None:
        th_ref = np.broadcast_to(q_ref * c.signs - c.offsets, shape + (6,)).reshape(n, 6)
    q = np.empty((n, 8, 6))
    within = np.empty((n, 8), dtype=bool)
    pos_err = np.empty((n, 8))
    rot_err = np.empty((n, 8))
    dist = np.empty((n, 8, 3))
    centre = np.empty((n, 3))
    with np.errstate(invalid="ignore", divide="ignore"):
        for s in range(0, n, _CHUNK):
            e = min(s + _CHUNK, n)
            out = _solve_chunk(c, Xf[s:e], None if th_ref is None else th_ref[s:e], pos_tol, rot_tol)
            q[s:e], within[s:e], pos_err[s:e], rot_err[s:e], dist[s:e], centre[s:e] = out
    return _assemble(c, q, within, pos_err, rot_err, dist, centre, q_ref, shape, pos_tol, rot_tol)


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


def ik(robot: Robot, X, q_ref=None, *, position_tol: float = 1e-9, rotation_tol: float = 1e-9) -> IKSolutions:
    """Every closed-form inverse kinematics solution of an OPW robot.

    Parameters
    ----------
    robot : Robot
        A robot of the ortho-parallel spherical-wrist family (``robot.opw`` set).
    X : array_like, shape (..., 4, 4)
        TCP pose in the robot base frame, exactly as :func:`drake6r.fk` returns
        it (the flange when the robot has no tool), metres.  The rotation block
        must be orthonormal to within ``ROTATION_TOLERANCE`` (1e-6); deviations
        above 1e-12 are projected onto the nearest rotation first.
    q_ref : array_like, shape (6,) or (..., 6), optional
        Reference configuration, rad: at a wrist singularity θ4 is taken from it
        and at a shoulder singularity θ1 (else 0); the default of
        :meth:`IKSolutions.nearest`.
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
    c = _consts(robot)
    if q_ref is not None:
        from drake6r.transforms import check_joints

        q_ref = check_joints(q_ref, name="q_ref")
    X = _check_poses(X)
    if q_ref is not None:
        try:
            np.broadcast_shapes(q_ref.shape[:-1], X.shape[:-2])
        except ValueError as exc:
            raise InputError(
                f"Expected q_ref of shape (6,) or {X.shape[:-2] + (6,)} to match the poses, got {q_ref.shape}"
            ) from exc
    return _ik_batch(c, X, q_ref, position_tol, rotation_tol)
