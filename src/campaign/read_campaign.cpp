// The campaign file's top level (docs/campaigns.md), read with the scenario
// reader's YAML helpers so that every problem is reported at its line and
// column, all of them at once, before any run starts.
#include <unistd.h>

#include "campaign/campaign_reader.hpp"

namespace cadmus::campaign {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> top_keys = {"scenario", "title",   "controller", "controller_folder", "seed",
                                           "repeat",   "grid",    "random",     "metrics",           "pass",
                                           "duration", "clock",   "timeout",    "record",            "results", "runs"};

fs::path relative_to(const fs::path& folder, const std::string& text) {
  const fs::path p(text);
  return (p.is_absolute() ? p : folder / p).lexically_normal();
}

void read_controller(scenario::SectionReader& r, const YAML::Node& n, Campaign& c) {
  if (n.IsScalar()) {
    // One string: split at spaces, as a shell would without quotes.
    std::string word;
    for (char ch : n.Scalar() + " ") {
      if (ch != ' ') {
        word += ch;
      } else if (!word.empty()) {
        c.controller.push_back(word);
        word.clear();
      }
    }
  } else if (n.IsSequence()) {
    for (const auto& w : n) {
      if (auto s = r.scalar(w, "a controller argument")) c.controller.push_back(*s);
    }
  } else {
    r.error(n, "controller must be a command line or a list of its words");
  }
  if (c.controller.empty() && (n.IsScalar() || n.IsSequence())) r.error(n, "controller is empty");
}

void read_single_values(scenario::SectionReader& r, const YAML::Node& root, Campaign& c, const fs::path& folder) {
  if (const auto n = root["scenario"]) {
    if (auto s = r.scalar(n, "scenario")) c.scenario = relative_to(folder, *s);
  } else {
    r.error(root, "a campaign needs 'scenario': the scenario file its runs run");
  }
  if (const auto n = root["title"]) c.title = r.scalar(n, "title").value_or("");
  if (const auto n = root["controller"]) read_controller(r, n, c);
  c.controller_folder = folder;
  if (const auto n = root["controller_folder"]) {
    if (auto s = r.scalar(n, "controller_folder")) c.controller_folder = relative_to(folder, *s);
  }
  if (const auto n = root["seed"]) c.seed = r.count(n, "the campaign seed");
  if (const auto n = root["repeat"]) {
    const auto v = r.integer(n, "repeat");
    if (v && (*v < 1 || *v > 1000000)) r.error(n, "repeat must be 1 or more (at most 1000000)");
    if (v) c.repeat = static_cast<int>(*v);
  }
  if (const auto n = root["duration"]) {
    const auto v = r.number(n, "duration");
    if (v && !(*v > 0.0 && *v < 1e7)) r.error(n, "duration must be more than 0 s (and below 1e7 s)");
    if (v) c.duration_s = *v;
  }
  if (const auto n = root["clock"]) c.clock = r.scalar(n, "clock");
  if (const auto n = root["timeout"]) {
    const auto v = r.number(n, "timeout");
    if (v && !(*v >= 0.0 && *v < 1e7)) r.error(n, "timeout must be 0 (none) or more seconds (below 1e7)");
    if (v) c.timeout_s = *v;
  }
  if (const auto n = root["record"]) {
    std::string rec = c.record;
    r.choose<std::string>(n, "record", {{"cadlog", "cadlog"}, {"csv", "csv"}, {"none", "none"}}, rec);
    c.record = rec;
  }
  c.results = folder / ("results-" + c.file.stem().string());
  if (const auto n = root["results"]) {
    if (auto s = r.scalar(n, "results")) c.results = relative_to(folder, *s);
  }
  c.runs_folder = c.results / "runs";
  if (const auto n = root["runs"]) {
    if (auto s = r.scalar(n, "runs")) {
      c.runs_folder = (c.results / *s).lexically_normal();
      if (c.runs_folder.filename().empty()) c.runs_folder = c.runs_folder.parent_path();
      if (fs::path(*s).is_absolute() || c.runs_folder.lexically_relative(c.results).string().starts_with("..")) {
        r.error(n, "runs must be a folder inside the results folder ('.' for the results folder itself)");
      }
    }
  }
  if (c.repeat > 1 && !c.seed) {
    r.error(root["repeat"], "repeat needs a campaign 'seed': without one every repetition is the same run");
  }
}

}  // namespace

Campaign read_campaign(const fs::path& file, bool check_values) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(file, ec).lexically_normal();
  plantdef::Diagnostics d(file.string());
  if (!fs::is_regular_file(absolute)) {
    d.error({0, 0}, "cannot open campaign file: no such file");
    throw Error(ErrorCode::file_not_found, d.data());
  }
  auto document = plantdef::load_yaml(absolute, "campaign file", d);
  if (!document) throw Error(ErrorCode::parse, d.data());
  scenario::SectionReader r(std::move(document->lines), d);
  const YAML::Node& root = document->root;
  Campaign c;
  c.file = absolute;
  if (!r.expect_map(root, "the campaign file")) {
    if (d.empty()) d.error({1, 1}, "the campaign file is empty: it needs at least 'scenario'");
    throw Error(ErrorCode::validation, d.data());
  }
  r.check_fields(root, top_keys, "the campaign");
  read_single_values(r, root, c, absolute.parent_path());
  if (const auto n = root["grid"]) read_grid(r, n, c);
  if (const auto n = root["random"]) read_random(r, n, c);
  if (const auto n = root["metrics"]) read_metrics(r, n, c);
  if (const auto n = root["pass"]) read_rules(r, n, c);
  if (!d.empty()) throw Error(ErrorCode::validation, d.data());
  check_against_scenario(r, root, c, check_values);
  if (!d.empty()) throw Error(ErrorCode::validation, d.data());
  return c;
}

}  // namespace cadmus::campaign
