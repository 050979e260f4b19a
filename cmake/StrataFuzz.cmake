# STRATA_FUZZ: every target is compiled for libFuzzer (coverage, no main), AddressSanitizer and
# UndefinedBehaviorSanitizer, so that the readers and the library code under them are all
# instrumented; tests/fuzz links its fuzz_<name> programs with -fsanitize=fuzzer. Clang only.
if(STRATA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "STRATA_FUZZ needs clang (libFuzzer), got ${CMAKE_CXX_COMPILER_ID}: "
                        "configure with -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang "
                        "(scripts/fuzz.sh does)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
