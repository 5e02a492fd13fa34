# tests/hdl: the Verilog twin (hdl/). Label hdl; kept out of the sanitizer step of tools/test.sh (which runs the
# labels unit|sim|middlebury), since the Verilated plugins are built without the sanitizers.
find_program(STEREO_LINT_VERILATOR verilator)
if(NOT STEREO_LINT_VERILATOR)
  message(STATUS "verilator not found: the hdl tests are not registered (tools/setup.sh installs it)")
  return()
endif()

# Every tool reads hdl/files.f, the one list of design files: Verilator through -F (paths relative to the list),
# Icarus through -c from hdl/.
set(STEREO_HDL_SOURCES -F ${CMAKE_SOURCE_DIR}/hdl/files.f)
find_program(STEREO_ICARUS iverilog)
if(NOT STEREO_ICARUS)
  message(STATUS "iverilog not found: the Icarus compile tests are not registered (tools/setup.sh installs it)")
endif()
# hdl_icarus_<name>: module `top` compiles in Icarus Verilog as Verilog-2005 (`iverilog -g2005`, a strict,
# 4-state, event-driven front end), without a warning, at the parameters given as NAME=VALUE.
function(stereo_icarus_compile name top)
  if(NOT STEREO_ICARUS)
    return()
  endif()
  set(params)
  foreach(p ${ARGN})
    list(APPEND params -P${top}.${p})
  endforeach()
  add_test(NAME hdl_icarus_${name}
           COMMAND ${STEREO_ICARUS} -g2005 -Wall -I. -c files.f -s ${top} ${params}
                   -o ${CMAKE_CURRENT_BINARY_DIR}/hdl_icarus_${name}.vvp
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/hdl)
  set_tests_properties(hdl_icarus_${name} PROPERTIES LABELS hdl TIMEOUT 120
                       FAIL_REGULAR_EXPRESSION "warning|sorry|error")
endfunction()
# Lint of every module at its default parameters, and of the top at configurations that exercise each generate
# branch: P < D, one unit, a non-power-of-two tree, one disparity, the largest window.
# One module per file, named as the file: the modules are the list's file names.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/hdl/files.f)
file(STRINGS ${CMAKE_SOURCE_DIR}/hdl/files.f stereo_hdl_list REGEX "^[^/ ]+\\.v$")
set(stereo_hdl_modules)
foreach(file ${stereo_hdl_list})
  get_filename_component(module ${file} NAME_WE)
  list(APPEND stereo_hdl_modules ${module})
endforeach()
foreach(module ${stereo_hdl_modules})
  add_test(NAME hdl_lint_${module}
           COMMAND ${STEREO_LINT_VERILATOR} --lint-only -Wall -I${CMAKE_SOURCE_DIR}/hdl --top-module ${module}
                   ${STEREO_HDL_SOURCES})
  set_tests_properties(hdl_lint_${module} PROPERTIES LABELS hdl TIMEOUT 120)
  stereo_icarus_compile(${module} ${module})
endforeach()
foreach(params "5;16;4;128" "3;16;1;64" "5;24;3;64" "3;1;1;64" "31;32;32;256" "9;64;64;640" "9;256;8;8192")
  list(GET params 0 w)
  list(GET params 1 d)
  list(GET params 2 p)
  list(GET params 3 mw)
  add_test(NAME hdl_lint_stereo_top_w${w}_d${d}_p${p}_mw${mw}
           COMMAND ${STEREO_LINT_VERILATOR} --lint-only -Wall -I${CMAKE_SOURCE_DIR}/hdl --top-module stereo_top
                   -GWINDOW=${w} -GDISPARITIES=${d} -GPARALLEL_UNITS=${p} -GMAX_WIDTH=${mw} ${STEREO_HDL_SOURCES})
  set_tests_properties(hdl_lint_stereo_top_w${w}_d${d}_p${p}_mw${mw} PROPERTIES LABELS hdl TIMEOUT 120)
  stereo_icarus_compile(stereo_top_w${w}_d${d}_p${p}_mw${mw} stereo_top WINDOW=${w} DISPARITIES=${d}
                        PARALLEL_UNITS=${p} MAX_WIDTH=${mw})
endforeach()
# Census cost (COST=1): c w D P MAX_WIDTH, the smallest and the largest census window.
foreach(params "5;5;16;4;128" "3;3;8;8;64" "9;9;64;64;640")
  list(GET params 0 c)
  list(GET params 1 w)
  list(GET params 2 d)
  list(GET params 3 p)
  list(GET params 4 mw)
  add_test(NAME hdl_lint_stereo_top_census_c${c}_w${w}_d${d}_p${p}_mw${mw}
           COMMAND ${STEREO_LINT_VERILATOR} --lint-only -Wall -I${CMAKE_SOURCE_DIR}/hdl --top-module stereo_top
                   -GCOST=1 -GCENSUS_WINDOW=${c} -GWINDOW=${w} -GDISPARITIES=${d} -GPARALLEL_UNITS=${p}
                   -GMAX_WIDTH=${mw} ${STEREO_HDL_SOURCES})
  set_tests_properties(hdl_lint_stereo_top_census_c${c}_w${w}_d${d}_p${p}_mw${mw} PROPERTIES LABELS hdl TIMEOUT 120)
  stereo_icarus_compile(stereo_top_census_c${c}_w${w}_d${d}_p${p}_mw${mw} stereo_top COST=1 CENSUS_WINDOW=${c}
                        WINDOW=${w} DISPARITIES=${d} PARALLEL_UNITS=${p} MAX_WIDTH=${mw})
endforeach()
# Left-right check and median (LR_CHECK, MEDIAN): each alone, both with census and P < D, one disparity (the
# check's shortest delay lines), and the largest configuration.
foreach(params "1;0;5;16;16;128;0;5" "-1;3;5;16;4;128;0;5" "0;3;3;8;4;64;1;3" "2;3;3;1;1;64;0;5" "1;3;9;256;8;8192;0;5")
  list(GET params 0 lr)
  list(GET params 1 med)
  list(GET params 2 w)
  list(GET params 3 d)
  list(GET params 4 p)
  list(GET params 5 mw)
  list(GET params 6 cost)
  list(GET params 7 c)
  add_test(NAME hdl_lint_stereo_top_lr${lr}_median${med}_cost${cost}_w${w}_d${d}_p${p}_mw${mw}
           COMMAND ${STEREO_LINT_VERILATOR} --lint-only -Wall -I${CMAKE_SOURCE_DIR}/hdl --top-module stereo_top
                   -GLR_CHECK=${lr} -GMEDIAN=${med} -GCOST=${cost} -GCENSUS_WINDOW=${c} -GWINDOW=${w}
                   -GDISPARITIES=${d} -GPARALLEL_UNITS=${p} -GMAX_WIDTH=${mw} ${STEREO_HDL_SOURCES})
  set_tests_properties(hdl_lint_stereo_top_lr${lr}_median${med}_cost${cost}_w${w}_d${d}_p${p}_mw${mw}
                       PROPERTIES LABELS hdl TIMEOUT 120)
  stereo_icarus_compile(stereo_top_lr${lr}_median${med}_cost${cost}_w${w}_d${d}_p${p}_mw${mw} stereo_top
                        LR_CHECK=${lr} MEDIAN=${med} COST=${cost} CENSUS_WINDOW=${c} WINDOW=${w}
                        DISPARITIES=${d} PARALLEL_UNITS=${p} MAX_WIDTH=${mw})
endforeach()
# SGM (AGGREGATION=1): paths mask, w, D, P, MAX_WIDTH, cost, c, LR_CHECK, MEDIAN. All four paths at P < D; the L
# path's one-cycle loop at P = D with census, the check and the median; the row paths alone at D = 1; T and TR at
# D / P = 3; the default configuration's size with the DSE's paths (lint only: Icarus takes long to elaborate it).
foreach(params "15;5;16;4;128;0;5;-1;0;icarus" "1;3;8;8;64;1;3;1;3;icarus" "14;3;1;1;64;0;5;-1;0;icarus"
               "12;5;24;8;64;0;5;0;0;icarus" "13;3;64;32;640;1;5;2;0;lint")
  list(GET params 0 paths)
  list(GET params 1 w)
  list(GET params 2 d)
  list(GET params 3 p)
  list(GET params 4 mw)
  list(GET params 5 cost)
  list(GET params 6 c)
  list(GET params 7 lr)
  list(GET params 8 med)
  list(GET params 9 tools)
  set(name sgm${paths}_cost${cost}_lr${lr}_median${med}_w${w}_d${d}_p${p}_mw${mw})
  add_test(NAME hdl_lint_stereo_top_${name}
           COMMAND ${STEREO_LINT_VERILATOR} --lint-only -Wall -I${CMAKE_SOURCE_DIR}/hdl --top-module stereo_top
                   -GAGGREGATION=1 -GSGM_PATHS=${paths} -GLR_CHECK=${lr} -GMEDIAN=${med} -GCOST=${cost}
                   -GCENSUS_WINDOW=${c} -GWINDOW=${w} -GDISPARITIES=${d} -GPARALLEL_UNITS=${p} -GMAX_WIDTH=${mw}
                   ${STEREO_HDL_SOURCES})
  set_tests_properties(hdl_lint_stereo_top_${name} PROPERTIES LABELS hdl TIMEOUT 120)
  if(tools STREQUAL "icarus")
    stereo_icarus_compile(stereo_top_${name} stereo_top AGGREGATION=1 SGM_PATHS=${paths} LR_CHECK=${lr} MEDIAN=${med}
                          COST=${cost} CENSUS_WINDOW=${c} WINDOW=${w} DISPARITIES=${d} PARALLEL_UNITS=${p}
                          MAX_WIDTH=${mw})
  endif()
endforeach()
add_test(NAME hdl_lint_stereo_top_rejects_bad_sgm_penalties
         COMMAND ${STEREO_LINT_VERILATOR} --lint-only -Wall -I${CMAKE_SOURCE_DIR}/hdl --top-module stereo_top
                 -GAGGREGATION=1 -GSGM_P1=300 -GSGM_P2=288 -GDISPARITIES=16 -GPARALLEL_UNITS=4 -GMAX_WIDTH=64
                 ${STEREO_HDL_SOURCES})
set_tests_properties(hdl_lint_stereo_top_rejects_bad_sgm_penalties PROPERTIES LABELS hdl TIMEOUT 120
                     PASS_REGULAR_EXPRESSION "SGM_P1_and_SGM_P2_must_be_0_le_P1_lt_P2_le_65535")
add_test(NAME hdl_lint_stereo_top_rejects_bad_sgm_paths
         COMMAND ${STEREO_LINT_VERILATOR} --lint-only -Wall -I${CMAKE_SOURCE_DIR}/hdl --top-module stereo_top
                 -GAGGREGATION=1 -GSGM_PATHS=16 -GDISPARITIES=16 -GPARALLEL_UNITS=4 -GMAX_WIDTH=64
                 ${STEREO_HDL_SOURCES})
set_tests_properties(hdl_lint_stereo_top_rejects_bad_sgm_paths PROPERTIES LABELS hdl TIMEOUT 120
                     PASS_REGULAR_EXPRESSION "SGM_PATHS_must_be_a_mask_in_1_to_15")
add_test(NAME hdl_lint_stereo_top_rejects_bad_aggregation
         COMMAND ${STEREO_LINT_VERILATOR} --lint-only -Wall -I${CMAKE_SOURCE_DIR}/hdl --top-module stereo_top
                 -GAGGREGATION=2 -GDISPARITIES=16 -GPARALLEL_UNITS=4 -GMAX_WIDTH=64 ${STEREO_HDL_SOURCES})
set_tests_properties(hdl_lint_stereo_top_rejects_bad_aggregation PROPERTIES LABELS hdl TIMEOUT 120
                     PASS_REGULAR_EXPRESSION "AGGREGATION_must_be_0_box_or_1_sgm")
# With the assertions on (as the lockstep plugin builds it): the assertion blocks lint-clean too, at a configuration
# with every block (census, the check, the median, P < D) and at D = 1 with FIFO depth 2^n - 1.
foreach(params "0;3;3;8;4;64;1;3" "0;0;3;1;1;64;0;5")
  list(GET params 0 lr)
  list(GET params 1 med)
  list(GET params 2 w)
  list(GET params 3 d)
  list(GET params 4 p)
  list(GET params 5 mw)
  list(GET params 6 cost)
  list(GET params 7 c)
  add_test(NAME hdl_lint_assertions_lr${lr}_median${med}_cost${cost}_w${w}_d${d}_p${p}_mw${mw}
           COMMAND ${STEREO_LINT_VERILATOR} --lint-only -Wall --assert -DSTEREO_ASSERTIONS -I${CMAKE_SOURCE_DIR}/hdl
                   --top-module stereo_top -GLR_CHECK=${lr} -GMEDIAN=${med} -GCOST=${cost} -GCENSUS_WINDOW=${c}
                   -GWINDOW=${w} -GDISPARITIES=${d} -GPARALLEL_UNITS=${p} -GMAX_WIDTH=${mw} ${STEREO_HDL_SOURCES})
  set_tests_properties(hdl_lint_assertions_lr${lr}_median${med}_cost${cost}_w${w}_d${d}_p${p}_mw${mw}
                       PROPERTIES LABELS hdl TIMEOUT 120)
endforeach()
add_test(NAME hdl_lint_stereo_top_rejects_bad_median
         COMMAND ${STEREO_LINT_VERILATOR} --lint-only -Wall -I${CMAKE_SOURCE_DIR}/hdl --top-module stereo_top
                 -GMEDIAN=5 -GDISPARITIES=16 -GPARALLEL_UNITS=4 -GMAX_WIDTH=64 ${STEREO_HDL_SOURCES})
set_tests_properties(hdl_lint_stereo_top_rejects_bad_median PROPERTIES LABELS hdl TIMEOUT 120
                     PASS_REGULAR_EXPRESSION "MEDIAN_must_be_0_off_or_3")
add_test(NAME hdl_lint_stereo_top_rejects_bad_lr_check
         COMMAND ${STEREO_LINT_VERILATOR} --lint-only -Wall -I${CMAKE_SOURCE_DIR}/hdl --top-module stereo_top
                 -GLR_CHECK=-2 -GDISPARITIES=16 -GPARALLEL_UNITS=4 -GMAX_WIDTH=64 ${STEREO_HDL_SOURCES})
set_tests_properties(hdl_lint_stereo_top_rejects_bad_lr_check PROPERTIES LABELS hdl TIMEOUT 120
                     PASS_REGULAR_EXPRESSION "LR_CHECK_must_be_minus_1_off_or_at_least_0")
add_test(NAME hdl_lint_stereo_top_rejects_bad_census_window
         COMMAND ${STEREO_LINT_VERILATOR} --lint-only -Wall -I${CMAKE_SOURCE_DIR}/hdl --top-module stereo_top
                 -GCOST=1 -GCENSUS_WINDOW=4 -GDISPARITIES=16 -GPARALLEL_UNITS=4 -GMAX_WIDTH=64 ${STEREO_HDL_SOURCES})
set_tests_properties(hdl_lint_stereo_top_rejects_bad_census_window PROPERTIES LABELS hdl TIMEOUT 120
                     PASS_REGULAR_EXPRESSION "CENSUS_WINDOW_must_be_odd_and_in_3_to_9")
# A parameter outside its constraint does not elaborate, and says which.
add_test(NAME hdl_lint_stereo_top_rejects_bad_units
         COMMAND ${STEREO_LINT_VERILATOR} --lint-only -Wall -I${CMAKE_SOURCE_DIR}/hdl --top-module stereo_top
                 -GDISPARITIES=16 -GPARALLEL_UNITS=3 -GMAX_WIDTH=64 ${STEREO_HDL_SOURCES})
set_tests_properties(hdl_lint_stereo_top_rejects_bad_units PROPERTIES LABELS hdl TIMEOUT 120
                     PASS_REGULAR_EXPRESSION "PARALLEL_UNITS_must_divide_DISPARITIES")
if(STEREO_ICARUS)
  # Icarus stops on the same parameter check, naming it (and so the compile tests above can fail).
  add_test(NAME hdl_icarus_stereo_top_rejects_bad_units
           COMMAND ${STEREO_ICARUS} -g2005 -I. -c files.f -s stereo_top -Pstereo_top.DISPARITIES=16
                   -Pstereo_top.PARALLEL_UNITS=3 -o ${CMAKE_CURRENT_BINARY_DIR}/hdl_icarus_rejects.vvp
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/hdl)
  set_tests_properties(hdl_icarus_stereo_top_rejects_bad_units PROPERTIES LABELS hdl TIMEOUT 120
                       PASS_REGULAR_EXPRESSION "PARALLEL_UNITS_must_divide_DISPARITIES")
endif()

stereo_add_gtest(test_hdl_lockstep
  SOURCES lockstep_test.cpp
  LIBS stereo_tb_lib stereo_scenegen stereo_sc_gtest_main
  LABELS hdl
  TIMEOUT 900)
# The tests share configurations through the plugin cache; running them one after another lets the first build
# each configuration once instead of several processes waiting on the same lock.
stereo_add_gtest(test_hdl_cli
  SOURCES cli_test.cpp
  LIBS stereo_eval nlohmann_json::nlohmann_json GTest::gtest_main
  LABELS hdl
  TIMEOUT 900)
add_dependencies(test_hdl_cli stereo_tb)
# Each block's LATENCY localparam (hdl/stereo_latency.vh) against the SystemC block's kLatency, read by Icarus.
stereo_add_gtest(test_hdl_latency
  SOURCES latency_test.cpp
  LIBS stereo_rtl stereo_cli stereo_sc_gtest_main
  LABELS hdl
  TIMEOUT 120)
target_compile_definitions(test_hdl_latency PRIVATE STEREO_TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The RTL's assertions (hdl/stereo_assert.vh) under Icarus Verilog: none fails on the unbroken design in three
# configurations, and each fails with its instance and rule on a copy of hdl/ broken on purpose (assertions/).
find_program(STEREO_IVERILOG iverilog)
find_program(STEREO_VVP vvp)
if(STEREO_IVERILOG AND STEREO_VVP)
  add_test(NAME hdl_assertions_fire
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/assertions/tamper_test.sh ${STEREO_IVERILOG} ${STEREO_VVP}
                   ${CMAKE_SOURCE_DIR}/hdl ${CMAKE_CURRENT_SOURCE_DIR}/assertions/assertion_tb.v
                   ${CMAKE_CURRENT_BINARY_DIR}/assertion_tamper)
  set_tests_properties(hdl_assertions_fire PROPERTIES LABELS hdl TIMEOUT 300)
else()
  message(STATUS "iverilog not found: hdl_assertions_fire is not registered (tools/setup.sh installs it)")
endif()

# Exported vectors under Icarus Verilog (the 4-state simulator; the tests skip where it is not installed).
stereo_add_gtest(test_hdl_vectors
  SOURCES vectors_test.cpp
  LIBS stereo_tb_lib stereo_scenegen stereo_sc_gtest_main
  LABELS hdl
  TIMEOUT 600)
