# The library's modules, one target each (cmake/modules.cmake; docs/architecture.md),
# defined in the order of their dependencies: each module.cmake names what its module may
# include. The shared library is made of every module's objects but vision's, and loads
# vision's (with capi_vision's) as the module libdemoplan-vision.so on the first vision
# call (capi/vision_module.hpp), so that a process that never calls one never loads
# OpenCV; the optional static library and the internal test library contain all.
include(core/module.cmake)
include(demo/module.cmake)
include(geometry/module.cmake)
include(vision/module.cmake)
include(plan/module.cmake)
include(robot/module.cmake)
include(io/module.cmake)
include(task/module.cmake)
include(report/module.cmake)
include(capi/module.cmake)
dp_module_targets(DEMOPLAN_CORE_MODULES core demo geometry plan robot io task report capi)
dp_module_targets(DEMOPLAN_VISION_MODULES vision capi_vision)

# Precompiled headers (cmake/pch.cmake): one for the modules without OpenCV, one for those
# with it, each compiled once and reused by the others (same flags and definitions).
dp_precompile(demoplan_core_objects ${DEMOPLAN_PCH_CORE})
foreach(t IN LISTS DEMOPLAN_CORE_MODULES)
  if(NOT t STREQUAL demoplan_core_objects)
    dp_reuse_pch(${t} demoplan_core_objects)
  endif()
endforeach()
dp_precompile(demoplan_vision_objects ${DEMOPLAN_PCH_VISION})
dp_reuse_pch(demoplan_capi_vision_objects demoplan_vision_objects)

# The public shared library: only dp_* symbols leave it (hidden visibility plus the
# version script, which also hides symbols of static archives linked in).
add_library(demoplan SHARED)
target_link_libraries(demoplan PRIVATE ${DEMOPLAN_CORE_MODULES} demoplan_warnings)
# Its vision entry points load and call the module (shared library only).
target_sources(demoplan PRIVATE capi/vision_loader.cpp capi/vision_calls.cpp)
target_include_directories(demoplan PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(demoplan PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/capi/demoplan.map
  EXPORT_NAME demoplan)
target_link_options(demoplan PRIVATE
  "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/capi/demoplan.map" "LINKER:--as-needed")
# Under clang's sanitizers the runtime is linked into programs only: the library's
# __asan_* / __tsan_* references are resolved by the program that loads it.
if(DEMOPLAN_NO_UNDEFINED)
  target_link_options(demoplan PRIVATE "LINKER:--no-undefined")
endif()
add_library(demoplan::demoplan ALIAS demoplan)

# The vision module, installed next to the library with its version: the vision objects,
# and of the core's objects those they call, taken from an archive of them by the linker.
# The core's process state (last error, log sink, input limits) is not among them: the
# module reaches the core's through the services it is given (vision_module_entry.cpp).
add_library(demoplan_core_archive STATIC)
target_link_libraries(demoplan_core_archive PRIVATE ${DEMOPLAN_CORE_MODULES})
add_library(demoplan_vision SHARED)
target_link_libraries(demoplan_vision PRIVATE ${DEMOPLAN_VISION_MODULES} demoplan_core_archive
  demoplan_warnings)
target_sources(demoplan_vision PRIVATE capi/vision_module_entry.cpp core/loader_build_tree.cpp)
set_target_properties(demoplan_vision PROPERTIES
  OUTPUT_NAME demoplan-vision
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/capi/vision_module.map)
target_link_options(demoplan_vision PRIVATE
  "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/capi/vision_module.map" "LINKER:--as-needed")
if(DEMOPLAN_NO_UNDEFINED)
  target_link_options(demoplan_vision PRIVATE "LINKER:--no-undefined")
endif()
# Whatever runs the shared library may make a vision call.
add_dependencies(demoplan demoplan_vision)

if(DEMOPLAN_BUILD_STATIC)
  add_library(demoplan_static STATIC)
  target_link_libraries(demoplan_static PRIVATE ${DEMOPLAN_CORE_MODULES} ${DEMOPLAN_VISION_MODULES})
  target_sources(demoplan_static PRIVATE core/loader_build_tree.cpp)
  target_include_directories(demoplan_static PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_definitions(demoplan_static INTERFACE DEMOPLAN_STATIC)
  set_target_properties(demoplan_static PROPERTIES OUTPUT_NAME demoplan)
endif()

# Internal static library for the C++ unit tests, which reach past the C API.
add_library(demoplan_internal STATIC)
target_link_libraries(demoplan_internal PUBLIC ${DEMOPLAN_CORE_MODULES} ${DEMOPLAN_VISION_MODULES})

# The isolated loader's helpers (core/isolated_loader.hpp), in <libdir>/demoplan/ next to
# the library, in the build tree as when installed, where the library looks for them.
# Linked --as-needed: the mesh helper loads assimp but not OpenCV, which costs ms a start.
set(DEMOPLAN_LOADER_BUILD_DIR ${CMAKE_CURRENT_BINARY_DIR}/demoplan)
include(loader/module.cmake)
target_link_libraries(demoplan_loader_main PUBLIC $<LINK_ONLY:demoplan_internal>)
foreach(helper mesh calibration)
  add_executable(demoplan_${helper}_loader loader/${helper}_loader.cpp)
  target_link_libraries(demoplan_${helper}_loader PRIVATE demoplan_loader_main demoplan_warnings)
  target_link_options(demoplan_${helper}_loader PRIVATE "LINKER:--as-needed")
  set_target_properties(demoplan_${helper}_loader PROPERTIES
    OUTPUT_NAME demoplan-${helper}-loader RUNTIME_OUTPUT_DIRECTORY ${DEMOPLAN_LOADER_BUILD_DIR})
endforeach()
add_dependencies(demoplan ${DEMOPLAN_LOADERS})
add_dependencies(demoplan_vision ${DEMOPLAN_LOADERS})
# Programs linked with the internal library (tests, benchmarks) find the build tree's
# helpers; the shipped libraries carry no build path.
target_sources(demoplan PRIVATE core/loader_build_tree.cpp)
target_sources(demoplan_internal PRIVATE core/loader_build_tree.cpp)
target_compile_definitions(demoplan_internal PRIVATE
  DEMOPLAN_BUILD_TREE_LOADER_DIR="${DEMOPLAN_LOADER_BUILD_DIR}")

# The renderer of the tests' synthetic images (a module of its own, under vision/).
include(vision/render/module.cmake)
