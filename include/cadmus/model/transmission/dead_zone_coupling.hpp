// Two bodies pressing on each other through a dead-zone contact along one line, the
// common form of eqs. 3.4-3.7 (gears), 3.11-3.12 (rack), 3.14-3.16 (screw), 3.21 (belt).
#pragma once

#include "cadmus/model/transmission/dead_zone.hpp"

namespace cadmus::model {

// Generalised loads on the two bodies, each positive in its own coordinate's sense.
struct CouplingLoads {
  double first;
  double second;
};

// Body i has coordinate q_i (an angle or a position); its contact point moves
// travel_i [m] per unit of q_i, so the offset is d = travel_1 q_1 - travel_2 q_2.
// The contact force F acts on body 1 as -arm_1 F and on body 2 as +arm_2 F. With
// arm_i = travel_i these are the generalised forces of the contact energy, and the
// coupling neither makes nor loses energy; a lossy part (a screw with eta < 1)
// gives body 1 a longer arm. The owning part validates travel and arm.
class DeadZoneCoupling {
 public:
  DeadZoneCoupling(const DeadZone& contact, double travel_1, double travel_2, double arm_1,
                   double arm_2) noexcept
      : contact_(contact), travel_1_(travel_1), travel_2_(travel_2), arm_1_(arm_1), arm_2_(arm_2) {}

  // Offset [m]: positive when body 1 leads body 2 along the contact line.
  [[nodiscard]] double offset_m(double q_1, double q_2) const noexcept {
    return travel_1_ * q_1 - travel_2_ * q_2;
  }
  [[nodiscard]] double offset_rate_m_s(double q_1_rate, double q_2_rate) const noexcept {
    return travel_1_ * q_1_rate - travel_2_ * q_2_rate;
  }

  // Contact force [N]; the rates matter only with contact damping.
  [[nodiscard]] double force_n(double q_1, double q_2, double q_1_rate,
                               double q_2_rate) const noexcept {
    return contact_.force_n(offset_m(q_1, q_2), offset_rate_m_s(q_1_rate, q_2_rate));
  }

  [[nodiscard]] CouplingLoads loads(double q_1, double q_2, double q_1_rate,
                                    double q_2_rate) const noexcept {
    const double f = force_n(q_1, q_2, q_1_rate, q_2_rate);
    return {-arm_1_ * f, arm_2_ * f};
  }

  [[nodiscard]] double energy_j(double q_1, double q_2) const noexcept {
    return contact_.energy_j(offset_m(q_1, q_2));
  }

  [[nodiscard]] const DeadZone& contact() const noexcept { return contact_; }

 private:
  DeadZone contact_;
  double travel_1_, travel_2_;
  double arm_1_, arm_2_;
};

}  // namespace cadmus::model
