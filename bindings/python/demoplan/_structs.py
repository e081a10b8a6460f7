"""ctypes mirrors of the structs and opaque handle types of demoplan.h.

The layouts must match the header exactly; tests compare ``ctypes.sizeof`` with the
``struct_size`` the library's ``*_def_init`` functions write.
"""

import ctypes
from ctypes import c_double, c_int32, c_uint32, c_uint64


class RankDef(ctypes.Structure):
    """``dp_rank_def``; fill with ``dp_rank_def_init`` before changing fields."""

    _fields_ = [
        ("struct_size", c_uint32),
        ("coordinate", c_int32),
        ("fit", c_int32),
        ("degree", c_int32),
        ("smoothing", c_double),
        ("derivative", c_int32),
        ("min_range_m", c_double),
        ("min_range_rad", c_double),
        ("time_limit_s", c_double),  # appended (issue 16)
        ("should_stop", ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p)),
        ("user", ctypes.c_void_p),
    ]


class KeyPoseC(ctypes.Structure):
    """``dp_keypose`` (96 bytes)."""

    _fields_ = [
        ("index", c_uint64),
        ("t", c_double),
        ("value", c_double),
        ("fitted", c_double),
        ("derivative", c_double),
        ("pose", c_double * 7),
    ]


class MeshLoadDef(ctypes.Structure):
    """``dp_mesh_load_def``; fill with ``dp_mesh_load_def_init``."""

    _fields_ = [
        ("struct_size", c_uint32),
        ("scale", c_double),
        ("up_axis", c_int32),
    ]


class SceneDef(ctypes.Structure):
    """``dp_scene_def``; fill with ``dp_scene_def_init``."""

    _fields_ = [
        ("struct_size", c_uint32),
        ("reserved", c_uint32),
    ]


class ContactC(ctypes.Structure):
    """``dp_contact`` (64 bytes)."""

    _fields_ = [
        ("colliding", c_int32),
        ("obstacle_index", c_int32),
        ("distance", c_double),
        ("point_object", c_double * 3),
        ("point_obstacle", c_double * 3),
    ]


class DemoC(ctypes.Structure):
    """Opaque ``dp_demo``."""


class RankingC(ctypes.Structure):
    """Opaque ``dp_ranking``."""


class MeshC(ctypes.Structure):
    """Opaque ``dp_mesh``."""


class SceneC(ctypes.Structure):
    """Opaque ``dp_scene``."""


LOG_FN = ctypes.CFUNCTYPE(None, c_int32, ctypes.c_char_p, ctypes.c_void_p)


# --- vision (marker capture) ---------------------------------------------------------

class ImageC(ctypes.Structure):
    """``dp_image`` (32 bytes): a caller's pixel buffer, read during the call only."""

    _fields_ = [
        ("data", ctypes.c_void_p),
        ("width", c_int32),
        ("height", c_int32),
        ("stride", ctypes.c_size_t),
        ("format", c_int32),
    ]


class DetectDef(ctypes.Structure):
    """``dp_detect_def``; fill with ``dp_detect_def_init``."""

    _fields_ = [
        ("struct_size", c_uint32),
        ("dictionary", ctypes.c_char_p),
        ("refinement", c_int32),
        ("camera_file", ctypes.c_char_p),
        ("marker_side", c_double),
    ]


class MarkerC(ctypes.Structure):
    """``dp_marker`` (152 bytes)."""

    _fields_ = [
        ("id", c_int32),
        ("refined", c_int32),
        ("corners", c_double * 8),
        ("has_pose", c_int32),
        ("pose", c_double * 7),
        ("rms_px", c_double),
        ("alternative_rms_px", c_double),
    ]


class TrackerDef(ctypes.Structure):
    """``dp_tracker_def``; fill with ``dp_tracker_def_init``."""

    _fields_ = [
        ("struct_size", c_uint32),
        ("refinement", c_int32),
        ("tracking", c_int32),
        ("sync_tolerance_s", c_double),
        ("huber_px", c_double),
        ("outlier_marker_px", c_double),
        ("reprojection_gate_px", c_double),
        ("max_marker_distance_m", c_double),
        ("moving", ctypes.c_char_p),
        ("fixed", ctypes.c_char_p),
    ]


class ObjectPoseC(ctypes.Structure):
    """``dp_object_pose`` (112 bytes)."""

    _fields_ = [
        ("found", c_int32),
        ("cameras", c_int32),
        ("markers", c_int32),
        ("corners", c_int32),
        ("rejected_markers", c_int32),
        ("ambiguous", c_int32),
        ("pose", c_double * 7),
        ("rms_px", c_double),
        ("confidence", c_double),
        ("sigma_position_m", c_double),
        ("sigma_rotation_rad", c_double),
    ]


class TrackerC(ctypes.Structure):
    """Opaque ``dp_tracker``."""


class CameraReportC(ctypes.Structure):
    """``dp_camera_report`` (56 bytes)."""

    _fields_ = [
        ("images", ctypes.c_int64),
        ("frames_without", ctypes.c_int64),
        ("compared", ctypes.c_int64),
        ("disagreed", ctypes.c_int64),
        ("lone", ctypes.c_int64),
        ("lone_rejected", ctypes.c_int64),
        ("implausible_markers", ctypes.c_int64),
    ]


class CalibrationDef(ctypes.Structure):
    """``dp_calibration_def``; fill with ``dp_calibration_def_init``."""

    _fields_ = [
        ("struct_size", c_uint32),
        ("squares_x", c_int32),
        ("squares_y", c_int32),
        ("square_m", c_double),
        ("marker_m", c_double),
        ("dictionary", ctypes.c_char_p),
        ("min_corners", c_int32),
    ]


class CameraCalibrationC(ctypes.Structure):
    """``dp_camera_calibration`` (200 bytes)."""

    _fields_ = [
        ("width", c_int32),
        ("height", c_int32),
        ("views", c_int32),
        ("corners", c_int32),
        ("camera_matrix", c_double * 9),
        ("distortion", c_double * 5),
        ("intrinsic_rms_px", c_double),
        ("rig_rms_px", c_double),
        ("world_T_camera", c_double * 7),
    ]


FRAME_PROGRESS_FN = ctypes.CFUNCTYPE(None, ctypes.c_int64, ctypes.c_int64, ctypes.c_void_p)
VISION_SHOULD_STOP_FN = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p)
"""``dp_should_stop_fn`` as the vision functions take it."""


# --- robots and trajectories (robot module) ---------------------------------------

STOP_FN = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p)


class RobotDef(ctypes.Structure):
    """``dp_robot_def``; fill with ``dp_robot_def_init``."""

    _fields_ = [
        ("struct_size", c_uint32),
        ("base_link", ctypes.c_char_p),
        ("tip_link", ctypes.c_char_p),
        ("tool_pose", c_double * 7),
        ("package_dirs", ctypes.POINTER(ctypes.c_char_p)),
        ("package_dir_count", ctypes.c_size_t),
        ("require_meshes", c_int32),
        ("srdf_path", ctypes.c_char_p),
        ("self_collision_samples", c_int32),
        ("rest_joint_names", ctypes.POINTER(ctypes.c_char_p)),
        ("rest_joint_values", ctypes.POINTER(c_double)),
        ("rest_joint_count", ctypes.c_size_t),
        ("joint_limits_path", ctypes.c_char_p),
    ]


class JointInfoC(ctypes.Structure):
    """``dp_joint_info``."""

    _fields_ = [
        ("name", ctypes.c_char_p),
        ("parent_link", ctypes.c_char_p),
        ("child_link", ctypes.c_char_p),
        ("type", c_int32),
        ("has_position_limits", c_int32),
        ("lower", c_double),
        ("upper", c_double),
        ("max_velocity", c_double),
        ("max_effort", c_double),
        ("mimic_joint", ctypes.c_char_p),
        ("mimic_multiplier", c_double),
        ("mimic_offset", c_double),
    ]


class IkDef(ctypes.Structure):
    """``dp_ik_def``; fill with ``dp_ik_def_init``."""

    _fields_ = [
        ("struct_size", c_uint32),
        ("position_tolerance", c_double),
        ("orientation_tolerance", c_double),
        ("max_iterations", c_int32),
        ("max_attempts", c_int32),
        ("random_seed", c_uint64),
        ("time_limit_s", c_double),  # appended (issue 16)
        ("should_stop", STOP_FN),
        ("user", ctypes.c_void_p),
    ]


class IkResultC(ctypes.Structure):
    """``dp_ik_result``."""

    _fields_ = [
        ("solved", c_int32),
        ("attempts", c_int32),
        ("iterations", c_int32),
        ("position_error", c_double),
        ("orientation_error", c_double),
    ]


class TimingDef(ctypes.Structure):
    """``dp_timing_def``; fill with ``dp_timing_def_init``."""

    _fields_ = [
        ("struct_size", c_uint32),
        ("max_velocity", ctypes.POINTER(c_double)),
        ("max_acceleration", ctypes.POINTER(c_double)),
        ("path_tolerance", c_double),
        ("rate_hz", c_double),
        ("velocity_scaling", c_double),
        ("acceleration_scaling", c_double),
    ]


class RobotContactC(ctypes.Structure):
    """``dp_robot_contact`` (16 bytes)."""

    _fields_ = [
        ("colliding", c_int32),
        ("link", c_int32),
        ("other_link", c_int32),
        ("obstacle", c_int32),
    ]


class RobotPlanDef(ctypes.Structure):
    """``dp_robot_plan_def``; fill with ``dp_robot_plan_def_init``."""

    _fields_ = [
        ("struct_size", c_uint32),
        ("world_T_base", c_double * 7),
        ("object_T_tool", c_double * 7),
        ("seed", ctypes.POINTER(c_double)),
        ("max_velocity", ctypes.POINTER(c_double)),
        ("max_acceleration", ctypes.POINTER(c_double)),
        ("default_max_acceleration", c_double),
        ("max_translation_step", c_double),
        ("max_rotation_step", c_double),
        ("max_joint_step", c_double),
        ("check_resolution", c_double),
        ("path_tolerance", c_double),
        ("rate_hz", c_double),
        ("time_limit_s", c_double),
        ("should_stop", STOP_FN),
        ("user", ctypes.c_void_p),
        ("random_seed", c_uint64),
        ("self_collision", c_int32),
        ("check_held_object", c_int32),
        ("velocity_scaling", c_double),
        ("acceleration_scaling", c_double),
    ]


class RobotPlanReportC(ctypes.Structure):
    """``dp_robot_plan_report``."""

    _fields_ = [
        ("outcome", c_int32),
        ("reserved", c_int32),
        ("samples", c_uint64),
        ("followed", c_uint64),
        ("breaks", c_uint64),
        ("ik_failures", c_uint64),
        ("blend_tolerance", c_double),
        ("time_scaling", c_double),
        ("seconds", c_double),
    ]


class RobotC(ctypes.Structure):
    """Opaque ``dp_robot``."""


class TrajectoryC(ctypes.Structure):
    """Opaque ``dp_trajectory``."""


# --- object planning (plan module, src/capi/capi_plan.cpp) ---

PLAN_PROGRESS_FN = ctypes.CFUNCTYPE(None, c_uint32, c_uint32, c_double, ctypes.c_void_p)
PLAN_SHOULD_STOP_FN = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.c_void_p)


class PlanDef(ctypes.Structure):
    """``dp_plan_def``; fill with ``dp_plan_def_init``. Callbacks are stored as
    ``c_void_p`` (cast a PLAN_SHOULD_STOP_FN / PLAN_PROGRESS_FN and keep it alive)."""

    _fields_ = [
        ("struct_size", c_uint32),
        ("planner", ctypes.c_char_p),
        ("seed", c_uint64),
        ("segment_time", c_double),
        ("time_limit", c_double),
        ("first_try_time", c_double),
        ("budget_growth", c_double),
        ("range", c_double),
        ("checks_per_second", c_double),
        ("max_step_m", c_double),
        ("max_step_rad", c_double),
        ("rotation_length", c_double),
        ("max_candidates", c_uint32),
        ("min_separation_s", c_double),
        ("free_pose_radius", c_double),
        ("rank", ctypes.POINTER(RankDef)),
        ("postprocess", c_int32),
        ("subdivide", c_int32),
        ("should_stop", ctypes.c_void_p),
        ("progress", ctypes.c_void_p),
        ("user", ctypes.c_void_p),
        ("split_try_time", c_double),
        ("resolution", c_double),
        ("clearance_margin", c_double),
        ("max_checks", c_uint64),
    ]


class PathCertificateC(ctypes.Structure):
    """``dp_path_certificate``."""

    _fields_ = [
        ("resolution", c_double),
        ("part_radius", c_double),
        ("min_clearance", c_double),
        ("clearance_step", c_double),
        ("clearance_margin", c_double),
    ]


class SceneConstraintsC(ctypes.Structure):
    """``dp_scene_constraints``; fill with ``dp_scene_constraints_init``."""

    _fields_ = [
        ("struct_size", c_uint32),
        ("frame", c_int32),
        ("bounded", c_uint32),
        ("locked", c_uint32),
        ("rpy_min", c_double * 3),
        ("rpy_max", c_double * 3),
    ]


class PathSegmentC(ctypes.Structure):
    """``dp_path_segment``."""

    _fields_ = [
        ("from_", ctypes.c_int64),
        ("to", ctypes.c_int64),
        ("planner", ctypes.c_char_p),
        ("time_s", c_double),
        ("attempts", c_int32),
        ("solved", c_int32),
    ]


class ReplacedKeyPoseC(ctypes.Structure):
    """``dp_replaced_keypose``."""

    _fields_ = [
        ("index", c_uint64),
        ("original", c_double * 7),
        ("replacement", c_double * 7),
        ("distance", c_double),
        ("translation_m", c_double),
        ("rotation_rad", c_double),
    ]


class PathC(ctypes.Structure):
    """Opaque ``dp_path``."""
