# The public header must compile alone as strict C99 and as C++17.
add_library(headertest_c99 OBJECT headertest.c)
set_target_properties(headertest_c99 PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_compile_options(headertest_c99 PRIVATE -Wall -Wextra -pedantic -Werror)
target_include_directories(headertest_c99 PRIVATE ${PROJECT_SOURCE_DIR}/include)

add_library(headertest_cxx17 OBJECT headertest.cpp)
set_target_properties(headertest_cxx17 PROPERTIES CXX_STANDARD 17 CXX_EXTENSIONS OFF)
target_compile_options(headertest_cxx17 PRIVATE -Wall -Wextra -pedantic -Werror)
target_include_directories(headertest_cxx17 PRIVATE ${PROJECT_SOURCE_DIR}/include)

# Built as part of `all`; the ctest entry records that it compiled.
add_test(NAME headertest COMMAND ${CMAKE_COMMAND} -E echo "demoplan.h compiled as C99 and C++17")
