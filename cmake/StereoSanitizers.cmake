# STEREO_SANITIZE=ON builds the project's own code with AddressSanitizer and UndefinedBehaviorSanitizer, so the
# test suite fails on the first out-of-bounds access, use after free, leak or undefined operation.
# Included from the root CMakeLists.txt before any target is defined: the flags reach every target the project
# builds and nothing else (SystemC, OpenCV and GoogleTest come prebuilt from Debian and stay uninstrumented).
# tools/test.sh builds such a tree in build-asan and runs the unit and sim tests in it.
# STEREO_FUZZ=ON (clang only; tools/fuzz.sh sets it) adds libFuzzer's coverage instrumentation as well, and makes
# tests/fuzz build each fuzz target as a libFuzzer executable; it implies the sanitizers.
option(STEREO_SANITIZE "Build with -fsanitize=address,undefined (tests stop at the first finding)" OFF)
option(STEREO_FUZZ "Build the libFuzzer executables of tests/fuzz (clang; implies STEREO_SANITIZE)" OFF)

if(STEREO_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "STEREO_FUZZ needs clang++ (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}")
endif()

if(STEREO_SANITIZE OR STEREO_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "STEREO_SANITIZE needs GCC or Clang, not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  # -fno-sanitize-recover: undefined behaviour aborts the test instead of printing a line that nobody reads.
  # -fno-omit-frame-pointer: readable stacks in the reports, even at -O1 and above.
  set(STEREO_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_compile_options(${STEREO_SANITIZE_FLAGS})
  add_link_options(${STEREO_SANITIZE_FLAGS})
  message(STATUS "STEREO_SANITIZE: building with ${STEREO_SANITIZE_FLAGS}")
endif()

if(STEREO_FUZZ)
  # Coverage feedback for the fuzzer from every library a target links; the fuzz executables themselves link
  # with -fsanitize=fuzzer (tests/fuzz/CMakeLists.txt), which brings libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
