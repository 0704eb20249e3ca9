// Protoc16 over a UART (docs/protocols.md "Protoc16 over a serial line", thesis
// listing B.8), the same byte rules as the PC's cadmus::link::Protoc16Server:
// 'a' + id reads register id (2 bytes back, high first); 'A' + id, high, low
// writes it; any other byte where a command is due is counted as garbage and
// skipped; a write whose value bytes do not arrive within TIMEOUT_TICKS of the
// previous byte is dropped and counted as truncated.
//
// The registers live outside: a read puts rd_id out and takes rd_data in the
// next tick; a write pulses wr_strobe with wr_id and wr_data. Received bytes
// wait in a 16-byte queue while the reply queue (16 bytes) has no room for a
// read's answer; a byte arriving with that queue full is counted in rx_overflows.
module protoc16_bridge #(
    parameter integer CLKS_PER_BIT = 104,       // 12 MHz / 115200
    parameter integer TIMEOUT_TICKS = 600000    // 50 ms at 12 MHz, as the PC link's default
) (
    input  wire        clk,
    input  wire        rst,
    input  wire        uart_rx_pin,
    output wire        uart_tx_pin,
    output reg  [4:0]  rd_id,
    input  wire [15:0] rd_data,
    output reg         wr_strobe,
    output reg  [4:0]  wr_id,
    output reg  [15:0] wr_data,
    output reg  [15:0] garbage_bytes,
    output reg  [15:0] truncated_writes,
    output reg  [15:0] reads,
    output reg  [15:0] writes,
    output reg  [15:0] rx_overflows,
    output wire [15:0] framing_errors
);
  generate
    if (TIMEOUT_TICKS < 1 || TIMEOUT_TICKS > 16777215) begin : bad_timeout
      $error("protoc16_bridge: TIMEOUT_TICKS must be in 1..2^24-1");
    end
  endgenerate

  wire [7:0] rx_byte;
  wire rx_valid;
  uart_rx #(.CLKS_PER_BIT(CLKS_PER_BIT)) receiver (
      .clk(clk), .rst(rst), .rx(uart_rx_pin), .data(rx_byte), .valid(rx_valid),
      .framing_errors(framing_errors));

  wire [7:0] in_head;
  wire in_empty;
  wire [4:0] in_level;
  reg in_pop;
  byte_fifo #(.ADDR_BITS(4)) in_queue (
      .clk(clk), .rst(rst), .push_data(rx_byte), .push(rx_valid), .pop(in_pop),
      .head(in_head), .empty(in_empty), .level(in_level));

  reg [7:0] out_data;
  reg out_push;
  wire [7:0] out_head;
  wire out_empty;
  wire [4:0] out_level;
  wire tx_busy;
  wire tx_start = !out_empty && !tx_busy;
  byte_fifo #(.ADDR_BITS(4)) out_queue (
      .clk(clk), .rst(rst), .push_data(out_data), .push(out_push), .pop(tx_start),
      .head(out_head), .empty(out_empty), .level(out_level));
  uart_tx #(.CLKS_PER_BIT(CLKS_PER_BIT)) transmitter (
      .clk(clk), .rst(rst), .data(out_head), .start(tx_start), .tx(uart_tx_pin), .busy(tx_busy));

  localparam [2:0] COMMAND = 3'd0, HIGH = 3'd1, LOW = 3'd2, READ_HIGH = 3'd3, READ_LOW = 3'd4;
  reg [2:0] state;
  reg [7:0] high;
  reg [15:0] answer;
  reg [23:0] since_byte;  // ticks since the last byte of a write in progress

  wire is_read = in_head >= 8'h61 && in_head <= 8'h7A;
  wire is_write = in_head >= 8'h41 && in_head <= 8'h5A;
  // A read's command byte stays queued until its two reply bytes fit.
  wire reply_fits = out_level <= 5'd14;

  always @(posedge clk) begin
    if (rst) begin
      state <= COMMAND;
      in_pop <= 1'b0;
      out_push <= 1'b0;
      out_data <= 8'd0;
      wr_strobe <= 1'b0;
      wr_id <= 5'd0;
      wr_data <= 16'd0;
      rd_id <= 5'd0;
      high <= 8'd0;
      answer <= 16'd0;
      since_byte <= 24'd0;
      garbage_bytes <= 16'd0;
      truncated_writes <= 16'd0;
      reads <= 16'd0;
      writes <= 16'd0;
      rx_overflows <= 16'd0;
    end else begin
      in_pop <= 1'b0;
      out_push <= 1'b0;
      wr_strobe <= 1'b0;
      if (rx_valid && in_level[4] && rx_overflows != 16'hFFFF) rx_overflows <= rx_overflows + 1'b1;
      since_byte <= rx_valid ? 24'd0 : (since_byte == 24'hFFFFFF ? since_byte : since_byte + 1'b1);
      // in_pop takes a tick to act, so a byte is looked at only when no pop is pending.
      case (state)
        COMMAND:
          if (!in_empty && !in_pop) begin
            if (is_read) begin
              if (reply_fits) begin
                rd_id <= in_head[4:0] - 5'd1;  // 'a' = 0x61: id = low five bits - 1
                in_pop <= 1'b1;
                state <= READ_HIGH;
              end
            end else begin
              in_pop <= 1'b1;
              if (is_write) begin
                wr_id <= in_head[4:0] - 5'd1;
                state <= HIGH;
              end else if (garbage_bytes != 16'hFFFF) begin
                garbage_bytes <= garbage_bytes + 1'b1;
              end
            end
          end
        READ_HIGH: begin  // rd_data answers rd_id now
          answer <= rd_data;
          out_data <= rd_data[15:8];
          out_push <= 1'b1;
          state <= READ_LOW;
        end
        READ_LOW: begin
          out_data <= answer[7:0];
          out_push <= 1'b1;
          if (reads != 16'hFFFF) reads <= reads + 1'b1;
          state <= COMMAND;
        end
        HIGH, LOW:
          if (!in_empty && !in_pop) begin
            in_pop <= 1'b1;
            if (state == HIGH) begin
              high <= in_head;
              state <= LOW;
            end else begin
              wr_data <= {high, in_head};
              wr_strobe <= 1'b1;
              if (writes != 16'hFFFF) writes <= writes + 1'b1;
              state <= COMMAND;
            end
          end else if (in_empty && since_byte >= TIMEOUT_TICKS) begin
            if (truncated_writes != 16'hFFFF) truncated_writes <= truncated_writes + 1'b1;
            state <= COMMAND;
          end
        default: state <= COMMAND;
      endcase
    end
  end
endmodule
