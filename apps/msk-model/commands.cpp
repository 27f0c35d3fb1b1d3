// msk-model's subcommands: model edits of a study (docs/scaling.md), each from a .osim to a .osim.

#include "commands.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "msk/io/coordinate_table.hpp"
#include "msk/io/model_summary.hpp"
#include "msk/io/osim_file.hpp"
#include "msk/model/model_edits.hpp"
#include "msk/scale/model_scaling.hpp"
#include "msk/scale/thesis_arm.hpp"
#include "msk/tool/tool_run.hpp"

namespace msk_model {
namespace {

msk::Model Read(const Inputs& in) { return msk::ReadOsim(in.model); }

std::string Write(const Inputs& in, const msk::Model& m, const std::string& what) {
  msk::RefuseOverwrite(in.output, {in.model});
  msk::WriteOsim(m, in.output);
  return what + "; wrote " + in.output;
}

// "name=v1[:v2…]" items: the values after '=' split at ':' (a ',' separates items on the command line).
std::vector<std::pair<std::string, std::vector<double>>> Items(const std::vector<std::string>& items, const std::string& what) {
  std::vector<std::pair<std::string, std::vector<double>>> out;
  for (const std::string& s : items) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) throw std::invalid_argument(what + " takes name=value items, got '" + s + "'");
    std::vector<double> v;
    std::stringstream values(s.substr(eq + 1));
    for (std::string x; std::getline(values, x, ':');) {
      size_t used = 0;
      double d = 0;
      try {
        d = std::stod(x, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != x.size() || !std::isfinite(d)) throw std::invalid_argument(what + ": '" + x + "' is not a number (in '" + s + "')");
      v.push_back(d);
    }
    out.emplace_back(s.substr(0, eq), v);
  }
  return out;
}

}  // namespace

std::string Info(const Inputs& in) { return msk::FormatModelSummary(Read(in), in.model); }

std::string Convert(const Inputs& in) { return Write(in, Read(in), "read " + in.model); }

std::string Lock(const Inputs& in) {
  const msk::Model m = Read(in);
  std::map<std::string, double> values;
  for (const auto& [name, v] : Items(in.items, "lock")) {
    if (v.size() != 1) throw std::invalid_argument("lock: give one value per coordinate (" + name + ")");
    const int c = m.GetCoordinate(name);
    values[name] = msk::IsStoredInDegrees(m, c) ? v[0] * M_PI / 180 : v[0];
  }
  return Write(in, msk::LockCoordinates(m, values), "locked " + std::to_string(values.size()) + " coordinates");
}

std::string Weld(const Inputs& in) {
  const msk::Model m = Read(in);
  const msk::Model w = msk::WeldJoints(m, in.items);
  return Write(in, w, "welded " + std::to_string(in.items.size()) + " joints (" + std::to_string(m.num_coordinates() - w.num_coordinates()) + " coordinates fewer)");
}

std::string Scale(const Inputs& in) {
  const msk::Model m = Read(in);
  std::vector<msk::BodyScale> scales;
  for (const auto& [name, v] : Items(in.items, "scale")) {
    (void)m.GetBody(name);  // throws listing the bodies
    if (v.size() != 1 && v.size() != 3) throw std::invalid_argument("scale: give one factor or three (sx:sy:sz) for '" + name + "'");
    scales.push_back({name, v.size() == 1 ? Eigen::Vector3d::Constant(v[0]) : Eigen::Vector3d(v[0], v[1], v[2])});
  }
  msk::ScaleModelOptions o;
  o.preserve_mass_distribution = in.preserve_mass_distribution;
  o.final_mass = in.mass;
  return Write(in, msk::ScaleModel(m, scales, o), "scaled " + std::to_string(scales.size()) + " bodies");
}

std::string SetMass(const Inputs& in) {
  msk::Model m = Read(in);
  int n = 0;
  for (const auto& [name, v] : Items(in.items, "set-mass")) {
    const msk::Body& b = m.bodies[static_cast<size_t>(m.GetBody(name))];
    if (v.size() != 1 && v.size() != 4 && v.size() != 7)
      throw std::invalid_argument("set-mass: give m, m:cx:cy:cz or m:cx:cy:cz:Ixx:Iyy:Izz for '" + name + "'");
    const Eigen::Vector3d com = v.size() >= 4 ? Eigen::Vector3d(v[1], v[2], v[3]) : b.mass_center;
    // Mass alone: the inertia keeps its shape, scaled with the mass.
    const Eigen::Matrix3d I = v.size() == 7 ? Eigen::Vector3d(v[4], v[5], v[6]).asDiagonal().toDenseMatrix() : b.mass > 0 ? Eigen::Matrix3d(b.inertia * (v[0] / b.mass)) : b.inertia;
    m = msk::SetBodyMassProperties(std::move(m), name, v[0], com, I);
    ++n;
  }
  return Write(in, m, "set the mass properties of " + std::to_string(n) + " bodies");
}

std::string RemoveMuscles(const Inputs& in) {
  const msk::Model m = Read(in);
  if (in.items.empty() == in.keep.empty()) throw std::invalid_argument("remove-muscles: give the muscles to remove, or --keep the ones to keep");
  const msk::Model edited = in.keep.empty() ? msk::RemoveMuscles(m, in.items) : msk::KeepMuscles(m, in.keep);
  return Write(in, edited, "removed " + std::to_string(m.muscles.size() - edited.muscles.size()) + " muscles");
}

std::string ThesisArm(const Inputs& in) {
  msk::ThesisArmInputs t;
  t.humerus_length = in.humerus;
  t.forearm_length = in.forearm;
  t.hand_length = in.hand;
  t.body_mass = in.body_mass;
  t.sex = in.sex == "female" ? msk::Sex::kFemale : msk::Sex::kMale;
  const msk::ThesisArm a = msk::MakeThesisArm(Read(in), t);
  std::ostringstream o;
  o << "thesis arm: humerus x" << a.humerus_factor << ", forearm x" << a.forearm_factor << ", " << a.model.muscles.size() << " muscles (removed "
    << a.removed_muscles.size() << ")";
  return Write(in, a.model, o.str());
}

}  // namespace msk_model
