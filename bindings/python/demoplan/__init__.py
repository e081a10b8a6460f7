"""demoplan: human assembly demonstrations to robot motion (Python binding).

A binding of the demoplan C library through cffi, its declarations generated from
demoplan.h (_cdecl.py): demonstrations and key poses, meshes and scenes, object
planning, robots (FK, IK, collision, timing) and their trajectories, marker detection,
tracking, capture and rig calibration; task files run as one job (:func:`run_task`). The library is found through the
``DEMOPLAN_LIBRARY`` environment variable, else the install location (see
:mod:`demoplan._loader`). numpy arrays are accepted everywhere numbers are, and
arrays are returned when numpy is importable; without numpy, plain lists.

Every failure raises :class:`DemoplanError` with ``.status`` (int), ``.name``
(``"DP_ERR_..."``) and ``.message`` (the library's ``dp_last_error()``).

Example::

    import demoplan
    with demoplan.Demo.load_csv("demo.csv") as demo:
        ranking = demoplan.rank(demo, coordinate="auto", fit="poly:7")
        for kp in ranking.top(5):
            print(kp.rank, kp.index, kp.t, kp.derivative)
"""

try:
    import _cffi_backend  # noqa: F401  (all the binding needs of cffi at run time)
except ImportError as _e:
    raise ImportError("demoplan needs cffi's backend (_cffi_backend): on Debian apt install "
                      "python3-cffi-backend, elsewhere pip install cffi (%s)" % _e)

from ._rank_def import FIT_POLYNOMIAL, FIT_SPLINE, coordinate_from_name
from .demo import DEFAULT_RATE_HZ, Demo
from .errors import DemoplanError, Status, status_name
from .log import LOG_DEBUG, LOG_ERROR, LOG_INFO, LOG_WARNING, log_to_logging, set_log_callback
from .mesh import UP_AXIS_CONVERT, UP_AXIS_KEEP, Mesh
from .plan import Path, plan_object, plan_params, planner_names
from .poses import (IDENTITY, compose, inverse, matrix_to_pose, pose_from_xyz_rpy,
                    pose_to_matrix, quat_to_rpy, relative, rpy_to_quat)
from .ranking import (COORD_ANGLE, COORD_AUTO, COORD_PITCH, COORD_ROLL, COORD_X, COORD_Y,
                      COORD_YAW, COORD_Z, KeyPose, Ranking, coordinate_name, rank)
from .scene import AXES, FRAMES, Contact, Obstacle, Scene
from .robot import IkResult, JointInfo, Robot, RobotContact
from .trajectory import Trajectory, plan_robot
from .task import Task, TaskResult, run_task
from .vision import (CameraCalibration, Marker, ObjectPose, Tracker, calibrate_rig, capture,
                     detect_markers)
from . import _arrays
from ._defs import default_options
from .version import (HEADER_VERSION, clear_error, last_error, library_path, status_string,
                      version_number, version_string, version_tuple)



def __getattr__(name):
    # HAVE_NUMPY (True when numpy is importable: outputs are then numpy arrays) is
    # computed when first asked for: it imports numpy, which import demoplan does not.
    if name == "HAVE_NUMPY":
        return _arrays.HAVE_NUMPY
    raise AttributeError("module %r has no attribute %r" % (__name__, name))


#: Version of this Python package: the header's it was generated from (one source).
__version__ = "%d.%d.%d" % HEADER_VERSION

__all__ = [
    "HAVE_NUMPY", "DemoplanError", "Status", "status_name", "status_string",
    "version_number", "version_string", "version_tuple", "HEADER_VERSION", "library_path",
    "last_error", "clear_error",
    "set_log_callback", "log_to_logging", "LOG_DEBUG", "LOG_INFO", "LOG_WARNING", "LOG_ERROR",
    "IDENTITY", "rpy_to_quat", "quat_to_rpy", "pose_to_matrix", "matrix_to_pose", "compose",
    "inverse", "relative", "pose_from_xyz_rpy",
    "Demo", "DEFAULT_RATE_HZ",
    "rank", "Ranking", "KeyPose", "coordinate_name", "coordinate_from_name",
    "COORD_AUTO", "COORD_X", "COORD_Y", "COORD_Z", "COORD_ROLL", "COORD_PITCH", "COORD_YAW",
    "COORD_ANGLE", "FIT_POLYNOMIAL", "FIT_SPLINE",
    "Mesh", "UP_AXIS_KEEP", "UP_AXIS_CONVERT",
    "Scene", "Contact", "Obstacle",
    "plan_object", "Path", "planner_names", "plan_params", "AXES", "FRAMES",
    "Robot", "JointInfo", "IkResult", "RobotContact", "Trajectory", "plan_robot",
    "detect_markers", "Marker", "Tracker", "ObjectPose", "capture", "calibrate_rig",
    "CameraCalibration", "default_options", "Task", "TaskResult", "run_task",
]
