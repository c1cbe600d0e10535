"""Closed-form IK of one pose in plain Python floats: the single-pose path of :func:`drake6r.ik`.

numpy costs about a microsecond per call, so a (4, 4) pose is solved with
:mod:`math` on Python floats, step by step the formulas of
:mod:`drake6r.ik_batch`; the two must agree (tests/test_ik.py checks it).
"""

from __future__ import annotations

import math
import struct

import numpy as np

from drake6r.ik_constants import (
    ELBOW_TOL,
    ORTHO_EXACT,
    PI,
    SHOULDER_TOL,
    STATUS_OK,
    STATUS_OUT_OF_REACH,
    STATUS_OUTSIDE_LIMITS,
    TWO_PI,
    WRIST_TOL,
    Consts,
)

# The single-pose result packed in one go: 8 slot records of 11 floats (q1..q6, position
# and rotation error, 3 singularity distances), the wrist centre (3), 8 × (valid, within).
_PACK = struct.Struct("91d16?").pack
_F8, _BOOL = np.dtype(np.float64), np.dtype(np.bool_)
_NAN_ARMS = (math.nan,) * 22  # the records of the two elbows of a missing shoulder
_NO_ARMS = (False,) * 4
_SQRT_HALF = math.sqrt(0.5)


def _fit(v: float, j: int, c: Consts):
    """A wrapped joint value outside the exact range: snap it if within ``LIMIT_TOL``,
    else shift it by turns if that fits (joints whose range leaves [-π, π)).

    Returns ``(value, inside)``, the same steps as ``drake6r.ik_batch._joint``.
    """
    lo_t, hi_t = c.lo_tl[j], c.hi_tl[j]
    if not lo_t <= v <= hi_t and j in c.wrap_joints:
        if v < lo_t:
            vv = v + TWO_PI * math.ceil((lo_t - v) * (1.0 / TWO_PI))
        else:
            vv = v + TWO_PI * math.floor((hi_t - v) * (1.0 / TWO_PI))
        if lo_t <= vv <= hi_t:
            v = vv
    if lo_t <= v <= hi_t:
        lo, hi = c.lo_l[j], c.hi_l[j]
        return (lo if v < lo else hi if v > hi else v), True
    return v, False


def _fit_wrist(q4: float, q5: float, q6: float, ok_arm: bool, c: Consts):
    """Wrist joint values of which one lies outside its exact range: :func:`_fit` each.

    Returns ``(q4, q5, q6, inside)``, ``inside`` for the whole solution.
    """
    inside = ok_arm
    if not c.lo_l[3] <= q4 <= c.hi_l[3]:
        q4, ok = _fit(q4, 3, c)
        inside = inside and ok
    if not c.lo_l[4] <= q5 <= c.hi_l[4]:
        q5, ok = _fit(q5, 4, c)
        inside = inside and ok
    if not c.lo_l[5] <= q6 <= c.hi_l[5]:
        q6, ok = _fit(q6, 5, c)
        inside = inside and ok
    return q4, q5, q6, inside


def solve_pose(c: Consts, X: np.ndarray, q_ref, pos_tol: float, rot_tol: float):
    """Every solution of one TCP pose X (4, 4) in plain floats: the formulas of the batch path.

    Each of the 8 slots is checked by the forward kinematics of its returned
    joint values: the arm (θ1..θ3) once per arm branch, the wrist rotation
    R_ce(θ4, θ5, θ6) per slot.

    Returns
    -------
    tuple or None
        The fields of :class:`drake6r.ik.IKSolutions` from ``q`` to
        ``wrist_centre``; None when the pose needs the general path
        (non-finite entries, a rotation to project or to reject), which raises
        or repairs.
    """
    (r00, r01, r02, px), (r10, r11, r12, py), (r20, r21, r22, pz), (l0, l1, l2, l3) = X.tolist()
    if not math.isfinite(r00 + r01 + r02 + px + r10 + r11 + r12 + py + r20 + r21 + r22 + pz):
        return None
    if l0 != 0.0 or l1 != 0.0 or l2 != 0.0 or l3 != 1.0:
        return None
    # |RᵀR − I| and |det R − 1| within ORTHO_EXACT, entry by entry (as the batch check).
    e = ORTHO_EXACT
    if not (-e <= r00 * r00 + r10 * r10 + r20 * r20 - 1.0 <= e
            and -e <= r01 * r01 + r11 * r11 + r21 * r21 - 1.0 <= e
            and -e <= r02 * r02 + r12 * r12 + r22 * r22 - 1.0 <= e
            and -e <= r00 * r01 + r10 * r11 + r20 * r21 <= e
            and -e <= r00 * r02 + r10 * r12 + r20 * r22 <= e
            and -e <= r01 * r02 + r11 * r12 + r21 * r22 <= e
            and -e <= (r10 * r21 - r20 * r11) * r02 + (r20 * r01 - r00 * r21) * r12
            + (r00 * r11 - r10 * r01) * r22 - 1.0 <= e):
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

    (a1, b, c1p, c2, c3, a2, k, psi3, o0, o1, o2, o3, o4, o5, g0, g1, g2, g3, g4, g5,
     l0, l1, l2, l3, l4, l5, h0, h1, h2, h3, h4, h5) = c.scalars
    floor, pi, tau, inv_tau = math.floor, PI, TWO_PI, 1.0 / TWO_PI
    atan2, cos, sin, sqrt, dist, hypot = math.atan2, math.cos, math.sin, math.sqrt, math.dist, math.hypot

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
    axial = c.w_axial

    # One record per slot, no-flip slots 0..3 in `rec`, flip slots 4..7 in `rec_f`:
    # q1..q6, position error, rotation error, singularity distances (3); flags (valid, within).
    rec, rec_f, flags, flags_f = [], [], [], []
    any_valid = any_ok = False
    for sh in (0, 1):
        xs = nn if sh == 0 else -nn
        t1 = base - atan2(b, xs)
        x = xs - a1
        D = (x * x + z * z - cck) / denom
        if not sh_exists or abs(D) > 1.0 + ELBOW_TOL:
            rec += _NAN_ARMS
            rec_f += _NAN_ARMS
            flags += _NO_ARMS
            flags_f += _NO_ARMS
            continue
        D = 1.0 if D > 1.0 else -1.0 if D < -1.0 else D
        sp = sqrt(1.0 - D * D)
        ct1, st1 = cos(t1), sin(t1)
        axz = atan2(x, z)
        # Arm rotation applied to the target: rows of Rz(−θ1) R (the third is R's own).
        u00, u02 = ct1 * r00 + st1 * r10, ct1 * r02 + st1 * r12
        e10, e12 = ct1 * r10 - st1 * r00, ct1 * r12 - st1 * r02
        # Joint 1 value and its FK trig, shared by both elbows and wrists.
        q1 = (t1 + o0) * g0
        if not -pi <= q1 < pi:
            q1 -= tau * floor((q1 + pi) * inv_tau)
        ok1 = l0 <= q1 <= h0
        if not ok1:
            q1, ok1 = _fit(q1, 0, c)
        f1 = g0 * q1 - o0
        fc1, fs1 = cos(f1), sin(f1)
        # FK check: the target centre and Rz(−θ1) R of the returned θ1 in the shoulder frame
        # (rows 0 and 1; row 2 is R's own).
        Cu = fc1 * Cx + fs1 * Cy
        ey_sh = b - (fc1 * Cy - fs1 * Cx)
        v00, v01, v02 = fc1 * r00 + fs1 * r10, fc1 * r01 + fs1 * r11, fc1 * r02 + fs1 * r12
        T10, T11, T12 = fc1 * r10 - fs1 * r00, fc1 * r11 - fs1 * r01, fc1 * r12 - fs1 * r02
        # Elbow angle φ (sin φ = ±sp) and θ2 = atan2(x, z) − atan2(k sin φ, c2 + k cos φ):
        # atan2 is odd in y, bit for bit, so the other elbow's values are the negated ones.
        ph = atan2(sp, D)
        ephi = ph if ph < pi - ph else pi - ph
        on_axis_2 = not x * x + z * z > 1e-24  # (c2 = k, folded): θ2 is free
        beta = atan2(k * sp, c2 + k * D)
        for el in (0, 1):
            up = sh == el
            t3 = (ph if up else -ph) - psi3
            if on_axis_2:
                t2 = 0.0 if q_ref is None else g1 * float(q_ref[1]) - o1
            else:
                t2 = axz - beta if up else axz + beta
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
                t4f, t6f = t4 + pi, t6 + pi
            ew = t5 if t5 < pi - t5 else pi - t5

            # Joint values 2, 3 and the arm's FK (shared by both wrist slots).
            q2 = (t2 + o1) * g1
            if not -pi <= q2 < pi:
                q2 -= tau * floor((q2 + pi) * inv_tau)
            q3 = (t3 + o2) * g2
            if not -pi <= q3 < pi:
                q3 -= tau * floor((q3 + pi) * inv_tau)
            if l1 <= q2 <= h1 and l2 <= q3 <= h2:
                ok_arm = ok1
            else:
                q2, ok2 = _fit(q2, 1, c) if not l1 <= q2 <= h1 else (q2, True)
                q3, ok3 = _fit(q3, 2, c) if not l2 <= q3 <= h2 else (q3, True)
                ok_arm = ok1 and ok2 and ok3
            f2 = g1 * q2 - o1
            g23 = f2 + (g2 * q3 - o2)
            fcb, fsb = cos(f2), sin(f2)
            fc23, fs23 = cos(g23), sin(g23)
            # Wrist-centre error in the shoulder frame (x: cx, y: b, z), then in the forearm frame.
            dx = c2 * fsb + c3 * fs23 + a2 * fc23 + a1 - Cu
            dz = c2 * fcb + c3 * fc23 - a2 * fs23 - z
            ex0 = fc23 * dx - fs23 * dz
            ey0 = ey_sh
            ez0 = fs23 * dx + fc23 * dz
            # T = R_0cᵀ R = Ry(−θ23) Rz(−θ1) R of the returned arm angles, what R_ce of the
            # wrist must equal, column-major with T01 and T20 negated (as written below).
            T00, T01, T02 = fc23 * v00 - fs23 * r20, fc23 * v01 - fs23 * r21, fc23 * v02 - fs23 * r22
            T20, T21, T22 = fs23 * v00 + fc23 * r20, fs23 * v01 + fc23 * r21, fs23 * v02 + fc23 * r22
            T = (T00, T10, -T20, -T01, T11, T21, T02, T12, T22)
            # TCP error = centre error + (R_ce − T) w: move the centre error by −T w once.
            if axial:
                ex0 -= T02 * w2
                ey0 -= T12 * w2
                ez0 -= T22 * w2
            else:
                ex0 -= T00 * w0 + T01 * w1 + T02 * w2
                ey0 -= T10 * w0 + T11 * w1 + T12 * w2
                ez0 -= T20 * w0 + T21 * w1 + T22 * w2

            # The two wrist slots: joint values, then the FK of the wrist against T, the
            # rotation error as ‖R_ce − T‖_F / √2 by math.dist.  Written out twice rather
            # than looped: a loop over tuples costs more than the arithmetic here.  The
            # flip's θ5 trig is the no-flip's, negated, when its returned value is bit for
            # bit the negated one (cos is even, sin odd).
            q4 = (t4 + o3) * g3
            if not -pi <= q4 < pi:
                q4 -= tau * floor((q4 + pi) * inv_tau)
            q5 = (t5 + o4) * g4
            if not -pi <= q5 < pi:
                q5 -= tau * floor((q5 + pi) * inv_tau)
            q6 = (t6 + o5) * g5
            if not -pi <= q6 < pi:
                q6 -= tau * floor((q6 + pi) * inv_tau)
            if l3 <= q4 <= h3 and l4 <= q5 <= h4 and l5 <= q6 <= h5:
                inside = ok_arm
            else:
                q4, q5, q6, inside = _fit_wrist(q4, q5, q6, ok_arm, c)
            f4, f5, f6 = g3 * q4 - o3, g4 * q5 - o4, g5 * q6 - o5
            c4, s4, c5, s5, c6, s6 = cos(f4), sin(f4), cos(f5), sin(f5), cos(f6), sin(f6)
            c4c5, s4c5 = c4 * c5, s4 * c5
            E02, E12 = c4 * s5, s4 * s5
            if axial:
                perr = hypot(ex0 + E02 * w2, ey0 + E12 * w2, ez0 + c5 * w2)
                rerr = _SQRT_HALF * dist((c4c5 * c6 - s4 * s6, s4c5 * c6 + c4 * s6, s5 * c6,
                                          c4c5 * s6 + s4 * c6, c4 * c6 - s4c5 * s6, s5 * s6, E02, E12, c5), T)
            else:  # R_ce entries, E01 and E20 negated (n01, n20) as in T
                E00, E10, E11 = c4c5 * c6 - s4 * s6, s4c5 * c6 + c4 * s6, c4 * c6 - s4c5 * s6
                n01, n20, E21 = c4c5 * s6 + s4 * c6, s5 * c6, s5 * s6
                perr = hypot(ex0 + E00 * w0 - n01 * w1 + E02 * w2, ey0 + E10 * w0 + E11 * w1 + E12 * w2,
                             ez0 - n20 * w0 + E21 * w1 + c5 * w2)
                rerr = _SQRT_HALF * dist((E00, E10, n20, n01, E11, E21, E02, E12, c5), T)
            valid = perr <= pos_tol and rerr <= rot_tol
            if valid:
                any_valid = True
                if inside:
                    any_ok = True
            rec += (q1, q2, q3, q4, q5, q6, perr, rerr, nn, ephi, ew)
            flags += (valid, inside)

            q4 = (t4f + o3) * g3
            if not -pi <= q4 < pi:
                q4 -= tau * floor((q4 + pi) * inv_tau)
            q5f = (o4 - t5) * g4
            if not -pi <= q5f < pi:
                q5f -= tau * floor((q5f + pi) * inv_tau)
            q6 = (t6f + o5) * g5
            if not -pi <= q6 < pi:
                q6 -= tau * floor((q6 + pi) * inv_tau)
            if l3 <= q4 <= h3 and l4 <= q5f <= h4 and l5 <= q6 <= h5:
                inside = ok_arm
            else:
                q4, q5f, q6, inside = _fit_wrist(q4, q5f, q6, ok_arm, c)
            f4, f5f, f6 = g3 * q4 - o3, g4 * q5f - o4, g5 * q6 - o5
            if f5f == -f5:
                s5 = -s5
            else:
                c5, s5 = cos(f5f), sin(f5f)
            c4, s4, c6, s6 = cos(f4), sin(f4), cos(f6), sin(f6)
            c4c5, s4c5 = c4 * c5, s4 * c5
            E02, E12 = c4 * s5, s4 * s5
            if axial:
                perr = hypot(ex0 + E02 * w2, ey0 + E12 * w2, ez0 + c5 * w2)
                rerr = _SQRT_HALF * dist((c4c5 * c6 - s4 * s6, s4c5 * c6 + c4 * s6, s5 * c6,
                                          c4c5 * s6 + s4 * c6, c4 * c6 - s4c5 * s6, s5 * s6, E02, E12, c5), T)
            else:  # R_ce entries, E01 and E20 negated (n01, n20) as in T
                E00, E10, E11 = c4c5 * c6 - s4 * s6, s4c5 * c6 + c4 * s6, c4 * c6 - s4c5 * s6
                n01, n20, E21 = c4c5 * s6 + s4 * c6, s5 * c6, s5 * s6
                perr = hypot(ex0 + E00 * w0 - n01 * w1 + E02 * w2, ey0 + E10 * w0 + E11 * w1 + E12 * w2,
                             ez0 - n20 * w0 + E21 * w1 + c5 * w2)
                rerr = _SQRT_HALF * dist((E00, E10, n20, n01, E11, E21, E02, E12, c5), T)
            valid = perr <= pos_tol and rerr <= rot_tol
            if valid:
                any_valid = True
                if inside:
                    any_ok = True
            rec_f += (q1, q2, q3, q4, q5f, q6, perr, rerr, nn, ephi, ew)
            flags_f += (valid, inside)

    status = STATUS_OK if any_ok else STATUS_OUTSIDE_LIMITS if any_valid else STATUS_OUT_OF_REACH
    buf = bytearray(_PACK(*rec, *rec_f, Cx, Cy, Cz, *flags, *flags_f))
    table = np.frombuffer(buf, _F8, 91)
    slots = table[:88].reshape(8, 11)
    masks = np.frombuffer(buf, _BOOL, 16, 728).reshape(8, 2)
    return (slots[:, :6], masks[:, 0], masks[:, 1], slots[:, 8:], slots[:, 6], slots[:, 7],
            np.array(status, dtype=np.int8), table[88:])
