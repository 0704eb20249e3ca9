// The 10-bit value nearest to high / period, halves up: (2 high 1023 + P) / (2 P),
// as cadmus::emulate::high_ticks_to_10bit (include/cadmus/emulate/pwm_duty.hpp)
// computes it. A restoring divider, one numerator bit per tick: `done` pulses
// HIGH_WIDTH + 12 ticks after `start` (33 for the default width).
module duty_divider #(
    parameter integer PERIOD_TICKS = 12000,  // 1..2^20
    parameter integer HIGH_WIDTH = 21        // holds PERIOD_TICKS
) (
    input  wire                  clk,
    input  wire                  rst,
    input  wire                  start,
    input  wire [HIGH_WIDTH-1:0] high_ticks,  // 0..PERIOD_TICKS
    output reg  [9:0]            duty,
    output reg                   done
);
  localparam integer NUM_WIDTH = HIGH_WIDTH + 12;  // 2 x 1023 x high + P fits
  localparam [NUM_WIDTH-1:0] DEN = 2 * PERIOD_TICKS;

  reg [NUM_WIDTH-1:0] rem;
  reg [NUM_WIDTH-1:0] num;
  reg [10:0] quo;
  reg [5:0] step;
  reg running;

  // Long division, MSB first; only the quotient's low bits can be set.
  wire [NUM_WIDTH-1:0] trial = {rem[NUM_WIDTH-2:0], num[NUM_WIDTH-1]};
  wire take = trial >= DEN;

  always @(posedge clk) begin
    if (rst) begin
      running <= 1'b0;
      done <= 1'b0;
      duty <= 10'd0;
      rem <= 0;
      num <= 0;
      quo <= 11'd0;
      step <= 6'd0;
    end else begin
      done <= 1'b0;
      if (start) begin
        // 2 x 1023 x high as (high << 11) - (high << 1): no multiplier block for a constant.
        num <= ({{(NUM_WIDTH-HIGH_WIDTH){1'b0}}, high_ticks} << 11)
             - ({{(NUM_WIDTH-HIGH_WIDTH){1'b0}}, high_ticks} << 1) + PERIOD_TICKS;
        rem <= 0;
        quo <= 11'd0;
        step <= 6'd0;
        running <= 1'b1;
      end else if (running) begin
        rem <= take ? trial - DEN : trial;
        num <= {num[NUM_WIDTH-2:0], 1'b0};
        quo <= {quo[9:0], take};
        step <= step + 1'b1;
        if (step == NUM_WIDTH - 1) begin
          running <= 1'b0;
          done <= 1'b1;
          duty <= {quo[8:0], take};  // high <= P, so the quotient is at most 1023
        end
      end
    end
  end
endmodule
