// UART receiver, 8 data bits, no parity, 1 stop bit, LSB first. The line is
// synchronised (two flip-flops) and sampled in the middle of each bit; a byte
// whose stop bit is low is not delivered and is counted in framing_errors.
module uart_rx #(
    parameter integer CLKS_PER_BIT = 104  // clock / baud, 4..65535 (12 MHz / 115200 = 104)
) (
    input  wire       clk,
    input  wire       rst,
    input  wire       rx,
    output reg  [7:0] data,
    output reg        valid,  // one tick: data holds a byte
    output reg  [15:0] framing_errors
);
  generate
    if (CLKS_PER_BIT < 4 || CLKS_PER_BIT > 65535) begin : bad_rate
      $error("uart_rx: CLKS_PER_BIT must be in 4..65535");
    end
  endgenerate

  reg [1:0] sync;
  wire line = sync[1];
  reg [15:0] timer;
  reg [3:0] bit_index;  // 0 start, 1..8 data, 9 stop
  reg busy;
  reg [7:0] shift;

  always @(posedge clk) begin
    if (rst) begin
      sync <= 2'b11;
      busy <= 1'b0;
      valid <= 1'b0;
      data <= 8'd0;
      timer <= 16'd0;
      bit_index <= 4'd0;
      shift <= 8'd0;
      framing_errors <= 16'd0;
    end else begin
      sync <= {sync[0], rx};
      valid <= 1'b0;
      if (!busy) begin
        if (!line) begin  // a start bit begins: its middle is half a bit on
          busy <= 1'b1;
          timer <= CLKS_PER_BIT / 2 - 1;
          bit_index <= 4'd0;
        end
      end else if (timer != 16'd0) begin
        timer <= timer - 1'b1;
      end else begin
        timer <= CLKS_PER_BIT - 1;
        bit_index <= bit_index + 1'b1;
        if (bit_index == 4'd0) begin
          if (line) busy <= 1'b0;  // a glitch, not a start bit
        end else if (bit_index <= 4'd8) begin
          shift <= {line, shift[7:1]};
        end else begin
          busy <= 1'b0;
          if (line) begin
            data <= shift;
            valid <= 1'b1;
          end else if (framing_errors != 16'hFFFF) begin
            framing_errors <= framing_errors + 1'b1;
          end
        end
      end
    end
  end
endmodule
