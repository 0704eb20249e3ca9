// `cadmus campaign FILE`: a campaign's runs on this machine (a pool of worker
// processes) or on Slurm (one job array), with runs.csv and summary.md in
// its results folder (docs/campaigns.md); `cadmus campaign-run`, the worker
// each run or array task is.
#pragma once

#include <string>
#include <vector>

namespace cadmus::app {

struct CampaignOptions {
  std::string file;
  std::string backend = "local";  // local or slurm
  int jobs = 0;                   // 0: the machine's cores
  bool wait = false;              // slurm: until the job array has left the queue
  std::size_t chunk = 10;         // slurm: runs per array task
  std::vector<std::string> sbatch_args;
  double poll_s = 2.0;
  bool check_only = false;
  bool quiet = false;
};

struct CampaignRunOptions {
  std::string file;
  std::size_t run = 0;  // one run, in this process
  std::string batch;    // or: an array task's chunk of a batch file
  std::size_t task = 0;
  std::size_t chunk = 1;
};

int campaign_command(const CampaignOptions& options);
int campaign_run_command(const CampaignRunOptions& options);

}  // namespace cadmus::app
