// Quadrature decoding by the difference of the two phases (thesis section 5.2.3).
#include "cadmus/emulate/quadrature_decoder.hpp"

namespace cadmus::emulate {

int QuadratureDecoder::update(QuadratureLevels levels) noexcept {
  // The phase 0..3 is the count modulo 4, so the phase step modulo 4 says how
  // far the count moved: 1 up, 3 down, 2 is both channels at once.
  const int step = (phase_of(levels) - phase_of(levels_) + 4) % 4;
  levels_ = levels;
  switch (step) {
    case 1:
      ++count_;
      return 1;
    case 3:
      --count_;
      return -1;
    case 2:
      ++illegal_;
      return 0;
    default:
      return 0;
  }
}

}  // namespace cadmus::emulate
