# stereo_bench: the simulation-speed benchmark (tools/benchmark.sh runs it; docs/performance.md has its figures).
add_executable(stereo_bench stereo_bench_main.cpp hdl_timing.cpp)
target_link_libraries(stereo_bench PRIVATE stereo_tb_lib stereo_scenegen stereo_cli nlohmann_json::nlohmann_json
  stereo_sc_tool_main)
