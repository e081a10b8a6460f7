"""Task files: one file names a whole job, one call runs it (``dp_task_load_json``,
``dp_task_run``): the demonstration (a recording or a pose CSV) to the object path and
the robot's trajectory, with a report of every stage."""

from ._args import path_in
from ._defs import make_def
from ._rank_def import make_rank_def
from ._handle import Handle
from ._lib import ffi, lib, struct_dict, text
from .demo import Demo
from .errors import DemoplanError, argument_error
from .plan import Path
from .ranking import Ranking
from .robot import Robot
from .scene import Scene
from .trajectory import Trajectory


def _borrowed(cls):
    """A subclass of a wrapper whose handle belongs to a TaskResult: never destroyed by
    itself; it keeps the result alive as long as it is used."""
    return type(cls.__name__, (cls,), {"_destroy": staticmethod(lambda ptr: None),
                                       "__module__": cls.__module__})


_VIEWS = {name: (_borrowed(cls), getattr(lib, "dp_task_result_" + name))
          for name, cls in (("scene", Scene), ("robot", Robot), ("demo", Demo),
                            ("ranking", Ranking), ("path", Path), ("trajectory", Trajectory))}


_RANK_ARGS = ("coordinate", "fit", "degree", "smoothing", "derivative", "min_range_m",
              "min_range_rad")


def _expect(value, cls, name):
    if not isinstance(value, cls):
        raise argument_error("%s: expected a demoplan.%s, got %s"
                             % (name, cls.__name__, type(value).__name__))


class Task(Handle):
    """A loaded task file, or a task built with :meth:`create` and the setters; see
    docs/file-formats.md for the format and docs/guide.md for an example."""

    _destroy = lib.dp_task_destroy
    _factories = "Task.load() or Task.create()"

    _scene = _robot = None  # borrowed by the task (set_scene, set_robot): kept alive here

    @classmethod
    def create(cls):
        """An empty task (dp_task_create): give it a scene and a demonstration with
        :meth:`set_scene` and :meth:`set_demo`, optionally a robot with :meth:`set_robot`."""
        out = ffi.new("dp_task **")
        lib.dp_task_create(out)
        return cls._adopt(out[0])

    def set_demo(self, demo, times=None):
        """The demonstration: a :class:`Demo`, or (n, 7) poses x y z qw qx qy qz of the
        moving part in the scene frame (with ``times`` in s, or None for 1/30 s steps).
        The task keeps its own copy; it replaces a task file's recording or CSV."""
        if not isinstance(demo, Demo):
            demo = Demo.from_poses(demo, times)
        elif times is not None:
            raise argument_error("times: give them with poses, not with a Demo")
        lib.dp_task_set_demo(self._handle, demo._handle)

    def set_scene(self, scene):
        """The scene (a committed :class:`Scene`), used by the task and its results; the
        task keeps a reference to it."""
        _expect(scene, Scene, "scene")
        lib.dp_task_set_scene(self._handle, scene._handle)
        self._scene = scene

    def set_robot(self, robot, **options):
        """The robot (a :class:`Robot` with a chain) for the trajectory stage, with every
        :func:`plan_robot` keyword (world_T_base, object_T_tool, velocity_scaling,
        max_velocity, time_limit_s, ...). None removes the robot: the run then ends with
        the object path."""
        if robot is None:
            if options:
                raise argument_error("set_robot(None) takes no options")
            lib.dp_task_set_robot(self._handle, ffi.NULL, ffi.NULL)
            self._robot = None
            return
        _expect(robot, Robot, "robot")
        dof = robot.dof
        keep = []
        d = make_def("dp_robot_plan_def", options, keep, exclude=("should_stop",),
                     lengths={"seed": dof, "max_velocity": dof, "max_acceleration": dof})
        lib.dp_task_set_robot(self._handle, robot._handle, d)
        self._robot = robot

    def set_rank(self, **options):
        """The ranking options: :func:`rank`'s keywords (coordinate, fit, degree,
        smoothing, derivative, min_range_m, min_range_rad)."""
        unknown = set(options) - set(_RANK_ARGS)
        if unknown:
            raise argument_error("unknown %s; expected %s"
                                 % (", ".join(sorted(unknown)), ", ".join(_RANK_ARGS)))
        args = dict.fromkeys(_RANK_ARGS)
        args.update(options)
        keep = []
        lib.dp_task_set_rank_def(self._handle, make_rank_def(keep=keep, **args))

    def set_plan(self, **options):
        """The planning options: :func:`plan_object`'s dp_plan_def keywords (planner,
        seed, time_limit, ...); the run's should_stop and progress apply."""
        keep = []
        d = make_def("dp_plan_def", options, keep, exclude=("rank", "should_stop", "progress"))
        lib.dp_task_set_plan_def(self._handle, d)

    @classmethod
    def load(cls, path):
        """Reads and checks a task file. Raises DemoplanError: DP_ERR_IO (the file, or a
        file it names, missing), DP_ERR_PARSE (naming the field; an unknown key),
        DP_ERR_UNSUPPORTED, DP_ERR_UNKNOWN_NAME, DP_ERR_OUT_OF_RANGE, ...
        (dp_task_load_json in demoplan.h)."""
        out = ffi.new("dp_task **")
        lib.dp_task_load_json(path_in(path, "path"), out)
        return cls._adopt(out[0])

    @property
    def file(self):
        return text(lib.dp_task_file(self._handle))

    def run(self, **options):
        """Runs the task; returns a :class:`TaskResult` whether or not every stage was
        done (see ``.ok``, ``.status``, ``.failed_stage``). Keywords are the fields of
        ``dp_task_run_def``: time_limit_s, should_stop() (True cancels),
        progress(stage, done, total, elapsed_s), override_seed and seed (or ``seed=N``
        alone). Bad arguments raise DemoplanError."""
        if "seed" in options and "override_seed" not in options:
            options["override_seed"] = 1
        progress = options.get("progress")
        if callable(progress):  # the stage name as str, not a char *
            options["progress"] = lambda stage, done, total, t: progress(text(stage), done, total, t)
        keep = []
        d = make_def("dp_task_run_def", options, keep)
        out = ffi.new("dp_task_result **")
        try:
            lib.dp_task_run(self._handle, d, out)
        except DemoplanError as e:
            if out[0] == ffi.NULL:
                raise  # nothing ran: bad arguments
            return TaskResult._adopt_run(out[0], e.message, (self._scene, self._robot))
        return TaskResult._adopt_run(out[0], "", (self._scene, self._robot))


class TaskResult(Handle):
    """What a run made and its report (immutable). The objects (:attr:`demo`,
    :attr:`ranking`, :attr:`path`, :attr:`trajectory`, :attr:`scene`, :attr:`robot`)
    belong to the result; each is None when its stage did not make it."""

    _destroy = lib.dp_task_result_destroy
    _factories = "Task.run() or run_task()"

    @classmethod
    def _adopt_run(cls, ptr, message, borrowed):
        r = cls._adopt(ptr)
        r._message = message
        r._borrowed = borrowed  # the task's scene and robot, which the result hands out
        return r

    def _view(self, name):
        cls, get = _VIEWS[name]
        ptr = get(self._handle)
        if ptr == ffi.NULL:
            return None
        view = cls._adopt(ptr)
        view._owner = self  # the result outlives its views
        return view

    @property
    def status(self):
        """DP_OK (0) or the failed stage's status (a negative dp_status)."""
        return int(lib.dp_task_result_status(self._handle))

    @property
    def ok(self):
        return self.status == 0

    @property
    def message(self):
        """dp_last_error() of the run: "<stage>: <outcome>: <message>" ("" when ok)."""
        return self._message

    @property
    def report(self):
        """The report as a dict (format "demoplan.report", docs/file-formats.md)."""
        import json  # here: json costs import demoplan 3 ms, and only reports need it
        return json.loads(text(lib.dp_task_result_report_json(self._handle)))

    def write_report(self, file):
        """Writes report.html: the stage report and SVG plots of what the run made, one
        self-contained page (dp_task_result_write_report, docs/report.md)."""
        lib.dp_task_result_write_report(self._handle, path_in(file, "file"))

    @property
    def failed_stage(self):
        return self.report["failed_stage"]

    @property
    def stages(self):
        """Per stage, the dp_task_stage fields as a dict, with its counters and warnings."""
        out = []
        h = self._handle
        for i in range(lib.dp_task_result_stage_count(h)):
            s = ffi.new("dp_task_stage *")
            lib.dp_task_result_stage(h, i, s)
            d = struct_dict(s[0])
            name, value = ffi.new("const char **"), ffi.new("double *")
            counters = {}
            for k in range(s.counter_count):
                lib.dp_task_result_stage_counter(h, i, k, name, value)
                counters[text(name[0])] = value[0]
            d["counters"] = counters
            d["warnings"] = [text(lib.dp_task_result_stage_warning(h, i, k))
                             for k in range(s.warning_count)]
            out.append(d)
        return out

    scene = property(lambda self: self._view("scene"))
    robot = property(lambda self: self._view("robot"))
    demo = property(lambda self: self._view("demo"))
    ranking = property(lambda self: self._view("ranking"))
    path = property(lambda self: self._view("path"))
    trajectory = property(lambda self: self._view("trajectory"))


def run_task(path, **options):
    """Loads the task file `path` and runs it: ``Task.load(path).run(**options)``."""
    with Task.load(path) as task:
        return task.run(**options)
