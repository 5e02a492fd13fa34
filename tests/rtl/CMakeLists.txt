# tests/rtl: the SystemC model's blocks. Unit tests need no simulation kernel; block tests each elaborate a small
# harness, one simulation per test process.
stereo_add_gtest(test_rtl_unit
  SOURCES m4k_test.cpp wta_test.cpp config_test.cpp stream_print_test.cpp column_costs_test.cpp
          sgm_path_unit_test.cpp
  LIBS stereo_rtl stereo_sc_gtest_main
  LABELS unit
  TIMEOUT 60)
stereo_add_gtest(test_rtl_blocks
  SOURCES line_buffer_test.cpp wta_tree_test.cpp frame_controller_test.cpp m4k_ram_block_test.cpp
          register_bus_test.cpp
  LIBS stereo_rtl stereo_sc_gtest_main
  LABELS sim
  TIMEOUT 60)
stereo_add_gtest(test_rtl_latency
  SOURCES block_latency_test.cpp matching_blocks_test.cpp sgm_blocks_test.cpp bm_lr_check_test.cpp
  LIBS stereo_rtl stereo_sc_gtest_main
  LABELS sim
  TIMEOUT 60)
