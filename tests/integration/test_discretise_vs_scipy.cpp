// Tustin and ZOH against scipy.signal.cont2discrete. The reference file is
// written in this build by reference/cont2discrete_reference.py; its path is
// the first argument.
//
// Tolerance: both sides compute in double precision by different routes
// (scipy through tf2ss, an inverse or expm, then poly(eig)), so each monic
// coefficient carries rounding of order n eps times the size of the
// coefficients it is formed from, the 1-norm of the discrete denominator
// (at most 2^n). We allow 16 n eps |den|_1, a factor 16 for the eigenvalue
// and exponential steps, about 1e-13 for order 4.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "cadmus/solve/discretise.hpp"

namespace {

std::string reference_path;

struct Case {
  std::string name, method;
  double sample_time_s = 0.0;
  std::vector<double> num_s, den_s, num_z, den_z;
};

std::vector<double> parse_numbers(const std::string& field) {
  std::istringstream in(field);
  std::vector<double> v;
  double x;
  while (in >> x) v.push_back(x);
  return v;
}

std::vector<Case> read_cases(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open scipy reference file " + path);
  std::vector<Case> cases;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::istringstream fields(line);
    for (std::string part; std::getline(fields, part, '|');) f.push_back(part);
    if (f.size() != 7) throw std::runtime_error("bad reference line: " + line);
    cases.push_back({f[0], f[1], std::stod(f[2]), parse_numbers(f[3]), parse_numbers(f[4]),
                     parse_numbers(f[5]), parse_numbers(f[6])});
  }
  return cases;
}

// scipy may return a shorter numerator; align both to the denominator's length.
std::vector<double> pad_to(std::vector<double> p, std::size_t n) {
  p.insert(p.begin(), n - p.size(), 0.0);
  return p;
}

TEST(DiscretiseVsScipy, AllCasesAgreeWithinRoundingBounds) {
  const auto cases = read_cases(reference_path);
  ASSERT_GE(cases.size(), 12u);
  int feedthrough = 0;
  for (const auto& c : cases) {
    const auto g = cadmus::solve::TransferFunction::continuous(c.num_s, c.den_s);
    const auto gz = c.method == "zoh" ? cadmus::solve::zoh(g, c.sample_time_s)
                                      : cadmus::solve::tustin(g, c.sample_time_s);
    const std::size_t n = gz.order();
    ASSERT_EQ(c.den_z.size(), n + 1) << c.name;
    double norm = 0.0;
    for (double d : c.den_z) norm += std::abs(d);
    const double tol = 16.0 * static_cast<double>(n) * std::numeric_limits<double>::epsilon() * norm;
    const auto num_ref = pad_to(c.num_z, n + 1);
    for (std::size_t i = 0; i <= n; ++i) {
      EXPECT_NEAR(gz.denominator()[i], c.den_z[i], tol) << c.name << " " << c.method << " den " << i;
      EXPECT_NEAR(gz.numerator()[i], num_ref[i], tol) << c.name << " " << c.method << " num " << i;
    }
    if (!gz.strictly_proper()) ++feedthrough;
  }
  EXPECT_GT(feedthrough, 4) << "the case list must include direct feedthrough";
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s REFERENCE_FILE\n", argv[0]);
    return 2;
  }
  reference_path = argv[1];
  return RUN_ALL_TESTS();
}
