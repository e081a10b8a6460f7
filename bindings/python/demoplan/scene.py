"""Scenes: fixed obstacles, one moving object, start, goal and bounds; collision queries."""

from ._args import index_in, name_in, path_in
from ._arrays import OutDoubles, doubles_in, from_c_array
from ._defs import make_def, new_def
from ._handle import Handle
from ._lib import MACROS, ffi, lib, struct_dict, text
from ._record import Record
from .errors import Status, argument_error
from .mesh import Mesh


class Contact(Record):
    """Result of :meth:`Scene.check_pose` or :meth:`Scene.distance`.

    Attributes:
        colliding: True if the object at the pose touches an obstacle.
        obstacle_index: the first colliding obstacle, in the order they were added (for
            a free pose in a distance query, the nearest one); -1 if none.
        obstacle: that obstacle's name, or None.
        distance: minimum distance (m); 0 when colliding; +inf with no obstacles; NaN
            for check_pose.
        point_object, point_obstacle: nearest points in the scene frame (distance
            queries only; NaN otherwise); when colliding, one point where the surfaces
            intersect.

    Collision is exact on the mesh surfaces: touching counts, but a part wholly inside
    another without touching its surface does not.
    """

    __slots__ = ("colliding", "obstacle_index", "obstacle", "distance", "point_object",
                 "point_obstacle")


class Obstacle(Record):
    """A fixed obstacle of a scene: its name, pose and triangle count."""

    __slots__ = ("name", "pose", "triangles")


def _mesh_ptr(mesh):
    if mesh is None:
        return ffi.NULL
    if not isinstance(mesh, Mesh):
        raise argument_error("mesh: expected a demoplan.Mesh, got %s" % type(mesh).__name__)
    return mesh._handle


def _pose_ptr(pose, name="pose"):
    return doubles_in(pose, (7,), name)


class Scene(Handle):
    """Obstacles, the moving object, its start and goal poses and position bounds.

    Either :meth:`load` a JSON scene (committed already), or :meth:`create` one and
    call add_obstacle / set_object / set_start / set_goal / set_bounds, then
    :meth:`commit`. A committed scene is immutable and may be queried from many
    threads; an uncommitted one belongs to one thread.
    """

    _destroy = lib.dp_scene_destroy
    _factories = "Scene.create() or Scene.load()"

    @classmethod
    def create(cls):
        """An empty, editable scene."""
        out = ffi.new("dp_scene **")
        lib.dp_scene_create(new_def("dp_scene_def"), out)
        return cls._adopt(out[0])

    @classmethod
    def load(cls, path):
        """Loads and commits a scene JSON file (mesh paths relative to the file).

        Raises DemoplanError: DP_ERR_IO, DP_ERR_PARSE (naming the field), DP_ERR_UNKNOWN_NAME,
        the mesh loading errors, DP_ERR_NOT_FINITE, DP_ERR_BAD_QUATERNION.
        """
        out = ffi.new("dp_scene **")
        lib.dp_scene_load(path_in(path), out)
        return cls._adopt(out[0])

    def __copy__(self):
        if not self.committed:
            raise TypeError("an uncommitted Scene cannot be copied")
        return self

    def __deepcopy__(self, memo):
        return self.__copy__()

    def __repr__(self):
        if self.closed:
            return "<demoplan.Scene (closed)>"
        return "<demoplan.Scene %d obstacles, object %r, %s>" % (
            self.obstacle_count, self.object_name,
            "committed" if self.committed else "editable")

    # -- building --------------------------------------------------------------

    def add_obstacle(self, name, mesh, pose):
        """Adds a fixed obstacle (unique name, 1..63 bytes) at `pose`; the mesh is shared."""
        p = _pose_ptr(pose)
        lib.dp_scene_add_obstacle(self._handle, name_in(name), _mesh_ptr(mesh), p.ptr)

    def set_object(self, name, mesh, mesh_pose=None):
        """Sets the moving object; mesh_pose (object frame -> mesh frame), None = identity."""
        p = _pose_ptr(mesh_pose, "mesh_pose")
        lib.dp_scene_set_object(self._handle, name_in(name), _mesh_ptr(mesh), p.ptr)

    def set_start(self, pose):
        """Sets the object's start pose."""
        lib.dp_scene_set_start(self._handle, _pose_ptr(pose).ptr)

    def set_goal(self, pose):
        """Sets the object's goal pose."""
        lib.dp_scene_set_goal(self._handle, _pose_ptr(pose).ptr)

    def set_bounds(self, min_xyz, max_xyz):
        """Sets the bounds of the object's position (m); min < max on every axis."""
        lo = doubles_in(min_xyz, (3,), "min_xyz")
        hi = doubles_in(max_xyz, (3,), "max_xyz")
        lib.dp_scene_set_bounds(self._handle, lo.ptr, hi.ptr)

    def commit(self):
        """Builds the collision structures and freezes the scene.

        DP_ERR_INVALID_STATE names what is missing; a failed commit changes nothing.
        """
        lib.dp_scene_commit(self._handle)

    # -- queries ---------------------------------------------------------------

    @property
    def committed(self):
        """True once committed (loaded scenes are)."""
        return bool(lib.dp_scene_is_committed(self._handle))

    def validate(self):
        """Checks that start and goal are inside the bounds and collision-free.

        Returns None; raises DemoplanError DP_ERR_OUT_OF_BOUNDS or DP_ERR_IN_COLLISION
        (the message says start or goal and names the obstacle), DP_ERR_INVALID_STATE.
        """
        lib.dp_scene_validate(self._handle)

    @property
    def obstacle_count(self):
        """Number of obstacles."""
        return int(lib.dp_scene_obstacle_count(self._handle))

    def obstacle_name(self, i):
        """Name of obstacle i."""
        i = index_in(i, self.obstacle_count, "obstacles")
        name = text(lib.dp_scene_obstacle_name(self._handle, i))
        if name is None:
            lib.dp_scene_obstacle_info(self._handle, i, ffi.NULL, ffi.NULL)  # the library's message
            raise argument_error("obstacle index %d is out of range" % i, Status.ERR_OUT_OF_RANGE)
        return name

    @property
    def obstacle_names(self):
        """Names of all obstacles, in order."""
        return [self.obstacle_name(i) for i in range(self.obstacle_count)]

    def obstacle(self, i):
        """Obstacle i as an :class:`Obstacle` (name, pose, triangles)."""
        name = self.obstacle_name(i)
        i = index_in(i, self.obstacle_count, "obstacles")
        pose, triangles = OutDoubles(7), ffi.new("size_t *")
        lib.dp_scene_obstacle_info(self._handle, i, pose.ptr, triangles)
        return Obstacle(name=name, pose=pose.value(), triangles=int(triangles[0]))

    @property
    def obstacles(self):
        """All obstacles as a list of :class:`Obstacle`."""
        return [self.obstacle(i) for i in range(self.obstacle_count)]

    @property
    def object_name(self):
        """Name of the moving object, or None if none is set."""
        return text(lib.dp_scene_object_name(self._handle))

    @property
    def object_triangles(self):
        """Triangle count of the moving object (0 if none)."""
        return int(lib.dp_scene_object_triangles(self._handle))

    @property
    def start(self):
        """The start pose; DP_ERR_INVALID_STATE if not set."""
        out = OutDoubles(7)
        lib.dp_scene_start(self._handle, out.ptr)
        return out.value()

    @property
    def goal(self):
        """The goal pose; DP_ERR_INVALID_STATE if not set."""
        out = OutDoubles(7)
        lib.dp_scene_goal(self._handle, out.ptr)
        return out.value()

    @property
    def bounds(self):
        """The position bounds as (min_xyz, max_xyz); DP_ERR_INVALID_STATE if not set."""
        lo, hi = OutDoubles(3), OutDoubles(3)
        lib.dp_scene_bounds(self._handle, lo.ptr, hi.ptr)
        return lo.value(), hi.value()

    def _contact(self, c):
        index = int(c.obstacle_index)
        name = self.obstacle_name(index) if 0 <= index < self.obstacle_count else None
        return Contact(colliding=bool(c.colliding), obstacle_index=index, obstacle=name,
                       distance=float(c.distance), point_object=from_c_array(c.point_object),
                       point_obstacle=from_c_array(c.point_obstacle))

    def check_pose(self, pose):
        """Places the object at `pose` and tests it against every obstacle (exact, boolean).

        Bounds are not checked. Needs a committed scene (else DP_ERR_INVALID_STATE).
        """
        c = ffi.new("dp_contact *")
        lib.dp_scene_check_pose(self._handle, _pose_ptr(pose).ptr, c)
        return self._contact(c)

    def distance(self, pose):
        """As :meth:`check_pose`, plus the minimum distance and the nearest points."""
        c = ffi.new("dp_contact *")
        lib.dp_scene_distance(self._handle, _pose_ptr(pose).ptr, c)
        return self._contact(c)

    # -- task constraints ------------------------------------------------------

    def set_constraints(self, frame=None, bounded=None, locked=None, rpy_min=None, rpy_max=None):
        """Sets rotation ranges and locked axes of the object (dp_scene_set_constraints).

        frame: "start" (default) or "scene" (or FRAME_*). bounded: the rotation axes whose
        rpy_min/rpy_max apply; locked: axes that must not move; each a mask of AXIS_* or a
        list of names ("x", "y", "z", "roll", "pitch", "yaw"). rpy_min/rpy_max: 3 angles
        (rad). Fields left out keep dp_scene_constraints_init's defaults.
        """
        options = {"frame": _named(frame, FRAMES, "frame"),
                   "bounded": _axes(bounded, "bounded"), "locked": _axes(locked, "locked"),
                   "rpy_min": rpy_min, "rpy_max": rpy_max}
        keep = []
        c = make_def("dp_scene_constraints", {k: v for k, v in options.items() if v is not None},
                     keep)
        lib.dp_scene_set_constraints(self._handle, c)

    @property
    def constraints(self):
        """The scene's constraints as a dict (frame, bounded, locked, rpy_min, rpy_max)."""
        c = new_def("dp_scene_constraints")
        lib.dp_scene_get_constraints(self._handle, c)
        values = struct_dict(c[0])
        del values["struct_size"]
        return values


AXES = {name: MACROS["DP_AXIS_" + name.upper()] for name in ("x", "y", "z", "roll", "pitch", "yaw")}
FRAMES = {"start": MACROS["DP_FRAME_START"], "scene": MACROS["DP_FRAME_SCENE"]}


def _named(value, names, field):
    if isinstance(value, str):
        if value.lower() not in names:
            raise argument_error("%s: unknown %r; expected one of %s"
                                 % (field, value, ", ".join(names)), Status.ERR_UNKNOWN_NAME)
        return names[value.lower()]
    return value


def _axes(value, field):
    if value is None or isinstance(value, int):
        return value
    mask = 0
    for name in ([value] if isinstance(value, str) else value):
        mask |= _named(name, AXES, field) if isinstance(name, str) else int(name)
    return mask
