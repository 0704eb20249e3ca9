// All transmission models of thesis section 3.2.1 (eqs. 3.1-3.21): gears,
// dead-zone backlash, rack and pinion, ball screw, belt.
#pragma once

#include "cadmus/model/transmission/ball_screw.hpp"
#include "cadmus/model/transmission/belt.hpp"
#include "cadmus/model/transmission/dead_zone.hpp"
#include "cadmus/model/transmission/dead_zone_coupling.hpp"
#include "cadmus/model/transmission/gear_backlash.hpp"
#include "cadmus/model/transmission/gear_pair.hpp"
#include "cadmus/model/transmission/rack_pinion.hpp"
#include "cadmus/model/transmission/rotary_linear_backlash.hpp"
