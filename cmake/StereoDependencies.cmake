# Every dependency comes from Debian's packages (see README: the set-up commands install them).
find_package(PkgConfig REQUIRED)
# Debian's libsystemc-dev ships a pkg-config file and no CMake package config.
pkg_check_modules(SYSTEMC REQUIRED IMPORTED_TARGET systemc)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(GTest REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# OpenCV's headers are third-party: include them as system headers so -Wall -Wextra speaks of our code only.
add_library(stereo_opencv INTERFACE)
target_include_directories(stereo_opencv SYSTEM INTERFACE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(stereo_opencv INTERFACE ${OpenCV_LIBS})

add_library(stereo_systemc INTERFACE)
target_link_libraries(stereo_systemc INTERFACE PkgConfig::SYSTEMC)
