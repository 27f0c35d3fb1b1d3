#include "msk/id/external_loads.hpp"

#include "msk/core/error.hpp"

namespace msk {

ExternalLoadSet::ExternalLoadSet(const Model& model, const ExternalLoads& loads, const Table& data, const std::string& file) {
  if (data.num_frames() < 2) throw ParseError(file, "external load data need at least 2 rows");
  t0_ = data.time[0];
  t1_ = data.time[data.num_frames() - 1];
  std::vector<double> t(data.time.data(), data.time.data() + data.num_frames());
  auto body = [&](const std::string& name, const std::string& what) {
    if (name == "ground") return 0;
    const int b = model.FindBody(name);
    if (b < 0) throw ParseError(file, "external force " + what + ": the model has no body '" + name + "'");
    return b;
  };
  auto columns = [&](const std::string& id) {
    std::vector<Function> fs;
    if (id.empty()) return fs;
    for (int c : ExternalLoadColumns(data, id, file)) {
      std::vector<double> y(data.values.rows());
      for (Eigen::Index r = 0; r < data.values.rows(); ++r) y[static_cast<size_t>(r)] = data.values(r, c);
      fs.push_back(Function::NaturalCubicSpline(t, y));
    }
    return fs;
  };
  for (const ExternalForceSpec& s : loads.forces) {
    if (s.disabled) continue;
    Force f;
    f.body = body(s.applied_to_body, s.name + " applied_to_body");
    f.force_frame = body(s.force_expressed_in_body, s.name + " force_expressed_in_body");
    f.point_frame = body(s.point_expressed_in_body, s.name + " point_expressed_in_body");
    f.f = columns(s.force_identifier);
    f.p = columns(s.point_identifier);
    f.tq = columns(s.torque_identifier);
    forces_.push_back(std::move(f));
  }
}

void ExternalLoadSet::At(double t, const KinematicsWorkspace& ws, std::vector<AppliedLoad>& out) const {
  out.clear();
  auto value = [&](const std::vector<Function>& fs) {
    Eigen::Vector3d v(0, 0, 0);
    for (size_t k = 0; k < fs.size(); ++k) v[static_cast<Eigen::Index>(k)] = fs[k].Value(t);
    return v;
  };
  for (const Force& f : forces_) {
    AppliedLoad l;
    l.body = f.body;
    const Eigen::Matrix3d& R = ws.X_GB[static_cast<size_t>(f.force_frame)].linear();
    l.force = R * value(f.f);
    l.torque = R * value(f.tq);
    // No point: the applied body's origin.
    l.point = f.p.empty() ? Eigen::Vector3d(ws.X_GB[static_cast<size_t>(f.body)].translation())
                          : Eigen::Vector3d(ws.X_GB[static_cast<size_t>(f.point_frame)] * value(f.p));
    out.push_back(l);
  }
}

}  // namespace msk
