// Empty on purpose: dp_test_pch exists to compile the unit tests' precompiled header
// (tests/CMakeLists.txt, cmake/pch.cmake).
