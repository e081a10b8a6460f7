"""Triangle meshes, loaded from files (assimp) or made from arrays."""

from ._args import float_field, int_field, path_in
from ._arrays import OutDoubles, OutIndices, doubles_in, indices_in, read_rows
from ._defs import new_def
from ._handle import Handle
from ._lib import MACROS, ffi, lib
from .errors import Status, argument_error

UP_AXIS_KEEP = MACROS["DP_UP_AXIS_KEEP"]
UP_AXIS_CONVERT = MACROS["DP_UP_AXIS_CONVERT"]

_UP_AXIS_NAMES = {"keep": UP_AXIS_KEEP, "convert": UP_AXIS_CONVERT}


def _up_axis_value(up_axis):
    if isinstance(up_axis, str):
        try:
            return _UP_AXIS_NAMES[up_axis.lower()]
        except KeyError:
            raise argument_error("up_axis: unknown value %r; expected 'keep' or 'convert'"
                                 % up_axis, Status.ERR_UNKNOWN_NAME)
    return int_field(up_axis, "up_axis")


class Mesh(Handle):
    """An immutable triangle mesh (vertices in metres). Share it across threads.

    Scenes keep their own reference, so a mesh may be closed after being added.
    """

    _destroy = lib.dp_mesh_destroy
    _factories = "Mesh.load() or Mesh.from_arrays()"

    @classmethod
    def load(cls, path, scale=1.0, up_axis="keep"):
        """Loads STL, OBJ, PLY, COLLADA or glTF 2; all meshes merged, polygons triangulated.

        scale multiplies every vertex (0.001 for files in mm). up_axis "keep" (default)
        ignores a COLLADA up-axis tag, "convert" rotates the tagged up axis onto +Z.
        Raises DemoplanError: DP_ERR_IO, DP_ERR_UNSUPPORTED, DP_ERR_PARSE,
        DP_ERR_BAD_MESH, DP_ERR_OUT_OF_RANGE (scale), DP_ERR_UNKNOWN_NAME (up_axis).
        """
        d = new_def("dp_mesh_load_def")
        d.scale = float_field(scale, "scale")
        d.up_axis = _up_axis_value(up_axis)
        out = ffi.new("dp_mesh **")
        lib.dp_mesh_load(path_in(path), d, out)
        return cls._adopt(out[0])

    @classmethod
    def from_arrays(cls, vertices, indices):
        """A mesh from (n, 3) vertices (m) and (m, 3) zero-based triangle indices (copied).

        Raises DemoplanError(DP_ERR_BAD_MESH) for no triangles, an index out of range or
        a NaN/Inf vertex; DP_ERR_NULL_POINTER for None.
        """
        v = doubles_in(vertices, (None, 3), "vertices")
        i = indices_in(indices, "indices")
        out = ffi.new("dp_mesh **")
        lib.dp_mesh_from_arrays(v.ptr, v.rows, i.ptr, i.rows, out)
        return cls._adopt(out[0])

    def __repr__(self):
        if self.closed:
            return "<demoplan.Mesh (closed)>"
        return "<demoplan.Mesh %d triangles, %d vertices>" % (self.triangle_count,
                                                             self.vertex_count)

    @property
    def triangle_count(self):
        """Number of triangles."""
        return int(lib.dp_mesh_triangle_count(self._handle))

    @property
    def vertex_count(self):
        """Number of vertices."""
        return int(lib.dp_mesh_vertex_count(self._handle))

    @property
    def dropped_primitives(self):
        """Line and point primitives dropped at load."""
        return int(lib.dp_mesh_dropped_primitives(self._handle))

    @property
    def bounds(self):
        """Axis-aligned bounding box as (min_xyz, max_xyz)."""
        lo, hi = OutDoubles(3), OutDoubles(3)
        lib.dp_mesh_bounds(self._handle, lo.ptr, hi.ptr)
        return lo.value(), hi.value()

    @property
    def vertices(self):
        """The vertices (m), (n, 3): a numpy array, or lists without numpy."""
        return read_rows(lib.dp_mesh_vertices, self._handle, 3)

    @property
    def triangles(self):
        """The triangles as zero-based vertex indices, (m, 3) uint32 (or lists of ints)."""
        n = self.triangle_count
        out = OutIndices(n, 3)
        lib.dp_mesh_triangles(self._handle, out.ptr, n, ffi.new("size_t *"))
        return out.value()
