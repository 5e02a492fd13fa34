# Fuzz targets of the parsers that read user files and command lines (the contract is in fuzz_target.hpp).
# Every build replays each target's seed corpus, corpus/<target>/, as a unit test (fuzz_replay_<target>), so
# the targets compile and keep passing with g++, and under STEREO_SANITIZE in build-asan.
# With STEREO_FUZZ=ON (clang; tools/fuzz.sh configures build-fuzz so) each target is also a libFuzzer
# executable, <build>/fuzz/fuzz_<target>, that tools/fuzz.sh runs for a while on a copy of its corpus.

# stereo_add_fuzz_target(<target> SUITE <GoogleTest suite name> SOURCES ... LIBS ...)
function(stereo_add_fuzz_target target)
  cmake_parse_arguments(ARG "" "SUITE" "SOURCES;LIBS" ${ARGN})
  stereo_add_gtest(fuzz_replay_${target}
    SOURCES corpus_replay_test.cpp ${ARG_SOURCES}
    LIBS ${ARG_LIBS} GTest::gtest_main
    LABELS unit
    TIMEOUT 60)
  target_compile_definitions(fuzz_replay_${target} PRIVATE
    FUZZ_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}" FUZZ_CORPUS_SUITE=${ARG_SUITE})
  if(STEREO_FUZZ)
    add_executable(fuzz_${target} libfuzzer_entry.cpp ${ARG_SOURCES})
    target_link_libraries(fuzz_${target} PRIVATE ${ARG_LIBS})
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  endif()
endfunction()

stereo_add_fuzz_target(pfm SUITE PfmFuzzCorpus SOURCES fuzz_pfm.cpp LIBS stereo_eval)
stereo_add_fuzz_target(scene_index SUITE SceneIndexFuzzCorpus SOURCES fuzz_scene_index.cpp LIBS stereo_eval)
stereo_add_fuzz_target(calib SUITE CalibFuzzCorpus SOURCES fuzz_calib.cpp LIBS stereo_eval)
stereo_add_fuzz_target(golden_cli SUITE GoldenCliFuzzCorpus SOURCES fuzz_golden_cli.cpp LIBS stereo_golden_options)
