// Recorded column names turned into valid MATLAB/Octave variable names (thesis
// section 4.3.3, recording for other tools), used for the MAT export's variables
// and the .dat export's file names (docs/recording.md).
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace cadmus::record {

inline constexpr std::size_t matlab_name_max = 63;  // MATLAB's namelengthmax

// [A-Za-z][A-Za-z0-9_]*, at most 63 characters, not a keyword: every run of
// other characters becomes one '_' and one at either end is dropped
// ("taps[2]" -> "taps_2"), a name not starting with a letter gets an "x"
// ("2dof" -> "x2dof"), a keyword gets a trailing '_' ("end" -> "end_").
[[nodiscard]] std::string matlab_name(std::string_view name);

// matlab_name of each, made unique against each other and against `reserved`
// by appending _2, _3, ... (the first comer keeps the plain name).
[[nodiscard]] std::vector<std::string> matlab_names(std::span<const std::string> names,
                                                    std::span<const std::string> reserved);

}  // namespace cadmus::record
