"""Pose helpers: RPY, quaternions, 4x4 matrices, composition.

A pose is 7 numbers x, y, z, qw, qx, qy, qz (metres, unit quaternion); RPY means
R = Rz(yaw) Ry(pitch) Rx(roll). Inputs may be numpy arrays or sequences; results are
numpy arrays when numpy is importable, lists otherwise. Bad input (None, NaN, a
non-unit quaternion, a matrix that is not a rotation) raises DemoplanError with the
library's status and message.
"""

from ._arrays import OutDoubles, doubles_in, numpy
from ._lib import lib
from .errors import DemoplanError, Status, argument_error

IDENTITY = (0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0)


def rpy_to_quat(rpy):
    """Roll, pitch, yaw (rad) to a unit quaternion (qw, qx, qy, qz)."""
    out = OutDoubles(4)
    lib.dp_rpy_to_quat(doubles_in(rpy, (3,), "rpy").ptr, out.ptr)
    return out.value()


def quat_to_rpy(quat_wxyz):
    """Unit quaternion (qw, qx, qy, qz) to roll, pitch, yaw (rad).

    Roll and yaw are in [-pi, pi], pitch in [-pi/2, pi/2]; at gimbal lock roll is 0.
    """
    out = OutDoubles(3)
    lib.dp_quat_to_rpy(doubles_in(quat_wxyz, (4,), "quat_wxyz").ptr, out.ptr)
    return out.value()


def pose_to_matrix(pose):
    """Pose to a 4x4 homogeneous matrix (numpy (4, 4), or 4 lists of 4)."""
    out = OutDoubles(4, 4)
    lib.dp_pose_to_matrix(doubles_in(pose, (7,), "pose").ptr, out.ptr)
    return out.value()


def _matrix_in(matrix):
    if matrix is None:
        return doubles_in(None, (16,), "matrix")
    for shape in ((4, 4), (16,)):
        try:
            return doubles_in(matrix, shape, "matrix")
        except DemoplanError:
            pass
    raise argument_error("matrix: expected a 4x4 matrix or 16 numbers (row-major)")


def matrix_to_pose(matrix):
    """4x4 homogeneous matrix (or 16 numbers, row-major) to a pose with qw >= 0."""
    out = OutDoubles(7)
    lib.dp_matrix_to_pose(_matrix_in(matrix).ptr, out.ptr)
    return out.value()


def compose(a, b):
    """a * b: pose b applied in a's frame."""
    out = OutDoubles(7)
    lib.dp_pose_compose(doubles_in(a, (7,), "a").ptr, doubles_in(b, (7,), "b").ptr, out.ptr)
    return out.value()


def inverse(a):
    """a^-1."""
    out = OutDoubles(7)
    lib.dp_pose_inverse(doubles_in(a, (7,), "a").ptr, out.ptr)
    return out.value()


def relative(a, b):
    """a^-1 * b: b expressed in a's frame (e.g. fixed_T_moving from two world poses)."""
    out = OutDoubles(7)
    lib.dp_pose_relative(doubles_in(a, (7,), "a").ptr, doubles_in(b, (7,), "b").ptr, out.ptr)
    return out.value()


def pose_from_xyz_rpy(xyz, rpy=(0.0, 0.0, 0.0)):
    """A pose from a position (m) and roll, pitch, yaw (rad)."""
    if xyz is None:
        raise argument_error("xyz is None", Status.ERR_NULL_POINTER)
    position = doubles_in(xyz, (3,), "xyz").ptr
    values = [position[i] for i in range(3)] + [float(q) for q in rpy_to_quat(rpy)]
    np = numpy()
    return np.array(values) if np is not None else values
