"""Demonstrations: poses of the moving part over time."""

from ._args import index_in, path_in
from ._arrays import OutDoubles, doubles_in, read_rows
from ._handle import Handle
from ._lib import MACROS, ffi, lib
from .errors import argument_error

#: Time step used when a demonstration has no timestamps: t_i = i / 30 s.
DEFAULT_RATE_HZ = MACROS["DP_DEMO_DEFAULT_RATE_HZ"]


class Demo(Handle):
    """An immutable demonstration: n >= 2 poses (n x 7) with strictly increasing times.

    Make one with :meth:`from_poses` or :meth:`load_csv`. Free it with :meth:`close`
    or a ``with`` block (it is also freed when garbage-collected). May be shared
    across threads.
    """

    _destroy = lib.dp_demo_destroy
    _factories = "Demo.from_poses() or Demo.load_csv()"

    @classmethod
    def from_poses(cls, poses, times=None, confidence=None):
        """A demonstration from an (n, 7) array of poses, optional n times (s) and
        optional n per-pose confidences in [0, 1] (what a tracker reports; ranking
        weights the fit by them and can skip poses below ``min_confidence``).

        Without times, t_i = i / DEFAULT_RATE_HZ. Raises DemoplanError: DP_ERR_NULL_POINTER
        (poses is None), DP_ERR_TOO_FEW_POSES, DP_ERR_NOT_FINITE, DP_ERR_BAD_QUATERNION,
        DP_ERR_BAD_TIMESTAMPS, DP_ERR_OUT_OF_RANGE (a confidence outside [0, 1]; the
        library's message names the index).
        """
        p = doubles_in(poses, (None, 7), "poses")
        t = doubles_in(times, (None,), "times")
        c = doubles_in(confidence, (None,), "confidence")
        for name, given, arr in (("times", times, t), ("confidence", confidence, c)):
            if poses is not None and given is not None and arr.rows != p.rows:
                raise argument_error("%s: %d values for %d poses" % (name, arr.rows, p.rows))
        out = ffi.new("dp_demo **")
        lib.dp_demo_from_poses_ex(p.ptr, t.ptr, c.ptr, p.rows, out)
        return cls._adopt(out[0])

    @classmethod
    def load_csv(cls, path):
        """Loads a pose CSV file (columns as in demoplan.h / docs/file-formats.md).

        Raises DemoplanError: DP_ERR_IO (missing file), DP_ERR_PARSE (row and column in
        the message), DP_ERR_UNKNOWN_NAME (columns), and the errors of from_poses.
        """
        out = ffi.new("dp_demo **")
        lib.dp_demo_load_csv(path_in(path), out)
        return cls._adopt(out[0])

    def __len__(self):
        return int(lib.dp_demo_count(self._handle))

    def __iter__(self):
        return iter(self.poses)

    def __repr__(self):
        if self.closed:
            return "<demoplan.Demo (closed)>"
        return "<demoplan.Demo %d poses, %s>" % (
            len(self), "timestamps" if self.has_times else "%g Hz spacing" % DEFAULT_RATE_HZ)

    @property
    def has_times(self):
        """True if the times came from the caller or a ``t`` column."""
        return bool(lib.dp_demo_has_times(self._handle))

    @property
    def poses(self):
        """All poses, (n, 7): a numpy array, or a list of lists without numpy."""
        return read_rows(lib.dp_demo_poses, self._handle, 7)

    @property
    def times(self):
        """All times (s), n values."""
        return read_rows(lib.dp_demo_times, self._handle)

    @property
    def has_confidence(self):
        """True if the poses carry confidences (a tracker's, a ``confidence`` column)."""
        return bool(lib.dp_demo_has_confidence(self._handle))

    @property
    def confidence(self):
        """Per-pose confidences in [0, 1], n values (all 1 without confidences)."""
        return read_rows(lib.dp_demo_confidences, self._handle)

    def pose(self, i):
        """Pose i (negative counts from the end). DP_ERR_OUT_OF_RANGE past the end."""
        out = OutDoubles(7)
        lib.dp_demo_pose(self._handle, index_in(i, len(self), "poses"), out.ptr, ffi.NULL)
        return out.value()

    def time(self, i):
        """Time of pose i (s)."""
        t = ffi.new("double *")
        lib.dp_demo_pose(self._handle, index_in(i, len(self), "poses"), OutDoubles(7).ptr, t)
        return t[0]

    def rank(self, *args, **kwargs):
        """Ranks the key poses: ``demo.rank(...)`` is :func:`demoplan.rank(demo, ...)`."""
        from .ranking import rank
        return rank(self, *args, **kwargs)

