// A first-in first-out queue of bytes, DEPTH = 2^ADDR_BITS entries. A push when
// full is refused (the caller counts it); `level` is the number held.
module byte_fifo #(
    parameter integer ADDR_BITS = 4  // 1..10
) (
    input  wire       clk,
    input  wire       rst,
    input  wire [7:0] push_data,
    input  wire       push,
    input  wire       pop,
    output wire [7:0] head,
    output wire       empty,
    output wire [ADDR_BITS:0] level
);
  generate
    if (ADDR_BITS < 1 || ADDR_BITS > 10) begin : bad_depth
      $error("byte_fifo: ADDR_BITS must be in 1..10");
    end
  endgenerate

  reg [7:0] mem [0:(1 << ADDR_BITS) - 1];
  reg [ADDR_BITS:0] wr, rd;
  assign level = wr - rd;
  assign empty = wr == rd;
  assign head = mem[rd[ADDR_BITS-1:0]];
  wire full = level[ADDR_BITS];

  always @(posedge clk) begin
    if (rst) begin
      wr <= 0;
      rd <= 0;
    end else begin
      if (push && !full) begin
        mem[wr[ADDR_BITS-1:0]] <= push_data;
        wr <= wr + 1'b1;
      end
      if (pop && !empty) rd <= rd + 1'b1;
    end
  end
endmodule
