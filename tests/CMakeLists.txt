include(GoogleTest)

# A gtest executable over the internal library. Tests find the shared data through
# DEMOPLAN_SHARED_DIR and the project's own files through DEMOPLAN_SOURCE_DIR.
function(dp_add_gtest name)
  add_executable(${name} ${ARGN})
  dp_gtest_setup(${name})
  dp_reuse_pch(${name} dp_test_pch)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120
    PROPERTIES ENVIRONMENT "DEMOPLAN_SHARED_DIR=${DEMOPLAN_SHARED_DIR}")
endfunction()

function(dp_gtest_setup name)
  target_link_libraries(${name} PRIVATE demoplan_internal GTest::gtest GTest::gtest_main
    demoplan_warnings)
  add_dependencies(${name} ${DEMOPLAN_LOADERS})  # meshes and calibration files load through it
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)
  target_compile_definitions(${name} PRIVATE
    DEMOPLAN_SHARED_DIR="${DEMOPLAN_SHARED_DIR}"
    DEMOPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DEMOPLAN_PYTHON="${Python3_EXECUTABLE}")
endfunction()

# The unit tests' precompiled header (cmake/pch.cmake), compiled once in a target set up
# as they are, with an empty source (gtest_main is its main).
add_executable(dp_test_pch unit/pch_host.cpp)
dp_gtest_setup(dp_test_pch)
dp_precompile(dp_test_pch ${DEMOPLAN_PCH_TESTS})

add_subdirectory(unit)
add_subdirectory(capi)
add_subdirectory(headertest)
foreach(dir modules python rust cli consumers)
  add_subdirectory(${dir})
endforeach()
