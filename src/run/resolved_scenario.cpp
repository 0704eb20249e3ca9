// Binding a scenario's names to the plant, building its sources.
#include "resolved_scenario.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "cadmus/error.hpp"
#include "cadmus/model/disturbance/csv_column.hpp"
#include "cadmus/model/disturbance/float32_file.hpp"
#include "cadmus/model/disturbance/function_source.hpp"
#include "cadmus/model/disturbance/pulse_train.hpp"
#include "cadmus/model/disturbance/random_source.hpp"
#include "cadmus/model/trajectory/gcode_source.hpp"
#include "plantdef/names.hpp"
#include "scenario/clock_check.hpp"

namespace cadmus::run {
namespace {

using plant::Kind;
using scenario::Comparison;
using scenario::VariableRef;

bool compare(double v, Comparison c, double t) noexcept {
  switch (c) {
    case Comparison::less: return v < t;
    case Comparison::less_equal: return v <= t;
    case Comparison::greater: return v > t;
    case Comparison::greater_equal: return v >= t;
    case Comparison::equal: return v == t;
    case Comparison::not_equal: return v != t;
  }
  return false;
}

class Resolver {
 public:
  Resolver(const scenario::ScenarioSpec& spec, plant::Plant& plant, plantdef::Diagnostics& d)
      : spec_(spec), plant_(plant), d_(d) {}

  std::optional<ResolvedScenario> run();
  std::optional<ConditionCheck> resolve(const scenario::Condition& c) { return condition(c); }

 private:
  bool in_range(const VariableRef& v, double value, const std::string& role);
  std::optional<plant::Handle> lookup(const VariableRef& v, std::vector<Kind> kinds,
                                      const std::string& role);
  void overrides();
  void registers(ResolvedScenario& r);
  void disturbances(ResolvedScenario& r);
  std::unique_ptr<model::DisturbanceSource> source(const scenario::DisturbanceBinding& b);
  std::optional<ConditionCheck> condition(const scenario::Condition& c);
  void events(ResolvedScenario& r);
  void record(ResolvedScenario& r);

  const scenario::ScenarioSpec& spec_;
  plant::Plant& plant_;
  plantdef::Diagnostics& d_;
};

std::string kinds_text(const std::vector<Kind>& kinds) {
  std::string s;
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    s += (i == 0 ? "" : i + 1 == kinds.size() ? " or " : ", ") + std::string(plant::to_string(kinds[i]));
  }
  return s;
}

std::optional<plant::Handle> Resolver::lookup(const VariableRef& v, std::vector<Kind> kinds,
                                              const std::string& role) {
  std::vector<std::string> names;
  for (const auto& info : plant_.variables()) names.push_back(info.name);
  const auto it = std::find(names.begin(), names.end(), v.name);
  if (it == names.end()) {
    std::string message = role + ": plant '" + std::string(plant_.name()) + "' has no variable '" +
                          v.name + "'";
    if (const auto hint = plantdef::closest(v.name, names); !hint.empty()) {
      message += " (did you mean '" + hint + "'?)";
    }
    d_.error(v.where, message);
    return std::nullopt;
  }
  const auto index = static_cast<std::size_t>(it - names.begin());
  const auto& info = plant_.variables()[index];
  if (!kinds.empty() && std::find(kinds.begin(), kinds.end(), info.kind) == kinds.end()) {
    d_.error(v.where, role + ": '" + v.name + "' is a " + std::string(plant::to_string(info.kind)) +
                          "; it must be one of: " + kinds_text(kinds));
    return std::nullopt;
  }
  if (v.element >= info.length) {
    d_.error(v.where, role + ": '" + v.name + "' has " + std::to_string(info.length) +
                          " elements; there is no element " + std::to_string(v.element));
    return std::nullopt;
  }
  return plant_.handle(index, v.element);
}

// A value the scenario gives a variable, against the variable's range (the
// rule --set, the run API and the monitor follow too).
bool Resolver::in_range(const VariableRef& v, double value, const std::string& role) {
  for (const auto& info : plant_.variables()) {
    if (info.name != v.name) continue;
    const auto problem = plant::range_problem(info, value);
    if (problem.empty()) return true;
    d_.error(v.where, role + ": " + v.text() + " = " + problem);
    return false;
  }
  return true;  // an unknown name is lookup()'s to report
}

// Parameters first, then a reset, so that models built from parameters (a
// seed, a size) are built from the scenario's values; then states and inputs.
void Resolver::overrides() {
  for (const auto& o : spec_.parameters) {
    if (auto h = lookup(o.variable, {Kind::parameter}, "override"); h && in_range(o.variable, o.value, "override"))
      h->set(o.value);
  }
  try {
    plant_.reset();
  } catch (const Error& e) {
    d_.error(spec_.parameters.empty() ? scenario::Location{} : spec_.parameters.front().variable.where,
             std::string("the plant refuses these parameters: ") + e.what());
  }
  const std::pair<const std::vector<scenario::Override>*, std::vector<Kind>> sections[] = {
      {&spec_.initial, {Kind::state, Kind::variable}},
      {&spec_.inputs, {Kind::input}}};
  for (const auto& [list, kinds] : sections) {
    for (const auto& o : *list) {
      if (auto h = lookup(o.variable, kinds, "override"); h && in_range(o.variable, o.value, "override"))
        h->set(o.value);
    }
  }
}

void Resolver::registers(ResolvedScenario& r) {
  for (const auto& b : spec_.link.registers) {
    const bool command = b.spec.direction == link::Direction::command;
    const auto h = command ? lookup(b.variable, {Kind::input, Kind::parameter, Kind::disturbance},
                                    "register " + std::to_string(b.spec.id))
                           : lookup(b.variable, {}, "register " + std::to_string(b.spec.id));
    if (!h) continue;
    if (b.encoder_pulses_per_rev > 0.0 && b.spec.encoding != link::Encoding::counter) {
      d_.error(b.where, "register " + std::to_string(b.spec.id) +
                            ": an encoder's counts need encoding counter");
      continue;
    }
    if (b.encoder_pulses_per_rev > 0.0 && command) {
      d_.error(b.where, "register " + std::to_string(b.spec.id) + ": an encoder is a sensor");
      continue;
    }
    if (command) {
      r.commands.push_back({b.spec.id, *h});
    } else {
      SensorBinding s{b.spec.id, *h, std::nullopt, {}, {}};
      if (b.encoder_pulses_per_rev > 0.0) {
        const auto pulses = static_cast<std::int64_t>(b.encoder_pulses_per_rev);
        if (static_cast<double>(pulses) != b.encoder_pulses_per_rev) {
          d_.error(b.where, "register " + std::to_string(b.spec.id) +
                                ": pulses per revolution must be a whole number");
          continue;
        }
        s.encoder.emplace(pulses, 1);  // a software register: only the count matters, not edge timing
      }
      r.sensors.push_back(std::move(s));
    }
  }
}

// A recorded file that is not there: the loader's error, with the command
// that makes the file when the scenario names one (`made_by`).
// The command is written to run in the scenario's folder, as the scenario's own
// paths are read from there; the hint says so, so it is right wherever it is typed.
template <class Load>
std::unique_ptr<model::DisturbanceSource> load_recorded(const std::filesystem::path& file,
                                                        const std::string& folder,
                                                        const scenario::DisturbanceBinding& b,
                                                        Load load) {
  try {
    return std::make_unique<model::RecordedSource>(load());
  } catch (const Error& e) {
    std::error_code error;
    if (b.made_by.empty() || std::filesystem::exists(file, error)) throw;
    const bool here = folder.empty() || std::filesystem::path(folder).lexically_normal() == ".";
    const std::string command = here ? b.made_by : "(cd " + folder + " && " + b.made_by + ")";
    throw Error(e.code(), std::string(e.what()) + "; make it with: " + command);
  }
}

model::trajectory::GcodeSourceSpec gcode_spec(const scenario::DisturbanceBinding& b) {
  using model::trajectory::Axis;
  model::trajectory::GcodeSourceSpec g;
  g.axis = b.axis == "y" ? Axis::y : b.axis == "z" ? Axis::z : Axis::x;
  g.quantity = b.quantity == "velocity" ? model::trajectory::Quantity::velocity
                                        : model::trajectory::Quantity::position;
  g.feed = {b.acceleration, b.rapid};
  g.travel_min_m = b.travel_min;
  g.travel_max_m = b.travel_max;
  return g;
}

std::unique_ptr<model::DisturbanceSource> Resolver::source(const scenario::DisturbanceBinding& b) {
  using scenario::SourceKind;
  const double h = plant_.sample_time_s();
  const std::filesystem::path file = std::filesystem::path(spec_.folder) / b.file;
  model::RecordWindow window{b.start_sample, b.count > 0 ? std::optional<std::int64_t>(b.count) : std::nullopt,
                             b.hold_last ? model::RecordEnd::hold_last : model::RecordEnd::repeat};
  switch (b.kind) {
    case SourceKind::constant: {
      const double value = b.value;
      auto f = [value](double) noexcept { return value; };
      return std::make_unique<model::FunctionSource<decltype(f)>>(f, h);
    }
    case SourceKind::pulse:
      return std::make_unique<model::PulseTrain>(
          model::PulseTrainSpec{b.amplitude, b.period_s, b.duty, b.start_s}, h);
    case SourceKind::random: {
      model::RandomSpec r;
      r.distribution = b.distribution == "normal" ? model::RandomDistribution::normal
                       : b.distribution == "truncated_normal" ? model::RandomDistribution::truncated_normal
                                                              : model::RandomDistribution::uniform;
      r.mean = b.mean;
      r.minimum = b.minimum;
      r.maximum = b.maximum;
      r.standard_deviation = b.standard_deviation;
      r.seed = spec_.seed;
      r.stream = b.stream;
      return std::make_unique<model::RandomSource>(r, h);
    }
    case SourceKind::float32_file:
      return load_recorded(file, spec_.folder, b, [&] { return model::load_float32_source(file, window, h); });
    case SourceKind::csv_column: {
      model::CsvColumn column = b.column;
      if (!b.column.empty() && b.column.find_first_not_of("0123456789") == std::string::npos) {
        column = static_cast<std::size_t>(std::stoul(b.column));
      }
      return load_recorded(file, spec_.folder, b, [&] {
        return model::load_csv_source(file, column, {b.header, b.delimiter, b.decimal}, window, h);
      });
    }
    case SourceKind::gcode:
      return std::make_unique<model::RecordedSource>(
          model::trajectory::load_gcode_source(file, gcode_spec(b), h));
  }
  return nullptr;
}

void Resolver::disturbances(ResolvedScenario& r) {
  for (const auto& b : spec_.disturbances) {
    const auto h = lookup(b.variable, {Kind::disturbance, Kind::input}, "disturbance");
    if (!h) continue;
    try {
      r.disturbances.push_back({*h, source(b), b.scale});
    } catch (const Error& e) {
      d_.error(b.variable.where, "disturbance '" + b.variable.text() + "': " + e.what());
    }
  }
}

std::optional<ConditionCheck> Resolver::condition(const scenario::Condition& c) {
  const auto h = lookup(c.variable, {}, "condition '" + c.text + "'");
  if (!h) return std::nullopt;
  return ConditionCheck{*h, c.comparison, c.value, c.text};
}

void Resolver::events(ResolvedScenario& r) {
  const double h = plant_.sample_time_s();
  for (const auto& e : spec_.events) {
    ScheduledEvent ev;
    ev.text = e.text;
    // The step starting at or after `at`, robust to decimal times in binary.
    if (e.at_s) ev.at_step = static_cast<std::int64_t>(std::ceil(*e.at_s / h - 1e-6));
    if (e.when) ev.when = condition(*e.when);
    for (const auto& a : e.actions) {
      ResolvedAction ra{a.kind, {}, 0, a.fault, a.value};
      using scenario::ActionKind;
      if (a.kind == ActionKind::set || a.kind == ActionKind::offset) {
        const auto kinds = a.kind == ActionKind::set
                               ? std::vector<Kind>{Kind::parameter, Kind::state, Kind::variable, Kind::input}
                               : std::vector<Kind>{Kind::state, Kind::variable, Kind::parameter};
        const auto t = lookup(a.variable, kinds, "event");
        if (!t) continue;
        if (a.kind == ActionKind::set && !in_range(a.variable, a.value, "event")) continue;
        ra.target = *t;
      } else if (a.kind == ActionKind::scale_disturbance) {
        const auto it = std::find_if(spec_.disturbances.begin(), spec_.disturbances.end(),
                                     [&](const auto& b) { return b.variable.text() == a.variable.text(); });
        if (it == spec_.disturbances.end()) {
          d_.error(a.variable.where, "event: '" + a.variable.text() +
                                         "' has no disturbance source in this scenario to scale");
          continue;
        }
        ra.index = static_cast<std::size_t>(it - spec_.disturbances.begin());
      } else {
        const auto it = std::find_if(r.sensors.begin(), r.sensors.end(),
                                     [&](const auto& s) { return s.register_id == a.register_id; });
        if (it == r.sensors.end()) {
          // A sensor register whose own line failed has said so already: no second error.
          const bool declared = std::any_of(spec_.link.registers.begin(), spec_.link.registers.end(), [&](const auto& b) {
            return b.spec.id == a.register_id && b.spec.direction == link::Direction::sensor;
          });
          if (!declared) {
            d_.error(e.where, "event: register " + std::to_string(a.register_id) +
                                  " is not a sensor register of this scenario");
          }
          continue;
        }
        ra.index = static_cast<std::size_t>(it - r.sensors.begin());
      }
      ev.actions.push_back(ra);
    }
    r.events.push_back(std::move(ev));
  }
}

void Resolver::record(ResolvedScenario& r) {
  // Resolved with or without a file: the monitor, an API callback or sink take
  // the same records (a run with no sink pushes none).
  if (spec_.record.variables.empty()) {
    for (const auto& e : plant::recordable_elements(plant_)) {
      r.record.push_back({e.name, plant_.handle(e.variable, e.element), e.variable});
    }
    return;
  }
  for (const auto& v : spec_.record.variables) {
    if (auto h = lookup(v, {}, "record")) r.record.push_back({v.text(), *h, plant_.index_of(v.name)});
  }
}

std::optional<ResolvedScenario> Resolver::run() {
  ResolvedScenario r;
  overrides();
  registers(r);
  disturbances(r);
  for (const auto& c : spec_.stop_when) {
    if (auto check = condition(c)) r.stop_when.push_back(*check);
  }
  for (const auto& c : spec_.finish_when) {
    if (auto check = condition(c)) r.finish_when.push_back(*check);
  }
  events(r);
  record(r);
  for (const auto& sc : spec_.score) {
    if (auto h = lookup(sc.variable, {}, "score '" + sc.name + "'")) {
      const auto& info = plant_.variables()[plant_.index_of(sc.variable.name)];
      const bool fraction = sc.kind == scenario::ScoreKind::fraction_above ||
                            sc.kind == scenario::ScoreKind::fraction_below;
      r.score.emplace_back(sc, *h, !sc.unit.empty() ? sc.unit : fraction ? "" : info.unit);
    }
  }
  for (auto& s : r.sensors) {  // each sensor's noise is its own reproducible stream
    model::RandomSpec noise;
    noise.distribution = model::RandomDistribution::normal;
    noise.mean = 0.0;
    noise.standard_deviation = 1.0;
    noise.seed = spec_.seed;
    noise.stream = 1'000'000 + static_cast<std::uint64_t>(s.register_id);
    s.noise = std::make_unique<model::RandomSource>(noise, plant_.sample_time_s());
  }
  scenario::check_wall_period(spec_.clock, plant_.sample_time_s(), d_);
  if (spec_.duration_s > 0.0) {
    r.duration_steps = std::llround(spec_.duration_s / plant_.sample_time_s());
    if (r.duration_steps < 1) {  // 0 steps would be read as "no duration": a run without end
      d_.error(spec_.duration_at, fmt::format("duration {:g} s is less than half a step of the plant ({:g} s)",
                                              spec_.duration_s, plant_.sample_time_s()));
    }
  }
  if (!d_.empty()) return std::nullopt;
  return r;
}

}  // namespace

RecordLayout record_layout(const scenario::ScenarioSpec& spec, const plant::Plant& plant,
                           const ResolvedScenario& resolved) {
  RecordLayout layout;
  layout.plant_name = std::string(plant.name());
  layout.scenario_file = spec.file;
  layout.seed = spec.seed;
  layout.step_s = plant.sample_time_s();
  for (const auto& c : resolved.record) {
    const auto& v = plant.variables()[c.variable];
    layout.columns.push_back({c.header, v.unit, v.kind, v.type});
  }
  for (const auto& e : resolved.events) layout.scenario_events.push_back(e.text);
  return layout;
}

std::optional<ConditionCheck> resolve_condition(const scenario::Condition& condition, plant::Plant& plant,
                                                plantdef::Diagnostics& diagnostics) {
  static const scenario::ScenarioSpec none;
  return Resolver(none, plant, diagnostics).resolve(condition);
}

bool ConditionCheck::holds() const noexcept { return compare(value.get(), comparison, threshold); }

std::optional<ResolvedScenario> resolve_scenario(const scenario::ScenarioSpec& spec,
                                                 plant::Plant& plant,
                                                 plantdef::Diagnostics& diagnostics) {
  return Resolver(spec, plant, diagnostics).run();
}

}  // namespace cadmus::run
