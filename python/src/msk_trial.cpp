// msk-trial for Python: a coupled human-arm/robot trial analysed end to end from its manifest
// (trial::AnalyseTrial), the tables in memory, written on request as the tool writes them.

#include <pybind11/stl.h>

#include <string>

#include "msk_bindings.hpp"
#include "trial/analysis.hpp"

namespace bindings {

void BindTrial(py::module_& m) {
  py::class_<trial::TrialAnalysis>(m, "TrialAnalysis", "What msk-trial computes for one trial: its tables, the report and its checks.")
      .def_readonly("hand_body", &trial::TrialAnalysis::hand_body)
      .def_readonly("hand_load", &trial::TrialAnalysis::hand_load)
      .def_readonly("coordinates", &trial::TrialAnalysis::coordinates, "IK, degrees")
      .def_readonly("generalized_forces", &trial::TrialAnalysis::generalized_forces)
      .def_readonly("activations", &trial::TrialAnalysis::activations, "static optimisation")
      .def_readonly("emg_envelopes", &trial::TrialAnalysis::emg_envelopes, "empty without EMG")
      .def_readonly("intent", &trial::TrialAnalysis::intent, "empty without an intent model")
      .def_readonly("report", &trial::TrialAnalysis::report, "Markdown")
      .def_readonly("checks", &trial::TrialAnalysis::checks, "(passed, what) per acceptance check")
      .def_readonly("ik_failed", &trial::TrialAnalysis::ik_failed)
      .def_readonly("so_failed", &trial::TrialAnalysis::so_failed)
      .def("write", &trial::WriteTrialAnalysis, py::arg("folder"), "Writes what msk-trial writes into `folder` (all files or none); returns the report's path.");
  m.def(
      "run_trial",
      [](const std::string& manifest, const std::string& lowpass, bool free_thorax, bool handle_constraint, double handle_weight,
         const std::string& intent_model, const std::string& intent_method, double intent_fraction) {
        trial::TrialAnalysisOptions o;
        o.lowpass = lowpass;
        o.free_thorax = free_thorax;
        o.handle_constraint = handle_constraint;
        o.handle_weight = handle_weight;
        o.intent_model = intent_model;
        o.intent_method = intent_method;
        o.intent_fraction = intent_fraction;
        py::gil_scoped_release release;
        return trial::AnalyseTrial(manifest, o);
      },
      py::arg("manifest"), py::arg("lowpass") = "2", py::arg("free_thorax") = false, py::arg("handle_constraint") = true, py::arg("handle_weight") = 100.0,
      py::arg("intent_model") = "", py::arg("intent_method") = "force", py::arg("intent_fraction") = 0.3,
      "msk-trial: robot FK → handle → hand load, IK with the handle constraint, ID, SO with the grip override, EMG, intent (docs/coupled_trial.md).");
}

}  // namespace bindings
