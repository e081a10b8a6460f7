#!/usr/bin/env bash
# ctest rust.bindings: regenerates the declarations into the build tree and fails with
# the diff if they differ from the checked-in demoplan-sys/src/bindings.rs (a header
# change without `make rust-bindgen`).
#   check-bindings.sh WORK_DIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
work=$1
mkdir -p "$work"
"$here/gen-bindings.sh" "$work/bindings.rs"
if ! diff -u "$here/demoplan-sys/src/bindings.rs" "$work/bindings.rs"; then
  echo "bindings/rust/demoplan-sys/src/bindings.rs is out of date with include/demoplan.h:" \
       "run 'make rust-bindgen' and commit the file" >&2
  exit 1
fi
echo "bindings.rs matches include/demoplan.h"
