"""The loaded library with the prototype of every function of demoplan.h.

Functions returning ``dp_status`` raise :class:`DemoplanError` (with the message of
``dp_last_error()``) through ``errcheck``, so call sites never test status codes.
A function the loaded library does not export (an older build) becomes a stub that
raises ``DP_ERR_UNSUPPORTED`` when called, so the rest of the package keeps working.
"""

import types
from ctypes import POINTER, c_char_p, c_double, c_int32, c_size_t, c_uint32, c_void_p

from . import _loader
from ._structs import (LOG_FN, ContactC, DemoC, KeyPoseC, MeshC, MeshLoadDef, RankDef,
                       RankingC, SceneC, SceneDef)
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
