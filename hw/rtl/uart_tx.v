// UART transmitter, 8N1, LSB first; takes a byte when `start` is high and it is idle.
module uart_tx #(
    parameter integer CLKS_PER_BIT = 104  // 4..65535
) (
    input  wire       clk,
    input  wire       rst,
    input  wire [7:0] data,
    input  wire       start,
    output reg        tx,
    output wire       busy
);
  generate
    if (CLKS_PER_BIT < 4 || CLKS_PER_BIT > 65535) begin : bad_rate
      $error("uart_tx: CLKS_PER_BIT must be in 4..65535");
    end
  endgenerate

  reg [9:0] frame;  // stop, data, start: shifted out from bit 0
  reg [3:0] left;
  reg [15:0] timer;
  assign busy = left != 4'd0 || timer != 16'd0;  // the stop bit lasts a whole bit

  always @(posedge clk) begin
    if (rst) begin
      tx <= 1'b1;
      frame <= 10'h3FF;
      left <= 4'd0;
      timer <= 16'd0;
    end else if (!busy) begin
      tx <= 1'b1;
      if (start) begin
        frame <= {1'b1, data, 1'b0};
        left <= 4'd10;
        timer <= 16'd0;
      end
    end else if (timer != 16'd0) begin
      timer <= timer - 1'b1;
    end else if (left != 4'd0) begin
      tx <= frame[0];
      frame <= {1'b1, frame[9:1]};
      timer <= CLKS_PER_BIT - 1;
      left <= left - 1'b1;
    end
  end
endmodule
