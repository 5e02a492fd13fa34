// techmap: Yosys $alu (from alumacc) onto Cyclone II carry chains, one cyc_le_arith LE per result bit.
// A carry bit used outside the chain (CO[i]) leaves through a cyc_le_carry_out LE; opt_clean drops the ones
// nobody reads. The operand inversion of a subtraction (BI constant 1) is a parameter of the LE, as the
// LUT computes it for free; a run-time add/subtract select (BI a signal) costs XOR logic in front of B.
(* techmap_celltype = "$alu" *)
module cyc_alu_map (A, B, CI, BI, X, Y, CO);
  parameter A_SIGNED = 0;
  parameter B_SIGNED = 0;
  parameter A_WIDTH = 1;
  parameter B_WIDTH = 1;
  parameter Y_WIDTH = 1;
  parameter _TECHMAP_CONSTMSK_BI_ = 0;
  parameter _TECHMAP_CONSTVAL_BI_ = 0;

  (* force_downto *) input [A_WIDTH-1:0] A;
  (* force_downto *) input [B_WIDTH-1:0] B;
  input CI, BI;
  (* force_downto *) output [Y_WIDTH-1:0] X, Y, CO;

  (* force_downto *) wire [Y_WIDTH-1:0] a_ext, b_ext;
  \$pos #(.A_SIGNED(A_SIGNED), .A_WIDTH(A_WIDTH), .Y_WIDTH(Y_WIDTH)) a_conv (.A(A), .Y(a_ext));
  \$pos #(.A_SIGNED(B_SIGNED), .A_WIDTH(B_WIDTH), .Y_WIDTH(Y_WIDTH)) b_conv (.A(B), .Y(b_ext));

  localparam CONST_BI = _TECHMAP_CONSTMSK_BI_ != 0;
  localparam INVERT = CONST_BI && _TECHMAP_CONSTVAL_BI_ != 0;
  (* force_downto *) wire [Y_WIDTH-1:0] b_in = CONST_BI ? b_ext : (b_ext ^ {Y_WIDTH{BI}});
  (* force_downto *) wire [Y_WIDTH:0] chain;
  assign chain[0] = CI;

  genvar i;
  generate
    for (i = 0; i < Y_WIDTH; i = i + 1) begin : bit_le
      cyc_le_arith #(.INVERT_B(INVERT ? 1 : 0)) le (.A(a_ext[i]), .B(b_in[i]), .CI(chain[i]), .S(Y[i]),
                                                     .CO(chain[i + 1]));
      cyc_le_carry_out tap (.CI(chain[i + 1]), .O(CO[i]));
    end
  endgenerate

  assign X = a_ext ^ (INVERT ? ~b_in : b_in);
endmodule
