# Tests of the Rust binding (bindings/rust), with Debian's cargo and rustc, offline:
#   rust.bindings    the checked-in demoplan-sys/src/bindings.rs is what bindgen makes of
#                    include/demoplan.h today (else: make rust-bindgen)
#   rust.cargo_test  cargo test of both crates (bindgen's layout tests, the safe crate's
#                    tests on the project's data) against this build tree's library
#   rust.whole_job   the example that runs the whole job, from the CSV to the trajectory
# Cargo's home and target live in <build>/rust; the two cargo tests share it, so they
# take a lock instead of waiting on cargo's. The consumer test builds against the
# installed tree in its own folder (tests/consumers/run.sh).

set(_dp_rust ${PROJECT_SOURCE_DIR}/bindings/rust)
# A missing toolchain is an error, not a silently smaller test suite: `make` installs it.
if(NOT EXISTS /usr/bin/bindgen OR NOT EXISTS /usr/bin/cargo)
  message(FATAL_ERROR "Debian's bindgen or cargo is missing: run scripts/install-deps (the Rust "
                      "binding's tests are part of the suite)")
endif()

add_test(NAME rust.bindings COMMAND ${_dp_rust}/check-bindings.sh ${CMAKE_CURRENT_BINARY_DIR}/bindgen)
set_tests_properties(rust.bindings PROPERTIES LABELS rust TIMEOUT 120)

if(DEMOPLAN_ASAN_UBSAN)
  # An uninstrumented Rust program cannot load the ASan-built library (as Python).
  message(STATUS "Rust binding: cargo tests skipped in a sanitizer build")
  return()
endif()

set(_dp_rust_env
  "DEMOPLAN_LIB_DIR=$<TARGET_FILE_DIR:demoplan>"
  "DEMOPLAN_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "DEMOPLAN_SHARED_DIR=${DEMOPLAN_SHARED_DIR}")
set(_dp_cargo ${_dp_rust}/cargo.sh ${PROJECT_BINARY_DIR}/rust)

add_test(NAME rust.cargo_test COMMAND ${_dp_cargo} test --no-fail-fast)
add_test(NAME rust.whole_job COMMAND ${_dp_cargo} run --example whole_job --
  ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
# The first run compiles both crates (about a minute on 2 cores).
set_tests_properties(rust.cargo_test rust.whole_job PROPERTIES
  ENVIRONMENT "${_dp_rust_env}" LABELS rust TIMEOUT 900 RESOURCE_LOCK rust_target)
