# Tests of the evaluation library (stereo_eval): unit tests on hand-built files, and a separate executable that
# reads ../shared/middlebury and skips when it is absent.
stereo_add_gtest(test_eval_unit
  SOURCES test_disparity_map.cpp test_pfm.cpp test_ground_truth.cpp test_metrics.cpp test_scenes.cpp
          test_loader_bad_inputs.cpp test_pictures.cpp
  LIBS stereo_eval GTest::gtest_main
  LABELS unit
  TIMEOUT 60)

stereo_add_gtest(test_eval_middlebury
  SOURCES test_middlebury.cpp
  LIBS stereo_eval GTest::gtest_main
  LABELS middlebury
  TIMEOUT 120)
