// Each block's latency in cycles, the SystemC blocks' kLatency (rtl::FrameController::kLatency, ...): defined
// once here, read by each block (its LATENCY localparam, which also sizes its control word's delay line) and by
// stereo_top, which sums them into PIPELINE_LATENCY.
`ifndef STEREO_LATENCY_VH
`define STEREO_LATENCY_VH
`define STEREO_FRAME_CONTROLLER_LATENCY 2  // input FIFO register, slot register
`define STEREO_CENSUS_TRANSFORM_LATENCY 3  // RAM address and pixel registers, window register, vector register
`define STEREO_LINE_BUFFER_LATENCY 2       // RAM address and pixel registers, column register
`define STEREO_SAD_ARRAY_LATENCY 3         // window registers, column costs, window sums
`define STEREO_SGM_AGGREGATION_LATENCY(sweeps) ((sweeps) + 3)  // collect, path cells, sums, the D / P groups out
`define STEREO_WTA_TREE_LATENCY(levels) ((levels) + 1)  // one register per tree level, then the running winner
`define STEREO_LR_CHECK_LATENCY 1          // the check into the output register
`define STEREO_MEDIAN_FILTER_LATENCY 4     // RAM read, window, two network stages
`define STEREO_DISPARITY_OUTPUT_LATENCY 1  // the port register
`endif
