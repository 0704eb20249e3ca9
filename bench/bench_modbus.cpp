// Lockstep cycles per second over Modbus TCP on loopback and Modbus RTU on a pty, each beside a
// raw libmodbus master/slave ping-pong of the same requests on the same transport, interleaved
// over repetitions (BENCHMARKS.md "Modbus: lockstep cycles per second"). A measurement, not a
// test: it exits 0 whatever the ratios, 1 when a run went wrong.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "link_bench.hpp"
#include "modbus_lockstep.hpp"
#include "modbus_raw_pingpong.hpp"

namespace {

namespace fs = std::filesystem;
using namespace cadmus::bench;

constexpr double target_ratio = 0.8;  // lockstep / raw, from the project's issue

struct Options {
  RunPlan plan;
  int repetitions = 7;
  std::string json, only, placement = "split";
};

bool parse_options(int argc, char** argv, Options& o) {
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--steps") o.plan.steps = std::atoi(v.c_str());
    else if (a == "--warmup") o.plan.warmup = std::atoi(v.c_str());
    else if (a == "--repetitions") o.repetitions = std::atoi(v.c_str());
    else if (a == "--json") o.json = v;
    else if (a == "--only") o.only = v;
    else if (a == "--placement" && (v == "split" || v == "same" || v == "free")) o.placement = v;
    else return false;
  }
  return argc % 2 == 1 && o.plan.steps > 0 && o.plan.warmup >= 0 && o.repetitions > 0;
}

struct Case {
  std::string transport, side;
  std::function<Measurement()> run;
  std::vector<Measurement> results;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::vector<double> rates(const Case& c) {
  std::vector<double> r;
  for (const auto& m : c.results) r.push_back(m.steps_per_s());
  return r;
}

void place_threads(Options& o) {
  if (o.placement == "split" && sysconf(_SC_NPROCESSORS_ONLN) < 2) o.placement = "same";
  if (o.placement == "free") return;
  o.plan.controller_cpu = o.placement == "split" ? 1 : 0;
  if (!pin_to_cpu(0)) {
    o.plan.controller_cpu = -1;
    o.placement = "free";
  }
  std::printf("placement %s: slave's side on CPU 0, master's side on CPU %d\n", o.placement.c_str(),
              o.plan.controller_cpu);
}

std::vector<Case> make_cases(const Options& o) {
  const fs::path source = CADMUS_SOURCE_DIR;
  const fs::path cache = fs::path(CADMUS_BINARY_DIR) / "bench" / "plant-cache";
  const fs::path law = source / "scenarios/spindle/spindle_pid.conf";
  const ModbusLockstepSetup tcp{source / "scenarios/spindle/scenario_modbus_tcp.yaml", law, cache};
  const ModbusLockstepSetup rtu{source / "scenarios/spindle/scenario_modbus_rtu.yaml", law, cache};
  const ModbusCycle tcp_cycle = modbus_cycle_of(tcp), rtu_cycle = modbus_cycle_of(rtu);
  std::printf("per cycle: FC 16 writing %d holding register(s) from %d, FC 04 reading %d input "
              "register(s) from %d\n",
              tcp_cycle.writes, tcp_cycle.write_first, tcp_cycle.reads, tcp_cycle.read_first);
  const RunPlan plan = o.plan;
  std::vector<Case> cases;
  cases.push_back({"tcp", "lockstep", [=] { return modbus_lockstep_run(tcp, plan); }, {}});
  cases.push_back({"tcp", "raw", [=] { return modbus_raw_pingpong(ModbusTransport::tcp, tcp_cycle, plan); }, {}});
  cases.push_back({"rtu", "lockstep", [=] { return modbus_lockstep_run(rtu, plan); }, {}});
  cases.push_back({"rtu", "raw", [=] { return modbus_raw_pingpong(ModbusTransport::rtu, rtu_cycle, plan); }, {}});
  std::erase_if(cases, [&](const Case& c) {
    return !o.only.empty() && o.only != c.transport && o.only != c.transport + "/" + c.side;
  });
  return cases;
}

// Within a transport the order alternates between repetitions, so neither side always goes first.
void run_all(std::vector<Case>& cases, int repetitions) {
  for (int r = 0; r < repetitions; ++r) {
    for (std::size_t i = 0; i < cases.size(); ++i) {
      std::size_t k = i;
      if (r % 2 == 1) k = i % 2 == 0 ? std::min(i + 1, cases.size() - 1) : i - 1;
      Case& c = cases[k];
      c.results.push_back(c.run());
      const Measurement& m = c.results.back();
      std::printf("rep %2d  %-3s %-8s %9.0f cycles/s%s%s\n", r + 1, c.transport.c_str(), c.side.c_str(),
                  m.steps_per_s(), m.problem.empty() ? "" : "  PROBLEM: ", m.problem.c_str());
      std::fflush(stdout);
    }
  }
}

const Case* find(const std::vector<Case>& cases, const std::string& t, const std::string& side) {
  for (const auto& c : cases)
    if (c.transport == t && c.side == side) return &c;
  return nullptr;
}

void print_summary(const std::vector<Case>& cases) {
  std::printf("\nmedian cycles per second (min .. max over repetitions), time per cycle\n");
  for (const auto& c : cases) {
    const auto r = rates(c);
    const double med = median(r);
    std::printf("  %-3s %-8s %9.0f  (%7.0f .. %7.0f)  %7.2f us\n", c.transport.c_str(), c.side.c_str(), med,
                *std::min_element(r.begin(), r.end()), *std::max_element(r.begin(), r.end()),
                med > 0 ? 1e6 / med : 0.0);
  }
  std::printf("ratios of medians\n");
  for (const char* t : {"tcp", "rtu"}) {
    const Case* lock = find(cases, t, "lockstep");
    const Case* raw = find(cases, t, "raw");
    if (!lock || !raw) continue;
    const double ratio = median(rates(*lock)) / median(rates(*raw));
    std::printf("  %s lockstep / raw   %.3f  (target >= %.1f: %s)\n", t, ratio, target_ratio,
                ratio >= target_ratio ? "met" : "NOT met");
  }
}

void write_json(const std::string& path, const Options& o, const std::vector<Case>& cases) {
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return;
  std::fprintf(f, "{\"steps\": %d, \"warmup\": %d, \"repetitions\": %d, \"placement\": \"%s\", \"cases\": [",
               o.plan.steps, o.plan.warmup, o.repetitions, o.placement.c_str());
  for (std::size_t i = 0; i < cases.size(); ++i) {
    std::fprintf(f, "%s\n {\"transport\": \"%s\", \"side\": \"%s\", \"median_cycles_per_s\": %.1f, \"runs\": [",
                 i ? "," : "", cases[i].transport.c_str(), cases[i].side.c_str(), median(rates(cases[i])));
    for (std::size_t k = 0; k < cases[i].results.size(); ++k) {
      const Measurement& m = cases[i].results[k];
      std::fprintf(f, "%s{\"cycles\": %lld, \"seconds\": %.6f, \"ok\": %s}", k ? ", " : "",
                   static_cast<long long>(m.steps), m.seconds, m.problem.empty() ? "true" : "false");
    }
    std::fprintf(f, "]}");
  }
  std::fprintf(f, "\n]}\n");
  std::fclose(f);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse_options(argc, argv, o)) {
    std::fprintf(stderr,
                 "usage: %s [--steps N] [--warmup N] [--repetitions R] [--json FILE]\n"
                 "          [--only tcp|rtu|tcp/lockstep|tcp/raw|rtu/lockstep|rtu/raw] [--placement split|same|free]\n"
                 "  defaults: --steps 10000 --warmup 500 --repetitions 7 --placement split\n",
                 argv[0]);
    return 2;
  }
  try {
    place_threads(o);
    auto cases = make_cases(o);
    std::printf("%d repetitions of %d warm-up and %d timed cycles each, interleaved\n\n", o.repetitions,
                o.plan.warmup, o.plan.steps);
    run_all(cases, o.repetitions);
    print_summary(cases);
    if (!o.json.empty()) write_json(o.json, o, cases);
    for (const auto& c : cases)
      for (const auto& m : c.results)
        if (!m.problem.empty()) return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cadmus_bench_modbus: %s\n", e.what());
    return 1;
  }
  return 0;
}
