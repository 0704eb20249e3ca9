// Lockstep steps per second over UDP loopback and over a pty, each beside a raw ping-pong of the
// same bytes on the same transport, interleaved over repetitions (thesis 4.3.5; BENCHMARKS.md
// "Links: lockstep steps per second"). A measurement, not a test: it exits 0 whatever the ratios.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "cadmus/error.hpp"
#include "link_bench.hpp"
#include "link_lockstep.hpp"
#include "link_raw_pingpong.hpp"

namespace {

namespace fs = std::filesystem;
using namespace cadmus::bench;

constexpr double target_ratio = 0.8;  // lockstep / raw, from the project's issue

struct Options {
  RunPlan plan;
  int repetitions = 11;
  std::string json;
  std::string only;  // empty: every case; "udp", "pty", or one case such as "pty/lockstep"
  std::string placement = "split";  // split: simulator CPU 0, controller CPU 1; same: both CPU 0
};

void usage(const char* program) {
  std::fprintf(
      stderr,
      "usage: %s [--steps N] [--warmup N] [--repetitions R] [--json FILE]\n"
      "          [--only udp|pty|udp/lockstep|udp/raw|pty/lockstep|pty/raw|pty/raw_per_byte]\n"
      "          [--placement split|same|free]\n"
      "  defaults: --steps 10000 --warmup 500 --repetitions 11 --placement split\n"
      "  split: the simulator's side on CPU 0, the controller's on CPU 1; same: both on CPU 0;\n"
      "  free: no pinning\n",
      program);
}

bool positive_int(const char* text, int& out) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || v < 0 || v > 100'000'000) return false;
  out = static_cast<int>(v);
  return true;
}

bool parse_options(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const char* value = i + 1 < argc ? argv[i + 1] : nullptr;
    if (a == "-h" || a == "--help" || value == nullptr) return false;
    ++i;
    if (a == "--steps" && positive_int(value, o.plan.steps) && o.plan.steps > 0) continue;
    if (a == "--warmup" && positive_int(value, o.plan.warmup)) continue;
    if (a == "--repetitions" && positive_int(value, o.repetitions) && o.repetitions > 0) continue;
    if (a == "--json") {
      o.json = value;
      continue;
    }
    if (a == "--only") {
      o.only = value;
      continue;
    }
    if (a == "--placement" &&
        (std::strcmp(value, "split") == 0 || std::strcmp(value, "same") == 0 ||
         std::strcmp(value, "free") == 0)) {
      o.placement = value;
      continue;
    }
    std::fprintf(stderr, "bad option or value: %s %s\n", a.c_str(), value);
    return false;
  }
  return true;
}

// One thing measured: a transport and a side, and its results over the repetitions.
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

// The two sides' CPUs. Unpinned, the scheduler sometimes puts both threads on one CPU (a
// ping-pong is then a direct switch) and sometimes on two (every message wakes the other CPU),
// and the rate changes several-fold between runs; pinned, every case sees the same placement.
void place_threads(Options& o) {
  if (o.placement == "split" && sysconf(_SC_NPROCESSORS_ONLN) < 2) {
    std::printf("warning: one CPU online: placement same instead of split\n");
    o.placement = "same";
  }
  if (o.placement == "free") return;
  const int simulator_cpu = 0;
  o.plan.controller_cpu = o.placement == "split" ? 1 : 0;
  if (!pin_to_cpu(simulator_cpu)) {
    std::printf("warning: pinning to CPU %d refused; running unpinned\n", simulator_cpu);
    o.plan.controller_cpu = -1;
    o.placement = "free";
  }
  std::printf("placement: simulator's side on CPU %d, controller's side on CPU %d\n", simulator_cpu,
              o.plan.controller_cpu);
}

void print_shape(const std::string& transport, const CycleShape& s) {
  std::printf("%s: %zu command register(s) written, %zu sensor register(s) read per cycle;",
              transport.c_str(), s.writes.size(), s.reads.size());
  if (transport == "udp") {
    std::printf(" a %zu-byte request, a %zu-byte reply\n", s.udp_request_bytes(),
                s.udp_reply_bytes());
    return;
  }
  for (const auto& [out, back] : s.serial_rounds())
    std::printf(" %zu bytes out, %zu back;", out, back);
  std::printf("\n");
}

std::vector<Case> make_cases(const Options& o) {
  const fs::path source = CADMUS_SOURCE_DIR;
  const fs::path cache = fs::path(CADMUS_BINARY_DIR) / "bench" / "plant-cache";
  const fs::path law = source / "scenarios/spindle/spindle_pid.conf";
  const LockstepSetup udp{source / "scenarios/spindle/scenario_lockstep_udp.yaml", law, cache};
  const LockstepSetup pty{source / "scenarios/spindle/scenario_lockstep_pty.yaml", law, cache};
  std::vector<Case> cases;
  const RunPlan plan = o.plan;
  const CycleShape udp_shape = lockstep_cycle_shape(udp), pty_shape = lockstep_cycle_shape(pty);
  print_shape("udp", udp_shape);
  print_shape("pty", pty_shape);
  cases.push_back({"udp", "lockstep", [=] { return lockstep_run(udp, plan); }, {}});
  cases.push_back({"udp", "raw", [=] { return raw_udp_pingpong(udp_shape, plan); }, {}});
  cases.push_back({"pty", "lockstep", [=] { return lockstep_run(pty, plan); }, {}});
  cases.push_back({"pty",
                   "raw",
                   [=] { return raw_pty_pingpong(pty_shape, plan, ByteCalls::per_message); },
                   {}});
  cases.push_back({"pty",
                   "raw_per_byte",
                   [=] { return raw_pty_pingpong(pty_shape, plan, ByteCalls::per_byte); },
                   {}});
  std::erase_if(cases, [&](const Case& c) {
    return !o.only.empty() && o.only != c.transport && o.only != c.transport + "/" + c.side;
  });
  if (cases.empty())
    throw cadmus::Error(cadmus::ErrorCode::invalid_argument,
                        "--only " + o.only + " matches no case");
  return cases;
}

// Within a transport the order alternates between repetitions, so that neither side always
// runs first after the other transport's cases.
void run_all(std::vector<Case>& cases, int repetitions) {
  for (int r = 0; r < repetitions; ++r) {
    std::vector<Case*> order;
    for (auto& c : cases) order.push_back(&c);
    if (r % 2 == 1) {
      for (auto first = order.begin(); first != order.end();) {
        auto last = std::find_if(first, order.end(),
                                 [&](Case* c) { return c->transport != (*first)->transport; });
        std::reverse(first, last);
        first = last;
      }
    }
    for (Case* c : order) {
      c->results.push_back(c->run());
      const Measurement& m = c->results.back();
      std::printf("rep %2d  %-4s %-13s %9.0f steps/s%s%s\n", r + 1, c->transport.c_str(),
                  c->side.c_str(), m.steps_per_s(),
                  m.problem.empty() ? "" : "  PROBLEM: ", m.problem.c_str());
      std::fflush(stdout);
    }
  }
}

const Case* find(const std::vector<Case>& cases, const std::string& transport,
                 const std::string& side) {
  for (const auto& c : cases) {
    if (c.transport == transport && c.side == side) return &c;
  }
  return nullptr;
}

// The per-repetition ratio a / b, whose median says how stable the ratio of medians is.
double paired_ratio_median(const Case& a, const Case& b) {
  std::vector<double> r;
  for (std::size_t i = 0; i < a.results.size() && i < b.results.size(); ++i) {
    if (b.results[i].steps_per_s() > 0)
      r.push_back(a.results[i].steps_per_s() / b.results[i].steps_per_s());
  }
  return median(r);
}

void print_summary(const std::vector<Case>& cases) {
  std::printf("\nmedian steps per second (min .. max over repetitions), time per cycle\n");
  for (const auto& c : cases) {
    const auto r = rates(c);
    const double med = median(r);
    std::printf("  %-4s %-13s %9.0f  (%7.0f .. %7.0f)  %7.2f us", c.transport.c_str(),
                c.side.c_str(), med, *std::min_element(r.begin(), r.end()),
                *std::max_element(r.begin(), r.end()), med > 0 ? 1e6 / med : 0.0);
    if (c.side == "lockstep") {
      std::vector<double> p50;
      for (const auto& m : c.results) p50.push_back(m.compute_p50_us);
      std::printf("  (executive's own work per step, median p50: %.1f us)", median(p50));
    }
    std::printf("\n");
  }
  std::printf("ratios of medians\n");
  for (const char* t : {"udp", "pty"}) {
    const Case* lock = find(cases, t, "lockstep");
    const Case* raw = find(cases, t, "raw");
    if (!lock || !raw) continue;
    const double ratio = median(rates(*lock)) / median(rates(*raw));
    std::printf("  %s lockstep / raw   %.3f  (per-repetition median %.3f; target >= %.1f: %s)\n", t,
                ratio, paired_ratio_median(*lock, *raw), target_ratio,
                ratio >= target_ratio ? "met" : "NOT met");
    if (const Case* bytewise = find(cases, t, "raw_per_byte")) {
      std::printf("  %s lockstep / raw_per_byte   %.3f  (raw_per_byte / raw %.3f)\n", t,
                  median(rates(*lock)) / median(rates(*bytewise)),
                  median(rates(*bytewise)) / median(rates(*raw)));
    }
  }
}

void write_json(const std::string& path, const Options& o, const std::vector<Case>& cases) {
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw cadmus::Error(cadmus::ErrorCode::invalid_argument, "cannot write '" + path + "'");
  std::fprintf(
      f, "{\"steps\": %d, \"warmup\": %d, \"repetitions\": %d, \"placement\": \"%s\", \"cases\": [",
      o.plan.steps, o.plan.warmup, o.repetitions, o.placement.c_str());
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    std::fprintf(
        f,
        "%s\n {\"transport\": \"%s\", \"side\": \"%s\", \"median_steps_per_s\": %.1f, \"runs\": [",
        i ? "," : "", c.transport.c_str(), c.side.c_str(), median(rates(c)));
    for (std::size_t k = 0; k < c.results.size(); ++k) {
      const Measurement& m = c.results[k];
      std::fprintf(
          f,
          "%s{\"steps\": %lld, \"seconds\": %.6f, \"steps_per_s\": %.1f, \"compute_p50_us\": %.2f, "
          "\"compute_p99_us\": %.2f, \"ok\": %s}",
          k ? ", " : "", static_cast<long long>(m.steps), m.seconds, m.steps_per_s(),
          m.compute_p50_us, m.compute_p99_us, m.problem.empty() ? "true" : "false");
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
    usage(argv[0]);
    return 2;
  }
  try {
    place_threads(o);
    auto cases = make_cases(o);
    std::printf("%d repetitions of %d warm-up and %d timed cycles each, interleaved\n\n",
                o.repetitions, o.plan.warmup, o.plan.steps);
    run_all(cases, o.repetitions);
    print_summary(cases);
    if (!o.json.empty()) write_json(o.json, o, cases);
    for (const auto& c : cases) {
      for (const auto& m : c.results) {
        if (!m.problem.empty())
          return 1;  // a run that did not do what it says was not a measurement
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cadmus_bench_links: %s\n", e.what());
    return 1;
  }
  return 0;
}
