// Tustin by polynomial substitution; zero-order hold through the state-space
// form and a matrix exponential (Eigen's scaling-and-squaring Pade).
#include "cadmus/solve/discretise.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <complex>
#include <unsupported/Eigen/MatrixFunctions>

#include "cadmus/error.hpp"
#include "cadmus/solve/step_size.hpp"

namespace cadmus::solve {
namespace {

using Poly = std::vector<double>;  // highest power first

Poly multiply(const Poly& p, const Poly& q) {
  Poly r(p.size() + q.size() - 1, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < q.size(); ++j) r[i + j] += p[i] * q[j];
  return r;
}

Poly power(const Poly& p, std::size_t k) {
  Poly r{1.0};
  for (std::size_t i = 0; i < k; ++i) r = multiply(r, p);
  return r;
}

void require_continuous(const TransferFunction& g, double sample_time_s) {
  if (g.is_discrete()) {
    throw Error(ErrorCode::invalid_argument,
                "only a continuous transfer function can be discretised; this one is already "
                "discrete");
  }
  require_valid_step(sample_time_s, "sampling time");
}

// Companion (controllable canonical) form of a monic denominator, as scipy's
// tf2ss builds it: first row -d1..-dn, ones on the subdiagonal.
Eigen::MatrixXd companion(const Poly& den) {
  const auto n = static_cast<Eigen::Index>(den.size() - 1);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index j = 0; j < n; ++j) a(0, j) = -den[static_cast<std::size_t>(j) + 1];
  for (Eigen::Index i = 1; i < n; ++i) a(i, i - 1) = 1.0;
  return a;
}

// Monic polynomial with the given roots; complex roots come in conjugate
// pairs, so the imaginary parts cancel and are dropped.
Poly poly_from_roots(const Eigen::VectorXcd& roots) {
  std::vector<std::complex<double>> c{1.0};
  for (Eigen::Index k = 0; k < roots.size(); ++k) {
    c.push_back(0.0);
    for (std::size_t i = c.size() - 1; i > 0; --i) c[i] -= roots(k) * c[i - 1];
  }
  Poly r;
  for (const auto& ci : c) r.push_back(ci.real());
  return r;
}

}  // namespace

TransferFunction tustin(const TransferFunction& g, double sample_time_s) {
  require_continuous(g, sample_time_s);
  const std::size_t n = g.order();
  const double c = 2.0 / sample_time_s;
  Poly num(n + 1, 0.0);
  Poly den(n + 1, 0.0);
  // s^k -> c^k (z - 1)^k / (z + 1)^k; multiply through by (z + 1)^n.
  double ck = 1.0;
  for (std::size_t k = 0; k <= n; ++k) {
    const Poly term = multiply(power({1.0, -1.0}, k), power({1.0, 1.0}, n - k));
    const double bk = g.numerator()[n - k];
    const double ak = g.denominator()[n - k];
    for (std::size_t i = 0; i <= n; ++i) {
      num[i] += ck * bk * term[i];
      den[i] += ck * ak * term[i];
    }
    ck *= c;
  }
  return TransferFunction::discrete(num, den, sample_time_s);
}

TransferFunction zoh(const TransferFunction& g, double sample_time_s) {
  require_continuous(g, sample_time_s);
  const std::size_t n = g.order();
  const Poly& num = g.numerator();
  const Poly& den = g.denominator();
  if (n == 0) return TransferFunction::discrete(num, den, sample_time_s);

  const auto ni = static_cast<Eigen::Index>(n);
  const Eigen::MatrixXd a = companion(den);
  const double d = num[0];
  Eigen::RowVectorXd c(ni);
  for (std::size_t i = 1; i <= n; ++i) c(static_cast<Eigen::Index>(i) - 1) = num[i] - d * den[i];

  // exp([[A, B], [0, 0]] T) = [[Ad, Bd], [0, 1]]
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(ni + 1, ni + 1);
  m.topLeftCorner(ni, ni) = a * sample_time_s;
  m(0, ni) = sample_time_s;  // B = e1
  const Eigen::MatrixXd e = m.exp();
  const Eigen::MatrixXd ad = e.topLeftCorner(ni, ni);
  const Eigen::VectorXd bd = e.topRightCorner(ni, 1);

  // Poles map exactly as z = exp(p T): an integrator stays exactly at z = 1.
  const Eigen::VectorXcd poles = a.eigenvalues();
  const Poly den_d = poly_from_roots((poles * sample_time_s).array().exp().matrix());

  // Numerator of C adj(zI - Ad) Bd + D det(zI - Ad), with the adjugate from the
  // Faddeev-LeVerrier recursion R0 = I, Rk = Ad R(k-1) + dk I. Working on the
  // vectors Rk Bd keeps small numerator coefficients accurate to their own
  // size rather than to the denominator's.
  Poly num_d(n + 1, 0.0);
  num_d[0] = d;
  Eigen::VectorXd v = bd;
  for (std::size_t k = 0; k < n; ++k) {
    if (k > 0) v = ad * v + den_d[k] * bd;
    num_d[k + 1] = c.dot(v) + d * den_d[k + 1];
  }
  return TransferFunction::discrete(num_d, den_d, sample_time_s);
}

}  // namespace cadmus::solve
