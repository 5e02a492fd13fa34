// techmap, run before alumacc: each two-operand $add / $sub becomes its own $alu, so that a sum of many terms
// stays a tree of carry-chain adders (as Quartus builds it) instead of being merged by alumacc into one $macc
// that maccmap would build from LUT full adders.
(* techmap_celltype = "$add $sub" *)
module cyc_add_map (A, B, Y);
  parameter A_SIGNED = 0;
  parameter B_SIGNED = 0;
  parameter A_WIDTH = 1;
  parameter B_WIDTH = 1;
  parameter Y_WIDTH = 1;
  parameter _TECHMAP_CELLTYPE_ = "";

  input [A_WIDTH-1:0] A;
  input [B_WIDTH-1:0] B;
  output [Y_WIDTH-1:0] Y;

  localparam SUBTRACT = _TECHMAP_CELLTYPE_ == "$sub";
  (* force_downto *) wire [Y_WIDTH-1:0] carry, xor_unused;
  \$alu #(.A_SIGNED(A_SIGNED), .B_SIGNED(B_SIGNED), .A_WIDTH(A_WIDTH), .B_WIDTH(B_WIDTH), .Y_WIDTH(Y_WIDTH))
      add (.A(A), .B(B), .CI(SUBTRACT ? 1'b1 : 1'b0), .BI(SUBTRACT ? 1'b1 : 1'b0), .X(xor_unused), .Y(Y),
           .CO(carry));
endmodule
