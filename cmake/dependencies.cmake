# Every third-party dependency, found once. All come from Debian 12 packages that
# scripts/install-deps installs.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fcl 0.7 REQUIRED)
find_package(assimp 5 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
# OMPL 1.5 exports variables, not targets; wrap them once.
find_package(ompl 1.5 REQUIRED)
add_library(demoplan_ompl INTERFACE)
target_include_directories(demoplan_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(demoplan_ompl INTERFACE ${OMPL_LIBRARIES})
pkg_check_modules(CCD REQUIRED IMPORTED_TARGET ccd)

# SuiteSparse 5.12 on Debian ships neither CMake nor pkg-config files for CHOLMOD.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSE_CONFIG_LIBRARY suitesparseconfig REQUIRED)
add_library(demoplan_cholmod INTERFACE)
target_include_directories(demoplan_cholmod SYSTEM INTERFACE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(demoplan_cholmod INTERFACE ${CHOLMOD_LIBRARY} ${SUITESPARSE_CONFIG_LIBRARY})

if(DEMOPLAN_BUILD_TOOLS)
  find_package(CLI11 2 REQUIRED)
endif()
if(DEMOPLAN_BUILD_TESTS)
  find_package(GTest REQUIRED)
  # Debian's interpreter, which has python3-numpy; not a pyenv or venv one.
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 COMPONENTS Interpreter)
endif()
if(DEMOPLAN_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# OpenCV 4.6 (Debian 12: libopencv-dev, libopencv-contrib-dev) for the vision module:
# ArUco/AprilTag detection, PnP, calibration files, image and video input.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc calib3d aruco videoio imgcodecs)
# AprilTag 3 (Debian 12: libapriltag-dev 3.3): the AprilTag families' detector, which finds
# far more tags on real photos than OpenCV's (vision/apriltag_library.hpp).
pkg_check_modules(apriltag REQUIRED IMPORTED_TARGET apriltag>=3)

# Robot module: URDF parsing with urdfdom (its targets bring tinyxml and console_bridge).
find_package(urdfdom REQUIRED)
# KDL is the peer that the IK benchmark and tests compare with; never linked into the
# library. orocos_kdl 1.5 exports variables, not targets; wrap them once.
find_package(orocos_kdl 1.4 QUIET)
if(orocos_kdl_FOUND)
  find_library(DEMOPLAN_KDL_LIBRARY NAMES ${orocos_kdl_LIBRARIES} orocos-kdl)
endif()
if(orocos_kdl_FOUND AND DEMOPLAN_KDL_LIBRARY)
  add_library(demoplan_kdl INTERFACE)
  target_include_directories(demoplan_kdl SYSTEM INTERFACE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(demoplan_kdl INTERFACE ${DEMOPLAN_KDL_LIBRARY})
elseif(DEMOPLAN_BUILD_BENCH)
  message(WARNING "orocos_kdl (liborocos-kdl-dev) not found: bench_ik is not built")
endif()
