#!/usr/bin/env bash
# Installs the built tree into a staging prefix (not on any search path), then builds
# tests/consumers/consumer.c against it three times -- through pkg-config (whose --libs alone
# must make a program that starts), statically from libdemoplan.a with pkg-config --static
# (Libs.private must be complete), and through find_package -- and runs them, also with
# the vision module moved away; then runs the installed Python package and builds and
# runs the Rust binding's whole-job example against the prefix (pkg-config, rpath).
# Also checks that the shared library exports dp_* symbols only and does not need
# OpenCV, and that the vision module exports its table getter only.
set -euo pipefail
# Nothing but what the installed files say may find the library.
unset LD_LIBRARY_PATH DEMOPLAN_LIBRARY DEMOPLAN_VISION_MODULE DEMOPLAN_LOADER_DIR
build=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
work="$build/consumers"
prefix="$work/prefix"
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$prefix" >/dev/null

lib=$(find "$prefix" -name libdemoplan.so.0 | head -n1)
[ -n "$lib" ] || { echo "libdemoplan.so.0 not installed under $prefix"; exit 1; }
libdir=$(dirname "$lib")

echo "== exported symbols"
# Type A is the version script's node name (DEMOPLAN_0), not a symbol of code or data.
bad=$(nm -D --defined-only "$lib" | awk '$2 != "A" {print $3}' | grep -v '^dp_' || true)
if [ -n "$bad" ]; then echo "symbols other than dp_* exported:"; echo "$bad" | head -20; exit 1; fi
echo "$(nm -D --defined-only "$lib" | awk '$2 != "A"' | wc -l) symbols, all dp_*"

echo "== the vision module"
module="$libdir/libdemoplan-vision.so.0"
[ -e "$module" ] || { echo "$module not installed"; exit 1; }
exports=$(nm -D --defined-only "$module" | awk '$2 != "A" {sub(/@.*/, "", $3); print $3}')
[ "$exports" = demoplan_vision_module ] || { echo "the vision module exports: $exports" | head -20; exit 1; }
if readelf -d "$lib" | grep NEEDED | grep -E 'opencv|apriltag'; then
  echo "libdemoplan.so.0 needs OpenCV or AprilTag: it must load them with the module only"; exit 1
fi
echo "libdemoplan.so.0 needs $(readelf -d "$lib" | grep -c NEEDED) libraries, none of OpenCV's"

echo "== pkg-config consumer"
export PKG_CONFIG_PATH="$libdir/pkgconfig"
# No -Wl,-rpath and no LD_LIBRARY_PATH: demoplan.pc's Libs must be enough.
cc -std=c99 -Wall -Wextra -pedantic -Werror "$src/tests/consumers/consumer.c" -o "$work/consumer_pc" \
  $(pkg-config --cflags --libs demoplan) -lm
(cd "$work" && ./consumer_pc)

echo "== without the vision module"
mv "$module" "$module.moved"
status=0
(cd "$work" && ./consumer_pc --without-vision) || status=$?
mv "$module.moved" "$module"
[ "$status" = 0 ] || exit "$status"

echo "== static library consumer (pkg-config --static)"
# libdemoplan.a with demoplan.pc's Libs.private, the archive named by its path (with the
# shared library beside it, -ldemoplan would take the .so). The program must link with
# nothing else and run its mesh and vision calls (vision linked in: no module).
archive="$libdir/libdemoplan.a"
[ -f "$archive" ] || { echo "$archive not installed (DEMOPLAN_BUILD_STATIC)"; exit 1; }
static_libs=$(pkg-config --static --libs demoplan | sed 's/-ldemoplan\b//')
c++ -o "$work/consumer_static" -x c -std=c99 -Wall -Wextra -pedantic -Werror \
  "$src/tests/consumers/consumer.c" $(pkg-config --cflags demoplan) -x none "$archive" $static_libs -lm
if readelf -d "$work/consumer_static" | grep NEEDED | grep -q 'libdemoplan'; then
  echo "consumer_static needs the shared libdemoplan: it must be linked from the archive"; exit 1
fi
(cd "$work" && ./consumer_static)

echo "== CMake find_package consumer"
cmake -S "$src/tests/consumers/cmake_project" -B "$work/cmake_build" \
  -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/cmake_build" >/dev/null
(cd "$work" && ./cmake_build/consumer)

echo "== Python package"
# The installed package, found through PYTHONPATH alone, must find the installed library
# (no DEMOPLAN_LIBRARY), run without the source tree, and load OpenCV only for vision.
pydir=$(dirname "$(find "$prefix" -path '*/demoplan/_install_location.py' | head -n1)")
[ -n "$pydir" ] && [ "$pydir" != . ] || { echo "the Python package is not installed under $prefix"; exit 1; }
(cd "$work" && env PYTHONPATH="$(dirname "$pydir")" \
  PYTHONDONTWRITEBYTECODE=1 /usr/bin/python3 - "$prefix" <<'PY'
import os, sys
prefix = os.path.realpath(sys.argv[1])
import demoplan
def mapped(part):
    with open("/proc/self/maps") as f:
        return any(part in line for line in f)
path = os.path.realpath(demoplan.library_path())
assert path.startswith(prefix + os.sep), "library %s is not the installed one" % path
assert os.path.realpath(demoplan.__file__).startswith(prefix + os.sep), demoplan.__file__
assert not mapped("libopencv"), "import demoplan loaded OpenCV"
demo = demoplan.Demo.from_poses([[0.01 * i, 0, 0, 1, 0, 0, 0] for i in range(12)])
ranking = demoplan.rank(demo)
assert len(ranking.top(3)) == 3
assert demoplan.detect_markers(bytes(32 * 32), width=32, height=32) == []
assert mapped(os.path.join(prefix, "")) and mapped("libdemoplan-vision.so.0")
print("python: demoplan %s from %s, vision module loaded on the first vision call"
      % (demoplan.version_string(), path))
PY
)

echo "== Rust consumer (bindings/rust through pkg-config, against the installed prefix)"
if [ -x /usr/bin/cargo ] && [ -x /usr/bin/rustc ]; then
  # Its own cargo folder (not the rust.* tests' <build>/rust), kept between runs so only
  # the first run compiles; DEMOPLAN_LIB_DIR unset so that pkg-config finds the prefix.
  rust_work="$build/rust-consumer"
  env -u DEMOPLAN_LIB_DIR "$src/bindings/rust/cargo.sh" "$rust_work" build --quiet --example whole_job
  example="$rust_work/target/debug/examples/whole_job"
  resolved=$(ldd "$example" | awk '$1 == "libdemoplan.so.0" {print $3}')
  resolved=$(realpath -e "$resolved" 2>/dev/null || echo "$resolved")
  case "$resolved" in
    "$libdir"/*) echo "whole_job links $resolved" ;;
    *) echo "whole_job resolves libdemoplan.so.0 to '$resolved', not the prefix's $libdir"; exit 1 ;;
  esac
  mkdir -p "$work/rust-out"
  "$example" "$src" "$work/rust-out"
  [ -s "$work/rust-out/trajectory.json" ] || { echo "the Rust consumer wrote no trajectory"; exit 1; }
else
  echo "Debian's cargo and rustc are missing (scripts/install-deps installs them)"
  exit 1
fi
