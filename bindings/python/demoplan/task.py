"""Task files: one file names a whole job, one call runs it (``dp_task_load_json``,
``dp_task_run``): the demonstration (a recording or a pose CSV) to the object path and
the robot's trajectory, with a report of every stage."""

import json

from ._args import path_in
from ._defs import make_def
from ._handle import Handle
from ._lib import ffi, lib, struct_dict, text
from .demo import Demo
from .errors import DemoplanError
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


class Task(Handle):
    """A loaded task file (immutable); see docs/file-formats.md for the format."""

    _destroy = lib.dp_task_destroy
    _factories = "Task.load()"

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
            return TaskResult._adopt_run(out[0], e.message)
        return TaskResult._adopt_run(out[0], "")


class TaskResult(Handle):
    """What a run made and its report (immutable). The objects (:attr:`demo`,
    :attr:`ranking`, :attr:`path`, :attr:`trajectory`, :attr:`scene`, :attr:`robot`)
    belong to the result; each is None when its stage did not make it."""

    _destroy = lib.dp_task_result_destroy
    _factories = "Task.run() or run_task()"

    @classmethod
    def _adopt_run(cls, ptr, message):
        r = cls._adopt(ptr)
        r._message = message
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
