# Tests of the Python binding: the standard library's unittest under the system Python
# (Debian's python3-numpy for the reference math, python3-cffi for the binding and for
# regenerating its declarations in test_cdecl), one ctest test per test_*.py file,
# against the library of this build tree. test_cdecl compiles probes with this build's
# C compiler.

set(DEMOPLAN_TEST_PYTHON /usr/bin/python3 CACHE FILEPATH "Python interpreter of the binding tests")
if(NOT EXISTS "${DEMOPLAN_TEST_PYTHON}")
  message(FATAL_ERROR "The Python binding tests need ${DEMOPLAN_TEST_PYTHON} (scripts/install-deps "
                      "installs python3), or -DDEMOPLAN_TEST_PYTHON=<interpreter>")
endif()

set(_dp_py_env
  "DEMOPLAN_LIBRARY=$<TARGET_FILE:demoplan>"
  "PYTHONPATH=${PROJECT_SOURCE_DIR}/bindings/python"
  "DEMOPLAN_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "DEMOPLAN_SHARED_DIR=${DEMOPLAN_SHARED_DIR}"
  "DEMOPLAN_C_COMPILER=${CMAKE_C_COMPILER}"
  "PYTHONDONTWRITEBYTECODE=1")
if(DEMOPLAN_SANITIZE)
  # An ASan-instrumented library inside an uninstrumented interpreter needs the runtime
  # preloaded, and libstdc++ with it (else ASan cannot intercept __cxa_throw and aborts
  # at the library's first exception). The interpreter's allocations are not leak-checked.
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
    OUTPUT_VARIABLE _dp_libasan OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so
    OUTPUT_VARIABLE _dp_libstdcxx OUTPUT_STRIP_TRAILING_WHITESPACE)
  list(APPEND _dp_py_env "LD_PRELOAD=${_dp_libasan}:${_dp_libstdcxx}" "ASAN_OPTIONS=detect_leaks=0")
endif()

file(GLOB _dp_py_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(_dp_test IN LISTS _dp_py_tests)
  get_filename_component(_dp_name ${_dp_test} NAME_WE)
  add_test(NAME python.${_dp_name}
    COMMAND ${DEMOPLAN_TEST_PYTHON} -m unittest -v ${_dp_name}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.${_dp_name} PROPERTIES
    ENVIRONMENT "${_dp_py_env}" LABELS python TIMEOUT 300)
endforeach()
