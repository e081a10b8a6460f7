include(GoogleTest)

# A gtest executable over the internal library. Tests find the shared data through
# DEMOPLAN_SHARED_DIR and the project's own files through DEMOPLAN_SOURCE_DIR.
function(dp_add_gtest name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE demoplan_internal GTest::gtest GTest::gtest_main)
  add_dependencies(${name} ${DEMOPLAN_LOADERS})  # meshes and calibration files load through it
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)
  target_compile_definitions(${name} PRIVATE
    DEMOPLAN_SHARED_DIR="${DEMOPLAN_SHARED_DIR}"
    DEMOPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DEMOPLAN_PYTHON="${Python3_EXECUTABLE}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120
    PROPERTIES ENVIRONMENT "DEMOPLAN_SHARED_DIR=${DEMOPLAN_SHARED_DIR}")
endfunction()

add_subdirectory(unit)
add_subdirectory(capi)
add_subdirectory(headertest)
foreach(dir python rust cli consumers)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
