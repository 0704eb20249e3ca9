// How to get the Verilated cores into a build, for every message that refuses one.
#pragma once

#include <string_view>

namespace cadmus::verilated {

inline constexpr std::string_view build_hint =
    "configure with Verilator installed (tools/setup.sh installs it) and -DCADMUS_BUILD_HW=ON";

}  // namespace cadmus::verilated
