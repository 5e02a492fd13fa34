# Unity builds for the targets (not the SystemC model itself, stereo_rtl: its speed is measured file by file) whose files share heavy headers (CLI11 2.1 is header-only: about 6 s of CPU per
# file that includes it; SystemC, OpenCV and GoogleTest 3-5 s more): CMake compiles each such target as a few
# concatenated files, so the headers are parsed once per batch instead of once per file. Measured in
# docs/verification.md ("Suite time"). Files of these targets must not define the same file-local name twice
# (anonymous namespaces and statics share one translation unit); SKIP_UNITY_BUILD_INCLUSION keeps a file out.
# STEREO_UNITY=OFF turns it off (e.g. to see which file a compile error belongs to).
option(STEREO_UNITY "Compile the targets listed in cmake/StereoUnity.cmake as unity builds" ON)

function(stereo_unity_targets)
  if(NOT STEREO_UNITY)
    return()
  endif()
  foreach(target IN LISTS ARGN)
    if(TARGET ${target})
      set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
    endif()
  endforeach()
endfunction()

# stereo_unity_skip(<target> <file>...): compile these files of the target on their own.
function(stereo_unity_skip target)
  if(TARGET ${target})
    set_source_files_properties(${ARGN} TARGET_DIRECTORY ${target} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  endif()
endfunction()
