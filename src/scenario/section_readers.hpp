// One reader per section of scenario.yaml (docs/scenario-format.md), each in
// its own file; read_scenario.cpp dispatches the top level to them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scenario_spec.hpp"
#include "section_reader.hpp"

namespace cadmus::scenario {

// read_run_fields.cpp: the top level's single values.
void read_plant(SectionReader& r, const YAML::Node& n, ScenarioSpec& s);
void read_description(SectionReader& r, const YAML::Node& n, ScenarioSpec& s);
void read_duration(SectionReader& r, const YAML::Node& n, ScenarioSpec& s);
void read_seed(SectionReader& r, const YAML::Node& n, ScenarioSpec& s);

// read_overrides.cpp: parameters, initial, inputs.
void read_overrides(SectionReader& r, const YAML::Node& n, const std::string& what,
                    std::vector<Override>& out);
void read_clock(SectionReader& r, const YAML::Node& n, ClockSpec& c);
void read_link(SectionReader& r, const YAML::Node& n, LinkSpec& l);
// read_registers.cpp, with read_register_line.cpp for a register's encoder and PWM line.
void read_registers(SectionReader& r, const YAML::Node& n, LinkSpec& l);
void read_encoder(SectionReader& r, const YAML::Node& n, const std::string& context, RegisterBinding& b);
void read_pwm_line(SectionReader& r, const YAML::Node& n, const std::string& context,
                   link::RegisterSpec& spec);
// read_register_emulator.cpp: `emulator:`, C++ or the Verilated cores, once the rest is read.
void read_register_emulator(SectionReader& r, const YAML::Node& n, const std::string& context,
                            link::RegisterSpec& spec);
// read_disturbances.cpp, with read_disturbance_source.cpp for one source's keys.
void read_disturbances(SectionReader& r, const YAML::Node& n, std::vector<DisturbanceBinding>& out);
void read_source(SectionReader& r, const YAML::Node& v, DisturbanceBinding& d);
// read_conditions.cpp: "name OP number", for stop_when, finish_when and events.
std::optional<Condition> read_condition(SectionReader& r, const YAML::Node& n, const std::string& what);
void read_conditions(SectionReader& r, const YAML::Node& n, const std::string& what,
                     std::vector<Condition>& out);
void read_events(SectionReader& r, const YAML::Node& n, std::vector<Event>& out);
void read_record(SectionReader& r, const YAML::Node& n, RecordSpec& out);
void read_controller(SectionReader& r, const YAML::Node& n, ScenarioSpec& s);
void read_monitor(SectionReader& r, const YAML::Node& n, MonitorSpec& m);
void read_solver(SectionReader& r, const YAML::Node& n, SolverOverride& o);
void read_fmu(SectionReader& r, const YAML::Node& n, FmuSpec& f);
void read_score(SectionReader& r, const YAML::Node& n, std::vector<ScoreSpec>& out);

}  // namespace cadmus::scenario
