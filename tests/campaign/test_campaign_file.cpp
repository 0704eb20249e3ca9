// The campaign file (docs/campaigns.md): what a good one plans, and every kind
// of bad input refused before any run, at its line, naming the field.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "cadmus/campaign/campaign.hpp"
#include "cadmus/campaign/results.hpp"
#include "cadmus/error.hpp"

namespace fs = std::filesystem;
using namespace cadmus::campaign;

namespace {

class CampaignFile : public ::testing::Test {
 protected:
  void SetUp() override {
    setenv("CADMUS_CACHE_DIR", CADMUS_TEST_CACHE, 1);
    folder_ = fs::path(CADMUS_BINARY_DIR) / "tests" / "campaign-file" /
              ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  // A campaign file on the spindle score scenario, with `body` after its first line.
  fs::path write(const std::string& body) {
    const auto file = folder_ / "campaign.yaml";
    std::ofstream(file) << "scenario: " << CADMUS_SOURCE_DIR << "/tests/scenarios/spindle_score.yaml\n" << body;
    return file;
  }
  // The first diagnostic of reading `body`, which must be refused.
  cadmus::Diagnostic refused(const std::string& body) {
    try {
      (void)read_campaign(write(body));
    } catch (const cadmus::Error& e) {
      EXPECT_FALSE(e.diagnostics().empty()) << e.what();
      if (!e.diagnostics().empty()) return e.diagnostics().front();
      return {};
    }
    ADD_FAILURE() << "accepted:\n" << body;
    return {};
  }
  fs::path folder_;
};

TEST(Seeds, SplitMix64IsTheReferenceGenerator) {
  // The first outputs of Vigna's splitmix64.c seeded with 0 (state += golden; mix).
  EXPECT_EQ(splitmix64(0), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(splitmix64(0x9E3779B97F4A7C15ULL), 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(run_seed(42, 7), splitmix64(splitmix64(42) + 7));
}

TEST_F(CampaignFile, PlansEveryCombinationRepeatedWithItsOwnSeed) {
  const auto file = write(
      "seed: 5\nrepeat: 3\ngrid:\n  torque_command: [10, 20]\n  omega: [0, 1, 2]\n"
      "random:\n  load_torque: {uniform: [1, 2]}\nmetrics:\n  mean_omega: score\n"
      "  peak: {max_abs: omega, from: 0.1}\npass: [\"peak < 80\"]\n");
  const auto c = read_campaign(file);
  const auto plans = plan_runs(c);
  ASSERT_EQ(plans.size(), 2u * 3u * 3u);
  std::set<std::uint64_t> seeds;
  for (std::size_t i = 0; i < plans.size(); ++i) {
    EXPECT_EQ(plans[i].index, i + 1);
    ASSERT_TRUE(plans[i].seed.has_value());
    EXPECT_EQ(*plans[i].seed, run_seed(5, i + 1));
    seeds.insert(*plans[i].seed);
    ASSERT_EQ(plans[i].values.size(), 3u);
    // The first axis varies slowest, repetitions fastest.
    EXPECT_EQ(plans[i].values[0].second, i < 9 ? "10" : "20");
    EXPECT_EQ(plans[i].values[1].second, std::to_string(i / 3 % 3));
    const double load = std::stod(plans[i].values[2].second);
    EXPECT_GE(load, 1.0);
    EXPECT_LT(load, 2.0);
  }
  EXPECT_EQ(seeds.size(), plans.size());
  // The same file plans the same runs, the same draws.
  const auto again = plan_runs(read_campaign(file));
  for (std::size_t i = 0; i < plans.size(); ++i) EXPECT_EQ(again[i].values, plans[i].values);
  ASSERT_EQ(c.metrics.size(), 2u);
  EXPECT_EQ(c.metrics[0].unit, "rad/s");
  EXPECT_EQ(c.results, folder_ / "results-campaign");
}

TEST_F(CampaignFile, WithoutMetricsTakesTheWholeScore) {
  const auto c = read_campaign(write(""));
  ASSERT_EQ(c.metrics.size(), 7u);  // the scenario's score: section
  EXPECT_EQ(c.metrics[0].name, "mean_omega");
  EXPECT_EQ(plan_runs(c).size(), 1u);
  EXPECT_FALSE(plan_runs(c)[0].seed.has_value());  // the scenario's own
}

TEST_F(CampaignFile, UnknownParameterAtItsLine) {
  const auto d = refused("grid:\n  torque_comand: [1, 2]\n");
  EXPECT_EQ(d.line, 3);
  EXPECT_NE(d.message.find("grid parameter 'torque_comand'"), std::string::npos) << d.message;
  EXPECT_NE(d.message.find("has no variable 'torque_comand'"), std::string::npos) << d.message;
}

TEST_F(CampaignFile, ValueOutsideTheRangeAtItsLine) {
  const auto d = refused("grid:\n  torque_command: [10, 99]\n");
  EXPECT_EQ(d.line, 3);
  EXPECT_NE(d.message.find("value '99'"), std::string::npos) << d.message;
}

TEST_F(CampaignFile, ConstantCannotBeDrawn) {
  const auto d = refused("seed: 1\nrandom:\n  b: {uniform: [0.004, 0.012]}\n");
  EXPECT_EQ(d.line, 4);
  EXPECT_NE(d.message.find("random parameter 'b'"), std::string::npos) << d.message;
}

TEST_F(CampaignFile, EmptyGrid) {
  EXPECT_NE(refused("grid: {}\n").message.find("grid is empty"), std::string::npos);
  const auto d = refused("grid:\n  torque_command: []\n");
  EXPECT_NE(d.message.find("has no values"), std::string::npos) << d.message;
}

TEST_F(CampaignFile, UnknownMetricInARule) {
  const auto d = refused("metrics:\n  peak: {max_abs: omega}\npass:\n  - peek < 3\n");
  EXPECT_EQ(d.line, 5);
  EXPECT_NE(d.message.find("no metric 'peek'"), std::string::npos) << d.message;
}

TEST_F(CampaignFile, UnknownScoreAndUnrecordedVariable) {
  auto d = refused("metrics:\n  x: {score: no_such_score}\n");
  EXPECT_EQ(d.line, 3);
  EXPECT_NE(d.message.find("no score 'no_such_score'"), std::string::npos) << d.message;
  d = refused("metrics:\n  x: {rms: no_such_variable}\n");
  EXPECT_NE(d.message.find("'no_such_variable' is not among the run's recorded variables"), std::string::npos) << d.message;
}

TEST_F(CampaignFile, UnknownFieldWithSuggestion) {
  const auto d = refused("repeats: 2\n");
  EXPECT_EQ(d.line, 2);
  EXPECT_NE(d.message.find("repeats"), std::string::npos) << d.message;
  EXPECT_NE(d.message.find("repeat"), std::string::npos) << d.message;
}

TEST_F(CampaignFile, DrawsAndRepeatsNeedASeed) {
  EXPECT_NE(refused("repeat: 2\n").message.find("needs a campaign 'seed'"), std::string::npos);
  EXPECT_NE(refused("random:\n  load_torque: {normal: [0, 1]}\n").message.find("need a campaign 'seed'"),
            std::string::npos);
}

TEST_F(CampaignFile, BadRuleForm) {
  const auto d = refused("pass: mean_omega is big\n");
  EXPECT_EQ(d.line, 2);
  EXPECT_NE(d.message.find("must read 'name OP number'"), std::string::npos) << d.message;
}

TEST_F(CampaignFile, ResultFiles) {
  const auto c = read_campaign(write("seed: 3\ngrid:\n  torque_command: [10, 20]\nmetrics:\n  mean_omega: score\n"
                                     "pass: mean_omega > 30\n"));
  const auto plans = plan_runs(c);
  RunResult r;
  r.index = 2;
  r.status = "finished";
  r.seed = *plans[1].seed;
  r.values = plans[1].values;
  r.metrics = {25.0};
  write_result(c, r);
  const auto back = read_result(c, plans[1]);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->metrics, r.metrics);
  EXPECT_FALSE(passes(c, *back));  // 25 is not > 30
  EXPECT_EQ(failed_rule(c, *back), "mean_omega > 30");
  // Another run's plan does not take it.
  RunPlan other = plans[1];
  other.values[0].second = "15";
  EXPECT_FALSE(read_result(c, other).has_value());
  // A run without a result is pending, never passed.
  const auto all = collect(c, plans);
  EXPECT_EQ(all[0].status, "pending");
  EXPECT_FALSE(passes(c, all[0]));
  const auto csv = runs_csv(c, all);
  EXPECT_NE(csv.find("\n1,10,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",finished,fail,25,"), std::string::npos) << csv;
}

}  // namespace
