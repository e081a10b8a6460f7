"""Robots: URDF models, their chain, forward and inverse kinematics, collision checks."""

from ._args import index_in, name_in, path_in, strings_in
from ._arrays import OutDoubles, doubles_in
from ._defs import make_def
from ._handle import Handle
from ._lib import MACROS, ffi, lib, struct_dict, text
from ._record import Record
from .errors import Status, argument_error

JOINT_TYPES = {MACROS["DP_JOINT_" + n.upper()]: n for n in
               ("fixed", "revolute", "continuous", "prismatic", "floating", "planar")}
PAIR_REASONS = {MACROS["DP_PAIR_" + n.upper()]: n for n in ("srdf", "adjacent", "never", "always")}


class JointInfo(Record):
    """A joint of the model (dp_joint_info); ``type`` is "revolute", "prismatic"..."""

    __slots__ = ("name", "parent_link", "child_link", "type", "has_position_limits", "lower",
                 "upper", "max_velocity", "max_effort", "mimic_joint", "mimic_multiplier",
                 "mimic_offset")


class IkResult(Record):
    """dp_robot_ik's answer: the joint values ``q`` and how well they reach the pose."""

    __slots__ = ("q", "solved", "attempts", "iterations", "position_error", "orientation_error")


class RobotContact(Record):
    """dp_robot_check's answer, with names: ``link`` and ``other_link`` (self-collision)
    are link names or None, ``obstacle`` the scene obstacle's index or -1."""

    __slots__ = ("colliding", "link", "other_link", "obstacle")


def _robot_def(base_link, tip_link, package_dirs, rest_joints, options, keep):
    exclude = ("base_link", "tip_link", "package_dirs", "package_dir_count",
               "rest_joint_names", "rest_joint_values", "rest_joint_count")
    d = make_def("dp_robot_def", options, keep, exclude=exclude)
    for field, value in (("base_link", base_link), ("tip_link", tip_link)):
        buf = ffi.NULL if value is None else ffi.new("char[]", name_in(value, field))
        keep.append(buf)
        setattr(d, field, buf)
    if package_dirs is not None:
        d.package_dirs, d.package_dir_count = strings_in(package_dirs, "package_dirs", keep)
    if rest_joints is not None:
        if not isinstance(rest_joints, dict):
            raise argument_error("rest_joints: expected a dict {joint name: value}")
        d.rest_joint_names, d.rest_joint_count = strings_in(list(rest_joints), "rest_joints", keep)
        values = doubles_in(list(rest_joints.values()), (len(rest_joints),), "rest_joints")
        keep.append(values)
        d.rest_joint_values = values.ptr
    return d


class Robot(Handle):
    """A URDF robot model and, when ``tip_link`` is given, the chain from base to tip.

    Immutable once loaded: share it across threads. Joint vectors (``q``) have
    :attr:`dof` values in chain order (:attr:`chain_joint_names`).
    """

    _destroy = lib.dp_robot_destroy
    _factories = "Robot.load() or Robot.from_urdf_string()"

    @classmethod
    def load(cls, path, base_link=None, tip_link=None, *, package_dirs=None, rest_joints=None,
             **options):
        """Loads a URDF file.

        base_link/tip_link: the chain (tip None: the model only, no kinematics).
        package_dirs: folders for package:// mesh paths. rest_joints: {joint name: value}
        for joints outside the chain during collision checks. Every other dp_robot_def
        field is a keyword: tool_pose, require_meshes, srdf_path, self_collision_samples,
        joint_limits_path. Raises DemoplanError: DP_ERR_IO, DP_ERR_PARSE, DP_ERR_UNKNOWN_NAME
        (links, joints), ... (dp_robot_load_urdf in demoplan.h).
        """
        keep = []
        d = _robot_def(base_link, tip_link, package_dirs, rest_joints, options, keep)
        out = ffi.new("dp_robot **")
        lib.dp_robot_load_urdf(path_in(path), d, out)
        return cls._adopt(out[0])

    @classmethod
    def from_urdf_string(cls, xml, base_dir=None, base_link=None, tip_link=None, *,
                         package_dirs=None, rest_joints=None, **options):
        """As :meth:`load`, from the URDF text; relative mesh paths from ``base_dir``."""
        keep = []
        d = _robot_def(base_link, tip_link, package_dirs, rest_joints, options, keep)
        out = ffi.new("dp_robot **")
        lib.dp_robot_from_urdf_string(name_in(xml, "xml"), path_in(base_dir, "base_dir"), d, out)
        return cls._adopt(out[0])

    def __repr__(self):
        if self.closed:
            return "<demoplan.Robot (closed)>"
        return "<demoplan.Robot %r, %d links, dof %d>" % (self.name, len(self.link_names),
                                                          self.dof)

    # -- model -----------------------------------------------------------------

    @property
    def name(self):
        return text(lib.dp_robot_name(self._handle))

    @property
    def link_names(self):
        """Every link of the model, in model order (indices as in RobotContact)."""
        h = self._handle
        return [text(lib.dp_robot_link_name(h, i)) for i in range(lib.dp_robot_link_count(h))]

    def joint(self, i):
        """Joint i of the model (negative counts from the end) as a :class:`JointInfo`."""
        n = lib.dp_robot_joint_count(self._handle)
        info = ffi.new("dp_joint_info *")
        lib.dp_robot_joint_info(self._handle, index_in(i, n, "joints"), info)
        values = struct_dict(info[0])
        values["type"] = JOINT_TYPES.get(values["type"], str(values["type"]))
        values["has_position_limits"] = bool(values["has_position_limits"])
        return JointInfo(**values)

    @property
    def joints(self):
        """Every joint of the model as a list of :class:`JointInfo`."""
        return [self.joint(i) for i in range(lib.dp_robot_joint_count(self._handle))]

    @property
    def dof(self):
        """Number of chain variables (0 without a chain)."""
        return int(lib.dp_robot_dof(self._handle))

    @property
    def chain_joint_names(self):
        """Names of the chain's variables, base to tip."""
        joints = self.joints
        return [joints[lib.dp_robot_chain_joint(self._handle, k)].name for k in range(self.dof)]

    @property
    def chain_limits(self):
        """(max_velocity, max_acceleration) of the chain, dof values each (0: not given)."""
        v, a = OutDoubles(self.dof), OutDoubles(self.dof)
        lib.dp_robot_chain_limits(self._handle, v.ptr, a.ptr, self.dof)
        return v.value(), a.value()

    @property
    def default_scaling(self):
        """(velocity, acceleration) default scaling factors of the joint_limits.yaml (or 1)."""
        v, a = ffi.new("double *"), ffi.new("double *")
        lib.dp_robot_default_scaling(self._handle, v, a)
        return v[0], a[0]

    def info(self):
        """A summary dict: name, links, joints (dicts), dof, chain joints and limits."""
        info = {"name": self.name, "links": self.link_names,
                "joints": [j._asdict() for j in self.joints], "dof": self.dof}
        if self.dof:
            velocity, acceleration = self.chain_limits
            info.update(chain=self.chain_joint_names, max_velocity=velocity,
                        max_acceleration=acceleration)
        return info

    # -- kinematics and collision ----------------------------------------------

    def _q(self, q, name="q"):
        return doubles_in(q, (None,), name)

    def middle(self):
        """The middle of every chain joint's range (0 for a joint without limits)."""
        joints = self.joints
        middle = []
        for k in range(self.dof):
            j = joints[lib.dp_robot_chain_joint(self._handle, k)]
            middle.append(0.5 * (j.lower + j.upper) if j.has_position_limits else 0.0)
        return middle

    def fk(self, q):
        """The tool pose (base frame) at joint values ``q`` (dof values)."""
        qin = self._q(q)
        out = OutDoubles(7)
        lib.dp_robot_fk(self._handle, qin.ptr, qin.rows, out.ptr)
        return out.value()

    def ik(self, pose, seed=None, **options):
        """Joint values that put the tool at ``pose`` (base frame), from ``seed`` (dof
        values; None: :meth:`middle`). Every dp_ik_def field is a keyword
        (position_tolerance, orientation_tolerance, max_iterations, max_attempts,
        random_seed, time_limit_s, should_stop). Returns an :class:`IkResult` (not solved
        is a result, not an error)."""
        keep = []
        d = make_def("dp_ik_def", options, keep)
        dof = self.dof
        if seed is None:
            seed = self.middle()
        s = self._q(seed, "seed")
        if s.rows != dof:
            raise argument_error("seed: %d values for dof %d" % (s.rows, dof))
        q, result = OutDoubles(max(dof, 1)), ffi.new("dp_ik_result *")
        lib.dp_robot_ik(self._handle, doubles_in(pose, (7,), "pose").ptr, s.ptr, dof, d, q.ptr,
                        result)
        values = q.value()[:dof]
        return IkResult(q=values, solved=bool(result.solved), attempts=result.attempts,
                        iterations=result.iterations, position_error=result.position_error,
                        orientation_error=result.orientation_error)

    def check(self, q, scene=None, world_T_base=None):
        """Collision of the robot at ``q``: self-collision, and against ``scene``'s
        obstacles (placed at ``world_T_base``, None: identity) when a scene is given."""
        from .scene import Scene
        if scene is not None and not isinstance(scene, Scene):
            raise argument_error("scene: expected a demoplan.Scene or None")
        qin = self._q(q)
        base = doubles_in(world_T_base, (7,), "world_T_base")
        c = ffi.new("dp_robot_contact *")
        lib.dp_robot_check(self._handle, ffi.NULL if scene is None else scene._handle, base.ptr,
                           qin.ptr, qin.rows, c)
        names = self.link_names
        return RobotContact(colliding=bool(c.colliding),
                            link=names[c.link] if c.link >= 0 else None,
                            other_link=names[c.other_link] if c.other_link >= 0 else None,
                            obstacle=int(c.obstacle))

    def collision_pairs(self, disabled=False):
        """Self-collision pairs as (link, link, reason): the checked ones (reason None) or,
        with ``disabled``, the skipped ones with "srdf", "adjacent", "never" or "always"."""
        which = 1 if disabled else 0
        count = ffi.new("size_t *")
        lib.dp_robot_collision_pairs(self._handle, which, ffi.NULL, ffi.NULL, 0, count)
        n = count[0]
        pairs, reasons = ffi.new("int32_t[]", 2 * n), ffi.new("int32_t[]", n)
        lib.dp_robot_collision_pairs(self._handle, which, pairs, reasons, n, count)
        names = self.link_names
        return [(names[pairs[2 * k]], names[pairs[2 * k + 1]], PAIR_REASONS.get(reasons[k]))
                for k in range(n)]

    def time_parameterize(self, waypoints, **options):
        """A timed :class:`Trajectory` through (n, dof) joint waypoints, rest to rest.

        Every dp_timing_def field is a keyword: max_velocity, max_acceleration (dof
        values), path_tolerance, rate_hz, velocity_scaling, acceleration_scaling.
        """
        from .trajectory import Trajectory
        dof = self.dof
        if dof == 0:
            raise argument_error("the robot has no chain (give tip_link)", Status.ERR_INVALID_STATE)
        keep = []
        d = make_def("dp_timing_def", options, keep,
                     lengths={"max_velocity": dof, "max_acceleration": dof})
        w = doubles_in(waypoints, (None, dof), "waypoints")
        out = ffi.new("dp_trajectory **")
        lib.dp_robot_time_parameterize(self._handle, w.ptr, w.rows, d, out)
        return Trajectory._adopt(out[0])
