#include "msk/emg/grip_cohort.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace msk {

GripCohort PoolGripCalibrations(const std::vector<GripCalibration>& members, const GripFitOptions& options) {
  GripCohort c;
  std::vector<GripSample> isometric, exercise;
  std::vector<const GripTrialResult*> trials, first, last;
  for (size_t m = 0; m < members.size(); ++m) {
    const GripCalibration& g = members[m];
    c.participants.push_back(g.participant);
    // The participant's own outlier trials stay out of the cohort as well.
    for (const GripSample& s : g.isometric)
      if (!g.trials[static_cast<size_t>(s.participant)].outlier) isometric.push_back({static_cast<int>(m), s.activation, s.force});
    for (const GripSample& s : g.exercise) exercise.push_back({static_cast<int>(m), s.activation, s.force});
    for (const auto& t : g.trials) trials.push_back(&t);
    for (int k : g.fatigue_first) first.push_back(&g.trials[static_cast<size_t>(k)]);
    for (int k : g.fatigue_last) last.push_back(&g.trials[static_cast<size_t>(k)]);
  }
  if (isometric.empty()) throw std::invalid_argument("cohort: no participant has isometric grip pairs");
  c.fit = FitGripModel(isometric, options);
  std::vector<GripSample> kept;
  for (const GripSample& s : exercise) {
    bool outlier = false;
    for (int o : c.fit.outliers) outlier = outlier || o == s.participant;
    if (!outlier) kept.push_back(s);
  }
  c.validation = GripErrors(c.fit.model, kept);
  c.validation_rmse = c.validation_sd = std::numeric_limits<double>::quiet_NaN();
  if (!c.validation.empty()) {
    double mean = 0, ss = 0;
    for (const auto& e : c.validation) mean += e.rmse / static_cast<double>(c.validation.size());
    for (const auto& e : c.validation) ss += (e.rmse - mean) * (e.rmse - mean);
    c.validation_rmse = mean;
    if (c.validation.size() > 1) c.validation_sd = std::sqrt(ss / static_cast<double>(c.validation.size() - 1));
  }
  c.peaks = PeakStatistics(trials);
  c.fatigue = FatigueTest(first, last);
  c.fatigue_first = static_cast<int>(first.size());
  c.fatigue_last = static_cast<int>(last.size());
  return c;
}

}  // namespace msk
