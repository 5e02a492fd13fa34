# tests/tb: the whole model in the testbench. One simulation per test process.
set(TB_TEST_LIBS stereo_tb_lib stereo_scenegen stereo_sc_gtest_main)
stereo_add_gtest(test_tb_regression
  SOURCES regression_test.cpp
  LIBS ${TB_TEST_LIBS}
  LABELS sim
  TIMEOUT 300)
stereo_add_gtest(test_tb_sequence
  SOURCES sequence_test.cpp
  LIBS ${TB_TEST_LIBS}
  LABELS sim
  TIMEOUT 300)
stereo_add_gtest(test_tb_edge_clock
  SOURCES edge_clock_test.cpp
  LIBS ${TB_TEST_LIBS}
  LABELS sim
  TIMEOUT 60)
stereo_add_gtest(test_tb_waveform
  SOURCES waveform_test.cpp
  LIBS ${TB_TEST_LIBS}
  LABELS sim
  TIMEOUT 60)
# The matching stages (census, left-right check, median) against the golden model, with their timing formulas.
stereo_add_gtest(test_tb_matching
  SOURCES matching_sim_test.cpp
  LIBS ${TB_TEST_LIBS}
  LABELS sim
  TIMEOUT 300)
# SGM aggregation against the golden model, with its timing formulas.
stereo_add_gtest(test_tb_sgm
  SOURCES sgm_sim_test.cpp
  LIBS ${TB_TEST_LIBS}
  LABELS sim
  TIMEOUT 120)
# The hole fill against the golden model, with its timing formulas.
stereo_add_gtest(test_tb_hole_fill
  SOURCES hole_fill_sim_test.cpp
  LIBS ${TB_TEST_LIBS}
  LABELS sim
  TIMEOUT 120)
stereo_add_gtest(test_tb_matching_cli
  SOURCES matching_tb_cli_test.cpp
  LIBS stereo_eval nlohmann_json::nlohmann_json GTest::gtest_main
  LABELS sim
  TIMEOUT 300)
add_dependencies(test_tb_matching_cli stereo_tb)
stereo_add_gtest(test_tb_matching_middlebury
  SOURCES matching_middlebury_test.cpp
  LIBS stereo_eval nlohmann_json::nlohmann_json GTest::gtest_main
  LABELS middlebury
  TIMEOUT 600)
add_dependencies(test_tb_matching_middlebury stereo_tb)
stereo_add_gtest(test_tb_cli
  SOURCES stereo_tb_cli_test.cpp
  LIBS stereo_eval nlohmann_json::nlohmann_json GTest::gtest_main
  LABELS sim
  TIMEOUT 300)
add_dependencies(test_tb_cli stereo_tb stereo_golden)
stereo_add_gtest(test_tb_middlebury
  SOURCES middlebury_sim_test.cpp
  LIBS ${TB_TEST_LIBS}
  LABELS middlebury
  TIMEOUT 600)
stereo_add_gtest(test_tb_faults
  SOURCES fault_test.cpp
  LIBS ${TB_TEST_LIBS}
  LABELS sim
  TIMEOUT 300)
stereo_add_gtest(test_tb_opencv_mode
  SOURCES opencv_mode_test.cpp
  LIBS ${TB_TEST_LIBS}
  LABELS sim
  TIMEOUT 300)
# The OpenCV mode's left-right check (BmLrCheck): small frames, N 0 .. 2, P < D, gaps; the scoreboard seen failing.
stereo_add_gtest(test_tb_bm_lr_check
  SOURCES bm_lr_check_sim_test.cpp
  LIBS ${TB_TEST_LIBS}
  LABELS sim
  TIMEOUT 120)
# The checkers seen failing: the test-only FaultInjector breaks the output stream or one input once per test.
stereo_add_gtest(test_tb_checkers
  SOURCES checker_test.cpp input_fault_test.cpp trace_opencv_test.cpp
  LIBS ${TB_TEST_LIBS}
  LABELS sim
  TIMEOUT 120)
# report.json's and report.html's content from a hand-made result (no simulation), and the synthesis field check.
stereo_add_gtest(test_tb_report_content
  SOURCES report_content_test.cpp frame_scorer_test.cpp
  LIBS ${TB_TEST_LIBS}
  LABELS unit
  TIMEOUT 60)
# tb::StreamMonitor alone with its own process: its cycles against the kernel's time.
stereo_add_gtest(test_tb_monitor
  SOURCES monitor_cycle_test.cpp
  LIBS ${TB_TEST_LIBS}
  LABELS sim
  TIMEOUT 60)
# tb_fault_run: a test-only executable (never installed, not stereo_tb) that ends a faulty run as stereo_tb does.
add_executable(tb_fault_run checker_tool_main.cpp)
target_link_libraries(tb_fault_run PRIVATE stereo_tb_lib)
set_target_properties(tb_fault_run PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
stereo_add_gtest(test_tb_checker_cli
  SOURCES checker_cli_test.cpp
  LIBS GTest::gtest_main
  LABELS sim
  TIMEOUT 120)
add_dependencies(test_tb_checker_cli tb_fault_run)
# report.html, the pictures and the progress line as stereo_tb writes them (report_files_test.cpp), and the page
# opened in headless Chromium (report_browser_test.cpp, label browser; skips without chromium).
stereo_add_gtest(test_tb_report_files
  SOURCES report_files_test.cpp
  LIBS stereo_golden_lib stereo_eval nlohmann_json::nlohmann_json GTest::gtest_main
  LABELS sim
  TIMEOUT 120)
add_dependencies(test_tb_report_files stereo_tb)
stereo_add_gtest(test_tb_report_browser
  SOURCES report_browser_test.cpp
  LIBS stereo_eval GTest::gtest_main
  LABELS browser
  TIMEOUT 300)
add_dependencies(test_tb_report_browser stereo_tb)
# The .gtkw opened in GTKWave itself on an Xvfb display (gtkwave_test.cpp, label gtkwave; skips without them).
stereo_add_gtest(test_tb_gtkwave
  SOURCES gtkwave_test.cpp
  LIBS GTest::gtest_main
  LABELS gtkwave
  TIMEOUT 300)
add_dependencies(test_tb_gtkwave stereo_tb)
