// techmap: a $mul with two non-constant operands onto the Cyclone II's 18 x 18 embedded multipliers (counted
// by stereo_synth: ceil(A / 18) x ceil(B / 18) per cell). A product with a constant is left to the generic
// flow (shifts and adds), as Quartus would also build a small constant product in LEs.
(* techmap_celltype = "$mul" *)
module cyc_mul_map (A, B, Y);
  parameter A_SIGNED = 0;
  parameter B_SIGNED = 0;
  parameter A_WIDTH = 1;
  parameter B_WIDTH = 1;
  parameter Y_WIDTH = 1;
  parameter _TECHMAP_CONSTMSK_A_ = 0;
  parameter _TECHMAP_CONSTMSK_B_ = 0;

  input [A_WIDTH-1:0] A;
  input [B_WIDTH-1:0] B;
  output [Y_WIDTH-1:0] Y;

  wire _TECHMAP_FAIL_ = (&_TECHMAP_CONSTMSK_A_) || (&_TECHMAP_CONSTMSK_B_);
  cyc_mult18 #(.A_WIDTH(A_WIDTH), .B_WIDTH(B_WIDTH), .Y_WIDTH(Y_WIDTH), .A_SIGNED(A_SIGNED),
               .B_SIGNED(B_SIGNED)) mult (.A(A), .B(B), .Y(Y));
endmodule
