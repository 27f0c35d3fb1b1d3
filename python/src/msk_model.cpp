// msk.Model and what is computed over pose arrays: forward kinematics (markers, body frames) and
// muscle-tendon lengths with moment arms. Poses are NumPy arrays, frames × the model's
// coordinates (rad, m; one pose may be a 1-D array), as Model.coordinates_from(table) makes them.
// The loops run with the GIL released.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "msk_bindings.hpp"
#include "msk/io/coordinate_table.hpp"
#include "msk/io/model_summary.hpp"
#include "msk/io/osim_file.hpp"
#include "msk/model/kinematics.hpp"
#include "msk/path/moment_arm.hpp"

namespace bindings {
namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// Poses (frames × nq, or one pose of nq) as nq × frames, the libraries' layout.
Eigen::MatrixXd Poses(const msk::Model& model, const Array& q) {
  const int nq = model.num_coordinates();
  if (q.ndim() != 1 && q.ndim() != 2) throw std::invalid_argument("poses must be a 1-D (one pose) or 2-D (frames x coordinates) array");
  const Eigen::Index frames = q.ndim() == 1 ? 1 : q.shape(0), cols = q.ndim() == 1 ? q.shape(0) : q.shape(1);
  if (cols != nq)
    throw std::invalid_argument("poses have " + std::to_string(cols) + " columns; the model '" + model.name + "' has " + std::to_string(nq) +
                                " coordinates (Model.coordinate_names)");
  Eigen::MatrixXd out(nq, frames);
  const double* data = q.data();  // C-contiguous (the array type's flags)
  for (Eigen::Index f = 0; f < frames; ++f)
    for (int c = 0; c < nq; ++c) out(c, f) = data[f * nq + c];
  return out;
}

std::vector<int> CoordinateList(const msk::Model& model, const std::optional<std::vector<std::string>>& names) {
  if (!names) return model.IndependentCoordinates();
  std::vector<int> out;
  for (const std::string& n : *names) out.push_back(model.GetCoordinate(n));
  return out;
}

// The names of a model's elements, in the model's order.
template <typename Element>
std::vector<std::string> Names(const std::vector<Element>& elements) {
  std::vector<std::string> n;
  for (const Element& e : elements) n.push_back(e.name);
  return n;
}

py::array_t<double> MarkerPositions(const msk::Model& model, const Array& q_in, bool apply_couplers) {
  Eigen::MatrixXd q = Poses(model, q_in);
  const Eigen::Index frames = q.cols(), nm = static_cast<Eigen::Index>(model.markers.size());
  py::array_t<double> out({frames, nm, Eigen::Index{3}});
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    msk::KinematicsWorkspace ws(model);
    Eigen::Matrix3Xd p(3, nm);
    for (Eigen::Index f = 0; f < frames; ++f) {
      if (apply_couplers) msk::ApplyCouplers(model, q.col(f));
      msk::CalcBodyPoses(model, ws, q.col(f));
      msk::CalcMarkerPositions(model, ws, p);
      for (Eigen::Index k = 0; k < nm; ++k)
        for (int i = 0; i < 3; ++i) o[(f * nm + k) * 3 + i] = p(i, k);
    }
  }
  return out;
}

py::array_t<double> BodyTransforms(const msk::Model& model, const Array& q_in, bool apply_couplers) {
  Eigen::MatrixXd q = Poses(model, q_in);
  const Eigen::Index frames = q.cols(), nb = model.num_bodies();
  py::array_t<double> out({frames, nb, Eigen::Index{4}, Eigen::Index{4}});
  double* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    msk::KinematicsWorkspace ws(model);
    for (Eigen::Index f = 0; f < frames; ++f) {
      if (apply_couplers) msk::ApplyCouplers(model, q.col(f));
      msk::CalcBodyPoses(model, ws, q.col(f));
      for (Eigen::Index b = 0; b < nb; ++b) {
        const Eigen::Matrix4d X = ws.X_GB[static_cast<size_t>(b)].matrix();
        for (int i = 0; i < 4; ++i)
          for (int j = 0; j < 4; ++j) o[((f * nb + b) * 4 + i) * 4 + j] = X(i, j);
      }
    }
  }
  return out;
}

// The muscles' paths about chosen coordinates with the workspace the evaluations share: warm
// search hints and sized buffers from one call to the next, as the C++ benchmark keeps them.
// Holds the model (shared) so that the paths it points into stay alive.
class MuscleGeometry {
 public:
  MuscleGeometry(std::shared_ptr<msk::Model> model, const std::optional<std::vector<std::string>>& coordinates,
                 const std::optional<std::vector<std::string>>& muscles, const std::string& paths_convention)
      : model_(std::move(model)), coords_(CoordinateList(*model_, coordinates)), ws_(*model_, msk::ParsePathConvention(paths_convention)) {
    if (muscles)
      for (const std::string& n : *muscles) paths_.push_back(&model_->muscles[static_cast<size_t>(model_->GetMuscle(n))].path);
    else
      for (const msk::Muscle& mu : model_->muscles) paths_.push_back(&mu.path);
    l_.resize(static_cast<Eigen::Index>(paths_.size()));
    r_.resize(static_cast<Eigen::Index>(paths_.size()), static_cast<Eigen::Index>(coords_.size()));
  }

  py::tuple Calc(const Array& q_in) {
    Eigen::MatrixXd q = Poses(*model_, q_in);
    const Eigen::Index frames = q.cols(), np = l_.size(), nc = r_.cols();
    py::array_t<double> lengths({frames, np}), arms({frames, np, nc});
    double* L = lengths.mutable_data();
    double* R = arms.mutable_data();
    {
      py::gil_scoped_release release;
      for (Eigen::Index f = 0; f < frames; ++f) {
        msk::ApplyCouplers(*model_, q.col(f));
        msk::CalcLengthsAndMomentArms(*model_, paths_, q.col(f), coords_, ws_, l_, r_);
        for (Eigen::Index k = 0; k < np; ++k) {
          L[f * np + k] = l_[k];
          for (Eigen::Index c = 0; c < nc; ++c) R[(f * np + k) * nc + c] = r_(k, c);
        }
      }
    }
    return py::make_tuple(lengths, arms);
  }

 private:
  std::shared_ptr<msk::Model> model_;
  std::vector<int> coords_;
  std::vector<const msk::PathDescription*> paths_;
  msk::PathWorkspace ws_;
  Eigen::VectorXd l_;
  Eigen::MatrixXd r_;
};

}  // namespace

void BindModel(py::module_& m) {
  py::class_<msk::Coordinate>(m, "Coordinate", "One generalized coordinate of a model (rad or m).")
      .def_readonly("name", &msk::Coordinate::name)
      .def_property_readonly("motion_type", [](const msk::Coordinate& c) { return std::string(msk::to_string(c.motion_type)); },
                             "OpenSim's name: 'Rotational', 'Translational' or 'Coupled'")
      .def_readonly("default_value", &msk::Coordinate::default_value)
      .def_property_readonly("range", [](const msk::Coordinate& c) { return py::make_tuple(c.range_min, c.range_max); })
      .def_readonly("locked", &msk::Coordinate::locked)
      .def_readonly("clamped", &msk::Coordinate::clamped)
      .def_property_readonly("coupled", [](const msk::Coordinate& c) { return c.coupler >= 0; }, "Whether a coupler constraint derives it.")
      .def("__repr__", [](const msk::Coordinate& c) { return "<msk.Coordinate '" + c.name + "' " + msk::to_string(c.motion_type) + ">"; });

  py::class_<msk::Model, std::shared_ptr<msk::Model>>(m, "Model", "An OpenSim model (.osim), read once and not changed afterwards.")
      .def_static(
          "load", [](const std::string& path) { return std::make_shared<msk::Model>(msk::ReadOsim(path)); }, py::arg("path"),
          "Reads an OpenSim 4.x (or 3.x) .osim file; msk.ParseError names the file and line of what is wrong.")
      .def("write", &msk::WriteOsim, py::arg("path"), "Writes the model as an OpenSim 4.x document (atomically).")
      .def(
          "info", [](const msk::Model& model, const std::string& source) { return msk::FormatModelSummary(model, source); }, py::arg("source") = "",
          "The report `msk-model info` prints: coordinates, bodies, muscles, markers, what the reader skipped.")
      .def_readonly("name", &msk::Model::name)
      .def_readonly("warnings", &msk::Model::warnings, "Elements the reader skipped.")
      .def_property_readonly("num_coordinates", &msk::Model::num_coordinates)
      .def_property_readonly("coordinates", [](const msk::Model& model) { return model.coordinates; })
      .def_property_readonly("coordinate_names",
                             [](const msk::Model& model) { return Names(model.coordinates); })
      .def_property_readonly("independent_coordinates",
                             [](const msk::Model& model) {
                               std::vector<std::string> n;
                               for (int c : model.IndependentCoordinates()) n.push_back(model.coordinates[static_cast<size_t>(c)].name);
                               return n;
                             },
                             "Coordinates neither locked nor coupler-dependent: what IK solves and moment arms are taken about by default.")
      .def_property_readonly("body_names",
                             [](const msk::Model& model) { return Names(model.bodies); },
                             "Ground first, then the bodies in the order body_transforms returns them.")
      .def_property_readonly("muscle_names",
                             [](const msk::Model& model) { return Names(model.muscles); })
      .def_property_readonly("marker_names",
                             [](const msk::Model& model) { return Names(model.markers); })
      .def("default_coordinates", &msk::Model::DefaultCoordinates, "Every coordinate at its default, couplers applied (rad, m).")
      .def(
          "coordinates_from",
          [](const msk::Model& model, const msk::Table& table) { return Eigen::MatrixXd(msk::CoordinatesFromTable(model, table).transpose()); },
          py::arg("table"),
          "Poses (frames × coordinates, rad and m) from a motion Table: columns matched by name or OpenSim 4 path, degrees converted, "
          "absent coordinates at their default, couplers applied.")
      .def(
          "table_from",
          [](const msk::Model& model, const Eigen::VectorXd& time, const Eigen::MatrixXd& q, bool in_degrees) {
            return msk::TableFromCoordinates(model, time, q.transpose(), in_degrees);
          },
          py::arg("time"), py::arg("poses"), py::arg("in_degrees") = true, "A motion Table (.mot layout) from time and poses (frames × coordinates).")
      .def("__repr__", [](const msk::Model& model) {
        return "<msk.Model '" + model.name + "': " + std::to_string(model.num_coordinates()) + " coordinates, " +
               std::to_string(model.muscles.size()) + " muscles, " + std::to_string(model.markers.size()) + " markers>";
      });

  m.def("marker_positions", &MarkerPositions, py::arg("model"), py::arg("poses"), py::arg("apply_couplers") = true,
        "Model markers in ground at each pose: frames × markers × 3, m (Model.marker_names order).");
  m.def("body_transforms", &BodyTransforms, py::arg("model"), py::arg("poses"), py::arg("apply_couplers") = true,
        "Each body's pose in ground at each pose: frames × bodies × 4 × 4 homogeneous transforms (Model.body_names order, ground first).");
  py::class_<MuscleGeometry>(m, "MuscleGeometry",
                             "Lengths and moment arms of chosen muscles about chosen coordinates, keeping its workspace between calls "
                             "(what a loop over single poses wants; lengths_and_moment_arms makes one per call).")
      .def(py::init<std::shared_ptr<msk::Model>, const std::optional<std::vector<std::string>>&, const std::optional<std::vector<std::string>>&,
                    const std::string&>(),
           py::arg("model"), py::arg("coordinates") = py::none(), py::arg("muscles") = py::none(), py::arg("paths") = "opensim")
      .def("lengths_and_moment_arms", &MuscleGeometry::Calc, py::arg("poses"), "As msk.lengths_and_moment_arms, for this object's muscles and coordinates.");
  m.def(
      "lengths_and_moment_arms",
      [](std::shared_ptr<msk::Model> model, const Array& q, const std::optional<std::vector<std::string>>& coordinates,
         const std::optional<std::vector<std::string>>& muscles, const std::string& paths) { return MuscleGeometry(std::move(model), coordinates, muscles, paths).Calc(q); },
      py::arg("model"), py::arg("poses"), py::arg("coordinates") = py::none(), py::arg("muscles") = py::none(), py::arg("paths") = "opensim",
        "Muscle-tendon lengths (frames × muscles, m) and moment arms −dL/dq (frames × muscles × coordinates, m) — analytic where no wrap is "
        "active, central differences elsewhere (docs/moment_arms.md). coordinates: default the independent ones; paths: 'opensim' (the "
        "lengths OpenSim 4.6 reports), 'opensim-path' or 'shortest'. Couplers are applied to each pose first.");
}

}  // namespace bindings
