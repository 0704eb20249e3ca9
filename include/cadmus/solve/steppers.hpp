// All fixed-step steppers in one include.
#pragma once

#include "cadmus/solve/abm4.hpp"
#include "cadmus/solve/euler.hpp"
#include "cadmus/solve/heun.hpp"
#include "cadmus/solve/integrate.hpp"
#include "cadmus/solve/rk4.hpp"
