# The library's modules as build targets (issue 14). Each folder of src/ is one module
# (docs/architecture.md draws the graph); its module.cmake calls dp_module(), which makes
# its target and states the modules it may include, and nothing else may be included:
#
#   dp_module(<name> [DIR <folder under src/>] [TARGET <target>] [STATIC]
#             [DEPENDS <module>...] [LIBS <third-party target>...] SOURCES <file>...)
#
# The module's code is compiled with one include root of its own, a folder of the build
# tree holding links to its own folder of src/ and to those of its DEPENDS, instead of
# all of src/. So `#include "robot/x.hpp"` in plan/ fails to compile: "robot/x.hpp: No
# such file". A module also sees what its DEPENDS depend on (their roots come with
# them), since their headers include those; the exact direct edges are checked by the
# test modules.include_graph (scripts/check-module-graph), which compares every include
# of src/ with the DEPENDS written here and with docs/architecture.md.
#
# A module's DEPENDS must be defined before it, so the graph has no cycle. The target is
# an object library demoplan_<name>_objects (or <target>; STATIC: a static library).
# Every module also sees the public header (include/demoplan.h).
set(DEMOPLAN_MODULE_ROOTS ${PROJECT_BINARY_DIR}/module_include)
set(DEMOPLAN_MODULE_GRAPH ${PROJECT_BINARY_DIR}/module_graph.txt)
file(WRITE ${DEMOPLAN_MODULE_GRAPH}
  "# module folder: the modules it may include (written by cmake/modules.cmake)\n")
set_property(GLOBAL PROPERTY DEMOPLAN_MODULES "")

# Links <root>/<dir> to src/<dir>, unless a folder above it is already linked.
function(dp_link_module_dir root dir)
  set(prefix "")
  string(REPLACE "/" ";" parts "${dir}")
  foreach(part IN LISTS parts)
    string(APPEND prefix "${part}")
    if(IS_SYMLINK ${root}/${prefix})
      return()
    endif()
    string(APPEND prefix "/")
  endforeach()
  get_filename_component(parent ${root}/${dir} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src/${dir} ${root}/${dir} SYMBOLIC)
endfunction()

function(dp_module name)
  cmake_parse_arguments(M "STATIC" "DIR;TARGET" "DEPENDS;LIBS;SOURCES" ${ARGN})
  if(M_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "dp_module(${name}): unknown arguments ${M_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT M_DIR)
    set(M_DIR ${name})
  endif()
  if(NOT M_TARGET)
    set(M_TARGET demoplan_${name}_objects)
  endif()
  get_property(defined GLOBAL PROPERTY DEMOPLAN_MODULES)
  if(name IN_LIST defined)
    message(FATAL_ERROR "dp_module(${name}) is defined twice")
  endif()

  set(root ${DEMOPLAN_MODULE_ROOTS}/${name})
  file(REMOVE_RECURSE ${root})
  file(MAKE_DIRECTORY ${root})
  set(dep_targets "")
  foreach(dep IN LISTS M_DEPENDS)
    if(NOT dep IN_LIST defined)
      message(FATAL_ERROR "dp_module(${name}): module '${dep}' is not defined before it "
                          "(a module depends only on modules defined earlier: no cycles)")
    endif()
    get_property(dep_dir GLOBAL PROPERTY DEMOPLAN_MODULE_DIR_${dep})
    get_property(dep_target GLOBAL PROPERTY DEMOPLAN_MODULE_TARGET_${dep})
    dp_link_module_dir(${root} ${dep_dir})
    list(APPEND dep_targets ${dep_target})
  endforeach()
  # Its own folder last: a dependency's folder may hold it (render's vision/render).
  dp_link_module_dir(${root} ${M_DIR})

  list(TRANSFORM M_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/src/${M_DIR}/)
  if(M_STATIC)
    add_library(${M_TARGET} STATIC ${M_SOURCES})
  else()
    add_library(${M_TARGET} OBJECT ${M_SOURCES})
  endif()
  target_include_directories(${M_TARGET} PUBLIC ${PROJECT_SOURCE_DIR}/include ${root})
  target_compile_definitions(${M_TARGET} PUBLIC DEMOPLAN_BUILDING)
  # Object libraries pass on usage requirements (roots, third-party libraries), not their
  # objects: the libraries of src/CMakeLists.txt collect those.
  target_link_libraries(${M_TARGET} PUBLIC ${dep_targets} ${M_LIBS} PRIVATE demoplan_warnings)

  set_property(GLOBAL APPEND PROPERTY DEMOPLAN_MODULES ${name})
  set_property(GLOBAL PROPERTY DEMOPLAN_MODULE_DIR_${name} ${M_DIR})
  set_property(GLOBAL PROPERTY DEMOPLAN_MODULE_TARGET_${name} ${M_TARGET})
  list(JOIN M_DEPENDS " " deps)
  file(APPEND ${DEMOPLAN_MODULE_GRAPH} "${name} ${M_DIR}: ${deps}\n")
endfunction()

# The object-library targets of the given modules.
function(dp_module_targets out)
  set(targets "")
  foreach(m IN LISTS ARGN)
    get_property(t GLOBAL PROPERTY DEMOPLAN_MODULE_TARGET_${m})
    if(NOT t)
      message(FATAL_ERROR "dp_module_targets: no module '${m}'")
    endif()
    list(APPEND targets ${t})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()
