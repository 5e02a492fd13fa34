add_library(stereo_golden_lib STATIC src/sad.cpp src/census.cpp src/sgm.cpp src/consistency.cpp src/opencv_bm.cpp
  src/opencv_sgbm.cpp src/bm.cpp)
target_include_directories(stereo_golden_lib PUBLIC include)
target_link_libraries(stereo_golden_lib PUBLIC stereo_eval stereo_opencv)

# cv::StereoSGBM's --sgbm-* options, shared by stereo_golden and stereo_tb.
add_library(stereo_sgbm_options STATIC src/sgbm_options.cpp)
target_include_directories(stereo_sgbm_options PUBLIC include)
target_link_libraries(stereo_sgbm_options PUBLIC stereo_golden_lib stereo_cli)

# stereo_golden's option set, a library of its own so that tests/fuzz can parse it without the tool's main.
add_library(stereo_golden_options STATIC src/tool_options.cpp)
target_include_directories(stereo_golden_options PUBLIC include)
target_link_libraries(stereo_golden_options PUBLIC stereo_cli stereo_checks stereo_sgbm_options)

add_executable(stereo_golden src/stereo_golden_main.cpp src/report_page.cpp)
target_link_libraries(stereo_golden PRIVATE stereo_golden_lib stereo_golden_options stereo_cli nlohmann_json::nlohmann_json)
