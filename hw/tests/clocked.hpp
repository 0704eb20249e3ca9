// One clock tick of a Verilated module: inputs are set before tick(), the
// module's posedge n is tick n, and outputs read after it are the values from
// that posedge on ("levels from tick n on", as the C++ emulators count time).
#pragma once

#include <cstdint>
#include <memory>

#include <verilated.h>

template <class Module>
struct Clocked {
  std::unique_ptr<VerilatedContext> context = std::make_unique<VerilatedContext>();
  std::unique_ptr<Module> m = std::make_unique<Module>(context.get());
  std::int64_t ticks = 0;  // posedges since reset was released

  Clocked() {
    m->rst = 1;
    for (int i = 0; i < 2; ++i) edge();
    m->rst = 0;
  }
  ~Clocked() { m->final(); }
  Clocked(const Clocked&) = delete;
  Clocked& operator=(const Clocked&) = delete;

  // Returns the tick just taken.
  std::int64_t tick() {
    edge();
    return ticks++;
  }

 private:
  void edge() {
    m->clk = 0;
    m->eval();
    m->clk = 1;
    m->eval();
  }
};
