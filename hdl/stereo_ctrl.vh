// The control word that travels with every slot through the pipeline (the SystemC model's rtl::Slot without its
// pixel and column fields, which only the line buffers need). Included inside a module body after GROUP_BITS is
// declared; the width is CTRL_BITS = GROUP_BITS + 7 (ports spell it [GROUP_BITS+6:0], declared before this).
/* verilator lint_off UNUSEDPARAM */
localparam integer CTRL_WORK           = 0;  // a (pixel, disparity group) is processed in this slot
localparam integer CTRL_NEW_COLUMN     = 1;  // first group of a pixel: the pixel pair enters lines and windows
localparam integer CTRL_EMIT           = 2;  // an output pixel leaves with this slot
localparam integer CTRL_EMIT_FROM_WORK = 3;  // ... carrying this slot's winner (else a flushed border pixel)
localparam integer CTRL_OUT_INVALID    = 4;  // the output pixel is outside the valid region
localparam integer CTRL_OUT_SOP        = 5;
localparam integer CTRL_OUT_EOP        = 6;
localparam integer CTRL_GROUP          = 7;  // first bit of the disparity group g (GROUP_BITS wide)
localparam integer CTRL_BITS           = CTRL_GROUP + GROUP_BITS;
/* verilator lint_on UNUSEDPARAM */
