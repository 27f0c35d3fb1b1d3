#include "base/stats/linear_regression.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <catch2/catch.hpp>
#include <random>

#include "base/stats/statistics.hpp"

namespace {

struct Data {
  Eigen::MatrixXd X;
  Eigen::VectorXd y;
};

// y = 1 + 2 x1 − 3 x3 + 1.5 x1 x3 + 0.1 ε; x2 and x4 play no part.
Data Synthetic(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  Data d{Eigen::MatrixXd(n, 4), Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < 4; ++j) d.X(i, j) = g(rng);
    d.y[i] = 1 + 2 * d.X(i, 0) - 3 * d.X(i, 2) + 1.5 * d.X(i, 0) * d.X(i, 2) + 0.1 * g(rng);
  }
  return d;
}

}  // namespace

TEST_CASE("regression: OLS equals the normal equations, the slope's t-test equals Pearson's") {
  const Data d = Synthetic(60, 1);
  const std::vector<base::Term> terms{{}, {0}, {2}, {0, 2}};
  const base::LinearModel m = base::FitLinearModel(d.X, d.y, terms);
  Eigen::MatrixXd D(60, 4);
  D << Eigen::VectorXd::Ones(60), d.X.col(0), d.X.col(2), d.X.col(0).cwiseProduct(d.X.col(2));
  const Eigen::MatrixXd DtD = D.transpose() * D;
  const Eigen::VectorXd beta = DtD.ldlt().solve(D.transpose() * d.y);
  CHECK((m.coefficients - beta).cwiseAbs().maxCoeff() < 1e-12);
  const Eigen::VectorXd se = (m.sse / m.dfe * DtD.inverse().diagonal().array()).sqrt();
  CHECK((m.standard_errors - se).cwiseAbs().maxCoeff() < 1e-12);
  CHECK(m.dfe == 56);
  // Simple regression: t of the slope is r √((n−2)/(1−r²)), the same p as Pearson's test.
  const base::LinearModel s = base::FitLinearModel(d.X.col(0), d.y, {{}, {0}});
  const base::Correlation c = base::Pearson(d.X.col(0), d.y);
  CHECK(s.p[1] == Approx(c.p).epsilon(1e-9));
  CHECK(s.r2 == Approx(c.r * c.r).epsilon(1e-12));
}

TEST_CASE("stepwise: from the constant model it finds exactly the terms that generated the data") {
  // A null term enters by chance with probability p_enter per step; this fixed data set has none.
  const Data d = Synthetic(120, 6);
  const base::StepwiseResult r = base::StepwiseLinearModel(d.X, d.y);
  std::vector<std::string> names;
  for (const auto& t : r.model.terms) names.push_back(base::TermName(t));
  std::sort(names.begin(), names.end());
  INFO("steps: " << [&] {
    std::string s;
    for (const auto& x : r.steps) s += x + "; ";
    return s;
  }());
  CHECK(names == std::vector<std::string>{"(Intercept)", "x1", "x1:x3", "x3"});
  // The coefficients are those of the plain fit of that model.
  const base::LinearModel m = base::FitLinearModel(d.X, d.y, r.model.terms);
  CHECK((r.model.coefficients - m.coefficients).cwiseAbs().maxCoeff() == 0);
  for (Eigen::Index k = 0; k < m.coefficients.size(); ++k) {
    const base::Term& t = r.model.terms[static_cast<size_t>(k)];
    const double truth = t.empty() ? 1 : t == base::Term{0} ? 2 : t == base::Term{2} ? -3 : 1.5;
    CHECK(m.coefficients[k] == Approx(truth).margin(0.05));
  }
  // Linear upper bound: the interaction cannot enter.
  base::StepwiseOptions linear;
  linear.interactions = false;
  const base::StepwiseResult l = base::StepwiseLinearModel(d.X, d.y, linear);
  for (const auto& t : l.model.terms) CHECK(t.size() <= 1);
}

TEST_CASE("stepwise: a term that loses its significance once others enter is removed") {
  // x2 = x1 + x3 + small noise: x2 alone explains y best and enters first; once x1 and x3 are
  // in, x2 adds nothing and is removed (p > 0.10).
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  const int n = 200;
  Eigen::MatrixXd X(n, 3);
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) {
    X(i, 0) = g(rng);
    X(i, 2) = g(rng);
    X(i, 1) = X(i, 0) + X(i, 2) + 0.3 * g(rng);
    y[i] = X(i, 0) + 1.2 * X(i, 2) + 0.2 * g(rng);
  }
  base::StepwiseOptions o;
  o.interactions = false;
  const base::StepwiseResult r = base::StepwiseLinearModel(X, y, o);
  std::string steps;
  for (const auto& s : r.steps) steps += s + "; ";
  INFO(steps);
  CHECK(r.steps.front().rfind("add x2", 0) == 0);
  CHECK(steps.find("remove x2") != std::string::npos);
  for (const auto& t : r.model.terms) CHECK(t != base::Term{1});
}
