# One folder per module, each with its own CMakeLists.txt calling dp_add_gtest().
set(DEMOPLAN_TEST_MODULES "core;demo;geometry;plan;robot;io;report;scenes;vision" CACHE STRING
    "Unit-test folders to build (a subset speeds up working on one module)")
foreach(module IN LISTS DEMOPLAN_TEST_MODULES)
  add_subdirectory(${module})
endforeach()
