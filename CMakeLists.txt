cmake_minimum_required(VERSION 3.22)
project(stereo_sad_fpga VERSION 0.1.0 LANGUAGES CXX)

# SystemC 2.3.4 in Debian is built for C++17: -std=c++20 fails at link time (docs/toolchain.md).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(StereoDependencies)
include(StereoTesting)
include(StereoSanitizers)

add_compile_options(-Wall -Wextra)

add_subdirectory(common)
add_subdirectory(golden)
add_subdirectory(rtl_model)
add_subdirectory(testbench)
add_subdirectory(data)

enable_testing()
add_subdirectory(tests)

include(StereoUnity)
stereo_unity_targets(stereo_cli stereo_checks stereo_eval stereo_tb_lib stereo_golden_lib stereo_synth_lib
                     stereo_dse_lib test_eval_unit test_rtl_unit test_rtl_blocks test_rtl_latency test_data_unit
                     test_resources_unit)
# testbench.cpp and scoreboard.cpp each name their own kKeptMismatches.
stereo_unity_skip(stereo_tb_lib ${CMAKE_SOURCE_DIR}/testbench/testbench.cpp)
