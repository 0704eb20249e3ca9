// Collects one receipt per receiver in use before a step (thesis section 6.3.3).
#include "cadmus/emulate/input_signaller.hpp"

#include <algorithm>
#include <string>

#include "cadmus/error.hpp"

namespace cadmus::emulate {

InputSignaller::InputSignaller(std::span<const std::uint16_t> ids_in_use) {
  if (ids_in_use.empty()) {
    throw Error(ErrorCode::invalid_argument,
                "input signaller: no command receivers in use, so no step could ever be due");
  }
  flags_.assign(
      static_cast<std::size_t>(*std::max_element(ids_in_use.begin(), ids_in_use.end())) + 1, 0);
  for (const std::uint16_t id : ids_in_use) {
    if (flags_[id] & kInUse) {
      throw Error(ErrorCode::invalid_argument,
                  "input signaller: receiver id " + std::to_string(id) + " is listed twice");
    }
    flags_[id] = kInUse;
  }
  in_use_count_ = ids_in_use.size();
  missing_ = in_use_count_;
}

bool InputSignaller::in_use(std::uint16_t id) const noexcept {
  return id < flags_.size() && (flags_[id] & kInUse) != 0;
}

bool InputSignaller::has_received(std::uint16_t id) const noexcept {
  return id < flags_.size() && (flags_[id] & kReceived) != 0;
}

bool InputSignaller::received(std::uint16_t id) noexcept {
  if (!in_use(id)) {
    ++ignored_;
  } else if (flags_[id] & kReceived) {
    ++repeated_;
  } else {
    flags_[id] |= kReceived;
    --missing_;
  }
  return complete();
}

void InputSignaller::reset() noexcept {
  for (auto& f : flags_) f &= kInUse;
  missing_ = in_use_count_;
}

}  // namespace cadmus::emulate
