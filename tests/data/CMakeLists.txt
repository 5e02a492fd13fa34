# tests/data: the synthetic scene generator and the make_scene tool (all fast, label unit).
stereo_add_gtest(test_data_unit
  SOURCES scene_generator_test.cpp make_scene_test.cpp
  LIBS stereo_scenegen stereo_eval GTest::gtest_main
  LABELS unit
  TIMEOUT 60)
# The CLI tests run build/bin/make_scene (found through STEREO_BIN_DIR).
add_dependencies(test_data_unit make_scene)
