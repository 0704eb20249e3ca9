// What a campaign's runs leave behind (docs/campaigns.md, "Results"): one
// result file per finished attempt, written whole or not at all, and the
// tables made from them, runs.csv and summary.md.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cadmus/campaign/campaign.hpp"

namespace cadmus::campaign {

struct RunResult {
  std::size_t index = 0;
  // finished or stopped (complete); failed, stalled, interrupted, error,
  // timeout, crashed (a failure, retried on resume); pending (no result yet).
  std::string status = "pending";
  std::string reason;
  std::uint64_t seed = 0;
  std::vector<std::pair<std::string, std::string>> values;
  std::vector<double> metrics;  // in the campaign's order; NaN: no value
  double wall_s = 0.0;
  // Complete and every rule holds.
  [[nodiscard]] bool complete() const noexcept { return status == "finished" || status == "stopped"; }
};

// The files of run `index`, relative to the results folder and absolute.
std::string log_name(const Campaign& c, std::size_t index);
std::string recording_name(const Campaign& c, std::size_t index);  // "" with record: none
std::filesystem::path result_path(const Campaign& c, std::size_t index);

// Written to a temporary name and renamed, so a reader never sees half of it.
void write_result(const Campaign& c, const RunResult& r);
// nullopt when there is none, it does not read, or it was made for other
// values or another seed than `plan` (the campaign file changed).
std::optional<RunResult> read_result(const Campaign& c, const RunPlan& plan);

// Whether a complete run passes every rule (a NaN metric fails its rule).
bool passes(const Campaign& c, const RunResult& r);
// The rule that fails first, as written; "" when all hold.
std::string failed_rule(const Campaign& c, const RunResult& r);

// One result per planned run (pending where there is none), in index order.
std::vector<RunResult> collect(const Campaign& c, const std::vector<RunPlan>& plans);

// runs.csv: index, parameters, seed, status, verdict, metrics, log, recording.
std::string runs_csv(const Campaign& c, const std::vector<RunResult>& results);
// summary.md: counts, per metric mean, spread and worst runs, failures with their logs.
std::string summary_md(const Campaign& c, const std::vector<RunResult>& results);
// Writes both into the results folder.
void write_tables(const Campaign& c, const std::vector<RunResult>& results);

}  // namespace cadmus::campaign
