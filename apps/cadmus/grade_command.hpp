// `cadmus grade SCENARIO [--vary name=v1,v2,...]... [-- CONTROLLER ARGS...]`:
// one controller run over every combination of the varied values (seeds, wind
// strengths, ...), each run's score collected into a scorecard an instructor
// can hand back (docs/cli.md). A grade is a campaign (docs/campaigns.md):
// it writes campaign.yaml into its folder and runs that.
#pragma once

#include <string>
#include <vector>

namespace cadmus::app {

struct GradeOptions {
  std::string scenario;
  std::vector<std::string> vary;        // name=v1,v2,...; `seed` is the scenario's seed
  std::vector<std::string> controller;  // empty: the scenario's own controller
  std::string out_dir;                  // runs' logs and recordings, scorecard.csv and .md
  std::string title;                    // printed atop the scorecard (e.g. the student's name)
  int jobs = 1;                         // runs at a time (1: a timed run has the machine to itself)
};

int grade_command(const GradeOptions& options);

}  // namespace cadmus::app
