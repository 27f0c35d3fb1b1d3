#include "trial/arm_model.hpp"

#include "msk/io/osim_file.hpp"
#include "msk/model/model_edits.hpp"

namespace trial {

TrialArmEdits ThesisTrialEdits() {
  TrialArmEdits e;
  e.locked = {{"pro_sup", 0.0}, {"deviation", 0.0}};
  e.placeholder_mass_properties = 1e-8;
  return e;
}

msk::Model TrialArmModel(const std::string& osim_path, const TrialArmEdits& edits) {
  msk::Model m = msk::ReadOsim(osim_path);
  std::map<std::string, double> lock = edits.locked;
  if (edits.hold_thorax)
    for (const char* c : {"r_x", "r_y", "r_z", "t_x", "t_y", "t_z"})
      if (m.FindCoordinate(c) >= 0 && !lock.count(c)) lock[c] = m.coordinates[static_cast<size_t>(m.GetCoordinate(c))].default_value;
  m = msk::LockCoordinates(m, lock);
  if (edits.placeholder_mass_properties >= 0) m = msk::SetPlaceholderMassProperties(m, edits.placeholder_mass_properties);
  return m;
}

}  // namespace trial
