# Labels: unit (no simulation), sim (SystemC simulation), middlebury (reads ../shared/middlebury; skips
# cleanly when absent), slow (long simulations).
# sc_main for test executables that link SystemC (which owns main()).
add_library(stereo_sc_gtest_main OBJECT support/sc_gtest_main.cpp)
target_link_libraries(stereo_sc_gtest_main PUBLIC GTest::gtest stereo_systemc)

add_subdirectory(eval)
add_subdirectory(golden)
add_subdirectory(data)
add_subdirectory(rtl)
add_subdirectory(tb)
add_subdirectory(tools)

# Fuzz targets (tests/fuzz): their seed corpora replay as unit tests; tools/fuzz.sh builds and runs the fuzzers.
option(STEREO_FUZZ_TESTS "Replay the fuzz targets' seed corpora as unit tests" ON)
if(STEREO_FUZZ_TESTS OR STEREO_FUZZ)
  add_subdirectory(fuzz)
endif()
add_subdirectory(resources)
add_subdirectory(hdl)
add_subdirectory(synth)
