// Fixed-point spindle solver: the ZOH difference equations of the spindle drive
// (thesis eqs. 5.1-5.4; scenarios/spindle/spindle_ccde.yaml) with the motor's
// torque envelope A and saturation, one step per `step` pulse.
//
//   T_net(k) = sat(T_cmd(k), Tmax(w_k)) - T_load(k)
//   w(k+1) = w(k) - ALPHA_W w(k) + BETA_W T_net(k)                  (eq. 5.3)
//   d(k+1) = d(k) - ALPHA_D d(k) + N1_D T_net(k) + N2_D T_net(k-1)
//   theta(k+1) = theta(k) + d(k+1)                                   (eq. 5.4)
//
// which is eq. 5.4, theta(k+1) = (2 - ALPHA_D) theta(k) - (1 - ALPHA_D) theta(k-1)
// + ..., written so that the angle's double pole at z = 1 is exact. Coefficients
// come from cadmus::solve::zoh through spindle_coefficients.vh (generated at build
// time). Units: torque in command steps of 35/512 N m x 2^-16, w in rad/s x 2^-32,
// theta and d in encoder counts x 2^-32. Each product is exact and rounded once
// (half up) to the state's unit; hw/docs/spindle_solver.md has the error analysis.
//
// Timing: a step pulse with ready high gives `done` 9 ticks later with the new
// state; ready comes back at once below the rated speed, else after the 26-tick
// envelope division for the new speed. A step while not ready is not taken and is
// counted in missed_steps.
module spindle_solver (
    input  wire               clk,
    input  wire               rst,
    input  wire               step,
    input  wire signed [26:0] torque_cmd,   // command steps x 2^16: (duty - 512) << 16
    input  wire signed [26:0] torque_load,  // the load torque, same unit
    output reg  signed [43:0] omega,
    output reg  signed [63:0] theta,
    output reg  signed [26:0] torque_motor, // sat(torque_cmd) of the last step
    output reg                done,
    output wire               ready,
    output reg         [31:0] steps,
    output reg         [15:0] missed_steps
);
`include "spindle_coefficients.vh"

  localparam [2:0] IDLE = 3'd0, MUL = 3'd1, WRITE = 3'd2, ENVELOPE = 3'd3;
  reg [2:0] state;
  reg [2:0] issue;          // the next product to issue
  reg [2:0] at_round, at_add;  // which product is in `prod`, which in `rounded`
  reg prod_valid, rounded_valid;
  reg signed [26:0] t_net, t_prev;
  reg signed [43:0] d;
  reg signed [43:0] acc_w, acc_d;
  reg [26:0] tmax;  // Tmax(omega), command steps x 2^16
  reg signed [69:0] prod, rounded, half_r;

  // The operands of product i, and its rounding shift to the state's unit.
  reg signed [44:0] op_a;
  reg [23:0] op_b;
  always @(*) begin
    case (issue)
      3'd0: begin op_a = {omega[43], omega}; op_b = ALPHA_W; end
      3'd1: begin op_a = {{18{t_net[26]}}, t_net}; op_b = BETA_W; end
      3'd2: begin op_a = {d[43], d}; op_b = ALPHA_D; end
      3'd3: begin op_a = {{18{t_net[26]}}, t_net}; op_b = N1_D; end
      default: begin op_a = {{18{t_prev[26]}}, t_prev}; op_b = N2_D; end
    endcase
  end
  // Each product's rounding shift to the state's unit; constants, so shifting by them
  // is wiring and the pipeline's last stage is a 5-way choice and an adder.
  localparam integer SH0 = ALPHA_W_SHIFT;
  localparam integer SH1 = TORQUE_FRACTION + BETA_W_SHIFT - SPEED_FRACTION;
  localparam integer SH2 = ALPHA_D_SHIFT;
  localparam integer SH3 = TORQUE_FRACTION + N1_D_SHIFT - ANGLE_FRACTION;
  localparam integer SH4 = TORQUE_FRACTION + N2_D_SHIFT - ANGLE_FRACTION;
  reg signed [69:0] half_of_issue;  // 2^(shift - 1): rounds half up
  always @(*) begin
    case (issue)
      3'd0: half_of_issue = 70'sd1 <<< (SH0 - 1);
      3'd1: half_of_issue = 70'sd1 <<< (SH1 - 1);
      3'd2: half_of_issue = 70'sd1 <<< (SH2 - 1);
      3'd3: half_of_issue = 70'sd1 <<< (SH3 - 1);
      default: half_of_issue = 70'sd1 <<< (SH4 - 1);
    endcase
  end
  reg signed [69:0] term;
  always @(*) begin
    case (at_add)
      3'd0: term = rounded >>> SH0;
      3'd1: term = rounded >>> SH1;
      3'd2: term = rounded >>> SH2;
      3'd3: term = rounded >>> SH3;
      default: term = rounded >>> SH4;
    endcase
  end

  // Saturation (eq. 3.23 as corrected): |cmd| >= Tmax gives +-Tmax.
  wire [26:0] cmd_mag = torque_cmd[26] ? -torque_cmd : torque_cmd;
  wire signed [26:0] t_sat = cmd_mag >= tmax ? (torque_cmd[26] ? -$signed(tmax) : $signed(tmax))
                                             : torque_cmd;

  // Envelope division: ENV_NUM / |omega|, only for W_RATED < |omega| <= W_PEAK, where the
  // quotient is below 2^26; the remainder starts with ENV_NUM's bits above those.
  reg [43:0] divisor;
  reg [44:0] rem;
  reg [25:0] quo;
  reg [4:0] div_step;
  wire [44:0] trial = {rem[43:0], ENV_NUM[25 - div_step]};
  wire take = trial >= {1'b0, divisor};
  wire [43:0] w_mag = acc_w[43] ? -acc_w : acc_w;

  assign ready = state == IDLE;

  always @(posedge clk) begin
    if (rst) begin
      state <= IDLE;
      omega <= 0;
      theta <= 0;
      d <= 0;
      t_net <= 0;
      t_prev <= 0;
      torque_motor <= 0;
      tmax <= TMAX_RATED;
      acc_w <= 0;
      acc_d <= 0;
      prod <= 0;
      rounded <= 0;
      half_r <= 0;
      issue <= 3'd0;
      at_round <= 3'd0;
      at_add <= 3'd0;
      prod_valid <= 1'b0;
      rounded_valid <= 1'b0;
      done <= 1'b0;
      steps <= 32'd0;
      missed_steps <= 16'd0;
      divisor <= 44'd1;
      rem <= 45'd0;
      quo <= 26'd0;
      div_step <= 5'd0;
    end else begin
      done <= 1'b0;
      if (step && state != IDLE && missed_steps != 16'hFFFF) missed_steps <= missed_steps + 1'b1;
      case (state)
        IDLE:
          if (step) begin
            torque_motor <= t_sat;
            t_net <= t_sat - torque_load;
            acc_w <= omega;
            acc_d <= d;
            issue <= 3'd0;
            prod_valid <= 1'b0;
            rounded_valid <= 1'b0;
            state <= MUL;
          end
        MUL: begin
          // Three stages: multiply, round, add in; product i + 1 enters as i moves on.
          if (issue <= 3'd4) begin
            prod <= op_a * $signed({1'b0, op_b});
            half_r <= half_of_issue;
            at_round <= issue;
            issue <= issue + 1'b1;
          end
          prod_valid <= issue <= 3'd4;
          rounded <= prod + half_r;
          at_add <= at_round;
          rounded_valid <= prod_valid;
          if (rounded_valid) begin
            case (at_add)
              3'd0: acc_w <= acc_w - term[43:0];
              3'd1: acc_w <= acc_w + term[43:0];
              3'd2: acc_d <= acc_d - term[43:0];
              default: acc_d <= acc_d + term[43:0];
            endcase
            if (at_add == 3'd4) state <= WRITE;
          end
        end
        WRITE: begin
          omega <= acc_w;
          d <= acc_d;
          theta <= theta + {{20{acc_d[43]}}, acc_d};
          t_prev <= t_net;
          done <= 1'b1;
          steps <= steps + 1'b1;
          if (w_mag <= W_RATED) begin
            tmax <= TMAX_RATED;
            state <= IDLE;
          end else if (w_mag > W_PEAK) begin
            tmax <= 27'd0;
            state <= IDLE;
          end else begin
            divisor <= w_mag;
            rem <= {1'b0, ENV_NUM[69:26]};
            quo <= 26'd0;
            div_step <= 5'd0;
            state <= ENVELOPE;
          end
        end
        ENVELOPE: begin
          rem <= take ? trial - {1'b0, divisor} : trial;
          quo <= {quo[24:0], take};
          div_step <= div_step + 1'b1;
          if (div_step == 5'd25) begin
            tmax <= {quo[24:0], take};
            state <= IDLE;
          end
        end
        default: state <= IDLE;
      endcase
    end
  end
endmodule
