# Precompiled headers: much of a file's compile time here is parsing the same third-party
# headers, and CI builds the library three times (Release, ASan+UBSan, TSan). Each set
# below is what most files of its targets include: Eigen (79 of the library's 137 files),
# OpenCV (the vision stage), GoogleTest (every unit test), CLI11 (13 of the tool's 15).
# Measured with gcc 12 -O3 (parse of the headers vs loading their .gch): std + Eigen
# 2.0 vs 0.5 s, + GoogleTest 2.8 vs 1.0 s, + OpenCV 2.7 vs 0.7 s, std + CLI11 6.6 vs
# 4.5 s. Left out: nlohmann-json (0.9 s to parse, 0.9 s more to load: no gain, a loss for
# the files without it), and what only a few files include (OMPL: 22, FCL: 4, assimp: 1),
# since every file of the target would load it. Off with -DDEMOPLAN_PCH=OFF (e.g. to
# check that each file includes what it uses).
option(DEMOPLAN_PCH "Precompile the common third-party headers" ON)

set(DEMOPLAN_PCH_STD
  <algorithm> <array> <cmath> <cstddef> <cstdint> <cstdio> <cstdlib> <cstring>
  <filesystem> <fstream> <functional> <limits> <map> <memory> <optional> <sstream>
  <string> <utility> <vector>)
set(DEMOPLAN_PCH_CORE ${DEMOPLAN_PCH_STD} <Eigen/Core> <Eigen/Geometry>)
set(DEMOPLAN_PCH_VISION ${DEMOPLAN_PCH_CORE} <opencv2/core.hpp> <opencv2/imgproc.hpp>
  <opencv2/calib3d.hpp>)
set(DEMOPLAN_PCH_TESTS ${DEMOPLAN_PCH_CORE} <random> <gtest/gtest.h>)
# The command-line tool: a C API client, no Eigen of its own.
set(DEMOPLAN_PCH_TOOLS ${DEMOPLAN_PCH_STD} <CLI/CLI.hpp>)

# dp_precompile(<target> <header>...): the target compiles these headers once.
function(dp_precompile target)
  if(DEMOPLAN_PCH)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()

# dp_reuse_pch(<target> <from>): the target uses <from>'s precompiled header (same
# compiler flags and code model: both executables, or both libraries).
function(dp_reuse_pch target from)
  if(DEMOPLAN_PCH)
    target_precompile_headers(${target} REUSE_FROM ${from})
  endif()
endfunction()
