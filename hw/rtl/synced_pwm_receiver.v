// Synchronised PWM receiver for runs with the controller as timing master
// (thesis 5.2.3.2, Fig. 5.11), as cadmus::emulate::SyncedPwmReceiver
// (include/cadmus/emulate/synced_pwm_receiver.hpp). A sync edge at tick s
// opens the window [s, s + P); in its last tick the high ticks seen in it are
// latched and `latched` pulses: that is the step trigger. Time between a
// window's end and the next sync is ignored; a sync inside an open window is
// counted in ignored_syncs and changes nothing. SYNC_SOURCE 0: a falling edge
// of sync_in (which idles high); 1: a rising edge of pwm_in itself, which needs
// 0 < duty < 100 %. Inputs must be synchronous to clk.
module synced_pwm_receiver #(
    parameter integer PERIOD_TICKS = 12000,  // 1..2^20
    parameter integer SYNC_SOURCE = 0        // 0 sync line falling edge, 1 input rising edge
) (
    input  wire        clk,
    input  wire        rst,
    input  wire        pwm_in,
    input  wire        sync_in,
    output reg  [20:0] high_ticks,
    output reg         latched,
    output wire [9:0]  duty,
    output wire        duty_valid,
    output reg         window_open,
    output reg  [15:0] ignored_syncs  // saturates
);
  generate
    if (PERIOD_TICKS < 1 || PERIOD_TICKS > 1048576) begin : bad_period
      $error("synced_pwm_receiver: PERIOD_TICKS must be in 1..2^20");
    end
    if (SYNC_SOURCE != 0 && SYNC_SOURCE != 1) begin : bad_source
      $error("synced_pwm_receiver: SYNC_SOURCE must be 0 (sync line) or 1 (input rising edge)");
    end
  endgenerate

  reg last_sync, last_in;
  reg [20:0] left;   // ticks of the window after this one
  reg [20:0] count;
  wire sync_edge = SYNC_SOURCE == 0 ? (last_sync && !sync_in) : (!last_in && pwm_in);
  wire [20:0] count_now = count + {20'd0, pwm_in};

  always @(posedge clk) begin
    if (rst) begin
      last_sync <= 1'b1;
      last_in <= 1'b0;
      left <= 21'd0;
      count <= 21'd0;
      high_ticks <= 21'd0;
      latched <= 1'b0;
      window_open <= 1'b0;
      ignored_syncs <= 16'd0;
    end else begin
      last_sync <= sync_in;
      last_in <= pwm_in;
      latched <= 1'b0;
      if (window_open) begin
        if (sync_edge && ignored_syncs != 16'hFFFF) ignored_syncs <= ignored_syncs + 1'b1;
        if (left == 21'd0) begin
          high_ticks <= count_now;
          latched <= 1'b1;
          window_open <= 1'b0;
        end else begin
          count <= count_now;
          left <= left - 1'b1;
        end
      end else if (sync_edge) begin
        // This tick is the window's first: its level counts.
        if (PERIOD_TICKS == 1) begin
          high_ticks <= {20'd0, pwm_in};
          latched <= 1'b1;
        end else begin
          window_open <= 1'b1;
          count <= {20'd0, pwm_in};
          left <= PERIOD_TICKS - 2;
        end
      end
    end
  end

  duty_divider #(.PERIOD_TICKS(PERIOD_TICKS), .HIGH_WIDTH(21)) to_duty (
      .clk(clk), .rst(rst), .start(latched), .high_ticks(high_ticks),
      .duty(duty), .done(duty_valid));
endmodule
