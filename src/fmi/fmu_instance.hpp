// One running FMU instance behind the plant table: the plant's buffers (what
// Handles read and write), the FMU calls, and for Model Exchange the
// integrator. Values set through Handles are taken to the FMU before each
// step; what the FMU computes is read back after it.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "fmu_model.hpp"

namespace cadmus::fmi {

class FmuInstance {
 public:
  explicit FmuInstance(FmuModel& model);

  void initialise();  // instantiated (or reset): values set, initialisation done, outputs read
  void reset();
  void step();
  void refresh_outputs();
  void states_edited();
  // The first state that is not finite, or -1.
  [[nodiscard]] std::int32_t non_finite_state() const noexcept;

  [[nodiscard]] void* address(std::uint32_t variable) noexcept;
  [[nodiscard]] const double* previous_states() const noexcept { return previous_.data(); }
  [[nodiscard]] std::int64_t step_index() const noexcept { return step_index_; }

 private:
  void set(const RefList& list, ValueType type);
  void set_all(Typed& typed);
  void get(const RefList& list, ValueType type);
  [[nodiscard]] bool differs(ValueType type, std::size_t slot) const noexcept;
  [[nodiscard]] bool anything_set() const noexcept;
  [[nodiscard]] bool changed(const RefList& list, ValueType type) const;
  [[nodiscard]] bool changed(const Typed& typed) const;
  void remember_settable() noexcept;
  void push_values();
  void read_values();
  void refuse_fixed_changes() const;
  [[nodiscard]] bool model_exchange() const noexcept { return model_.kind == InterfaceKind::model_exchange; }

  FmuModel& model_;
  FmuLog log_;
  std::unique_ptr<FmuCalls> calls_;
  std::optional<MeIntegrator> me_;
  std::vector<double> reals_, shadow_reals_, scratch_reals_, previous_;
  std::vector<std::int32_t> ints_, shadow_ints_, scratch_ints_;
  std::vector<std::uint64_t> narrow_, shadow_narrow_, scratch_narrow_;  // narrow_types.hpp
  std::int64_t step_index_ = 0;
};

}  // namespace cadmus::fmi
