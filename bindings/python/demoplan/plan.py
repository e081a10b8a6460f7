"""Object planning: the held part's path from the scene's start to its goal, guided by a
demonstration (``dp_plan_object``)."""

from ctypes import POINTER, byref, c_size_t, c_uint64, cast, c_void_p

from ._args import name_in, path_in
from ._arrays import OutDoubles
from ._handle import Handle
from ._lib import lib
from ._structs import (PLAN_SHOULD_STOP_FN, PathC, PathCertificateC, PathSegmentC, PlanDef,
                       ReplacedKeyPoseC)
from .demo import Demo
from .errors import argument_error
from .scene import Scene

PLAN_SOLVED, PLAN_TIMEOUT, PLAN_INFEASIBLE, PLAN_CANCELLED = 0, 1, 2, 3


def planner_names():
    """Names accepted by ``plan_object(planner=...)``; DDRRTConnect first."""
    return [lib.dp_planner_name(i).decode() for i in range(lib.dp_planner_count())]


class Path(Handle):
    """A planned object path and its report (immutable)."""

    _destroy = lib.dp_path_destroy
    _factories = "plan_object() or Path.load()"

    @classmethod
    def load(cls, path):
        """Reads a path file written by :meth:`write_json` (format "demoplan.path").

        Raises DemoplanError: DP_ERR_IO, DP_ERR_PARSE (naming the field, or the line and
        column of bad JSON), DP_ERR_UNSUPPORTED (another version), DP_ERR_NOT_FINITE,
        DP_ERR_BAD_QUATERNION (naming the pose); see dp_path_load_json in demoplan.h.
        """
        out = POINTER(PathC)()
        lib.dp_path_load_json(path_in(path, "path"), byref(out))
        return cls._adopt(out)

    @property
    def status(self):
        """"solved", "timeout", "infeasible" or "cancelled" (results, not errors)."""
        return lib.dp_plan_status_name(lib.dp_path_status(self._handle)).decode()

    @property
    def solved(self):
        return lib.dp_path_status(self._handle) == PLAN_SOLVED

    @property
    def message(self):
        return lib.dp_path_message(self._handle).decode("utf-8", "replace")

    def _poses(self, fn):
        n = c_size_t()
        fn(self._handle, None, 0, byref(n))
        out = OutDoubles(n.value, 7)
        fn(self._handle, out.ptr, n.value, byref(n))
        return out.value()

    @property
    def poses(self):
        """n x 7 poses (x y z qw qx qy qz, scene frame), start to goal; empty unless solved."""
        return self._poses(lib.dp_path_poses)

    @property
    def raw_poses(self):
        """The path as planned, before shortcutting and smoothing."""
        return self._poses(lib.dp_path_raw_poses)

    def _indices(self, fn):
        n = c_size_t()
        fn(self._handle, None, 0, byref(n))
        buf = (c_uint64 * max(n.value, 1))()
        fn(self._handle, buf, n.value, byref(n))
        return [int(buf[i]) for i in range(n.value)]

    @property
    def used_key_poses(self):
        """Demonstration indices of the key poses visited, in visiting order."""
        return self._indices(lib.dp_path_used_keyposes)

    @property
    def candidates(self):
        """Demonstration indices of the ranked candidates, in rank order."""
        return self._indices(lib.dp_path_candidates)

    @property
    def segments(self):
        """One dict per segment: from, to (demo index, -1 start, -2 goal), planner,
        time_s, attempts, solved."""
        n = c_size_t()
        lib.dp_path_segments(self._handle, None, 0, byref(n))
        buf = (PathSegmentC * max(n.value, 1))()
        lib.dp_path_segments(self._handle, buf, n.value, byref(n))
        return [{"from": s.from_, "to": s.to, "planner": s.planner.decode(), "time_s": s.time_s,
                 "attempts": s.attempts, "solved": bool(s.solved)} for s in buf[:n.value]]

    @property
    def replaced(self):
        """Colliding candidates moved to a free pose: (index, translation_m, rotation_rad)."""
        n = c_size_t()
        lib.dp_path_replaced(self._handle, None, 0, byref(n))
        buf = (ReplacedKeyPoseC * max(n.value, 1))()
        lib.dp_path_replaced(self._handle, buf, n.value, byref(n))
        return [(int(r.index), r.translation_m, r.rotation_rad) for r in buf[:n.value]]

    @property
    def certificate(self):
        """dict: resolution, part_radius, min_clearance, clearance_step, clearance_margin
        (metres; see dp_path_certificate)."""
        c = PathCertificateC()
        lib.dp_path_get_certificate(self._handle, byref(c))
        return {name: getattr(c, name) for name, _ in PathCertificateC._fields_}

    @property
    def validity_checks(self):
        return int(lib.dp_path_validity_checks(self._handle))

    @property
    def total_time(self):
        """Seconds the call took."""
        return lib.dp_path_total_time(self._handle)

    @property
    def seed(self):
        return int(lib.dp_path_seed(self._handle))

    @property
    def planner(self):
        return lib.dp_path_planner(self._handle).decode()

    def write_json(self, file):
        """Writes the path file (format "demoplan.path", docs/file-formats.md)."""
        lib.dp_path_write_json(self._handle, path_in(file, "file"))

    def __repr__(self):
        if self.closed:
            return "<demoplan.Path (closed)>"
        return "<demoplan.Path %s, %d poses>" % (self.status, len(self.poses))


def plan_object(scene, demo=None, *, planner="DDRRTConnect", seed=1, segment_time=5.0,
                time_limit=30.0, checks_per_second=0.0, max_candidates=10,
                min_separation_s=0.2, postprocess=True, subdivide=True, split_try_time=0.0,
                should_stop=None):
    """Plans the scene's object from start to goal, guided by `demo` (poses in the scene
    frame) when given. Returns a :class:`Path` whatever the outcome (see ``.status``);
    bad input raises DemoplanError (see dp_plan_object in demoplan.h). `should_stop`, a
    callable returning True to cancel, is polled on this thread at least every ms."""
    if not isinstance(scene, Scene):
        raise argument_error("scene: expected a demoplan.Scene, got %s" % type(scene).__name__)
    if demo is not None and not isinstance(demo, Demo):
        raise argument_error("demo: expected a demoplan.Demo or None, got %s" % type(demo).__name__)
    d = PlanDef()
    lib.dp_plan_def_init(byref(d))
    d.planner = name_in(planner, "planner")
    d.seed = seed
    d.segment_time = segment_time
    d.time_limit = time_limit
    d.checks_per_second = checks_per_second
    d.max_candidates = max_candidates
    d.min_separation_s = min_separation_s
    d.postprocess = 1 if postprocess else 0
    d.subdivide = 1 if subdivide else 0
    d.split_try_time = split_try_time
    callback = None
    if should_stop is not None:
        callback = PLAN_SHOULD_STOP_FN(lambda user: 1 if should_stop() else 0)
        d.should_stop = cast(callback, c_void_p)
    out = POINTER(PathC)()
    lib.dp_plan_object(scene._handle, demo._handle if demo is not None else None, byref(d),
                       byref(out))
    del callback  # kept alive until here: the call is over
    return Path._adopt(out)
