"""Roll/pitch/yaw: the paper's formulas against Drake's RollPitchYaw."""

import numpy as np
import pytest
from pydrake.math import RollPitchYaw, RotationMatrix

from drake6r import rpy, rpy_to_rotation
from drake6r.errors import InputError


def _random_rotations(rng, n):
    # Uniform on SO(3) via unit quaternions.
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    w, x, y, z = q.T
    return np.stack(
        [
            1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
            2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
            2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y),
        ],
        axis=-1,
    ).reshape(n, 3, 3)


def _near_gimbal_lock(rng, n):
    # Pitch within 1e-3 .. 1e-7 rad of ±90°, any roll and yaw.
    sign = rng.choice([-1.0, 1.0], size=n)
    pitch = sign * (np.pi / 2 - 10.0 ** rng.uniform(-7, -3, size=n))
    angles = np.stack([rng.uniform(-np.pi, np.pi, n), pitch, rng.uniform(-np.pi, np.pi, n)], axis=-1)
    return np.stack([RotationMatrix(RollPitchYaw(a)).matrix() for a in angles])


def test_rpy_equals_drake_on_random_rotations():
    rng = np.random.default_rng(7)
    R = np.concatenate([_random_rotations(rng, 9000), _near_gimbal_lock(rng, 1000)])
    ours = rpy(R)
    drake = np.array([RollPitchYaw(RotationMatrix(Ri)).vector() for Ri in R])
    # Roll and yaw lose conditioning as 1 / cos(pitch) near gimbal lock.
    scale = 1.0 / np.maximum(np.cos(drake[:, 1]), 1e-12)
    err = np.abs(np.angle(np.exp(1j * (ours - drake))))
    assert np.all(err[:, 1] < 1e-12)
    assert np.all(err[:, [0, 2]] < 1e-13 * scale[:, None] + 1e-12)
    # And the angles rebuild the rotation, also at gimbal lock.
    np.testing.assert_allclose(rpy_to_rotation(ours), R, atol=1e-12)


def test_rpy_exactly_at_gimbal_lock_rebuilds_rotation():
    for pitch in (np.pi / 2, -np.pi / 2):
        R = RotationMatrix(RollPitchYaw(0.3, pitch, -1.1)).matrix()
        np.testing.assert_allclose(rpy_to_rotation(rpy(R)), R, atol=1e-12)
        assert abs(rpy(R)[1] - pitch) < 1e-7


def test_rpy_to_rotation_equals_drake():
    rng = np.random.default_rng(3)
    angles = rng.uniform([-np.pi, -np.pi / 2, -np.pi], [np.pi, np.pi / 2, np.pi], size=(1000, 3))
    drake = np.stack([RotationMatrix(RollPitchYaw(a)).matrix() for a in angles])
    np.testing.assert_allclose(rpy_to_rotation(angles), drake, atol=1e-14)


def test_hand_worked_rpy():
    # Flange pointing down (Rx 180°): roll π, pitch 0, yaw 0.
    np.testing.assert_allclose(np.abs(rpy(np.diag([1.0, -1.0, -1.0]))), [np.pi, 0, 0], atol=1e-15)
    # A pure 30° yaw.
    c, s = np.cos(np.pi / 6), np.sin(np.pi / 6)
    np.testing.assert_allclose(rpy(np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])), [0, 0, np.pi / 6])


def test_batched_rpy_equals_loop():
    R = _random_rotations(np.random.default_rng(5), 24).reshape(2, 3, 4, 3, 3)
    out = rpy(R)
    for idx in np.ndindex(2, 3, 4):
        np.testing.assert_array_equal(out[idx], rpy(R[idx]))


def test_rpy_rejects_bad_shape():
    with pytest.raises(InputError, match=r"\(\.\.\., 3, 3\) or pose \(\.\.\., 4, 4\), got shape \(3, 4\)"):
        rpy(np.zeros((3, 4)))
    with pytest.raises(InputError, match="roll, pitch, yaw"):
        rpy_to_rotation([1.0, 2.0])
