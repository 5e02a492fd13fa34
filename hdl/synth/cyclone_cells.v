// Counting cells of the carry-aware Cyclone flow (cyclone_le.ys). They stand for Cyclone II logic elements
// (LEs) the generic LUT mapper must not touch; stereo_synth counts them. Blackboxes: no behaviour is simulated.
//
// cyc_le_arith      one LE in arithmetic mode: the LUT split into a sum (S = A ^ B' ^ CI) and a carry
//                   (CO = majority(A, B', CI)), B' = B inverted when INVERT_B (a subtraction's operand; the
//                   inversion is free inside the LUT). CO feeds the next LE's CI on the dedicated carry chain.
// cyc_le_carry_out  one LE that takes a carry off the chain into general routing (a comparator's answer, an
//                   adder's carry out): the chain cannot leave the LAB's carry path any other way.
// cyc_mult18        an 18 x 18 embedded multiplier (or the several an operand wider than 18 bits needs).
(* blackbox *)
module cyc_le_arith #(parameter INVERT_B = 0) (input A, input B, input CI, output S, output CO);
endmodule

(* blackbox *)
module cyc_le_carry_out (input CI, output O);
endmodule

(* blackbox *)
module cyc_mult18 #(parameter A_WIDTH = 1, parameter B_WIDTH = 1, parameter Y_WIDTH = 1,
                    parameter A_SIGNED = 0, parameter B_SIGNED = 0)
                   (input [A_WIDTH-1:0] A, input [B_WIDTH-1:0] B, output [Y_WIDTH-1:0] Y);
endmodule
