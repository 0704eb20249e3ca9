// Continuous-to-discrete conversion of a transfer function G(s) for sampling
// time T: Tustin's bilinear substitution s = (2/T)(z - 1)/(z + 1) (thesis eq.
// 3.63), and the exact zero-order-hold equivalent, which is what the thesis's
// spindle transfer functions (5.1, 5.2) actually are (departure D16 in docs/sources.md).
#pragma once

#include "cadmus/solve/transfer_function.hpp"

namespace cadmus::solve {

// Bilinear (Tustin) discretisation, by exact polynomial substitution.
// Throws cadmus::Error if g is not continuous or T is not positive and finite.
TransferFunction tustin(const TransferFunction& g, double sample_time_s);

// Zero-order-hold discretisation: the input is held constant over each sample,
// so the result is exact at the sampling instants. Poles are exp(p T) of the
// continuous poles p; the numerator comes from the state-space form, with the
// matrix exponential of [[A, B], [0, 0]] T. Same errors as tustin().
TransferFunction zoh(const TransferFunction& g, double sample_time_s);

}  // namespace cadmus::solve
