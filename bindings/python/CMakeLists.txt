# Installs the demoplan Python package (pure Python over the C library through cffi).
# The top-level CMakeLists.txt adds this directory.

set(DEMOPLAN_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Install directory of the Python package: relative to CMAKE_INSTALL_PREFIX, or absolute")

# The package finds the library through _install_location.py, which records the library
# directory relative to the installed package (absolute if the package directory is).
if(IS_ABSOLUTE "${DEMOPLAN_PYTHON_INSTALL_DIR}")
  set(_dp_py_libdir "${CMAKE_INSTALL_FULL_LIBDIR}")
else()
  file(RELATIVE_PATH _dp_py_libdir "/prefix/${DEMOPLAN_PYTHON_INSTALL_DIR}/demoplan"
       "/prefix/${CMAKE_INSTALL_LIBDIR}")
endif()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/_install_location.py CONTENT [[
"""Written by the CMake install rule: where the installed package finds the library."""

LIBDIR = "@_dp_py_libdir@"
]] @ONLY)

install(DIRECTORY demoplan DESTINATION ${DEMOPLAN_PYTHON_INSTALL_DIR}
  PATTERN "__pycache__" EXCLUDE PATTERN "*.pyc" EXCLUDE PATTERN "_install_location.py" EXCLUDE)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/_install_location.py
  DESTINATION ${DEMOPLAN_PYTHON_INSTALL_DIR}/demoplan)
