// The scenario format, described once: every section of scenario.yaml with its
// keys, each key's type, default, allowed values and meaning. The section
// readers check the keys they are given against it ("unknown field ... did you
// mean"), and a test checks docs/scenario-format.md against it, so that the
// reader and the documentation cannot drift apart.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace cadmus::scenario::format {

struct Key {
  std::string_view name;
  std::string_view type;     // what the value is: seconds, number, text, choice, ...
  std::string_view fallback;  // the default as the documentation writes it; "" for none
  std::vector<std::string_view> allowed;  // a choice's values, in the order errors list them
  std::string_view meaning;               // one line
  // Where the key applies, when the section has variants (a link's transport,
  // a disturbance's source); empty: everywhere.
  std::vector<std::string_view> only_for;
};

struct Section {
  std::string_view name;  // as the documentation's key table is marked: <!-- keys: NAME -->
  std::vector<Key> keys;  // in the order "did you mean" breaks ties in
};

// Every time in seconds that becomes a wall-clock timeout or a count of steps
// is at most this, so that its conversion to nanoseconds (int64) cannot
// overflow: 1e7 s is about 116 days.
inline constexpr double max_seconds = 1e7;
inline constexpr std::string_view max_seconds_text = "1e7 s (about 116 days)";

const std::vector<Section>& sections();
// The section of that name; std::logic_error for a name the table lacks.
const Section& section(std::string_view name);
// Its keys' names, for the field check. With a variant, the keys that apply to it.
std::vector<std::string> key_names(std::string_view section_name, std::string_view variant = {});
// How the documentation writes a key's type: "choice: a, b, c" for a choice.
std::string type_text(const Key& key);

}  // namespace cadmus::scenario::format
