# The public header must compile alone as strict C99 and as C++17.
add_library(headertest_c99 OBJECT headertest.c)
set_target_properties(headertest_c99 PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_link_libraries(headertest_c99 PRIVATE demoplan_warnings)
target_compile_options(headertest_c99 PRIVATE -Werror)
target_include_directories(headertest_c99 PRIVATE ${PROJECT_SOURCE_DIR}/include)

add_library(headertest_cxx17 OBJECT headertest.cpp)
set_target_properties(headertest_cxx17 PROPERTIES CXX_STANDARD 17 CXX_EXTENSIONS OFF)
target_link_libraries(headertest_cxx17 PRIVATE demoplan_warnings)
target_compile_options(headertest_cxx17 PRIVATE -Werror)
target_include_directories(headertest_cxx17 PRIVATE ${PROJECT_SOURCE_DIR}/include)

# The ctest entries compile the header again when the tests run (syntax only), so a
# header that stops compiling alone fails a test, not only the build.
get_target_property(warnings demoplan_warnings INTERFACE_COMPILE_OPTIONS)
set(headertest_flags ${warnings} -Werror -fsyntax-only -I${PROJECT_SOURCE_DIR}/include)
add_test(NAME headertest.c99
  COMMAND ${CMAKE_C_COMPILER} -std=c99 ${headertest_flags} ${CMAKE_CURRENT_SOURCE_DIR}/headertest.c)
add_test(NAME headertest.cxx17
  COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 ${headertest_flags} ${CMAKE_CURRENT_SOURCE_DIR}/headertest.cpp)

# The library just built against the released ABI (abi/README.md, scripts/abi-check): a
# function removed or changed, a field of a public struct removed, moved or retyped fails
# with abidiff's report; added functions pass. The self-test proves the check still sees a
# moved field (that a suppression does not hide it). The baseline is gcc's description of
# the library; the sanitizer builds (clang) skip both.
if(NOT DEMOPLAN_SANITIZE AND NOT DEMOPLAN_FUZZ AND NOT DEMOPLAN_TSAN)
  find_program(DEMOPLAN_ABIDIFF abidiff REQUIRED)
  add_test(NAME abi.abidiff COMMAND ${PROJECT_SOURCE_DIR}/scripts/abi-check $<TARGET_FILE:demoplan>)
  add_test(NAME abi.abidiff_self_test
    COMMAND ${PROJECT_SOURCE_DIR}/scripts/abi-check --self-test $<TARGET_FILE:demoplan>)
endif()
