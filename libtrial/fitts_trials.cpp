#include "trial/fitts_trials.hpp"

#include "msk/core/error.hpp"
#include "trial/interaction.hpp"
#include "trial/manifest.hpp"

namespace trial {

FittsTrial ReadFittsTrial(const std::string& path) {
  const TrialManifest m = ReadTrialManifest(path);
  if (m.participant.empty() || !(m.distance > 0) || !(m.width > 0))
    throw msk::ParseError(path, "needs \"conditions\": {\"participant\", \"distance_m\", \"width_m\"} for a Fitts fit (phri-sim writes them)");
  const TrialInteraction movement = ReadTrialInteraction(m);
  FittsTrial t;
  t.manifest = path;
  t.participant = m.participant;
  t.distance = m.distance;
  t.width = m.width;
  t.start = movement.time[0];
  t.end = movement.time[movement.time.size() - 1];
  return t;
}

}  // namespace trial
