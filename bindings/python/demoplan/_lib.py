"""The loaded library with the prototype of every function of demoplan.h.

Functions returning ``dp_status`` raise :class:`DemoplanError` (with the message of
``dp_last_error()``) through ``errcheck``, so call sites never test status codes.
A function the loaded library does not export (an older build) becomes a stub that
raises ``DP_ERR_UNSUPPORTED`` when called, so the rest of the package keeps working.
"""

import types
from ctypes import (POINTER, c_char_p, c_double, c_int32, c_int64, c_size_t, c_uint32,
                    c_uint64, c_void_p)

from . import _loader
from ._structs import (LOG_FN, ContactC, DemoC, KeyPoseC, MeshC, MeshLoadDef, RankDef,
                       RankingC, SceneC, SceneDef)
from ._structs import (IkDef, IkResultC, JointInfoC, RobotC, RobotContactC, RobotDef,
                       RobotPlanDef, RobotPlanReportC, TimingDef, TrajectoryC)
from ._structs import (FRAME_PROGRESS_FN, VISION_SHOULD_STOP_FN, CalibrationDef,
                       CameraCalibrationC, CameraReportC, DetectDef, ImageC, MarkerC,
                       ObjectPoseC, TrackerC, TrackerDef)
from ._structs import (PathC, PathCertificateC, PathSegmentC, PlanDef,  # object planning
                       ReplacedKeyPoseC, SceneConstraintsC)
from .errors import DemoplanError, Status

_dll, library_path = _loader.load()

_status = "dp_status"  # marker: c_int32 plus the raising errcheck
_pd = POINTER(c_double)


def _raise_on_failure(result, func, args):
    if result != 0:
        raise DemoplanError(result, _dll.dp_last_error().decode("utf-8", "replace"))
    return result


def _missing(name):
    def stub(*args):
        raise DemoplanError(Status.ERR_UNSUPPORTED,
                            "%s is not exported by the loaded library %s" % (name, library_path))
    stub.__name__ = name
    return stub


# name: (restype, argtypes). A dp_status result raises on failure; as an argument it is int32.
_PROTOTYPES = {
    # version, status, errors, logging
    "dp_version_number": (c_uint32, []),
    "dp_version_string": (c_char_p, []),
    "dp_status_string": (c_char_p, [c_int32]),
    "dp_last_error": (c_char_p, []),
    "dp_clear_error": (None, []),
    "dp_set_log_callback": (_status, [LOG_FN, c_void_p, c_int32]),
    # pose helpers
    "dp_rpy_to_quat": (_status, [_pd, _pd]),
    "dp_quat_to_rpy": (_status, [_pd, _pd]),
    "dp_pose_to_matrix": (_status, [_pd, _pd]),
    "dp_matrix_to_pose": (_status, [_pd, _pd]),
    "dp_pose_compose": (_status, [_pd, _pd, _pd]),
    "dp_pose_inverse": (_status, [_pd, _pd]),
    "dp_pose_relative": (_status, [_pd, _pd, _pd]),
    # demonstrations
    "dp_demo_from_poses": (_status, [_pd, _pd, c_size_t, POINTER(POINTER(DemoC))]),
    "dp_demo_load_csv": (_status, [c_char_p, POINTER(POINTER(DemoC))]),
    "dp_demo_destroy": (None, [POINTER(DemoC)]),
    "dp_demo_count": (c_size_t, [POINTER(DemoC)]),
    "dp_demo_has_times": (c_int32, [POINTER(DemoC)]),
    "dp_demo_poses": (_status, [POINTER(DemoC), _pd, c_size_t, POINTER(c_size_t)]),
    "dp_demo_times": (_status, [POINTER(DemoC), _pd, c_size_t, POINTER(c_size_t)]),
    "dp_demo_pose": (_status, [POINTER(DemoC), c_size_t, _pd, _pd]),
    # ranking
    "dp_rank_def_init": (None, [POINTER(RankDef)]),
    "dp_demo_rank": (_status, [POINTER(DemoC), POINTER(RankDef), POINTER(POINTER(RankingC))]),
    "dp_ranking_destroy": (None, [POINTER(RankingC)]),
    "dp_ranking_count": (c_size_t, [POINTER(RankingC)]),
    "dp_ranking_coordinate": (c_int32, [POINTER(RankingC)]),
    "dp_coordinate_name": (c_char_p, [c_int32]),
    "dp_coordinate_from_name": (_status, [c_char_p, POINTER(c_int32)]),
    "dp_ranking_fit_rms": (c_double, [POINTER(RankingC)]),
    "dp_ranking_keyposes": (_status, [POINTER(RankingC), POINTER(KeyPoseC), c_size_t,
                                      POINTER(c_size_t)]),
    "dp_ranking_curve": (_status, [POINTER(RankingC), c_size_t, _pd, _pd, _pd]),
    # meshes
    "dp_mesh_load_def_init": (None, [POINTER(MeshLoadDef)]),
    "dp_mesh_load": (_status, [c_char_p, POINTER(MeshLoadDef), POINTER(POINTER(MeshC))]),
    "dp_mesh_from_arrays": (_status, [_pd, c_size_t, POINTER(c_uint32), c_size_t,
                                      POINTER(POINTER(MeshC))]),
    "dp_mesh_destroy": (None, [POINTER(MeshC)]),
    "dp_mesh_triangle_count": (c_size_t, [POINTER(MeshC)]),
    "dp_mesh_vertex_count": (c_size_t, [POINTER(MeshC)]),
    "dp_mesh_dropped_primitives": (c_size_t, [POINTER(MeshC)]),
    "dp_mesh_bounds": (_status, [POINTER(MeshC), _pd, _pd]),
    "dp_mesh_vertices": (_status, [POINTER(MeshC), _pd, c_size_t, POINTER(c_size_t)]),
    "dp_mesh_triangles": (_status, [POINTER(MeshC), POINTER(c_uint32), c_size_t,
                                    POINTER(c_size_t)]),
    # scenes
    "dp_scene_def_init": (None, [POINTER(SceneDef)]),
    "dp_scene_create": (_status, [POINTER(SceneDef), POINTER(POINTER(SceneC))]),
    "dp_scene_load": (_status, [c_char_p, POINTER(POINTER(SceneC))]),
    "dp_scene_destroy": (None, [POINTER(SceneC)]),
    "dp_scene_add_obstacle": (_status, [POINTER(SceneC), c_char_p, POINTER(MeshC), _pd]),
    "dp_scene_set_object": (_status, [POINTER(SceneC), c_char_p, POINTER(MeshC), _pd]),
    "dp_scene_set_start": (_status, [POINTER(SceneC), _pd]),
    "dp_scene_set_goal": (_status, [POINTER(SceneC), _pd]),
    "dp_scene_set_bounds": (_status, [POINTER(SceneC), _pd, _pd]),
    "dp_scene_constraints_init": (None, [POINTER(SceneConstraintsC)]),
    "dp_scene_set_constraints": (_status, [POINTER(SceneC), POINTER(SceneConstraintsC)]),
    "dp_scene_get_constraints": (_status, [POINTER(SceneC), POINTER(SceneConstraintsC)]),
    "dp_scene_commit": (_status, [POINTER(SceneC)]),
    "dp_scene_is_committed": (c_int32, [POINTER(SceneC)]),
    "dp_scene_validate": (_status, [POINTER(SceneC)]),
    "dp_scene_obstacle_count": (c_size_t, [POINTER(SceneC)]),
    "dp_scene_obstacle_name": (c_char_p, [POINTER(SceneC), c_size_t]),
    "dp_scene_obstacle_info": (_status, [POINTER(SceneC), c_size_t, _pd, POINTER(c_size_t)]),
    "dp_scene_object_name": (c_char_p, [POINTER(SceneC)]),
    "dp_scene_object_triangles": (c_size_t, [POINTER(SceneC)]),
    "dp_scene_start": (_status, [POINTER(SceneC), _pd]),
    "dp_scene_goal": (_status, [POINTER(SceneC), _pd]),
    "dp_scene_bounds": (_status, [POINTER(SceneC), _pd, _pd]),
    "dp_scene_check_pose": (_status, [POINTER(SceneC), _pd, POINTER(ContactC)]),
    "dp_scene_distance": (_status, [POINTER(SceneC), _pd, POINTER(ContactC)]),
    # object planning (plan module, src/capi/capi_plan.cpp)
    "dp_plan_def_init": (None, [POINTER(PlanDef)]),
    "dp_plan_object": (_status, [POINTER(SceneC), POINTER(DemoC), POINTER(PlanDef),
                                 POINTER(POINTER(PathC))]),
    "dp_path_destroy": (None, [POINTER(PathC)]),
    "dp_path_status": (c_int32, [POINTER(PathC)]),
    "dp_plan_status_name": (c_char_p, [c_int32]),
    "dp_path_message": (c_char_p, [POINTER(PathC)]),
    "dp_path_poses": (_status, [POINTER(PathC), _pd, c_size_t, POINTER(c_size_t)]),
    "dp_path_raw_poses": (_status, [POINTER(PathC), _pd, c_size_t, POINTER(c_size_t)]),
    "dp_path_used_keyposes": (_status, [POINTER(PathC), POINTER(c_uint64), c_size_t,
                                        POINTER(c_size_t)]),
    "dp_path_candidates": (_status, [POINTER(PathC), POINTER(c_uint64), c_size_t,
                                     POINTER(c_size_t)]),
    "dp_path_segments": (_status, [POINTER(PathC), POINTER(PathSegmentC), c_size_t,
                                   POINTER(c_size_t)]),
    "dp_path_replaced": (_status, [POINTER(PathC), POINTER(ReplacedKeyPoseC), c_size_t,
                                   POINTER(c_size_t)]),
    "dp_path_validity_checks": (c_uint64, [POINTER(PathC)]),
    "dp_path_get_certificate": (_status, [POINTER(PathC), POINTER(PathCertificateC)]),
    "dp_path_total_time": (c_double, [POINTER(PathC)]),
    "dp_path_seed": (c_uint64, [POINTER(PathC)]),
    "dp_path_planner": (c_char_p, [POINTER(PathC)]),
    "dp_path_write_json": (_status, [POINTER(PathC), c_char_p]),
    # path files read back (plan module, src/capi/capi_path_load.cpp)
    "dp_path_load_json": (_status, [c_char_p, POINTER(POINTER(PathC))]),
    "dp_planner_count": (c_size_t, []),
    "dp_planner_name": (c_char_p, [c_size_t]),
    # robots (robot module): models, kinematics, collision, planning along a path
    "dp_robot_def_init": (None, [POINTER(RobotDef)]),
    "dp_robot_load_urdf": (_status, [c_char_p, POINTER(RobotDef), POINTER(POINTER(RobotC))]),
    "dp_robot_from_urdf_string": (_status, [c_char_p, c_char_p, POINTER(RobotDef),
                                            POINTER(POINTER(RobotC))]),
    "dp_robot_destroy": (None, [POINTER(RobotC)]),
    "dp_robot_name": (c_char_p, [POINTER(RobotC)]),
    "dp_robot_link_count": (c_size_t, [POINTER(RobotC)]),
    "dp_robot_link_name": (c_char_p, [POINTER(RobotC), c_size_t]),
    "dp_robot_joint_count": (c_size_t, [POINTER(RobotC)]),
    "dp_robot_joint_info": (_status, [POINTER(RobotC), c_size_t, POINTER(JointInfoC)]),
    "dp_robot_dof": (c_size_t, [POINTER(RobotC)]),
    "dp_robot_chain_joint": (c_int64, [POINTER(RobotC), c_size_t]),
    "dp_robot_chain_limits": (_status, [POINTER(RobotC), _pd, _pd, c_size_t]),
    "dp_robot_default_scaling": (_status, [POINTER(RobotC), _pd, _pd]),
    "dp_robot_fk": (_status, [POINTER(RobotC), _pd, c_size_t, _pd]),
    "dp_ik_def_init": (None, [POINTER(IkDef)]),
    "dp_robot_ik": (_status, [POINTER(RobotC), _pd, _pd, c_size_t, POINTER(IkDef), _pd,
                              POINTER(IkResultC)]),
    "dp_robot_check": (_status, [POINTER(RobotC), POINTER(SceneC), _pd, _pd, c_size_t,
                                 POINTER(RobotContactC)]),
    "dp_robot_collision_pairs": (_status, [POINTER(RobotC), c_int32, POINTER(c_int32),
                                           POINTER(c_int32), c_size_t, POINTER(c_size_t)]),
    "dp_robot_plan_def_init": (None, [POINTER(RobotPlanDef)]),
    "dp_plan_robot": (_status, [POINTER(RobotC), POINTER(SceneC), _pd, c_size_t,
                                POINTER(RobotPlanDef), POINTER(POINTER(TrajectoryC))]),
    # trajectories (robot module)
    "dp_timing_def_init": (None, [POINTER(TimingDef)]),
    "dp_robot_time_parameterize": (_status, [POINTER(RobotC), _pd, c_size_t, POINTER(TimingDef),
                                             POINTER(POINTER(TrajectoryC))]),
    "dp_trajectory_destroy": (None, [POINTER(TrajectoryC)]),
    "dp_trajectory_count": (c_size_t, [POINTER(TrajectoryC)]),
    "dp_trajectory_dof": (c_size_t, [POINTER(TrajectoryC)]),
    "dp_trajectory_duration": (c_double, [POINTER(TrajectoryC)]),
    "dp_trajectory_joint_name": (c_char_p, [POINTER(TrajectoryC), c_size_t]),
    "dp_trajectory_times": (_status, [POINTER(TrajectoryC), _pd, c_size_t, POINTER(c_size_t)]),
    "dp_trajectory_positions": (_status, [POINTER(TrajectoryC), _pd, c_size_t,
                                          POINTER(c_size_t)]),
    "dp_trajectory_velocities": (_status, [POINTER(TrajectoryC), _pd, c_size_t,
                                           POINTER(c_size_t)]),
    "dp_trajectory_accelerations": (_status, [POINTER(TrajectoryC), _pd, c_size_t,
                                              POINTER(c_size_t)]),
    "dp_trajectory_write_json": (_status, [POINTER(TrajectoryC), c_char_p]),
    "dp_trajectory_write_csv": (_status, [POINTER(TrajectoryC), c_char_p]),
    "dp_trajectory_plan_report": (_status, [POINTER(TrajectoryC), POINTER(RobotPlanReportC)]),
    "dp_trajectory_message": (c_char_p, [POINTER(TrajectoryC)]),
    # vision: marker detection, tracker, capture (src/capi/capi_vision.cpp)
    "dp_detect_def_init": (None, [POINTER(DetectDef)]),
    "dp_detect_markers": (_status, [POINTER(ImageC), POINTER(DetectDef), POINTER(MarkerC), c_size_t,
                                    POINTER(c_size_t)]),
    "dp_detect_markers_file": (_status, [c_char_p, POINTER(DetectDef), POINTER(MarkerC), c_size_t,
                                         POINTER(c_size_t)]),
    "dp_tracker_def_init": (None, [POINTER(TrackerDef)]),
    "dp_tracker_create": (_status, [POINTER(c_char_p), _pd, c_size_t, c_char_p, POINTER(TrackerDef),
                                    POINTER(POINTER(TrackerC))]),
    "dp_capture": (_status, [c_char_p, c_char_p, POINTER(TrackerDef), FRAME_PROGRESS_FN,
                             VISION_SHOULD_STOP_FN, c_void_p, POINTER(POINTER(TrackerC))]),
    "dp_tracker_destroy": (None, [POINTER(TrackerC)]),
    "dp_tracker_push_frame": (_status, [POINTER(TrackerC), c_uint32, c_double, POINTER(ImageC)]),
    "dp_tracker_push_file": (_status, [POINTER(TrackerC), c_uint32, c_double, c_char_p]),
    "dp_tracker_flush": (_status, [POINTER(TrackerC)]),
    "dp_tracker_camera_count": (c_size_t, [POINTER(TrackerC)]),
    "dp_tracker_object_count": (c_size_t, [POINTER(TrackerC)]),
    "dp_tracker_frame_count": (c_size_t, [POINTER(TrackerC)]),
    "dp_tracker_object_name": (c_char_p, [POINTER(TrackerC), c_size_t]),
    "dp_tracker_object_pose": (_status, [POINTER(TrackerC), c_size_t, c_size_t, _pd,
                                         POINTER(ObjectPoseC)]),
    "dp_tracker_sightings": (_status, [POINTER(TrackerC), c_size_t, c_size_t, POINTER(c_size_t)]),
    "dp_tracker_check": (_status, [POINTER(TrackerC)]),
    "dp_tracker_object_cameras": (_status, [POINTER(TrackerC), c_size_t, c_size_t,
                                            POINTER(c_uint64), POINTER(c_uint64),
                                            POINTER(c_int32)]),
    "dp_tracker_camera_report": (_status, [POINTER(TrackerC), c_size_t, POINTER(CameraReportC)]),
    "dp_tracker_demo": (_status, [POINTER(TrackerC), c_char_p, c_char_p, c_double,
                                  POINTER(POINTER(DemoC))]),
    "dp_calibration_def_init": (None, [POINTER(CalibrationDef)]),
    "dp_calibrate_rig": (_status, [POINTER(c_char_p), c_size_t, POINTER(CalibrationDef), c_char_p,
                                   FRAME_PROGRESS_FN, c_void_p, POINTER(CameraCalibrationC)]),
}


def _bind_all():
    ns = types.SimpleNamespace()
    missing = []
    for name, (restype, argtypes) in _PROTOTYPES.items():
        try:
            fn = getattr(_dll, name)
        except AttributeError:
            missing.append(name)
            setattr(ns, name, _missing(name))
            continue
        fn.argtypes = argtypes
        if restype == _status:
            fn.restype = c_int32
            fn.errcheck = _raise_on_failure
        else:
            fn.restype = restype
        setattr(ns, name, fn)
    return ns, tuple(missing)


#: Namespace of bound C functions: ``lib.dp_demo_count(ptr)``.
lib, missing_symbols = _bind_all()

if isinstance(lib.dp_version_number, types.FunctionType):
    raise ImportError("demoplan: %s does not export dp_version_number" % library_path)
if lib.dp_version_number() // 10000 != _loader.ABI_MAJOR:
    raise ImportError("demoplan: %s is version %s; this package needs major version %d"
                      % (library_path, lib.dp_version_string().decode(), _loader.ABI_MAJOR))

__all__ = ["lib", "library_path", "missing_symbols"]
