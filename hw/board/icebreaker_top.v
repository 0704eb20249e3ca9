// The spindle HIL system on the iCEBreaker (iCE40UP5K, 12 MHz oscillator): PWM,
// sync and encoder lines on PMOD 1A, Protoc16 on the FTDI's UART (the board's USB
// serial port), the red LED lit once the encoder had to carry edges. Wiring:
// docs/wiring.md "iCEBreaker FPGA spindle HIL"; pins: icebreaker.pcf.
module icebreaker_top (
    input  wire CLK,
    input  wire BTN_N,
    input  wire RX,
    output wire TX,
    input  wire P1A1,   // PWM from the controller
    input  wire P1A2,   // sync from the controller, falling edge opens a PWM window
    output wire P1A3,   // encoder A
    output wire P1A4,   // encoder B
    output wire P1A7,   // encoder index
    output wire LEDR_N,
    output wire LEDG_N
);
  // Reset for the first 2^8 ticks after configuration and while the button is held.
  reg [8:0] por = 9'd0;
  always @(posedge CLK) begin
    if (!BTN_N) por <= 9'd0;
    else if (!por[8]) por <= por + 1'b1;
  end
  wire rst = !por[8];

  wire overrun;
  spindle_hil #(.PWM_PERIOD_TICKS(12000), .ENC_TICKS(11900), .ENC_SPACING(1),
                .CLKS_PER_BIT(104), .UART_TIMEOUT_TICKS(600000)) hil (
      .clk(CLK), .rst(rst), .pwm_pin(P1A1), .sync_pin(P1A2), .uart_rx_pin(RX),
      .uart_tx_pin(TX), .enc_a(P1A3), .enc_b(P1A4), .enc_index(P1A7), .overrun_led(overrun));

  assign LEDR_N = !overrun;
  assign LEDG_N = rst;  // green once running
endmodule
