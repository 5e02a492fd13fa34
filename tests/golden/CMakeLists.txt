# Golden model, cv::StereoBM runner and the stereo_golden tool. Unit tests run on generated images in seconds;
# the Middlebury accuracy test reads ../shared/middlebury and skips when it is absent.
stereo_add_gtest(test_golden_sad
  SOURCES sad_test.cpp
  LIBS stereo_golden_lib GTest::gtest_main
  LABELS unit
  TIMEOUT 60)

stereo_add_gtest(test_golden_opencv_bm
  SOURCES opencv_bm_test.cpp
  LIBS stereo_golden_lib GTest::gtest_main
  LABELS unit
  TIMEOUT 60)

stereo_add_gtest(test_golden_cli
  SOURCES stereo_golden_cli_test.cpp
  LIBS stereo_golden_lib nlohmann_json::nlohmann_json GTest::gtest_main
  LABELS unit
  TIMEOUT 60)
# The test runs the built tool (found through STEREO_BIN_DIR), so the tool must be built first.
add_dependencies(test_golden_cli stereo_golden)

stereo_add_gtest(test_golden_middlebury
  SOURCES middlebury_test.cpp
  LIBS stereo_golden_lib GTest::gtest_main
  LABELS middlebury
  TIMEOUT 120)
