// Free-running PWM receiver (thesis 5.2.3.2, Fig. 5.10): a counter of the ticks
// the input is high and a timer that latches and clears it at the end of every
// PERIOD_TICKS ticks, as cadmus::emulate::PwmReceiver
// (include/cadmus/emulate/pwm_receiver.hpp). Period k is ticks
// [k P, (k+1) P) after reset; `latched` pulses in its last tick with high_ticks
// the count over it, and `duty_valid` pulses when the 10-bit duty is ready.
// The input must be synchronous to clk (a pin goes through a synchroniser first).
module pwm_receiver #(
    parameter integer PERIOD_TICKS = 12000  // 1..2^20
) (
    input  wire        clk,
    input  wire        rst,
    input  wire        pwm_in,
    output reg  [20:0] high_ticks,
    output reg         latched,
    output wire [9:0]  duty,
    output wire        duty_valid
);
  generate
    if (PERIOD_TICKS < 1 || PERIOD_TICKS > 1048576) begin : bad_period
      $error("pwm_receiver: PERIOD_TICKS must be in 1..2^20");
    end
  endgenerate

  reg [20:0] phase;
  reg [20:0] count;
  wire [20:0] count_now = count + {20'd0, pwm_in};

  always @(posedge clk) begin
    if (rst) begin
      phase <= 21'd0;
      count <= 21'd0;
      high_ticks <= 21'd0;
      latched <= 1'b0;
    end else begin
      latched <= 1'b0;
      if (phase == PERIOD_TICKS - 1) begin
        phase <= 21'd0;
        count <= 21'd0;
        high_ticks <= count_now;
        latched <= 1'b1;
      end else begin
        phase <= phase + 1'b1;
        count <= count_now;
      end
    end
  end

  duty_divider #(.PERIOD_TICKS(PERIOD_TICKS), .HIGH_WIDTH(21)) to_duty (
      .clk(clk), .rst(rst), .start(latched), .high_ticks(high_ticks),
      .duty(duty), .done(duty_valid));
endmodule
