// techmap, run before alumacc: every ordered comparison becomes one subtraction on a carry chain whose sign is
// the answer. Both operands are extended by one bit (sign- or zero-, as the comparison is signed or not), so the
// (N + 1)-bit difference is exact and its top bit is its sign; the last of the N + 1 LEs is the one that takes
// the borrow off the chain (the structure of Quartus' lpm_compare). The non-strict forms use a + ~b = a - b - 1,
// so no comparison needs an inverter after the chain:
//   a < b: sign(a - b)   a > b: sign(b - a)   a <= b: sign(a + ~b)   a >= b: sign(b + ~a)
// (alumacc alone would build a <= b as a < b plus an equality tree over the difference.)
(* techmap_celltype = "$lt $le $gt $ge" *)
module cyc_compare_map (A, B, Y);
  parameter A_SIGNED = 0;
  parameter B_SIGNED = 0;
  parameter A_WIDTH = 1;
  parameter B_WIDTH = 1;
  parameter Y_WIDTH = 1;
  parameter _TECHMAP_CELLTYPE_ = "";

  input [A_WIDTH-1:0] A;
  input [B_WIDTH-1:0] B;
  output [Y_WIDTH-1:0] Y;

  localparam SIGNED = A_SIGNED && B_SIGNED;
  localparam N = (A_WIDTH > B_WIDTH ? A_WIDTH : B_WIDTH) + 1;
  localparam SWAP = _TECHMAP_CELLTYPE_ == "$gt" || _TECHMAP_CELLTYPE_ == "$ge";
  localparam STRICT = _TECHMAP_CELLTYPE_ == "$lt" || _TECHMAP_CELLTYPE_ == "$gt";

  (* force_downto *) wire [N-1:0] a_ext, b_ext, difference, carry, xor_unused;
  \$pos #(.A_SIGNED(SIGNED), .A_WIDTH(A_WIDTH), .Y_WIDTH(N)) a_conv (.A(A), .Y(a_ext));
  \$pos #(.A_SIGNED(SIGNED), .A_WIDTH(B_WIDTH), .Y_WIDTH(N)) b_conv (.A(B), .Y(b_ext));
  \$alu #(.A_SIGNED(SIGNED), .B_SIGNED(SIGNED), .A_WIDTH(N), .B_WIDTH(N), .Y_WIDTH(N))
      subtract (.A(SWAP ? b_ext : a_ext), .B(SWAP ? a_ext : b_ext), .CI(STRICT ? 1'b1 : 1'b0), .BI(1'b1), .X(xor_unused),
                .Y(difference), .CO(carry));
  wire negative = difference[N-1];
  assign Y = negative;  // zero-extended
endmodule
