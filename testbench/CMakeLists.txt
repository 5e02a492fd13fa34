# The testbench joins the SystemC model (rtl_model/) and the reference side (golden/, common/ loaders).
add_library(stereo_tb_lib STATIC
  pixel_source.cpp
  disparity_sink.cpp
  scoreboard.cpp
  fault_injector.cpp
  testbench.cpp
  frame_files.cpp
  report.cpp)
target_include_directories(stereo_tb_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stereo_tb_lib PUBLIC stereo_rtl stereo_golden_lib stereo_eval stereo_cli nlohmann_json::nlohmann_json)

add_executable(stereo_tb stereo_tb_main.cpp)
target_link_libraries(stereo_tb PRIVATE stereo_tb_lib stereo_cli)
target_compile_definitions(stereo_tb PRIVATE STEREO_DEFAULT_SCENE_DIR="${CMAKE_SOURCE_DIR}/data/scenes/default")

add_subdirectory(bench)
add_subdirectory(dse)
