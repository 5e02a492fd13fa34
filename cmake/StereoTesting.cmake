# One helper registers every GoogleTest executable with CTest. Each discovered test runs in its own process,
# which SystemC needs: a finished simulation cannot be restarted inside one process.
include(GoogleTest)

# stereo_add_gtest(<name> SOURCES ... LIBS ... LABELS ... [TIMEOUT s])
function(stereo_add_gtest name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock)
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
