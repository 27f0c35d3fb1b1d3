#include "msk/emg/grip_model.hpp"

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
// uncoupled one-parameter least-squares problems (the regressors never overlap).
KneeFit FitAtKnee(const std::vector<const GripSample*>& s, double knee, double Fk) {
  double ll = 0, lf = 0, hh = 0, hf = 0;
  for (const GripSample* x : s) {
    const double d = x->activation - knee, f = x->force - Fk;
    if (d <= 0) {
      ll += d * d;
      lf += d * f;
    } else {
      hh += d * d;
      hf += d * f;
    }
  }
  KneeFit k;
  k.model.knee_force = Fk;
  k.model.knee_activation = knee;
  k.model.slope_low = ll > 0 ? lf / ll : 0;
  k.model.slope_high = hh > 0 ? hf / hh : 0;
  for (const GripSample* x : s) {
    const double r = x->force - k.model.Force(x->activation);
    k.sse += r * r;
  }
  return k;
}

GripModel FitOnce(const std::vector<const GripSample*>& s, double Fk) {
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
    const double e = FitAtKnee(s, k, Fk).sse;
    if (e < best_sse) {
      best_sse = e;
      best_knee = k;
    }
  }
  const double h = (hi - lo) / grid;
  double a = std::max(lo, best_knee - h), b = std::min(hi, best_knee + h);
  const double g = (std::sqrt(5.0) - 1) / 2;
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = FitAtKnee(s, c, Fk).sse, fd = FitAtKnee(s, d, Fk).sse;
  for (int it = 0; it < 200 && b - a > 1e-13; ++it) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - g * (b - a);
      fc = FitAtKnee(s, c, Fk).sse;
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + g * (b - a);
      fd = FitAtKnee(s, d, Fk).sse;
    }
  }
  const KneeFit refined = FitAtKnee(s, 0.5 * (a + b), Fk);
  return refined.sse <= best_sse ? refined.model : FitAtKnee(s, best_knee, Fk).model;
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
  std::map<int, std::pair<int, double>> acc;
  for (const GripSample& s : samples) {
    const double r = s.force - model.Force(s.activation);
    auto& a = acc[s.participant];
    a.first += 1;
    a.second += r * r;
  }
  std::vector<ParticipantError> out;
  for (const auto& [p, a] : acc) out.push_back({p, a.first, std::sqrt(a.second / a.first)});
  return out;
}

GripFit FitGripModel(const std::vector<GripSample>& samples, const GripFitOptions& o) {
  GripFit fit;
  std::vector<int> excluded;
  auto kept = [&](int p) { return std::find(excluded.begin(), excluded.end(), p) == excluded.end(); };
  for (;;) {
    std::vector<const GripSample*> use;
    for (const GripSample& s : samples)
      if (kept(s.participant)) use.push_back(&s);
    fit.model = FitOnce(use, o.knee_force);
    fit.participants = GripErrors(fit.model, samples);
    if (!o.remove_outliers) break;
    // The worst participant whose error is far above the other kept participants'.
    int worst = -1;
    double worst_z = 0;
    for (const ParticipantError& e : fit.participants) {
      if (!kept(e.participant)) continue;
      std::vector<double> others;
      for (const ParticipantError& q : fit.participants)
        if (q.participant != e.participant && kept(q.participant)) others.push_back(q.rmse);
      if (others.size() < 2) continue;
      double mean, sd;
      MeanSd(others, mean, sd);
      if (e.rmse - mean <= 1e-9) continue;  // differences at round-off are no outliers
      const double z = sd > 0 ? (e.rmse - mean) / sd : (e.rmse > mean ? INFINITY : 0);
      if (z > o.outlier_sd && z > worst_z) {
        worst_z = z;
        worst = e.participant;
      }
    }
    if (worst < 0) break;
    excluded.push_back(worst);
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
