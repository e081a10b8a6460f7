"""Timed joint trajectories, and the robot motion that carries the object along a path."""

from ._args import path_in
from ._arrays import doubles_in, read_rows
from ._defs import make_def
from ._handle import Handle
from ._lib import ffi, lib, struct_dict, text
from .errors import argument_error



def robot_plan_outcome_name(outcome):
    """The library's name of a DP_ROBOT_PLAN_* value, or the number as text if unknown."""
    name = text(lib.dp_robot_plan_outcome_name(outcome))
    return name if name is not None else str(outcome)


class Trajectory(Handle):
    """A timed joint trajectory (immutable): points at a fixed rate, rest to rest.

    Arrays: :attr:`times` (n,), :attr:`positions`, :attr:`velocities`,
    :attr:`accelerations` (n, dof), joints in :attr:`joint_names` order.
    """

    _destroy = lib.dp_trajectory_destroy
    _factories = "plan_robot() or Robot.time_parameterize()"

    def __len__(self):
        return int(lib.dp_trajectory_count(self._handle))

    def __repr__(self):
        if self.closed:
            return "<demoplan.Trajectory (closed)>"
        return "<demoplan.Trajectory %s, %d points, %.3f s>" % (self.outcome, len(self),
                                                                self.duration)

    @property
    def dof(self):
        return int(lib.dp_trajectory_dof(self._handle))

    @property
    def duration(self):
        """Seconds from the first point to the last."""
        return float(lib.dp_trajectory_duration(self._handle))

    @property
    def joint_names(self):
        h = self._handle
        return [text(lib.dp_trajectory_joint_name(h, i)) for i in range(self.dof)]

    @property
    def times(self):
        return read_rows(lib.dp_trajectory_times, self._handle)

    @property
    def positions(self):
        return read_rows(lib.dp_trajectory_positions, self._handle, self.dof)

    @property
    def velocities(self):
        return read_rows(lib.dp_trajectory_velocities, self._handle, self.dof)

    @property
    def accelerations(self):
        return read_rows(lib.dp_trajectory_accelerations, self._handle, self.dof)

    @property
    def report(self):
        """dp_robot_plan_report as a dict; ``outcome`` as a name ("solved", "no_ik"...)."""
        r = ffi.new("dp_robot_plan_report *")
        lib.dp_trajectory_plan_report(self._handle, r)
        values = struct_dict(r[0])
        del values["reserved"]
        values["outcome"] = robot_plan_outcome_name(values["outcome"])
        return values

    @property
    def outcome(self):
        """"solved", "no_ik", "planning_failed", "timeout", "cancelled" or "in_collision"."""
        return self.report["outcome"]

    @property
    def solved(self):
        return self.outcome == "solved"

    @property
    def message(self):
        """Why an unsolved plan failed ("" when solved)."""
        return text(lib.dp_trajectory_message(self._handle))

    def write_json(self, file):
        """Writes the ROS JointTrajectory-shaped JSON (docs/file-formats.md)."""
        lib.dp_trajectory_write_json(self._handle, path_in(file, "file"))

    def write_csv(self, file):
        """Writes the CSV: time_from_start, position.<joint>..., velocity..., acceleration..."""
        lib.dp_trajectory_write_csv(self._handle, path_in(file, "file"))


def plan_robot(robot, scene, path, **options):
    """The robot's joint trajectory carrying the scene's object along ``path`` (a
    :class:`Path` or (n, 7) world_T_object poses), IK along it, joint-space planning
    across breaks, timing, every sample checked (dp_plan_robot).

    Every dp_robot_plan_def field is a keyword: world_T_base, object_T_tool (7 numbers),
    seed, max_velocity, max_acceleration (dof values), default_max_acceleration,
    max_translation_step, max_rotation_step, max_joint_step, check_resolution,
    path_tolerance, rate_hz, time_limit_s, should_stop (callable), random_seed,
    self_collision, check_held_object, velocity_scaling, acceleration_scaling.
    Returns a :class:`Trajectory` whatever the outcome (``.solved``, ``.message``); bad
    input raises DemoplanError.
    """
    from .plan import Path
    from .robot import Robot
    from .scene import Scene
    if not isinstance(robot, Robot):
        raise argument_error("robot: expected a demoplan.Robot, got %s" % type(robot).__name__)
    if not isinstance(scene, Scene):
        raise argument_error("scene: expected a demoplan.Scene, got %s" % type(scene).__name__)
    poses = doubles_in(path.poses if isinstance(path, Path) else path, (None, 7), "path")
    dof = robot.dof
    keep = []
    d = make_def("dp_robot_plan_def", options, keep,
                 lengths={"seed": dof, "max_velocity": dof, "max_acceleration": dof})
    out = ffi.new("dp_trajectory **")
    lib.dp_plan_robot(robot._handle, scene._handle, poses.ptr, poses.rows, d, out)
    return Trajectory._adopt(out[0])
