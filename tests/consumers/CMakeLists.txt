# Installs the tree and builds a C consumer through pkg-config and find_package, and the
# Rust binding's example through pkg-config.
add_test(NAME consumer_install COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh
  ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
# It installs the whole tree, so it must not race the tests that still run.
set_tests_properties(consumer_install PROPERTIES RUN_SERIAL TRUE TIMEOUT 600)
