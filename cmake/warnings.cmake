# One set of warnings for all of the project's own code (library modules, helpers, the
# tool, tests, benchmarks): link demoplan_warnings PRIVATE. The C API tests add -Werror
# (tests/capi/CMakeLists.txt); the library does not, so a newer compiler's new warning
# never breaks a user's build.
add_library(demoplan_warnings INTERFACE)
target_compile_options(demoplan_warnings INTERFACE -Wall -Wextra -Wpedantic)
