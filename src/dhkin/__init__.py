"""dhkin: geometric Jacobians and kinematic singularities of serial arms.

The package follows the book: the description of an arm (:mod:`dhkin.model`: the exact
expression grammar of robot files, the DH table and its one numeric chain form), rigid-body
maths (:mod:`dhkin.spatial`), forward kinematics (:mod:`dhkin.kinematics`), the geometric
Jacobian (:mod:`dhkin.jacobian`), the :class:`Robot` that carries them (:mod:`dhkin.robot`),
then singularities, inverse kinematics, redundancy and figures. Every function of the
functional layer takes a :class:`DHTable` (a :class:`Robot` is one); the named tolerances of
all comparisons are in :mod:`dhkin.tolerances`.

Conventions used throughout: joint angles in radians (degrees only on the command line and
figure axes, always labelled), lengths in metres, Jacobian rows ``[v; omega]`` in the base
frame, and the DH convention (standard or modified) stated in every robot file.
"""

from .model import DHTable
from .robot import (
    Joint,
    Robot,
    RobotFileError,
    load_robot,
    modified_from_standard,
    robot_from_dict,
    shipped_robots,
)

__all__ = ["DHTable", "Joint", "Robot", "RobotFileError", "load_robot", "modified_from_standard",
           "robot_from_dict", "shipped_robots"]
__version__ = "0.1.0"

_SUBMODULES = ("tolerances", "model", "spatial", "kinematics", "jacobian", "robot",
               "singularities", "measures", "statics", "zerosets", "ik", "redundancy", "viz",
               "book", "cli")


def __getattr__(name: str):
    """Load a submodule on first use (``dhkin.ik.solve`` works after ``import dhkin``)."""
    if name in _SUBMODULES:
        import importlib

        return importlib.import_module(f"{__name__}.{name}")
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
