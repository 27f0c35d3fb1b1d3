// The model edits of a study (msk-model lock, weld, scale, set-mass, remove-muscles, thesis-arm)
// as methods of msk.Model that return the edited model: a Model never changes once loaded.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "msk_bindings.hpp"
#include "msk/model/model_edits.hpp"
#include "msk/scale/model_scaling.hpp"
#include "msk/scale/thesis_arm.hpp"

namespace bindings {
namespace {

using ModelPtr = std::shared_ptr<msk::Model>;
ModelPtr Own(msk::Model m) { return std::make_shared<msk::Model>(std::move(m)); }

}  // namespace

void BindEdits(py::module_& m) {
  auto model = py::reinterpret_borrow<py::class_<msk::Model, std::shared_ptr<msk::Model>>>(m.attr("Model"));
  model.def(
      "lock", [](const msk::Model& self, const std::map<std::string, double>& values) { return Own(msk::LockCoordinates(self, values)); }, py::arg("values"),
      "A copy with each named coordinate locked at its value (rad or m): it leaves IK and SO.");
  model.def(
      "weld", [](const msk::Model& self, const std::vector<std::string>& joints) { return Own(msk::WeldJoints(self, joints)); }, py::arg("joints"),
      "A copy with the named joints welded at their coordinates' defaults (their coordinates removed).");
  model.def(
      "scale",
      [](const msk::Model& self, const std::map<std::string, py::object>& factors, bool preserve_mass_distribution, double mass) {
        std::vector<msk::BodyScale> scales;
        for (const auto& [body, value] : factors) {
          (void)self.GetBody(body);  // ValueError listing the bodies
          const py::array_t<double, py::array::c_style | py::array::forcecast> s(value);  // a number or a sequence
          if (s.size() != 1 && s.size() != 3) throw std::invalid_argument("scale: give one factor or three (sx, sy, sz) for '" + body + "'");
          const double* f = s.data();
          scales.push_back({body, s.size() == 1 ? Eigen::Vector3d::Constant(f[0]) : Eigen::Vector3d(f[0], f[1], f[2])});
        }
        msk::ScaleModelOptions o;
        o.preserve_mass_distribution = preserve_mass_distribution;
        o.final_mass = mass;
        return Own(msk::ScaleModel(self, scales, o));
      },
      py::arg("factors"), py::arg("preserve_mass_distribution") = false, py::arg("mass") = -1.0,
      "A copy scaled by OpenSim's rules (docs/scaling.md): factors {body: s or (sx, sy, sz)}; mass > 0 rescales the total mass to it.");
  model.def(
      "set_mass",
      [](const msk::Model& self, const std::string& body, double mass, const Eigen::VectorXd& mass_center, const Eigen::MatrixXd& inertia) {
        return Own(msk::SetBodyMassProperties(self, body, mass, Sized(mass_center, 3, "mass_center"), Shaped(inertia, 3, 3, "inertia")));
      },
      py::arg("body"), py::arg("mass"), py::arg("mass_center"), py::arg("inertia"),
      "A copy with one body's mass (kg), mass centre (m, in the body) and inertia about it (3 × 3, kg m²) replaced.");
  model.def(
      "remove_muscles",
      [](const msk::Model& self, std::optional<std::vector<std::string>> remove, std::optional<std::vector<std::string>> keep) {
        if (remove.has_value() == keep.has_value()) throw std::invalid_argument("remove_muscles: give the muscles to remove, or keep= the ones to keep");
        return Own(remove ? msk::RemoveMuscles(self, *remove) : msk::KeepMuscles(self, *keep));
      },
      py::arg("remove") = py::none(), py::arg("keep") = py::none(), "A copy without the named muscles (or with only those in keep).");
  m.def(
      "thesis_arm",
      [](const msk::Model& mobl, double humerus, double forearm, double body_mass, double hand, const std::string& sex) {
        msk::ThesisArmInputs in;
        in.humerus_length = humerus;
        in.forearm_length = forearm;
        in.hand_length = hand;
        in.body_mass = body_mass;
        if (sex != "male" && sex != "female") throw std::invalid_argument("sex must be 'male' or 'female', not '" + sex + "'");
        in.sex = sex == "male" ? msk::Sex::kMale : msk::Sex::kFemale;
        return Own(msk::MakeThesisArm(mobl, in).model);
      },
      py::arg("mobl"), py::arg("humerus"), py::arg("forearm"), py::arg("body_mass"), py::arg("hand") = 0.08, py::arg("sex") = "male",
      "msk-model thesis-arm: the thesis' 5-DoF experiment arm from MoBL-ARMS, scaled to the segment lengths (m), de Leva masses "
      "for the body mass (kg), unused muscles removed (docs/scaling.md §4).");
}

}  // namespace bindings
