#!/usr/bin/env bash
# Installs the built tree into a staging prefix, then builds tests/consumers/consumer.c
# against it twice -- through pkg-config and through find_package -- and runs both.
# Also checks that the shared library exports dp_* symbols only, and builds and runs the
# Rust binding's whole-job example against the prefix (pkg-config, rpath).
set -euo pipefail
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

echo "== pkg-config consumer"
export PKG_CONFIG_PATH="$libdir/pkgconfig"
cc -std=c99 -Wall -Wextra -pedantic -Werror "$src/tests/consumers/consumer.c" -o "$work/consumer_pc" \
  $(pkg-config --cflags --libs demoplan) -lm -Wl,-rpath,"$libdir"
"$work/consumer_pc"

echo "== CMake find_package consumer"
cmake -S "$src/tests/consumers/cmake_project" -B "$work/cmake_build" \
  -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/cmake_build" >/dev/null
"$work/cmake_build/consumer"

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
