"""Object planning: the held part's path from the scene's start to its goal, guided by a
demonstration (``dp_plan_object``)."""

from ._args import path_in
from ._arrays import from_c_array, read_rows, read_structs
from ._defs import make_def
from ._handle import Handle
from ._lib import MACROS, ffi, lib, struct_dict, text
from ._rank_def import make_rank_def
from .demo import Demo
from .errors import argument_error
from .scene import Scene

PLAN_SOLVED = MACROS["DP_PLAN_SOLVED"]
PLAN_TIMEOUT = MACROS["DP_PLAN_TIMEOUT"]
PLAN_INFEASIBLE = MACROS["DP_PLAN_INFEASIBLE"]
PLAN_CANCELLED = MACROS["DP_PLAN_CANCELLED"]


def planner_names():
    """Names accepted by ``plan_object(planner=...)``; DDRRTConnect first."""
    return [text(lib.dp_planner_name(i)) for i in range(lib.dp_planner_count())]


def plan_params():
    """The tuning parameters of planning (dp_plan_param_info): a list of dicts with
    ``name``, ``description``, ``min_value``, ``max_value`` (``sys.float_info.max``: any
    finite value), ``min_exclusive``, ``integer`` and ``default_value``. Each name is also
    a keyword of :func:`plan_object`, checked against the same range by the planner."""
    info = ffi.new("dp_param_info *")
    out = []
    for i in range(lib.dp_plan_param_count()):
        lib.dp_plan_param_info(i, info)
        d = struct_dict(info[0])
        d["min_exclusive"] = bool(d["min_exclusive"])
        d["integer"] = bool(d["integer"])
        out.append(d)
    return out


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
        out = ffi.new("dp_path **")
        lib.dp_path_load_json(path_in(path, "path"), out)
        return cls._adopt(out[0])

    @property
    def status(self):
        """"solved", "timeout", "infeasible" or "cancelled" (results, not errors)."""
        return text(lib.dp_plan_status_name(lib.dp_path_status(self._handle)))

    @property
    def solved(self):
        return lib.dp_path_status(self._handle) == PLAN_SOLVED

    @property
    def message(self):
        return text(lib.dp_path_message(self._handle))

    def _poses(self, fn):
        return read_rows(fn, self._handle, 7)

    @property
    def poses(self):
        """n x 7 poses (x y z qw qx qy qz, scene frame), start to goal; empty unless solved."""
        return self._poses(lib.dp_path_poses)

    @property
    def raw_poses(self):
        """The path as planned, before shortcutting and smoothing."""
        return self._poses(lib.dp_path_raw_poses)

    def _indices(self, fn):
        return read_structs(fn, self._handle, "uint64_t", int)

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
        segments = read_structs(lib.dp_path_segments, self._handle, "dp_path_segment", struct_dict)
        for s in segments:
            s["solved"] = bool(s["solved"])
        return segments

    @property
    def replaced(self):
        """Colliding candidates moved to a free pose: (index, translation_m, rotation_rad)."""
        return read_structs(lib.dp_path_replaced, self._handle, "dp_replaced_keypose",
                            lambda r: (int(r.index), r.translation_m, r.rotation_rad))

    @property
    def replaced_poses(self):
        """Colliding candidates moved to a free pose, as dicts of every dp_replaced_keypose
        field (index, original, replacement, distance, translation_m, rotation_rad)."""
        return read_structs(lib.dp_path_replaced, self._handle, "dp_replaced_keypose",
                            lambda r: {k: from_c_array(v) if isinstance(v, list) else v
                                       for k, v in struct_dict(r).items()})

    @property
    def certificate(self):
        """dict: resolution, part_radius, min_clearance, clearance_step, clearance_margin
        (metres; see dp_path_certificate)."""
        c = ffi.new("dp_path_certificate *")
        lib.dp_path_get_certificate(self._handle, c)
        return struct_dict(c[0])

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
        return text(lib.dp_path_planner(self._handle))

    def write_json(self, file):
        """Writes the path file (format "demoplan.path", docs/file-formats.md)."""
        lib.dp_path_write_json(self._handle, path_in(file, "file"))

    def __repr__(self):
        if self.closed:
            return "<demoplan.Path (closed)>"
        return "<demoplan.Path %s, %d poses>" % (self.status, len(self.poses))


def plan_object(scene, demo=None, *, rank=None, **options):
    """Plans the scene's object from start to goal, guided by `demo` (poses in the scene
    frame) when given. Returns a :class:`Path` whatever the outcome (see ``.status``);
    bad input raises DemoplanError (see dp_plan_object in demoplan.h).

    Every field of ``dp_plan_def`` is a keyword argument by its C name (planner, seed,
    segment_time, time_limit, first_try_time, budget_growth, range, checks_per_second,
    max_step_m, max_step_rad, rotation_length, max_candidates, min_separation_s,
    free_pose_radius, postprocess, subdivide, split_try_time, resolution,
    clearance_margin, max_checks); those left out keep dp_plan_def_init's defaults
    (``default_options("plan")``). ``should_stop()`` (True cancels) and
    ``progress(attempts, key_poses_inserted, elapsed_s)`` are Python callables, called
    on this thread. ``rank`` is a dict of :func:`rank`'s keyword arguments (coordinate,
    fit, degree, smoothing, derivative, min_range_m, min_range_rad, min_confidence,
    weight_by_confidence; fit defaults to "spline" as without ``rank``) for the ranking of
    the demonstration.
    """
    if not isinstance(scene, Scene):
        raise argument_error("scene: expected a demoplan.Scene, got %s" % type(scene).__name__)
    if demo is not None and not isinstance(demo, Demo):
        raise argument_error("demo: expected a demoplan.Demo or None, got %s" % type(demo).__name__)
    keep = []  # buffers and callbacks the def points to, alive until the call returns
    d = make_def("dp_plan_def", options, keep, exclude=("rank",))
    if rank is not None:
        if not isinstance(rank, dict):
            raise argument_error("rank: expected a dict of rank() arguments, got %s"
                                 % type(rank).__name__)
        args = dict.fromkeys(("coordinate", "fit", "degree", "smoothing", "derivative",
                              "min_range_m", "min_range_rad"))
        confidence = ("min_confidence", "weight_by_confidence")
        unknown = set(rank) - set(args) - set(confidence)
        if unknown:
            raise argument_error("rank: unknown %s; expected %s"
                                 % (", ".join(sorted(unknown)), ", ".join(list(args) + list(confidence))))
        args.update((k, v) for k, v in rank.items() if k in args)
        if args["fit"] is None:
            args["fit"] = "spline"  # dp_plan_object's own default ranking
        fields = {k: rank[k] for k in confidence if rank.get(k) is not None}
        if "weight_by_confidence" in fields:
            fields["weight_by_confidence"] = 1 if fields["weight_by_confidence"] else 0
        rank_def = make_rank_def(keep=keep, **args, **fields)
        keep.append(rank_def)
        d.rank = rank_def
    out = ffi.new("dp_path **")
    lib.dp_plan_object(scene._handle, demo._handle if demo is not None else ffi.NULL, d, out)
    return Path._adopt(out[0])
