#pragma once
// The arm model of a coupled trial: the .osim as read, with the thorax held at its default
// pose (the person sits), and the edits the thesis made for its grip-strength experiments
// (seed §5.3.6: the joints the task does not use locked at the experiment's posture, neutral
// pronation/supination and no wrist deviation; §5.1 modification 1: bodies without
// anthropometric mass properties set to 1e-8). phri-sim and msk-trial build it the same way
// from the manifest, so the analysis uses the model the trial was recorded with.

#include <map>
#include <string>

#include "msk/model/model.hpp"

namespace trial {

struct TrialArmEdits {
  bool hold_thorax = true;
  std::map<std::string, double> locked;        ///< coordinate → value (rad)
  double placeholder_mass_properties = -1;     ///< kg and kg·m²; negative: as in the file
};

/// The thesis' edits: pro_sup and deviation locked at 0, placeholder bodies at 1e-8.
TrialArmEdits ThesisTrialEdits();

msk::Model TrialArmModel(const std::string& osim_path, const TrialArmEdits& edits);

}  // namespace trial
