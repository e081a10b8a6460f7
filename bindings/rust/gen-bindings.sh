#!/usr/bin/env bash
# Generates the Rust declarations of demoplan-sys from include/demoplan.h with Debian's
# bindgen, formatted by Debian's rustfmt (named explicitly: another rustfmt on PATH, e.g.
# rustup's, formats differently and would make the checked-in file depend on the machine).
#   gen-bindings.sh [OUT]   OUT defaults to demoplan-sys/src/bindings.rs
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
header="$here/../../include/demoplan.h"
out=${1:-$here/demoplan-sys/src/bindings.rs}
for tool in /usr/bin/bindgen /usr/bin/rustfmt; do
  [ -x "$tool" ] || { echo "gen-bindings: $tool missing (scripts/install-deps installs it)" >&2; exit 1; }
done
# Every dp_* function and type and DP_* macro; size_t as usize; macros as signed
# integers (dp_status, the coordinate, fit and outcome codes are int32_t).
RUSTFMT=/usr/bin/rustfmt /usr/bin/bindgen "$header" \
  --allowlist-function 'dp_.*' --allowlist-type 'dp_.*' --allowlist-var 'DP_.*' \
  --size_t-is-usize --default-macro-constant-type signed \
  --output "$out.tmp"
mv "$out.tmp" "$out"
