"""Key-pose ranking of a demonstration (the paper's method and its extensions)."""

from ._arrays import OutDoubles, from_c_array, read_structs
from ._handle import Handle
from ._lib import MACROS, ffi, lib, text
from ._record import Record
from ._rank_def import FIT_LABELS, make_rank_def
from .demo import Demo
from .errors import Status, argument_error

COORD_AUTO = MACROS["DP_COORD_AUTO"]
COORD_X = MACROS["DP_COORD_X"]
COORD_Y = MACROS["DP_COORD_Y"]
COORD_Z = MACROS["DP_COORD_Z"]
COORD_ROLL = MACROS["DP_COORD_ROLL"]
COORD_PITCH = MACROS["DP_COORD_PITCH"]
COORD_YAW = MACROS["DP_COORD_YAW"]
COORD_ANGLE = MACROS["DP_COORD_ANGLE"]


def coordinate_name(coordinate):
    """Name of a DP_COORD_* value ("auto", "x", ..., "angle"), or None if unknown."""
    return text(lib.dp_coordinate_name(int(coordinate)), "ascii")


class KeyPose(Record):
    """One ranked demonstration pose.

    Attributes:
        rank: 1 for the best (largest |derivative|), then 2, 3, ...
        index: index of the pose in the demonstration.
        t: its time (s).
        value: the fitted coordinate's value in the demonstration (m or rad).
        fitted: the fitted curve at t.
        derivative: D_n, the fitted curve's derivative of the chosen order at t.
        pose: the demonstration pose (7 numbers).
    """

    __slots__ = ("rank", "index", "t", "value", "fitted", "derivative", "pose")


class Ranking(Handle):
    """Every pose of a demonstration ordered by descending |D_n|, plus the fitted curve.

    Made by :func:`rank`. Immutable; free with :meth:`close` or a ``with`` block.
    Attributes ``fit`` ("polynomial" or "spline"), ``degree``, ``smoothing`` and
    ``derivative_order`` record the settings used.
    """

    _destroy = lib.dp_ranking_destroy
    _factories = "demoplan.rank()"

    @classmethod
    def _from_def(cls, ptr, rank_def):
        obj = cls._adopt(ptr)
        obj.fit = FIT_LABELS.get(rank_def.fit, str(rank_def.fit))
        obj.degree = rank_def.degree
        obj.smoothing = rank_def.smoothing
        obj.derivative_order = rank_def.derivative
        obj._keyposes = None
        return obj

    def __len__(self):
        return int(lib.dp_ranking_count(self._handle))

    def __repr__(self):
        if self.closed:
            return "<demoplan.Ranking (closed)>"
        return "<demoplan.Ranking %d poses, coordinate %s, %s fit>" % (
            len(self), self.coordinate, self.fit)

    @property
    def coordinate_id(self):
        """The fitted coordinate as a DP_COORD_* number (AUTO resolved)."""
        return int(lib.dp_ranking_coordinate(self._handle))

    @property
    def coordinate(self):
        """Name of the fitted coordinate ("x", ..., "yaw", "angle")."""
        return coordinate_name(self.coordinate_id)

    @property
    def fit_rms(self):
        """Root-mean-square residual of the fit at the demonstration poses (m or rad)."""
        return float(lib.dp_ranking_fit_rms(self._handle))

    @property
    def keyposes(self):
        """All key poses, best first, as a list of :class:`KeyPose`."""
        if self._keyposes is None:
            rows = read_structs(lib.dp_ranking_keyposes, self._handle, "dp_keypose",
                                lambda kp: (int(kp.index), kp.t, kp.value, kp.fitted,
                                            kp.derivative, from_c_array(kp.pose)))
            self._keyposes = tuple(KeyPose(k + 1, *row) for k, row in enumerate(rows))
        return list(self._keyposes)

    def top(self, k):
        """The k best key poses."""
        return self.keyposes[:k]

    def curve(self, samples=500):
        """The fitted curve at `samples` evenly spaced times, first to last pose.

        Returns (t, value, derivative), each `samples` long; derivative is of the
        ranking's order. DP_ERR_OUT_OF_RANGE unless 2 <= samples <= 10,000,000.
        """
        if isinstance(samples, bool) or not isinstance(samples, int):
            raise argument_error("samples: expected an int, got %r" % (samples,))
        if samples < 0:
            raise argument_error("samples: %d is negative" % samples, Status.ERR_OUT_OF_RANGE)
        # Let the library check the count before anything is allocated.
        lib.dp_ranking_curve(self._handle, samples, ffi.NULL, ffi.NULL, ffi.NULL)
        t, value, derivative = OutDoubles(samples), OutDoubles(samples), OutDoubles(samples)
        lib.dp_ranking_curve(self._handle, samples, t.ptr, value.ptr, derivative.ptr)
        return t.value(), value.value(), derivative.value()


def rank(demo, coordinate="auto", fit=None, *, degree=None, smoothing=None, derivative=None,
         min_range_m=None, min_range_rad=None, min_confidence=None, weight_by_confidence=None,
         time_limit_s=None, should_stop=None):
    """Fits a curve to one pose coordinate of `demo` and ranks every pose by |D_n|.

    Args:
        demo: a :class:`Demo`.
        coordinate: "auto" (default), "x", "y", "z", "roll", "pitch", "yaw", "angle",
            or a COORD_* number. Unknown names raise DP_ERR_UNKNOWN_NAME.
        fit: None (the library default, a degree-7 polynomial), "polynomial", "poly:N",
            "spline" or "spline:S", or FIT_POLYNOMIAL / FIT_SPLINE.
        degree: polynomial degree (1..30, < number of poses).
        smoothing: spline smoothing lambda (>= 0).
        derivative: derivative order used for ranking, 1 or 2.
        min_range_m, min_range_rad: thresholds of the "auto" choice.
        min_confidence: poses whose confidence (Demo.confidence) is below this (0..1)
            are neither fitted nor ranked.
        weight_by_confidence: False fits every pose alike (default True: weighted by
            its confidence; no effect on a demonstration without confidences).
        time_limit_s: wall-clock limit (s); DP_ERR_TIMEOUT when it runs out.
        should_stop: a callable polled during the fit; True cancels (DP_ERR_CANCELLED).
    Unset arguments keep the defaults of dp_rank_def_init. The library validates every
    value and raises DemoplanError naming the field.
    """
    if demo is not None and not isinstance(demo, Demo):
        raise argument_error("demo: expected a demoplan.Demo, got %s" % type(demo).__name__)
    keep, extra = [], {}
    if time_limit_s is not None:
        extra["time_limit_s"] = time_limit_s
    if should_stop is not None:
        extra["should_stop"] = should_stop
    if min_confidence is not None:
        extra["min_confidence"] = min_confidence
    if weight_by_confidence is not None:
        extra["weight_by_confidence"] = 1 if weight_by_confidence else 0
    rank_def = make_rank_def(coordinate, fit, degree, smoothing, derivative,
                             min_range_m, min_range_rad, keep, **extra)
    out = ffi.new("dp_ranking **")
    lib.dp_demo_rank(ffi.NULL if demo is None else demo._handle, rank_def, out)
    return Ranking._from_def(out[0], rank_def)
