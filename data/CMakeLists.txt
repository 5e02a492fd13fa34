# data/: the synthetic scene generator (library for tests, make_scene for files) and the embedded default scene.
add_library(stereo_scenegen STATIC generator/scene_generator.cpp)
# Included as "generator/scene_generator.hpp".
target_include_directories(stereo_scenegen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stereo_scenegen PUBLIC stereo_opencv stereo_eval PRIVATE stereo_cli)

add_executable(make_scene generator/make_scene_main.cpp)
target_link_libraries(make_scene PRIVATE stereo_scenegen stereo_cli CLI11::CLI11)
