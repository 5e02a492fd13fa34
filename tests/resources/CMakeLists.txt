# tests/resources: the Cyclone II resource estimate, the device table and the design-space sweep.
stereo_add_gtest(test_resources_unit
  SOURCES estimate_test.cpp sweep_test.cpp
  LIBS stereo_dse_lib stereo_sc_gtest_main
  LABELS unit
  TIMEOUT 60)
stereo_add_gtest(test_resources_dse
  SOURCES dse_cli_test.cpp
  LIBS stereo_opencv nlohmann_json::nlohmann_json GTest::gtest_main
  LABELS sim
  TIMEOUT 300)
add_dependencies(test_resources_dse stereo_dse stereo_tb make_scene)
