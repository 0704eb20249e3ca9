// Quadrature counter: turns A/B level changes back into a signed count, as the
// controller's encoder interface does (thesis section 5.2.3.1, Fig. 5.6-5.7).
#pragma once

#include <cstdint>

#include "cadmus/emulate/encoder_emulator.hpp"
#include "cadmus/emulate/quadrature_levels.hpp"

namespace cadmus::emulate {

// Counts one step per legal transition: up when A leads B (clockwise), down
// when B leads A. A change of both channels at once cannot say which way it
// went, so it is counted as an error and leaves the count alone; the decoder
// then follows the new levels so that later transitions decode correctly.
class QuadratureDecoder {
 public:
  explicit QuadratureDecoder(QuadratureLevels initial = {}, std::int64_t initial_count = 0) noexcept
      : levels_(initial), count_(initial_count) {}

  // Takes the levels after a transition; returns the step taken (+1, -1, or 0
  // for no change and for an illegal transition).
  int update(QuadratureLevels levels) noexcept;
  int on_edge(const EncoderEdge& edge) noexcept { return update(edge.levels); }

  [[nodiscard]] std::int64_t count() const noexcept { return count_; }
  [[nodiscard]] QuadratureLevels levels() const noexcept { return levels_; }
  [[nodiscard]] std::int64_t illegal_transitions() const noexcept { return illegal_; }

 private:
  QuadratureLevels levels_;
  std::int64_t count_;
  std::int64_t illegal_ = 0;
};

}  // namespace cadmus::emulate
