"""Shared fixtures: every bundled robot model, and seeded generators."""

import numpy as np
import pytest

import drake6r

MODEL_NAMES = drake6r.list_models()


@pytest.fixture(scope="session", params=MODEL_NAMES)
def robot(request):
    """Each bundled robot model in turn."""
    return drake6r.load_robot(request.param)


@pytest.fixture(scope="session")
def hk6r():
    """The paper's robot, with its torch."""
    return drake6r.load_robot("hk6r")


@pytest.fixture
def rng():
    return np.random.default_rng(20261213)


def random_configurations(robot, n, rng):
    """``n`` configurations uniformly within the joint limits, shape (n, 6)."""
    return rng.uniform(robot.q_lower, robot.q_upper, size=(n, 6))
