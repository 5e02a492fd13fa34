# stereo_config: the parameter types, plain C++ (rtl_model links this and nothing from OpenCV).
add_library(stereo_config STATIC src/config.cpp src/bm_config.cpp)
target_include_directories(stereo_config PUBLIC include)

# stereo_eval: loaders, writers, ground truth, masks, metrics and the scene index (OpenCV; no datapath code).
add_library(stereo_eval STATIC
  src/disparity_map.cpp
  src/image_io.cpp
  src/pfm.cpp
  src/ground_truth.cpp
  src/metrics.cpp
  src/scenes.cpp
  src/disparity_pictures.cpp
  src/html_page.cpp)
target_include_directories(stereo_eval PUBLIC include)
target_link_libraries(stereo_eval PUBLIC stereo_config stereo_opencv stereo_cli)
target_compile_definitions(stereo_eval PRIVATE STEREO_DEFAULT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# stereo_cli: one-line errors with exit status 2, all-or-nothing output files and child processes, for every tool.
add_library(stereo_cli STATIC src/cli.cpp src/mode_options.cpp src/matching_options.cpp src/process.cpp src/progress.cpp)
target_include_directories(stereo_cli PUBLIC include)
target_link_libraries(stereo_cli PUBLIC stereo_config CLI11::CLI11)
