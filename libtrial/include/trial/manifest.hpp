#pragma once
// The manifest of a coupled human-arm/robot trial (JSON): which files hold what, at which
// rates, how the robot is placed relative to the person, the grip calibration, and the truth a
// simulated trial knows. phri-sim writes it; msk-trial reads it. Paths are relative to the
// manifest's folder.

#include <array>
#include <map>
#include <string>

namespace trial {

struct TrialManifest {
  std::string arm_model, robot_model, handle;      ///< .osim (optional: a robot-only recording has none), .urdf, handle .json
  std::string base_link = "base", tip_link = "right_hand";
  std::string markers, robot_joints, wrench, emg, grip;  ///< data files (markers optional, as the arm)
  double marker_rate = 125, robot_rate = 100, wrench_rate = 125, emg_rate = 1000;
  std::array<double, 6> robot_in_ground{0, 0, 0, 0, 0, 0};  ///< x y z (m), roll pitch yaw (rad): robot world in the arm's ground
  std::string hand_body = "hand";
  /// The hand's pose in the handle's sensor frame (a firm grip), x y z roll pitch yaw; optional.
  std::array<double, 6> hand_in_sensor{0, 0, 0, 0, 0, 0};
  bool has_hand_in_sensor = false;
  /// The participant's grip calibration, msk-emg session's grip_model.json (optional; msk-trial
  /// --grip-calibration gives or overrides it): the normalisation ranges and the grip model that
  /// turn the trial's FDP sEMG or grip force into the FDP/EDC activation.
  std::string grip_calibration;
  /// The edits that turn the .osim into the model the trial was recorded with (see
  /// trial/arm_model.hpp): coordinates locked (rad) besides the thorax, and the mass
  /// properties given to placeholder bodies (kg and kg·m²; negative: as in the file).
  std::map<std::string, double> locked;
  double placeholder_mass_properties = -1;
  /// The trial's conditions as the experimenter set them (not truth): who, and the Fitts target
  /// (distance and width, m; negative: not given). phri-assess fitts --manifests reads them.
  std::string participant;
  double distance = -1, width = -1;
  /// The movement's window on the robot clock (s), when the recording marks it (e.g. from an
  /// event); otherwise the movement is where the endpoint moves faster than 2.5 cm/s.
  bool has_movement = false;
  double movement_start = 0, movement_end = 0;
  std::map<std::string, std::string> truth;  ///< "coordinates", "inverse_dynamics", "activation", "hand_load", "grip_point" → file
  std::map<std::string, double> truth_values;  ///< e.g. "grip_activation", "marker_noise_m"
  std::string directory;  ///< folder of the manifest (set on reading)

  std::string Path(const std::string& relative) const;
};

/// Throws msk::ParseError naming the file and the missing or malformed key.
TrialManifest ReadTrialManifest(const std::string& path);
void WriteTrialManifest(std::ostream& out, const TrialManifest& m);

}  // namespace trial
