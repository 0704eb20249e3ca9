// The encoder core's period: strobe the new target, clock until its edges are out.
#include "verilated_encoder.hpp"

#include <verilated.h>

#include "Vcore_encoder.h"
#include "cadmus/emulate/encoder_command.hpp"
#include "cadmus/emulate/quadrature_levels.hpp"
#include "clock.hpp"

namespace cadmus::verilated {
namespace {

// The core is Verilated with TICKS_PER_PERIOD = kMaxCommandEdges and MIN_SPACING = 1
// (src/CMakeLists.txt), so its MAX_EDGES is EncoderDifference's: the same edges are
// carried. COUNTS_PER_REV only drives the index line, which no register carries.
static_assert(CADMUS_CORE_ENCODER_TICKS == emulate::kMaxCommandEdges);
constexpr int kPositionBits = CADMUS_CORE_ENCODER_POS_WIDTH;
constexpr std::int64_t kPositionLimit = std::int64_t{1} << (kPositionBits - 1);
constexpr std::uint64_t kPositionMask = (std::uint64_t{1} << kPositionBits) - 1;
// A strobe, the 16-tick divider, and every edge within TICKS_PER_PERIOD after it.
constexpr int kLatency = 16;
constexpr std::int64_t kMaxTicks = 1 + kLatency + CADMUS_CORE_ENCODER_TICKS + 1;

}  // namespace

VerilatedEncoder::VerilatedEncoder(std::int64_t pulses_per_revolution)
    : quantiser_(pulses_per_revolution, emulate::kMaxCommandEdges),
      context_(std::make_unique<VerilatedContext>()),
      core_(std::make_unique<Vcore_encoder>(context_.get())),
      decoder_(emulate::levels_for_count(0), 0) {
  core_->strobe = 0;
  core_->target = 0;
  reset(*core_);
}

VerilatedEncoder::~VerilatedEncoder() { core_->final(); }

void VerilatedEncoder::tick() noexcept {
  posedge(*core_);
  (void)decoder_.update({core_->enc_a != 0, core_->enc_b != 0});
}

std::optional<std::int32_t> VerilatedEncoder::period(double angle_rad) noexcept {
  const auto count = quantiser_.quantise(angle_rad);
  if (!count) return std::nullopt;
  if (!started_) {
    // The lines start at the shaft's first position: no edges for getting there.
    origin_ = *count;
    started_ = true;
    return 0;
  }
  const std::int64_t target = *count - origin_;
  if (target < -kPositionLimit || target >= kPositionLimit) return std::nullopt;
  const auto before = static_cast<std::uint16_t>(decoder_.count());
  core_->target = static_cast<std::uint64_t>(target) & kPositionMask;
  core_->strobe = 1;
  tick();
  core_->strobe = 0;
  // Only the edges' order reaches the counter, so the period ends when they are out.
  for (std::int64_t t = 1; core_->busy != 0 && t < kMaxTicks; ++t) tick();
  const auto after = static_cast<std::uint16_t>(decoder_.count());
  return static_cast<std::int16_t>(static_cast<std::uint16_t>(after - before));
}

}  // namespace cadmus::verilated
