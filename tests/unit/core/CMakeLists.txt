dp_add_gtest(core_tests pose_test.cpp input_file_test.cpp isolated_loader_test.cpp xml_depth_test.cpp
  json_fields_test.cpp)

# The misbehaving helper that isolated_loader_test runs.
add_executable(fake_loader fake_loader.cpp)
target_link_libraries(fake_loader PRIVATE demoplan_loader_main)
target_compile_definitions(core_tests PRIVATE FAKE_LOADER="$<TARGET_FILE:fake_loader>")
add_dependencies(core_tests fake_loader)
