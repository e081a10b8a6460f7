#!/usr/bin/env bash
# Runs Debian's cargo on this workspace the way CI can: /usr/bin/cargo with /usr/bin/rustc
# (not a rustup toolchain that may come first on PATH), offline, with Cargo.lock as
# checked in, CARGO_HOME and the target directory inside WORK_DIR (nothing written to
# the source tree or ~/.cargo). The library is found through DEMOPLAN_LIB_DIR, else
# pkg-config (PKG_CONFIG_PATH): see demoplan-sys/build.rs.
#   cargo.sh WORK_DIR COMMAND [ARGS...]    e.g. cargo.sh build/rust test
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
work=$1; shift
command=$1; shift
for tool in /usr/bin/cargo /usr/bin/rustc /usr/bin/rustdoc; do
  [ -x "$tool" ] || { echo "cargo.sh: $tool missing (scripts/install-deps installs it)" >&2; exit 1; }
done
mkdir -p "$work"
work=$(cd "$work" && pwd)
export CARGO_HOME="$work/cargo-home" CARGO_TARGET_DIR="$work/target"
export RUSTC=/usr/bin/rustc RUSTDOC=/usr/bin/rustdoc
cd "$here"
exec /usr/bin/cargo "$command" --offline --locked "$@"
