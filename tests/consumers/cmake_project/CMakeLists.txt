# A user's CMake project consuming the installed package.
cmake_minimum_required(VERSION 3.16)
project(demoplan_consumer C)
find_package(demoplan 0.1 REQUIRED)
add_executable(consumer ../consumer.c)
target_link_libraries(consumer PRIVATE demoplan::demoplan m)
