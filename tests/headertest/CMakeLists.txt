# The public header must compile alone as strict C99 and as C++17.
add_library(headertest_c99 OBJECT headertest.c)
set_target_properties(headertest_c99 PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_options(headertest_c99 PRIVATE -Wall -Wextra -pedantic -Werror)
target_include_directories(headertest_c99 PRIVATE ${PROJECT_SOURCE_DIR}/include)

add_library(headertest_cxx17 OBJECT headertest.cpp)
set_target_properties(headertest_cxx17 PROPERTIES CXX_STANDARD 17 CXX_EXTENSIONS OFF)
target_compile_options(headertest_cxx17 PRIVATE -Wall -Wextra -pedantic -Werror)
target_include_directories(headertest_cxx17 PRIVATE ${PROJECT_SOURCE_DIR}/include)

# The ctest entries compile the header again when the tests run (syntax only), so a
# header that stops compiling alone fails a test, not only the build.
set(headertest_flags -Wall -Wextra -pedantic -Werror -fsyntax-only -I${PROJECT_SOURCE_DIR}/include)
add_test(NAME headertest.c99
  COMMAND ${CMAKE_C_COMPILER} -std=c99 ${headertest_flags} ${CMAKE_CURRENT_SOURCE_DIR}/headertest.c)
add_test(NAME headertest.cxx17
  COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 ${headertest_flags} ${CMAKE_CURRENT_SOURCE_DIR}/headertest.cpp)
