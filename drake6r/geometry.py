"""Link shapes and inertias derived from the kinematics, in numpy.

A link is drawn (and weighed) as solid cylinders along the segments of its
outline (:attr:`drake6r.robot.KinematicChain.outline`), with the link's
radius; a link with no length (a wrist link) is a solid sphere.  The mass of
a link, from the model file, is shared among its segments by length.  The
plant bridge turns these numbers into Drake shapes and spatial inertias.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from drake6r.robot import Robot

#: Segments shorter than this (m) are ignored for shape and mass.
MIN_SEGMENT = 1e-3


@dataclass(frozen=True)
class Segment:
    """A cylinder between two points of a body frame.

    Attributes
    ----------
    start, end : ndarray, shape (3,)
        End points in the body frame, metres.
    radius : float
        Metres.
    """

    start: np.ndarray
    end: np.ndarray
    radius: float

    @property
    def length(self) -> float:
        return float(np.linalg.norm(self.end - self.start))

    @property
    def midpoint(self) -> np.ndarray:
        return 0.5 * (self.start + self.end)

    @property
    def direction(self) -> np.ndarray:
        return (self.end - self.start) / self.length


def body_segments(robot: Robot, body: int) -> list[Segment]:
    """Cylinder segments of body ``body`` (0 base, 1..6 links) in its own frame."""
    outline = robot.chain.outline[body]
    radius = float(robot.link_radii[body])
    return [
        Segment(a, b, radius)
        for a, b in zip(outline[:-1], outline[1:], strict=True)
        if np.linalg.norm(b - a) >= MIN_SEGMENT
    ]


def cylinder_rotation(direction) -> np.ndarray:
    """A rotation (3, 3) taking the z axis to the unit vector ``direction``."""
    z = np.asarray(direction, dtype=float)
    z = z / np.linalg.norm(z)
    helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


def solid_cylinder_inertia(mass: float, radius: float, length: float) -> np.ndarray:
    """Central inertia (3, 3) of a solid cylinder along z, kg·m²."""
    ixx = mass * (3.0 * radius**2 + length**2) / 12.0
    return np.diag([ixx, ixx, 0.5 * mass * radius**2])


def link_inertia(robot: Robot, body: int) -> tuple[float, np.ndarray, np.ndarray]:
    """Mass, centre of mass and central inertia of link ``body`` (1..6).

    Returns
    -------
    mass : float
        kg, from the model file.
    p_BoBcm : ndarray, shape (3,)
        Centre of mass in the body frame, metres.
    I_Bcm : ndarray, shape (3, 3)
        Rotational inertia about the centre of mass, body-frame axes, kg·m².
    """
    mass = float(robot.link_masses[body - 1])
    segments = body_segments(robot, body)
    radius = float(robot.link_radii[body])
    if not segments:
        return mass, np.zeros(3), np.eye(3) * 0.4 * mass * radius**2
    lengths = np.array([s.length for s in segments])
    masses = mass * lengths / lengths.sum()
    com = sum(m * s.midpoint for m, s in zip(masses, segments, strict=True)) / mass
    inertia = np.zeros((3, 3))
    for m, s in zip(masses, segments, strict=True):
        R = cylinder_rotation(s.direction)
        d = s.midpoint - com
        # Parallel-axis theorem: shift each segment's central inertia to the link COM.
        inertia += R @ solid_cylinder_inertia(m, radius, s.length) @ R.T + m * (
            (d @ d) * np.eye(3) - np.outer(d, d)
        )
    return mass, com, inertia
