# One helper registers every GoogleTest executable with CTest. Each discovered test runs in its own process,
# which SystemC needs: a finished simulation cannot be restarted inside one process.
include(GoogleTest)

# STEREO_TEST_LABELS (a regular expression, empty = every label): a build tree that runs only some labels builds
# only the test executables carrying one of them. tools/test.sh's sanitizer tree runs unit and sim, so it neither
# compiles nor links the hdl, browser and middlebury executables. The others stay defined (EXCLUDE_FROM_ALL) so
# that add_dependencies() and target properties on them still work; `cmake --build --target NAME` builds one.
set(STEREO_TEST_LABELS "" CACHE STRING "Build only the test executables with a label matching this regex (empty: all)")

# stereo_add_gtest(<name> SOURCES ... LIBS ... LABELS ... [TIMEOUT s])
function(stereo_add_gtest name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  set(wanted TRUE)
  if(STEREO_TEST_LABELS)
    set(wanted FALSE)
    foreach(label IN LISTS ARG_LABELS)
      if(label MATCHES "^(${STEREO_TEST_LABELS})$")
        set(wanted TRUE)
      endif()
    endforeach()
  endif()
  set(exclude "")
  if(NOT wanted)
    set(exclude EXCLUDE_FROM_ALL)
  endif()
  add_executable(${name} ${exclude} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock)
  if(NOT wanted)
    return()
  endif()
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  # The environment goes through `cmake -E env` as the tests' launcher: CMake 3.25's gtest_discover_tests splits
  # a list-valued ENVIRONMENT property into separate properties, so only its first variable would be set.
  set_property(TARGET ${name} PROPERTY CROSSCOMPILING_EMULATOR
    "${CMAKE_COMMAND};-E;env;SYSTEMC_DISABLE_COPYRIGHT_MESSAGE=1;STEREO_SOURCE_DIR=${CMAKE_SOURCE_DIR};STEREO_BIN_DIR=${CMAKE_BINARY_DIR}/bin")
  gtest_discover_tests(${name}
    DISCOVERY_TIMEOUT 60
    PROPERTIES
      LABELS "${ARG_LABELS}"
      TIMEOUT ${ARG_TIMEOUT}
      SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endfunction()
