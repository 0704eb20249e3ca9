// One clock tick of a Verilated model, and its synchronous reset: inputs are set
// before posedge(), outputs read after it are the values from that edge on (as the
// testbenches in hw/tests count time).
#pragma once

namespace cadmus::verilated {

template <class Model>
void posedge(Model& m) noexcept {
  m.clk = 0;
  m.eval();
  m.clk = 1;
  m.eval();
}

// Every core resets synchronously on `rst` (hw/README.md); two edges, as on the board.
template <class Model>
void reset(Model& m) noexcept {
  m.rst = 1;
  posedge(m);
  posedge(m);
  m.rst = 0;
}

}  // namespace cadmus::verilated
