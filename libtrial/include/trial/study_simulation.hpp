#pragma once
// A whole synthetic study with per-participant truth (docs/study.md): for each participant drawn
// from the seed — sex, body mass, humerus and forearm lengths, Fitts' a and b, a grip relation —
// their own arm model (msk::MakeThesisArm), a grip calibration session, Fitts reaches over the
// thesis' 3 × 3 array of distances and widths, and reaches to two targets for an intent model;
// and study.yaml, the manifest the workflow (workflow/Snakefile) reads. phri-sim study's.

#include <functional>
#include <string>
#include <vector>

namespace trial {

struct StudySpec {
  int participants = 10;
  unsigned seed = 1;
  std::vector<double> distances{0.12, 0.18, 0.24};       ///< m (thesis §4.1.1)
  std::vector<double> widths{0.01875, 0.0375, 0.05625};  ///< m
  int repetitions = 2;                                   ///< Fitts reaches per distance and width
  /// deg from the robot's +x: 45° keeps the 0.24 m reach inside every drawn arm's workspace
  /// (at 90° the elbow reaches full extension for arms below ~0.3 m + 0.27 m).
  double fitts_direction = 45;
  std::vector<double> intent_directions{45, 135};        ///< deg: the two targets
  int intent_reaches = 4;                                ///< per target (train on all but the last, test on the last)
  double intent_distance = 0.18;                         ///< m
  double marker_noise = 1e-3;                            ///< m
  std::string mobl_model, robot_model, handle;           ///< MoBL-ARMS .osim, Sawyer .urdf, handle .json
  std::string output;                                    ///< the study folder
};

/// One participant's truth, as drawn (truth.json in the participant's folder).
struct StudyParticipant {
  std::string id;
  std::string sex;                    ///< "male" or "female"
  double body_mass = 0;               ///< kg, N(72, 10) in [50, 100]
  double humerus = 0, forearm = 0;    ///< m, N(0.31, 0.02) and N(0.27, 0.015), ±3 SD
  double fitts_a = 0, fitts_b = 0;    ///< s and s/bit, N(0.894, 0.25) in [0.3, 1.4] and N(0.155, 0.05) in [0.05, 0.4] (thesis Table 4.1's mean and spread)
};

/// Writes the study; `progress(done, total)` after each trial. Returns a one-line summary;
/// throws on bad inputs (msk::ParseError naming the file) or a reach an arm cannot follow.
std::string SimulateStudy(const StudySpec& spec, const std::function<void(int, int)>& progress = {});

}  // namespace trial
