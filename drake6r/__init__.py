"""drake6r: modelling and planning for 6R industrial robots, built on Drake.

The kinematics core (``load_robot``, ``fk``, ``ik``, ``rpy``) is numpy only;
the Drake-facing parts (``build_plant``, ``drake_ik``) import pydrake when
first used, so ``import drake6r`` stays light.
"""

import logging

from drake6r.errors import Drake6rError, InputError, ModelError

# ik is imported eagerly (numpy only, cheap): the function shares its name with
# its module, and a lazy attribute would be replaced by the module the moment
# anyone ran ``from drake6r.ik import ...``.
from drake6r.ik import IKSolutions, ik
from drake6r.kinematics import fk
from drake6r.model_files import list_models, load_robot, robot_from_dict
from drake6r.robot import DHTable, JointLimits, OPWParameters, Robot, Tool
from drake6r.rpy import pose_from_xyz_rpy, rpy, rpy_to_rotation

logging.getLogger(__name__).addHandler(logging.NullHandler())

# name -> module, imported on first access (pydrake costs ~0.5 s to import).
_LAZY = {
    "build_plant": "drake6r.plant",
    "RobotPlant": "drake6r.plant",
    "drake_ik": "drake6r.numerical_ik",
}

__all__ = [
    "DHTable",
    "Drake6rError",
    "IKSolutions",
    "InputError",
    "JointLimits",
    "ModelError",
    "OPWParameters",
    "Robot",
    "Tool",
    "fk",
    "ik",
    "list_models",
    "load_robot",
    "pose_from_xyz_rpy",
    "robot_from_dict",
    "rpy",
    "rpy_to_rotation",
    *_LAZY,
]


def __getattr__(name):
    if name in _LAZY:
        import importlib

        value = getattr(importlib.import_module(_LAZY[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'drake6r' has no attribute {name!r}")
