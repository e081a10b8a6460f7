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
