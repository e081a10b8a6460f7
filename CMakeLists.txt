cmake_minimum_required(VERSION 3.25)

# The version lives in include/demoplan.h; read it so there is one source of truth.
file(STRINGS include/demoplan.h _dp_version_lines REGEX "#define DP_VERSION_(MAJOR|MINOR|PATCH) ")
foreach(_line IN LISTS _dp_version_lines)
  string(REGEX MATCH "DP_VERSION_([A-Z]+) ([0-9]+)" _m "${_line}")
  set(_dp_${CMAKE_MATCH_1} ${CMAKE_MATCH_2})
endforeach()
project(demoplan VERSION ${_dp_MAJOR}.${_dp_MINOR}.${_dp_PATCH} LANGUAGES C CXX)

option(DEMOPLAN_BUILD_TESTS "Build the test suites" ON)
option(DEMOPLAN_BUILD_BENCH "Build the benchmarks" ON)
option(DEMOPLAN_BUILD_TOOLS "Build the demoplan command-line tool" ON)
option(DEMOPLAN_BUILD_STATIC "Also build and install libdemoplan.a (the library's objects archived: no second compile)" ON)
option(DEMOPLAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DEMOPLAN_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; library under ASan+UBSan)" OFF)
option(DEMOPLAN_TSAN "Build with ThreadSanitizer (for the thread tests: make test-tsan)" OFF)
set(DEMOPLAN_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH
    "Shared test data (paper, robots, markers); tests skip without it, fail under CI=true")

# ccache, when present, shares objects between build trees (Release and sanitizer
# builds of one checkout, several checkouts). Never required. It caches a file compiled
# with a precompiled header (cmake/pch.cmake) only with this sloppiness (its manual).
find_program(DEMOPLAN_CCACHE ccache)
if(DEMOPLAN_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${DEMOPLAN_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER /usr/bin/env CCACHE_SLOPPINESS=pch_defines,time_macros
      ${DEMOPLAN_CCACHE})
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_C_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)

if(DEMOPLAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
include(cmake/fuzz_tsan.cmake)
include(cmake/pch.cmake)
include(cmake/warnings.cmake)
include(cmake/modules.cmake)

include(GNUInstallDirs)
include(cmake/dependencies.cmake)

# The isolated loader's helper programs (src/CMakeLists.txt); whatever loads meshes or
# calibration files at run time depends on them.
set(DEMOPLAN_LOADERS demoplan_mesh_loader demoplan_calibration_loader)
add_subdirectory(src)
if(DEMOPLAN_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
add_subdirectory(bindings/python)
if(DEMOPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DEMOPLAN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(DEMOPLAN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
include(cmake/install.cmake)
