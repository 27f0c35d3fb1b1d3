#pragma once
// The Fitts' law data of recorded trials (thesis §4.5, Table 4.1): each trial's participant,
// target distance and width from its manifest's conditions, and its movement time from the
// robot log — the grip point's speed above 2.5 cm/s, the same movement trial/interaction.hpp
// cuts for pHRIP. phri-assess fitts --manifests fits them per participant.

#include <string>
#include <vector>

namespace trial {

struct FittsTrial {
  std::string manifest, participant;
  double distance = 0, width = 0;  ///< m
  double start = 0, end = 0;       ///< s, robot clock: the movement
  double movement_time() const { return end - start; }
};

/// Throws msk::ParseError naming the manifest when its conditions lack the participant, the
/// distance or the width, or when no movement is found in its robot log.
FittsTrial ReadFittsTrial(const std::string& manifest_path);

}  // namespace trial
