# The clang sanitizer builds of issue 15 (make test-asan / fuzz, make test-tsan).
#  DEMOPLAN_FUZZ: every object (library, tests, tools) gets ASan, UBSan and libFuzzer's
#  coverage hooks (-fsanitize=fuzzer-no-link: counters and comparison callbacks, which
#  the sanitizer runtime answers with no-ops in a program without libFuzzer); the
#  libFuzzer targets of tests/fuzz link -fsanitize=fuzzer, which brings libFuzzer's
#  main(). So one build runs the unit and C API tests under ASan+UBSan and the fuzzers.
#  Needs clang (Debian 12: clang-14, libclang-rt-14-dev).
#  DEMOPLAN_TSAN: everything under ThreadSanitizer, for tests/capi/capi_threads.
#  DEMOPLAN_SANITIZE (CMakeLists.txt) is the same ASan+UBSan with gcc, without fuzzers.
if(DEMOPLAN_FUZZ AND DEMOPLAN_TSAN)
  message(FATAL_ERROR "DEMOPLAN_FUZZ and DEMOPLAN_TSAN are separate builds")
endif()
if((DEMOPLAN_FUZZ OR DEMOPLAN_TSAN) AND DEMOPLAN_SANITIZE)
  message(FATAL_ERROR "DEMOPLAN_FUZZ / DEMOPLAN_TSAN replace DEMOPLAN_SANITIZE; pick one")
endif()
if(DEMOPLAN_FUZZ OR DEMOPLAN_TSAN)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT CMAKE_C_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DEMOPLAN_FUZZ / DEMOPLAN_TSAN need clang: -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
  endif()
endif()
if(DEMOPLAN_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  # The C test programs load a C++ library checked by UBSan's C++ parts (vptr, function
  # types), whose handlers clang links into C++ programs only: a C program asks for them,
  # and for libstdc++, which they use.
  add_link_options(-fsanitize=address,undefined -fsanitize-link-c++-runtime)
  string(APPEND CMAKE_C_STANDARD_LIBRARIES " -lstdc++")
endif()
if(DEMOPLAN_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
# Whether the unit tests run under ASan+UBSan (either compiler): the tests that cannot
# (an uninstrumented interpreter or Rust program loading the library) or must not leak-
# check (capi_limits) look at this.
if(DEMOPLAN_SANITIZE OR DEMOPLAN_FUZZ)
  set(DEMOPLAN_ASAN_UBSAN ON)
else()
  set(DEMOPLAN_ASAN_UBSAN OFF)
endif()
# clang links its sanitizer runtimes into programs only, so a shared library built with
# one has undefined __asan_* / __tsan_* references that the program resolves.
if(DEMOPLAN_FUZZ OR DEMOPLAN_TSAN)
  set(DEMOPLAN_NO_UNDEFINED OFF)
else()
  set(DEMOPLAN_NO_UNDEFINED ON)
endif()
