#pragma once
// A simulated coupled trial (docs/coupled_trial.md): the MoBL-ARMS right arm holds the Sawyer
// handle and reaches to a Fitts target under admittance control. Everything a lab would record
// is generated from one intended endpoint path, together with the truth. phri-sim's and Python's.

#include <string>
#include <vector>

#include "trial/arm_model.hpp"

namespace trial {

struct TrialSpec {
  std::string arm_model, robot_model, handle;  ///< .osim, .urdf, handle .json
  double distance = 0.18;       ///< m, Fitts distance (thesis §4.1.1: 0.12, 0.18, 0.24)
  double width = 0.0375;        ///< m, Fitts width (0.01875, 0.0375, 0.05625)
  double direction = 90;        ///< deg, reach direction in the horizontal plane from the robot's +x
  double elevation = 0;         ///< deg, the reach's angle above the horizontal plane (the distance is along the reach)
  double marker_noise = 1e-3;   ///< m, standard deviation per marker coordinate
  double grip_level = 0.33;     ///< fraction of MVC held during the trial (33/66/100 %)
  double admittance_gain = 0.04;  ///< (m/s)/N: the hand pushes ẋ / K_a
  /// Fitts' law MT = a + b·log2(2D/W) (seed eq 2.1): the mean of the ten participants' fits in
  /// thesis Table 4.1 (a 0.26–1.41 s, b 0.02–0.55 s/bit). It sets the minimum-jerk reach's whole
  /// duration; timed as the thesis times a movement (between the crossings of 2.5 cm/s, §4.5)
  /// the reach lasts ~0.75 of it, which the manifest's truth gives as movement_time_s.
  double fitts_a = 0.894, fitts_b = 0.155;
  unsigned seed = 1;
  /// The participant's truth.json from phri-sim grip-session: the FDP/EDC sEMG is generated on
  /// that participant's electrodes and the grip force through that participant's grip relation
  /// (empty: a nominal participant, trial::GripParticipant's defaults).
  std::string participant;
  /// Who the manifest's conditions name (empty: the participant's id, "P01" for the nominal one).
  std::string participant_id;
  /// A firm grip: the hand keeps its pose in the handle's frame (and the manifest says which,
  /// for msk-trial's handle-pose constraint); otherwise only the hand's Handle marker follows
  /// the grip point and the forearm and wrist stay near neutral.
  bool firm_grip = false;
  /// The arm model's edits (thorax held, joints locked, placeholder mass properties); the
  /// manifest records them so that msk-trial analyses the same model.
  trial::TrialArmEdits arm_edits = trial::ThesisTrialEdits();
  std::vector<double> home{0, -0.9, 0, 1.8, 0, 0.6, 0};  ///< robot joint angles at the start, rad
  std::string output;           ///< folder; trial.json and the data files
};

/// Runs the simulation and writes the trial; returns a one-line summary. Throws on bad inputs.
std::string SimulateTrial(const TrialSpec& spec);

}  // namespace trial
