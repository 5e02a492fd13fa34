# The SystemC model of the FPGA pipeline: SystemC, the standard library and stereo_config only (no OpenCV).
add_library(stereo_rtl STATIC
  stream.cpp
  m4k_ram.cpp
  line_buffer.cpp
  matching_cost.cpp
  census_transform.cpp
  lr_check.cpp
  median_filter.cpp
  hole_fill.cpp
  window_registers.cpp
  sad_unit.cpp
  sad_array.cpp
  column_costs.cpp
  wta_tree.cpp
  sgm_path_unit.cpp
  sgm_aggregation.cpp
  frame_controller.cpp
  disparity_output.cpp
  prefilter_xsobel.cpp
  texture_accumulator.cpp
  cost_vector_store.cpp
  uniqueness_checker.cpp
  subpixel_unit.cpp
  bm_lr_check.cpp
  stereo_top.cpp
  timing.cpp
  resources.cpp
  cyclone2.cpp)
target_include_directories(stereo_rtl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stereo_rtl PUBLIC stereo_config stereo_systemc)
