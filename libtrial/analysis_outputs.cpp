#include <filesystem>

#include "msk/io/atomic_file.hpp"
#include "msk/io/storage_file.hpp"
#include "trial/analysis.hpp"
#include "trial/hand_load_files.hpp"

namespace trial {

std::string WriteTrialAnalysis(const TrialAnalysis& a, const std::string& folder) {
  std::filesystem::create_directories(folder);
  auto p = [&](const char* n) { return (std::filesystem::path(folder) / n).string(); };
  msk::StagedOutputs out;
  StageHandLoad(out, p("hand_load_ExternalLoads.xml"), a.hand_body, a.hand_load);
  out.Stage(p("ik.mot"), [&](std::ostream& s) { msk::WriteStorage(s, a.coordinates); });
  out.Stage(p("id.sto"), [&](std::ostream& s) { msk::WriteStorage(s, a.generalized_forces); });
  out.Stage(p("StaticOptimization_activation.sto"), [&](std::ostream& s) { msk::WriteStorage(s, a.activations); });
  if (a.emg_envelopes.num_frames() > 0) out.Stage(p("emg_envelopes.sto"), [&](std::ostream& s) { msk::WriteStorage(s, a.emg_envelopes, 9); });
  if (a.intent.num_frames() > 0) out.Stage(p("intent.sto"), [&](std::ostream& s) { msk::WriteStorage(s, a.intent); });
  out.Stage(p("report.md"), [&](std::ostream& s) { s << a.report; });
  out.Commit();
  return p("report.md");
}

}  // namespace trial
