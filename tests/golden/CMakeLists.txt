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

# The cv::StereoSGBM runner: defaults, every parameter reaching OpenCV, the no-output code, refused values.
stereo_add_gtest(test_golden_opencv_sgbm
  SOURCES opencv_sgbm_test.cpp
  LIBS stereo_golden_lib stereo_scenegen GTest::gtest_main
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

# The StereoBM-compatible golden model: each stage, then the whole model against cv::StereoBM on a parameter grid.
stereo_add_gtest(test_golden_bm
  SOURCES bm_test.cpp
  LIBS stereo_golden_lib stereo_scenegen GTest::gtest_main
  LABELS unit
  TIMEOUT 120)

stereo_add_gtest(test_golden_bm_cli
  SOURCES bm_cli_test.cpp
  LIBS stereo_golden_lib stereo_scenegen nlohmann_json::nlohmann_json GTest::gtest_main
  LABELS unit
  TIMEOUT 60)
add_dependencies(test_golden_bm_cli stereo_golden)

# computeBm == cv::StereoBM on every shared Middlebury scene, with the accuracy of SAD and BM recorded.
stereo_add_gtest(test_golden_bm_middlebury
  SOURCES bm_middlebury_test.cpp
  LIBS stereo_golden_lib GTest::gtest_main
  LABELS middlebury
  TIMEOUT 300)

# stereo_golden on malformed files, impossible numbers and command lines CLI11 must refuse.
stereo_add_gtest(test_golden_cli_bad_input
  SOURCES golden_cli_bad_input_test.cpp
  LIBS stereo_golden_lib GTest::gtest_main
  LABELS unit
  TIMEOUT 60)
add_dependencies(test_golden_cli_bad_input stereo_golden)

# The matching stages' parameters (cost, census window, left-right check, median) and their shared options.
stereo_add_gtest(test_golden_matching_config
  SOURCES matching_config_test.cpp canonical_config_test.cpp
  LIBS stereo_cli GTest::gtest_main
  LABELS unit
  TIMEOUT 60)

# The golden matching stages (census, left-right check, median) against brute-force references written in the test.
stereo_add_gtest(test_golden_census
  SOURCES census_lr_median_test.cpp
  LIBS stereo_golden_lib GTest::gtest_main
  LABELS unit
  TIMEOUT 60)

# The golden semi-global matching: hand-worked frames (each path, the penalties' corners, one-pixel-wide and -high
# valid regions, the check and the median on S), the bound on L_r, and a memoised recursion on random frames.
stereo_add_gtest(test_golden_sgm
  SOURCES sgm_test.cpp
  LIBS stereo_golden_lib GTest::gtest_main
  LABELS unit
  TIMEOUT 60)

# stereo_golden with --cost, --census-window, --lr-check and --median: equal to the library, the JSON keys, bad values.
stereo_add_gtest(test_golden_matching_cli
  SOURCES matching_cli_test.cpp
  LIBS stereo_golden_lib stereo_eval nlohmann_json::nlohmann_json GTest::gtest_main
  LABELS unit
  TIMEOUT 60)
add_dependencies(test_golden_matching_cli stereo_golden)

# Census beats SAD (and, with the left-right check, cv::StereoBM) on teddy; skips without ../shared/middlebury.
stereo_add_gtest(test_golden_census_middlebury
  SOURCES census_middlebury_test.cpp
  LIBS stereo_golden_lib GTest::gtest_main
  LABELS middlebury
  TIMEOUT 120)
