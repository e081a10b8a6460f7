"""Run by test_lean_import.py in a fresh interpreter: prints, as JSON, what
``import demoplan`` loaded, then what a first vision call loaded (or its error)."""

import sys

# Standard modules that cost import demoplan 5-50 ms each, which it does not need to
# load (its result records and library search are written without them).
SLOW_STDLIB = ("dataclasses", "inspect", "typing", "pathlib", "json", "ast")
preloaded = set(sys.modules)  # what the interpreter (site, .pth files) loaded itself


def mapped(part):
    with open("/proc/self/maps") as f:
        return any(part in line for line in f)


def state():
    return {"opencv": mapped("libopencv"), "vision_module": mapped("libdemoplan-vision"),
            "numpy": "numpy" in sys.modules}


import demoplan  # noqa: E402

report = {"after_import": state(),
          "slow_stdlib_loaded": sorted(m for m in SLOW_STDLIB
                                       if m in sys.modules and m not in preloaded)}
demoplan.Demo.from_poses([[0.01 * i, 0, 0, 1, 0, 0, 0] for i in range(12)]).close()
report["after_lists"] = state()
try:
    markers = demoplan.detect_markers(bytes(64 * 64), width=64, height=64)
    report["markers"] = len(markers)
except demoplan.DemoplanError as e:
    report["error"] = {"name": e.name, "message": e.message}
report["after_vision"] = state()
import json  # noqa: E402  (after the measurement: json is one of SLOW_STDLIB)

print(json.dumps(report))
