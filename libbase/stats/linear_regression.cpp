#include "base/stats/linear_regression.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "base/stats/distributions.hpp"

namespace base {
namespace {

Eigen::VectorXd TermColumn(const Eigen::Ref<const Eigen::MatrixXd>& X, const Term& t) {
  Eigen::VectorXd c = Eigen::VectorXd::Ones(X.rows());
  for (int j : t) c.array() *= X.col(j).array();
  return c;
}

bool Contains(const std::vector<Term>& terms, const Term& t) { return std::find(terms.begin(), terms.end(), t) != terms.end(); }

// The F-test p-value of the one coefficient that separates a smaller model (sse_small) from a
// larger one (sse_large, dfe_large residual degrees of freedom).
double NestedP(double sse_small, double sse_large, int dfe_large) {
  const double F = (sse_small - sse_large) / (sse_large / dfe_large);
  return base::FSurvival(std::max(F, 0.0), 1, dfe_large);
}

}  // namespace

std::string TermName(const Term& t) {
  if (t.empty()) return "(Intercept)";
  std::string s;
  for (size_t i = 0; i < t.size(); ++i) s += (i ? ":x" : "x") + std::to_string(t[i] + 1);
  return s;
}

LinearModel FitLinearModel(const Eigen::Ref<const Eigen::MatrixXd>& X, const Eigen::Ref<const Eigen::VectorXd>& y,
                           const std::vector<Term>& terms) {
  const Eigen::Index n = X.rows(), k = static_cast<Eigen::Index>(terms.size());
  if (y.size() != n) throw std::invalid_argument("regression: X and y differ in rows");
  if (n <= k) throw std::invalid_argument("regression: " + std::to_string(n) + " observations cannot fit " + std::to_string(k) + " terms");
  Eigen::MatrixXd D(n, k);
  for (Eigen::Index j = 0; j < k; ++j) D.col(j) = TermColumn(X, terms[static_cast<size_t>(j)]);
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(D);
  if (qr.rank() < k) throw std::invalid_argument("regression: the terms are linearly dependent");
  LinearModel m;
  m.terms = terms;
  m.coefficients = qr.solve(y);
  const Eigen::VectorXd r = y - D * m.coefficients;
  m.sse = r.squaredNorm();
  m.dfe = static_cast<int>(n - k);
  const double s2 = m.sse / m.dfe;
  m.rmse = std::sqrt(s2);
  const double sst = (y.array() - y.mean()).square().sum();
  const bool has_intercept = Contains(terms, Term{});
  m.r2 = has_intercept ? 1 - m.sse / sst : 1 - m.sse / y.squaredNorm();
  m.adjusted_r2 = 1 - (1 - m.r2) * static_cast<double>(n - (has_intercept ? 1 : 0)) / m.dfe;
  // Cov(β) = s² (DᵀD)⁻¹, from the triangular factor: (DᵀD)⁻¹ = P R⁻¹ R⁻ᵀ Pᵀ.
  const Eigen::MatrixXd R = qr.matrixR().topLeftCorner(k, k).triangularView<Eigen::Upper>();
  const Eigen::MatrixXd Rinv = R.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(k, k));
  const Eigen::MatrixXd cov_perm = Rinv * Rinv.transpose();
  const Eigen::MatrixXd cov = qr.colsPermutation() * cov_perm * qr.colsPermutation().transpose();
  m.standard_errors = (s2 * cov.diagonal()).cwiseSqrt();
  m.t = m.coefficients.cwiseQuotient(m.standard_errors);
  m.p.resize(k);
  for (Eigen::Index j = 0; j < k; ++j) m.p[j] = 2 * base::StudentTSurvival(std::abs(m.t[j]), m.dfe);
  return m;
}

StepwiseResult StepwiseLinearModel(const Eigen::Ref<const Eigen::MatrixXd>& X, const Eigen::Ref<const Eigen::VectorXd>& y,
                                   const StepwiseOptions& o) {
  const int p = static_cast<int>(X.cols());
  std::vector<Term> candidates;
  for (int j = 0; j < p; ++j) candidates.push_back({j});
  if (o.interactions)
    for (int j = 0; j < p; ++j)
      for (int k = j + 1; k < p; ++k) candidates.push_back({j, k});
  StepwiseResult out;
  std::vector<Term> terms{Term{}};
  LinearModel current = FitLinearModel(X, y, terms);
  auto allowed_to_add = [&](const Term& t) {  // hierarchy: both main effects first
    if (t.size() < 2) return true;
    return Contains(terms, Term{t[0]}) && Contains(terms, Term{t[1]});
  };
  auto allowed_to_remove = [&](const Term& t) {
    if (t.empty()) return false;
    if (t.size() == 1)
      for (const Term& u : terms)
        if (u.size() == 2 && (u[0] == t[0] || u[1] == t[0])) return false;
    return true;
  };
  auto format = [](const char* verb, const Term& t, double pv) {
    std::ostringstream s;
    s << verb << " " << TermName(t) << " (p = " << pv << ")";
    return s.str();
  };
  for (int step = 0; step < o.max_steps; ++step) {
    // Step 2: add the candidate with the smallest p-value below p_enter.
    double best_p = o.p_enter;
    int best = -1;
    LinearModel best_model;
    for (size_t c = 0; c < candidates.size(); ++c) {
      const Term& t = candidates[c];
      if (Contains(terms, t) || !allowed_to_add(t)) continue;
      std::vector<Term> trial = terms;
      trial.push_back(t);
      if (static_cast<Eigen::Index>(trial.size()) >= X.rows()) continue;
      LinearModel m;
      try {
        m = FitLinearModel(X, y, trial);
      } catch (const std::invalid_argument&) {
        continue;  // collinear with the model
      }
      const double pv = NestedP(current.sse, m.sse, m.dfe);
      if (pv < best_p) {
        best_p = pv;
        best = static_cast<int>(c);
        best_model = m;
      }
    }
    if (best >= 0) {
      terms.push_back(candidates[static_cast<size_t>(best)]);
      current = best_model;
      out.steps.push_back(format("add", candidates[static_cast<size_t>(best)], best_p));
      continue;
    }
    // Step 3: remove the term with the largest p-value above p_remove, then back to step 2.
    double worst_p = o.p_remove;
    int worst = -1;
    LinearModel worst_model;
    for (size_t i = 0; i < terms.size(); ++i) {
      if (!allowed_to_remove(terms[i])) continue;
      std::vector<Term> trial = terms;
      trial.erase(trial.begin() + static_cast<long>(i));
      const LinearModel m = FitLinearModel(X, y, trial);
      const double pv = NestedP(m.sse, current.sse, current.dfe);
      if (pv > worst_p) {
        worst_p = pv;
        worst = static_cast<int>(i);
        worst_model = m;
      }
    }
    if (worst < 0) break;
    out.steps.push_back(format("remove", terms[static_cast<size_t>(worst)], worst_p));
    terms.erase(terms.begin() + worst);
    current = worst_model;
  }
  out.model = current;
  return out;
}

}  // namespace base
