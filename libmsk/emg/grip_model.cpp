#include "msk/emg/grip_model.hpp"

#include "msk/emg/statistics.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace msk {

double GripModel::Force(double e) const {
  return knee_force + (e <= knee_activation ? slope_low : slope_high) * (e - knee_activation);
}

double GripModel::Activation(double f) const {
  if (!(slope_low > 0) || !(slope_high > 0)) throw std::invalid_argument("grip model: the inverse needs positive slopes");
  const double e = knee_activation + (f - knee_force) / (f <= knee_force ? slope_low : slope_high);
  return std::clamp(e, 0.0, 1.0);
}

namespace {

struct KneeFit {
  double sse = 0;
  GripModel model;
};

// For a fixed knee E_k: F − F_k = s_low·min(E − E_k, 0) + s_high·max(E − E_k, 0), two
// uncoupled one-parameter (weighted) least-squares problems (the regressors never overlap).
// `w` empty: every sample weighs 1.
KneeFit FitAtKnee(const std::vector<const GripSample*>& s, const std::vector<double>& w, double knee, double Fk) {
  double ll = 0, lf = 0, hh = 0, hf = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    const GripSample* x = s[i];
    const double wi = w.empty() ? 1.0 : w[i];
    const double d = x->activation - knee, f = x->force - Fk;
    if (d <= 0) {
      ll += wi * d * d;
      lf += wi * d * f;
    } else {
      hh += wi * d * d;
      hf += wi * d * f;
    }
  }
  KneeFit k;
  k.model.knee_force = Fk;
  k.model.knee_activation = knee;
  k.model.slope_low = ll > 0 ? lf / ll : 0;
  k.model.slope_high = hh > 0 ? hf / hh : 0;
  for (size_t i = 0; i < s.size(); ++i) {
    const double r = s[i]->force - k.model.Force(s[i]->activation);
    k.sse += (w.empty() ? 1.0 : w[i]) * r * r;
  }
  return k;
}

GripModel FitOnce(const std::vector<const GripSample*>& s, double Fk, const std::vector<double>& w = {}) {
  if (s.size() < 4) throw std::invalid_argument("grip model: needs at least 4 samples, got " + std::to_string(s.size()));
  double lo = s[0]->activation, hi = lo;
  for (const GripSample* x : s) {
    lo = std::min(lo, x->activation);
    hi = std::max(hi, x->activation);
  }
  if (!(hi > lo)) throw std::invalid_argument("grip model: the activations have no spread");
  // Profile search: a grid, then golden section inside the best grid cell's neighbours.
  const int grid = 400;
  double best_knee = lo, best_sse = INFINITY;
  for (int i = 0; i <= grid; ++i) {
    const double k = lo + (hi - lo) * i / grid;
    const double e = FitAtKnee(s, w, k, Fk).sse;
    if (e < best_sse) {
      best_sse = e;
      best_knee = k;
    }
  }
  const double h = (hi - lo) / grid;
  double a = std::max(lo, best_knee - h), b = std::min(hi, best_knee + h);
  const double g = (std::sqrt(5.0) - 1) / 2;
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = FitAtKnee(s, w, c, Fk).sse, fd = FitAtKnee(s, w, d, Fk).sse;
  for (int it = 0; it < 200 && b - a > 1e-13; ++it) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - g * (b - a);
      fc = FitAtKnee(s, w, c, Fk).sse;
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + g * (b - a);
      fd = FitAtKnee(s, w, d, Fk).sse;
    }
  }
  const KneeFit refined = FitAtKnee(s, w, 0.5 * (a + b), Fk);
  return refined.sse <= best_sse ? refined.model : FitAtKnee(s, w, best_knee, Fk).model;
}


// A fit that a minority of outlying samples cannot pull: at each knee of a grid over the
// activations, the slopes by iteratively reweighted least squares with Tukey's biweight
// (c = 4.685 robust SDs, the SD from the residuals' MAD), and the knee whose fit has the
// smallest median absolute residual (Rousseeuw's least median of squares as the criterion, so
// that a coherent cluster of outliers cannot bend the knee towards itself).
GripModel RobustFit(const std::vector<const GripSample*>& s, double Fk) {
  double lo = s[0]->activation, hi = lo;
  for (const GripSample* x : s) {
    lo = std::min(lo, x->activation);
    hi = std::max(hi, x->activation);
  }
  std::vector<double> w(s.size()), r(s.size());
  GripModel best;
  double best_median = INFINITY;
  const int grid = 100;
  for (int g = 1; g < grid; ++g) {
    const double knee = lo + (hi - lo) * g / grid;
    std::fill(w.begin(), w.end(), 1.0);
    GripModel m = FitAtKnee(s, w, knee, Fk).model;
    for (int it = 0; it < 10; ++it) {
      for (size_t i = 0; i < s.size(); ++i) r[i] = std::abs(s[i]->force - m.Force(s[i]->activation));
      const double scale = 1.4826 * Median(r);
      if (!(scale > 0)) break;
      for (size_t i = 0; i < s.size(); ++i) {
        const double u = r[i] / (4.685 * scale);
        w[i] = u < 1 ? (1 - u * u) * (1 - u * u) : 0;
      }
      m = FitAtKnee(s, w, knee, Fk).model;
    }
    for (size_t i = 0; i < s.size(); ++i) r[i] = std::abs(s[i]->force - m.Force(s[i]->activation));
    const double med = Median(r);
    if (med < best_median) {
      best_median = med;
      best = m;
    }
  }
  return best;
}

void MeanSd(const std::vector<double>& v, double& mean, double& sd) {
  mean = 0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  sd = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0;
}

}  // namespace

std::vector<ParticipantError> GripErrors(const GripModel& model, const std::vector<GripSample>& samples) {
  struct Sums {
    int n = 0;
    double residual = 0, force = 0;
  };
  std::map<int, Sums> acc;
  for (const GripSample& s : samples) {
    const double r = s.force - model.Force(s.activation);
    Sums& a = acc[s.participant];
    a.n += 1;
    a.residual += r * r;
    a.force += s.force * s.force;
  }
  std::vector<ParticipantError> out;
  for (const auto& [p, a] : acc) out.push_back({p, a.n, std::sqrt(a.residual / a.n), std::sqrt(a.force / a.n)});
  return out;
}

GripFit FitGripModel(const std::vector<GripSample>& samples, const GripFitOptions& o) {
  GripFit fit;
  std::vector<int> excluded;
  auto kept = [&](int p) { return std::find(excluded.begin(), excluded.end(), p) == excluded.end(); };
  auto fit_kept = [&]() {
    std::vector<const GripSample*> use;
    for (const GripSample& s : samples)
      if (kept(s.participant)) use.push_back(&s);
    fit.model = FitOnce(use, o.knee_force);
    fit.participants = GripErrors(fit.model, samples);
  };
  auto error = [&](const ParticipantError& e) { return o.log_errors ? std::log(std::max(e.rmse, 1e-300)) : e.rmse; };
  fit_kept();
  const size_t groups = fit.participants.size();
  if (o.remove_outliers && groups >= 4) {
    // A robust start: two outliers pull the least-squares fit and inflate the spread each is
    // judged against, hiding each other. So first a fit that outlying samples cannot pull
    // (RobustFit), and the groups far from it (error above the median by outlier_sd scaled
    // MADs) as the first outliers; then the rule, for every group on the model refitted
    // without the current outliers, until the outlier set repeats.
    std::vector<const GripSample*> all;
    for (const GripSample& s : samples) all.push_back(&s);
    const GripModel robust = RobustFit(all, o.knee_force);
    const std::vector<ParticipantError> start = GripErrors(robust, samples);
    // Screened on plain RMSE: against the robust fit the weakest trials fit far better than the
    // strongest, so log RMSE would spread the clean groups over a wide range.
    std::vector<double> e;
    for (const ParticipantError& g : start) e.push_back(g.rmse);
    const double med = Median(e);
    std::vector<double> dev;
    for (double x : e) dev.push_back(std::abs(x - med));
    const double mad = 1.4826 * Median(dev);
    for (const ParticipantError& g : start)
      if (mad > 0 && g.rmse > med + o.outlier_sd * mad) excluded.push_back(g.participant);
    if (!excluded.empty()) fit_kept();
    for (size_t it = 0; it <= groups; ++it) {
      std::vector<int> flagged;
      for (const ParticipantError& g : fit.participants) {
        std::vector<double> others;  // the non-outliers but this group
        for (const ParticipantError& q : fit.participants)
          if (q.participant != g.participant && kept(q.participant)) others.push_back(error(q));
        if (others.size() < 2) continue;
        double mean, sd;
        MeanSd(others, mean, sd);
        if (error(g) - mean > o.outlier_sd * sd + 1e-9) flagged.push_back(g.participant);
      }
      std::sort(flagged.begin(), flagged.end());
      if (flagged == excluded) break;
      excluded = flagged;
      fit_kept();
    }
  }
  fit.outliers = excluded;
  std::vector<double> rmses;
  double sse = 0;
  int n = 0;
  for (const ParticipantError& e : fit.participants)
    if (kept(e.participant)) {
      rmses.push_back(e.rmse);
      sse += e.rmse * e.rmse * e.samples;
      n += e.samples;
    }
  MeanSd(rmses, fit.mean_rmse, fit.sd_rmse);
  fit.rmse = std::sqrt(sse / n);
  return fit;
}

}  // namespace msk
