# The two sanitizer builds of issue 15 that the default build never sees.
#  DEMOPLAN_FUZZ: every library object gets libFuzzer's coverage hooks plus ASan and UBSan
#  (-fsanitize=fuzzer-no-link,...); only the fuzzers in tests/fuzz link -fsanitize=fuzzer,
#  which brings libFuzzer's main(). Needs clang (Debian 12: clang-14, libclang-rt-14-dev).
#  DEMOPLAN_TSAN: everything under ThreadSanitizer, for tests/capi/capi_threads.
if(DEMOPLAN_FUZZ AND DEMOPLAN_TSAN)
  message(FATAL_ERROR "DEMOPLAN_FUZZ and DEMOPLAN_TSAN are separate builds")
endif()
if((DEMOPLAN_FUZZ OR DEMOPLAN_TSAN) AND DEMOPLAN_SANITIZE)
  message(FATAL_ERROR "DEMOPLAN_FUZZ / DEMOPLAN_TSAN replace DEMOPLAN_SANITIZE; pick one")
endif()
if(DEMOPLAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT CMAKE_C_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DEMOPLAN_FUZZ needs clang: -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(DEMOPLAN_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
