"""Building a dp_rank_def from rank()'s keyword arguments."""

from ._args import float_field, int_field, name_in
from ._defs import make_def
from ._lib import MACROS, ffi, lib
from .errors import Status, argument_error

FIT_POLYNOMIAL = MACROS["DP_FIT_POLYNOMIAL"]
FIT_SPLINE = MACROS["DP_FIT_SPLINE"]

_FIT_NAMES = {"poly": FIT_POLYNOMIAL, "polynomial": FIT_POLYNOMIAL, "spline": FIT_SPLINE}
FIT_LABELS = {FIT_POLYNOMIAL: "polynomial", FIT_SPLINE: "spline"}

def coordinate_from_name(name):
    """DP_COORD_* value of a coordinate name ("pitch"), parsed by the library.

    Raises DemoplanError(DP_ERR_UNKNOWN_NAME) for an unknown name.
    """
    value = ffi.new("int32_t *")
    lib.dp_coordinate_from_name(name_in(name, "name"), value)
    return value[0]


def coordinate_id(coordinate):
    """A coordinate given by name or as a DP_COORD_* number."""
    if isinstance(coordinate, str):
        return coordinate_from_name(coordinate)
    return int_field(coordinate, "coordinate")


def parse_fit(fit):
    """``fit`` as (DP_FIT_* or None, degree or None, smoothing or None).

    Accepts None (library default), a DP_FIT_* number, "polynomial"/"poly",
    "poly:N" (degree N), "spline" and "spline:S" (smoothing S).
    """
    if fit is None:
        return None, None, None
    if not isinstance(fit, str):
        return int_field(fit, "fit"), None, None
    kind, _, param = fit.partition(":")
    kind = kind.strip().lower()
    if kind not in _FIT_NAMES:
        raise argument_error("fit: unknown fit %r; expected polynomial, poly:N, spline or spline:S"
                             % fit, Status.ERR_UNKNOWN_NAME)
    fit_id = _FIT_NAMES[kind]
    if not param.strip():
        return fit_id, None, None
    try:
        value = int(param) if fit_id == FIT_POLYNOMIAL else float(param)
    except ValueError:
        raise argument_error("fit: %r has a bad parameter %r" % (fit, param))
    if fit_id == FIT_POLYNOMIAL:
        return fit_id, value, None
    return fit_id, None, value


def _merge(name, from_fit, given):
    if from_fit is not None and given is not None and from_fit != given:
        raise argument_error("%s=%r conflicts with the fit string's %r" % (name, given, from_fit))
    return given if given is not None else from_fit


def make_rank_def(coordinate, fit, degree, smoothing, derivative, min_range_m, min_range_rad,
                  keep, **fields):
    """A dp_rank_def: the library's defaults (dp_rank_def_init) with the given fields set.

    ``fields`` are further dp_rank_def fields by name (time_limit_s, should_stop);
    buffers and callbacks go to ``keep``.
    """
    d = make_def("dp_rank_def", fields, keep)
    fit_id, fit_degree, fit_smoothing = parse_fit(fit)
    degree = _merge("degree", fit_degree, degree)
    smoothing = _merge("smoothing", fit_smoothing, smoothing)
    if coordinate is not None:
        d.coordinate = coordinate_id(coordinate)
    if fit_id is not None:
        d.fit = fit_id
    if degree is not None:
        d.degree = int_field(degree, "degree")
    if smoothing is not None:
        d.smoothing = float_field(smoothing, "smoothing")
    if derivative is not None:
        d.derivative = int_field(derivative, "derivative")
    if min_range_m is not None:
        d.min_range_m = float_field(min_range_m, "min_range_m")
    if min_range_rad is not None:
        d.min_range_rad = float_field(min_range_rad, "min_range_rad")
    return d
