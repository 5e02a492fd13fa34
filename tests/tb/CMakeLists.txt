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
