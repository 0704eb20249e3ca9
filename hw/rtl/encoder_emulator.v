// Quadrature encoder emulator driven by a position in counts (thesis 5.2.3.1,
// Fig. 5.8-5.9), revised so that no count is ever lost: the same rules as
// cadmus::emulate::EncoderEmulator (include/cadmus/emulate/encoder_emulator.hpp).
//
// A strobe starts a period with a new target count. The edges still owed,
// pending = target - count on the lines, are planned as
// planned = min(|pending|, MAX_EDGES) edges with delay = TICKS_PER_PERIOD / planned
// ticks between them; whatever does not fit stays pending for the next period
// and `overrun` says so, instead of an edge being dropped. The delay comes from
// a 16-step divider, so edge i appears LATENCY + i x delay ticks after the
// strobe (LATENCY = 16). A strobe that comes before the period's edges are out
// replans from the count actually on the lines: nothing is lost then either.
module encoder_emulator #(
    parameter integer TICKS_PER_PERIOD = 1000,  // the period's span for edges, 1..65535
    parameter integer MIN_SPACING = 1,           // fewest ticks between edges, 1..TICKS_PER_PERIOD
    parameter integer COUNTS_PER_REV = 4096,     // 4 x lines; the index marks count 0 mod this
    parameter integer POS_WIDTH = 32             // position width in counts, 8..48
) (
    input  wire                        clk,
    input  wire                        rst,
    input  wire                        strobe,    // one tick: a new period begins, target valid
    input  wire signed [POS_WIDTH-1:0] target,    // shaft position in counts (floor of angle)
    output wire                        enc_a,
    output wire                        enc_b,
    output wire                        enc_index,  // high while the count is 0 mod COUNTS_PER_REV
    output reg signed  [POS_WIDTH-1:0] count,      // the count on the lines
    output reg                         overrun,    // this period's change exceeds MAX_EDGES
    output reg         [15:0]          overruns,   // periods that carried edges over (saturates)
    output wire                        busy        // edges of this period still to come
);
  localparam integer LIMIT_EDGES = TICKS_PER_PERIOD / MIN_SPACING;
  localparam integer MAX_EDGES = LIMIT_EDGES > 32767 ? 32767 : LIMIT_EDGES;
  localparam integer DIV_BITS = 16;

  generate
    if (TICKS_PER_PERIOD < 1 || TICKS_PER_PERIOD > 65535) begin : bad_ticks
      $error("encoder_emulator: TICKS_PER_PERIOD must be in 1..65535");
    end
    if (MIN_SPACING < 1 || MIN_SPACING > TICKS_PER_PERIOD) begin : bad_spacing
      $error("encoder_emulator: MIN_SPACING must be in 1..TICKS_PER_PERIOD");
    end
    if (COUNTS_PER_REV < 4 || COUNTS_PER_REV > 16777216 || COUNTS_PER_REV % 4 != 0) begin : bad_cpr
      $error("encoder_emulator: COUNTS_PER_REV must be a multiple of 4 in 4..2^24");
    end
    if (POS_WIDTH < 8 || POS_WIDTH > 48) begin : bad_width
      $error("encoder_emulator: POS_WIDTH must be in 8..48");
    end
  endgenerate

  localparam [1:0] IDLE = 2'd0, DIVIDE = 2'd1, RUN = 2'd2;
  reg [1:0] state;
  reg up;                       // direction of this period's edges
  reg [15:0] planned, done;     // edges planned, edges emitted
  reg [15:0] delay, wait_left;  // ticks between edges, ticks to the next one
  reg [4:0] div_step;
  reg [15:0] quotient;
  reg [16:0] remainder;
  reg [23:0] rev_phase;         // count mod COUNTS_PER_REV, for the index

  // An edge due this tick goes out before a strobe in the same tick replans.
  wire fire = state == RUN && wait_left == 16'd1;
  wire signed [POS_WIDTH-1:0] count_now = fire ? (up ? count + 1'b1 : count - 1'b1) : count;
  wire signed [POS_WIDTH:0] pending = {target[POS_WIDTH-1], target} - {count_now[POS_WIDTH-1], count_now};
  wire [POS_WIDTH:0] magnitude = pending[POS_WIDTH] ? -pending : pending;
  wire too_many = magnitude > MAX_EDGES;
  wire [15:0] plan = too_many ? MAX_EDGES[15:0] : magnitude[15:0];

  // One restoring-division step of TICKS_PER_PERIOD / planned, MSB first.
  localparam [15:0] DIVIDEND = TICKS_PER_PERIOD[15:0];
  wire [16:0] shifted = {remainder[15:0], DIVIDEND[DIV_BITS-1-div_step]};
  wire take = shifted >= {1'b0, planned};
  wire [16:0] rem_next = take ? shifted - {1'b0, planned} : shifted;
  wire [15:0] quo_next = {quotient[14:0], take};

  assign enc_b = count[1];
  assign enc_a = count[0] ^ count[1];
  assign enc_index = rev_phase == 24'd0;
  assign busy = state != IDLE;

  always @(posedge clk) begin
    if (rst) begin
      state <= IDLE;
      count <= 0;
      rev_phase <= 24'd0;
      overrun <= 1'b0;
      overruns <= 16'd0;
      up <= 1'b1;
      planned <= 16'd0;
      done <= 16'd0;
      delay <= 16'd0;
      wait_left <= 16'd0;
      div_step <= 5'd0;
      quotient <= 16'd0;
      remainder <= 17'd0;
    end else begin
      if (fire) begin
        count <= count_now;
        if (up) rev_phase <= rev_phase == COUNTS_PER_REV - 1 ? 24'd0 : rev_phase + 1'b1;
        else rev_phase <= rev_phase == 24'd0 ? COUNTS_PER_REV - 1 : rev_phase - 1'b1;
        done <= done + 1'b1;
        wait_left <= delay;
        if (done + 1'b1 == planned) state <= IDLE;
      end else if (state == RUN) begin
        wait_left <= wait_left - 1'b1;
      end
      if (state == DIVIDE) begin
        remainder <= rem_next;
        quotient <= quo_next;
        div_step <= div_step + 1'b1;
        if (div_step == DIV_BITS - 1) begin
          state <= RUN;
          delay <= quo_next;
          wait_left <= quo_next;
        end
      end
      if (strobe) begin
        up <= !pending[POS_WIDTH];
        planned <= plan;
        done <= 16'd0;
        overrun <= too_many;
        if (too_many && overruns != 16'hFFFF) overruns <= overruns + 1'b1;
        div_step <= 5'd0;
        quotient <= 16'd0;
        remainder <= 17'd0;
        state <= plan == 16'd0 ? IDLE : DIVIDE;
      end
    end
  end
endmodule
