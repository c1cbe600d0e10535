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

# The single-pose result: q (48), errors (16), distances (24), wrist centre (3), packed in one go.
_PACK91 = struct.Struct("91d").pack
_NAN = math.nan


def _fit(v: float, j: int, c: Consts):
    """A wrapped joint value outside the exact range: snap it if within ``LIMIT_TOL``,
    else shift it by turns if that fits (joints whose range leaves [-π, π)).

    Returns ``(value, inside)``, the same steps as :func:`_joint`.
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


def solve_pose(c: Consts, X: np.ndarray, q_ref, pos_tol: float, rot_tol: float):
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
    if dev > ORTHO_EXACT:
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
    floor, INV_TWO_PI = math.floor, 1.0 / TWO_PI
    atan2, cos, sin, sqrt = math.atan2, math.cos, math.sin, math.sqrt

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
    return (floats[:48].reshape(8, 6), flags[:8], flags[8:], floats[64:88].reshape(8, 3), floats[48:56],
            floats[56:64], np.array(status, dtype=np.int8), floats[88:])
