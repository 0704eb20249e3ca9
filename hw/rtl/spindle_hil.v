// The thesis's FPGA system on one chip (chapter 5, Fig. 5.3): the controller's
// torque in as a synchronised PWM (or as Protoc16 writes), the fixed-point
// spindle solver, the encoder emulator on its angle, and a status register file
// over the UART. Board-independent; board/icebreaker_top.v puts it on pins.
//
// Each PWM window (a sync falling edge opens it, thesis 5.2.3.2) is one step:
// duty v gives the torque command (v - 512) x 35/512 N m, the solver steps, and
// the encoder spreads the new angle's count change over ENC_TICKS ticks. A write
// of register 0 over Protoc16 is a step too, with the value written as v: the
// spindle scenario's register map (scenarios/spindle/README.md), so the same
// controller program runs against the chip as against the PC.
//
// Registers (Protoc16 'a' + id reads, 'A' + id writes):
//   0 W  torque duty 0..1023 (a write steps)       1 R  512 + counts in the last step
//   2 W  load torque, signed, command steps x 2^-6  3 R  steps taken, low 16 bits
//   4 R  steps missed (trigger while busy)          5 R  encoder periods with carried edges
//   6 R  garbage bytes                              7 R  truncated writes
//   8 R  speed, signed, rad/s x 16                  9 R  motor torque, signed, steps x 64
//  10 R  status bits: 0 solver ready, 1 encoder busy, 2 overrun this period, 3 window open
module spindle_hil #(
    parameter integer PWM_PERIOD_TICKS = 12000,  // 1 ms at 12 MHz
    parameter integer ENC_TICKS = 11900,         // the encoder's span, below the period
    parameter integer ENC_SPACING = 1,
    parameter integer CLKS_PER_BIT = 104,        // 115200 baud at 12 MHz
    parameter integer UART_TIMEOUT_TICKS = 600000
) (
    input  wire clk,
    input  wire rst,
    input  wire pwm_pin,
    input  wire sync_pin,
    input  wire uart_rx_pin,
    output wire uart_tx_pin,
    output wire enc_a,
    output wire enc_b,
    output wire enc_index,
    output wire overrun_led
);
  generate
    if (ENC_TICKS + 64 > PWM_PERIOD_TICKS) begin : bad_span
      $error("spindle_hil: ENC_TICKS must leave 64 ticks of the PWM period for the step");
    end
  endgenerate

  // Pins into the clock domain: two flip-flops each.
  reg [1:0] pwm_s, sync_s;
  always @(posedge clk) begin
    pwm_s <= {pwm_s[0], pwm_pin};
    sync_s <= {sync_s[0], sync_pin};
  end

  wire [9:0] duty;
  wire duty_valid, window_open;
  wire [20:0] high_ticks;
  wire latched;
  wire [15:0] ignored_syncs;
  synced_pwm_receiver #(.PERIOD_TICKS(PWM_PERIOD_TICKS), .SYNC_SOURCE(0)) receiver (
      .clk(clk), .rst(rst), .pwm_in(pwm_s[1]), .sync_in(sync_s[1]), .high_ticks(high_ticks),
      .latched(latched), .duty(duty), .duty_valid(duty_valid), .window_open(window_open),
      .ignored_syncs(ignored_syncs));

  wire [4:0] rd_id, wr_id;
  reg [15:0] rd_data;
  wire wr_strobe;
  wire [15:0] wr_data, garbage, truncated, n_reads, n_writes, rx_overflows, framing;
  protoc16_bridge #(.CLKS_PER_BIT(CLKS_PER_BIT), .TIMEOUT_TICKS(UART_TIMEOUT_TICKS)) bridge (
      .clk(clk), .rst(rst), .uart_rx_pin(uart_rx_pin), .uart_tx_pin(uart_tx_pin),
      .rd_id(rd_id), .rd_data(rd_data), .wr_strobe(wr_strobe), .wr_id(wr_id), .wr_data(wr_data),
      .garbage_bytes(garbage), .truncated_writes(truncated), .reads(n_reads), .writes(n_writes),
      .rx_overflows(rx_overflows), .framing_errors(framing));

  reg signed [15:0] load_reg;
  wire uart_step = wr_strobe && wr_id == 5'd0;
  wire [9:0] uart_duty = wr_data > 16'd1023 ? 10'd1023 : wr_data[9:0];  // above 1023 is 100 %
  wire [9:0] step_duty = duty_valid ? duty : uart_duty;
  reg [9:0] last_duty;
  always @(posedge clk) begin
    if (rst) begin
      load_reg <= 16'sd0;
      last_duty <= 10'd512;
    end else begin
      if (wr_strobe && wr_id == 5'd2) load_reg <= wr_data;
      if ((duty_valid || uart_step) && solver_ready) last_duty <= step_duty;
    end
  end

  wire signed [43:0] omega;
  wire signed [63:0] theta;
  wire signed [26:0] torque_motor;
  wire solver_done, solver_ready;
  wire [31:0] steps;
  wire [15:0] missed;
  spindle_solver solver (
      .clk(clk), .rst(rst), .step(duty_valid || uart_step),
      .torque_cmd($signed({1'b0, step_duty, 16'd0}) - $signed({11'd512, 16'd0})),
      .torque_load({load_reg[15], load_reg, 10'd0}),
      .omega(omega), .theta(theta), .torque_motor(torque_motor), .done(solver_done),
      .ready(solver_ready), .steps(steps), .missed_steps(missed));

  wire signed [31:0] target = theta[63:32];  // floor of the angle in counts
  wire signed [31:0] count;
  wire overrun, enc_busy;
  wire [15:0] overruns;
  encoder_emulator #(.TICKS_PER_PERIOD(ENC_TICKS), .MIN_SPACING(ENC_SPACING),
                     .COUNTS_PER_REV(4096), .POS_WIDTH(32)) encoder (
      .clk(clk), .rst(rst), .strobe(solver_done), .target(target), .enc_a(enc_a), .enc_b(enc_b),
      .enc_index(enc_index), .count(count), .overrun(overrun), .overruns(overruns), .busy(enc_busy));

  // Register 1: the step's count change, as the PC's 10-bit encoder register carries it.
  reg signed [31:0] last_target;
  reg [15:0] counts_reg;
  wire signed [31:0] change = target - last_target;
  always @(posedge clk) begin
    if (rst) begin
      last_target <= 32'sd0;
      counts_reg <= 16'd512;
    end else if (solver_done) begin
      last_target <= target;
      counts_reg <= change > 511 ? 16'd1023 : change < -512 ? 16'd0 : change[15:0] + 16'd512;
    end
  end

  always @(*) begin
    case (rd_id)
      5'd0: rd_data = {6'd0, last_duty};
      5'd1: rd_data = counts_reg;
      5'd2: rd_data = load_reg;
      5'd3: rd_data = steps[15:0];
      5'd4: rd_data = missed;
      5'd5: rd_data = overruns;
      5'd6: rd_data = garbage;
      5'd7: rd_data = truncated;
      5'd8: rd_data = omega[43:28];
      5'd9: rd_data = torque_motor[25:10];
      5'd10: rd_data = {12'd0, window_open, overrun, enc_busy, solver_ready};
      default: rd_data = 16'd0;
    endcase
  end

  assign overrun_led = overruns != 16'd0;
endmodule
