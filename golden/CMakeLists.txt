add_library(stereo_golden_lib STATIC src/sad.cpp src/opencv_bm.cpp)
target_include_directories(stereo_golden_lib PUBLIC include)
target_link_libraries(stereo_golden_lib PUBLIC stereo_eval stereo_opencv)

add_executable(stereo_golden src/stereo_golden_main.cpp)
target_link_libraries(stereo_golden PRIVATE stereo_golden_lib stereo_cli nlohmann_json::nlohmann_json)
