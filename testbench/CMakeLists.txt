# The testbench joins the SystemC model (rtl_model/) and the reference side (golden/, common/ loaders).
add_library(stereo_tb_lib STATIC
  pixel_source.cpp
  disparity_sink.cpp
  scoreboard.cpp
  fault_injector.cpp
  testbench.cpp
  frame_files.cpp
  report.cpp
  report_html.cpp
  matching_report.cpp
  hdl_model.cpp
  hdl_cosim.cpp
  vector_export.cpp
  waveform.cpp
  run_inputs.cpp
  frame_scorer.cpp)
target_include_directories(stereo_tb_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stereo_tb_lib PUBLIC stereo_rtl stereo_golden_lib stereo_eval stereo_cli
  nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})

# Co-simulation with the Verilog twin (hdl/): each configuration's Verilated stereo_top is built on first use into
# a plugin under hdl-cache/ (hdl_model.cpp). Without verilator the build still works; --model hdl then says why not.
find_program(STEREO_VERILATOR_EXECUTABLE verilator)
pkg_get_variable(STEREO_SYSTEMC_INCLUDE systemc includedir)
pkg_get_variable(STEREO_SYSTEMC_LIBDIR systemc libarchdir)
if(NOT STEREO_SYSTEMC_LIBDIR)
  pkg_get_variable(STEREO_SYSTEMC_LIBDIR systemc libdir)
endif()
set(STEREO_HDL_CACHE_DIR "${CMAKE_BINARY_DIR}/hdl-cache" CACHE PATH "Verilated stereo_top plugins, one per configuration")
target_compile_definitions(stereo_tb_lib PRIVATE
  STEREO_HDL_VERILATOR="$<IF:$<BOOL:${STEREO_VERILATOR_EXECUTABLE}>,${STEREO_VERILATOR_EXECUTABLE},verilator>"
  STEREO_HDL_SOURCE_DIR="${CMAKE_SOURCE_DIR}/hdl"
  STEREO_HDL_PLUGIN_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  STEREO_HDL_CACHE_DIR="${STEREO_HDL_CACHE_DIR}"
  STEREO_SYSTEMC_INCLUDE="${STEREO_SYSTEMC_INCLUDE}"
  STEREO_SYSTEMC_LIBDIR="${STEREO_SYSTEMC_LIBDIR}")

# main() of every SystemC tool: SystemC's banner kept out of the tools' output (sc_tool_main.cpp).
add_library(stereo_sc_tool_main OBJECT sc_tool_main.cpp)
target_link_libraries(stereo_sc_tool_main PUBLIC stereo_systemc)

add_executable(stereo_tb stereo_tb_main.cpp)
target_link_libraries(stereo_tb PRIVATE stereo_tb_lib stereo_sgbm_options stereo_cli stereo_checks stereo_sc_tool_main)
target_compile_definitions(stereo_tb PRIVATE STEREO_DEFAULT_SCENE_DIR="${CMAKE_SOURCE_DIR}/data/scenes/default")

add_subdirectory(bench)
add_subdirectory(dse)
add_subdirectory(synth)
