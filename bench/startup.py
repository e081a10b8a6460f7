#!/usr/bin/env python3
"""Start-up cost of a client that never calls a vision function (issue 12), as JSON.

For each build given, three programs:
  c_client        bench/startup_client (a C program linked with libdemoplan): start =
                  load + dp_version_string; shared objects and max RSS after ranking and
                  planning from pose arrays ("plan")
  cli_version     `demoplan version`
  python_import   /usr/bin/python3 -c "import demoplan"
and, for the C client, the same work after one vision call ("vision": the module and
OpenCV loaded), the cost that the lean start avoids.

start_ms is the median wall time of --runs runs of the start command (fork to exit,
measured here), work_ms that of the work command (for the C client: ranking and
planning); shared_objects counts the objects the dynamic linker loaded in the work
command (LD_DEBUG=files, dlopen included; the program itself not counted); max_rss_kb is
the largest ru_maxrss of its runs. python_bare is the interpreter alone.

  bench/startup.py --build build [--before BUILD_OF_MAIN --before-source SOURCE_OF_MAIN]
The C client of --build runs against the --before library too (LD_LIBRARY_PATH): the
same program, the old and the new library.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import time

PYTHON = "/usr/bin/python3"


def run_once(cmd, env):
    """(wall seconds, max RSS in KB, stdout) of one run."""
    start = time.perf_counter()
    p = subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    out = p.stdout.read()
    err = p.stderr.read()
    _, status, usage = os.wait4(p.pid, 0)
    wall = time.perf_counter() - start
    p.returncode = os.waitstatus_to_exitcode(status)
    if p.returncode != 0:
        raise RuntimeError("%s failed (%d): %s" % (" ".join(cmd), p.returncode, err.decode()[-2000:]))
    return wall, usage.ru_maxrss, out.decode()


def loaded_objects(cmd, env):
    """Shared objects the dynamic linker loaded in one run (LD_DEBUG=files)."""
    p = subprocess.run(cmd, env=dict(env, LD_DEBUG="files"), capture_output=True, text=True)
    if p.returncode != 0:
        raise RuntimeError("%s failed: %s" % (" ".join(cmd), p.stderr[-2000:]))
    names = set()
    for line in p.stderr.splitlines():
        if "generating link map" in line and "file=" in line:
            names.add(line.split("file=", 1)[1].split(" [", 1)[0])
    return sorted(names)


def measure(start_cmd, work_cmd, env, runs):
    walls = [run_once(start_cmd, env)[0] for _ in range(runs)]
    work = [run_once(work_cmd, env) for _ in range(runs)]
    objects = loaded_objects(work_cmd, env)
    out = work[-1][2].strip()
    return {
        "start_ms": round(1e3 * statistics.median(walls), 1),
        "start_ms_min": round(1e3 * min(walls), 1),
        "work_ms": round(1e3 * statistics.median(w for w, _, _ in work), 1),
        "shared_objects": len(objects),
        "opencv_loaded": any("libopencv" in o for o in objects),
        "max_rss_kb": max(rss for _, rss, _ in work),
        "output": out.splitlines()[-1] if out else "",
    }


def programs(build, source, client):
    """name -> (start command, work command, environment) for one build."""
    lib = os.path.join(build, "src", "libdemoplan.so")
    base = dict(os.environ, PYTHONDONTWRITEBYTECODE="1")
    base.pop("DEMOPLAN_VISION_MODULE", None)
    # The C client of the new build, against this build's library.
    cenv = dict(base, LD_LIBRARY_PATH=os.path.join(build, "src"))
    cli = os.path.join(build, "tools", "demoplan")
    penv = dict(base, DEMOPLAN_LIBRARY=lib, PYTHONPATH=os.path.join(source, "bindings", "python"))
    py = [PYTHON, "-c", "import demoplan"]
    return {
        "c_client": ([client, "version"], [client, "plan"], cenv),
        "c_client_after_vision_call": ([client, "version"], [client, "vision"], cenv),
        "cli_version": ([cli, "version"], [cli, "version"], base),
        "python_import": (py, py, penv),
        # The interpreter alone: the part of python_import that is not demoplan's.
        "python_bare": ([PYTHON, "-c", "pass"], [PYTHON, "-c", "pass"], base),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", required=True, help="build tree of this checkout")
    ap.add_argument("--source", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    ap.add_argument("--before", help="a build tree of the library before the split (e.g. of main)")
    ap.add_argument("--before-source", help="its source tree (for its Python package)")
    ap.add_argument("--runs", type=int, default=21)
    a = ap.parse_args()
    build = os.path.abspath(a.build)
    client = os.path.join(build, "bench", "startup_client")
    builds = {"after": (build, os.path.abspath(a.source))}
    if a.before:
        builds["before"] = (os.path.abspath(a.before), os.path.abspath(a.before_source or a.source))
    result = {"runs": a.runs, "load_average_at_start": [round(x, 2) for x in os.getloadavg()], "builds": {}}
    for name, (b, src) in builds.items():
        progs = programs(b, src, client)
        if name == "before":
            del progs["c_client_after_vision_call"]  # the old library loads OpenCV anyway
            del progs["python_bare"]
        result["builds"][name] = {"build": b, **{k: measure(*v, a.runs) for k, v in progs.items()}}
    result["load_average_at_end"] = [round(x, 2) for x in os.getloadavg()]
    json.dump(result, sys.stdout, indent=2)
    print()


if __name__ == "__main__":
    main()
