// Tables and OpenSim's data files: msk.Table (.sto/.mot) and msk.MarkerTable (.trc), their
// arrays as NumPy (frames × columns, copied in and out: a Table owns its data).

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <stdexcept>
#include <string>

#include "msk_bindings.hpp"
#include "msk/core/table.hpp"
#include "msk/io/storage_file.hpp"
#include "msk/io/trc_file.hpp"

namespace bindings {
namespace {

msk::Table MakeTable(std::vector<std::string> labels, const Eigen::VectorXd& time, const Eigen::MatrixXd& values, std::string name,
                     bool in_degrees) {
  if (values.rows() != time.size() || values.cols() != static_cast<Eigen::Index>(labels.size()))
    throw std::invalid_argument("Table: values is " + std::to_string(values.rows()) + " x " + std::to_string(values.cols()) + ", expected frames (" +
                                std::to_string(time.size()) + ") x labels (" + std::to_string(labels.size()) + ")");
  msk::Table t;
  t.name = std::move(name);
  t.labels = std::move(labels);
  t.time = time;
  t.values = values;
  t.in_degrees = in_degrees;
  return t;
}

// A setter may rename or replace values, not change a table's shape (its readers and writers
// index one by the other): a ValueError naming both sizes otherwise.
void Same(size_t n, Eigen::Index expected, const char* what, const char* of) {
  if (static_cast<Eigen::Index>(n) != expected)
    throw std::invalid_argument(std::string(what) + " has " + std::to_string(n) + " entries; the table has " + std::to_string(expected) + " " + of);
}

}  // namespace

void BindTables(py::module_& m) {
  py::class_<msk::Table>(m, "Table", "A time series as OpenSim stores it (.sto, .mot): time, named columns, header metadata.")
      .def(py::init(&MakeTable), py::arg("labels"), py::arg("time"), py::arg("values"), py::arg("name") = "", py::arg("in_degrees") = false,
           "A table from column labels, a time vector (frames) and values (frames × labels).")
      .def_readwrite("name", &msk::Table::name, "The first header line (e.g. 'Coordinates').")
      .def_property(
          "labels", [](const msk::Table& t) { return t.labels; },
          [](msk::Table& t, const std::vector<std::string>& v) {
            Same(v.size(), t.values.cols(), "labels", "columns of values");
            t.labels = v;
          },
          "Column labels, time excluded (as many as the columns; a Table of another shape is a new Table).")
      .def_readwrite("in_degrees", &msk::Table::in_degrees, "Whether the file's angles are in degrees (no reader converts).")
      .def_readwrite("metadata", &msk::Table::metadata, "key=value header lines other than nRows, nColumns and inDegrees.")
      .def_property(
          "time", [](const msk::Table& t) { return Eigen::VectorXd(t.time); },
          [](msk::Table& t, const Eigen::VectorXd& v) {
            Same(v.size(), t.values.rows(), "time", "rows of values");
            t.time = v;
          },
          "Time of each frame, s (a copy).")
      .def_property(
          "values", [](const msk::Table& t) { return Eigen::MatrixXd(t.values); },
          [](msk::Table& t, const Eigen::MatrixXd& v) { t.values = Shaped(v, t.time.size(), static_cast<Eigen::Index>(t.labels.size()), "values"); },
          "Frames × columns (a copy).")
      .def_property_readonly("num_frames", &msk::Table::num_frames)
      .def("column", [](const msk::Table& t, const std::string& label) { return Eigen::VectorXd(t.values.col(t.GetColumn(label))); },
           py::arg("label"), "One column's values by label (ValueError listing the labels when absent).")
      .def("__repr__", [](const msk::Table& t) {
        return "<msk.Table '" + t.name + "': " + std::to_string(t.num_frames()) + " frames x " + std::to_string(t.num_columns()) + " columns>";
      });

  m.def("read_sto", &msk::ReadStorage, py::arg("path"), "Reads an OpenSim Storage or Motion file (.sto, .mot) into a Table.");
  m.def("read_mot", &msk::ReadStorage, py::arg("path"), "Reads an OpenSim Motion file (.mot); the same reader as read_sto.");
  m.def(
      "write_sto", [](const std::string& path, const msk::Table& t, int digits) { msk::WriteStorage(path, t, digits); }, py::arg("path"),
      py::arg("table"), py::arg("significant_digits") = 17,
      "Writes a Table as an OpenSim Storage file, atomically (all of it or nothing); 17 digits round-trip every double.");

  py::class_<msk::MarkerTable>(m, "MarkerTable", "Marker trajectories of a .trc file: positions in the file's unit, NaN where missing.")
      .def_property(
          "marker_names", [](const msk::MarkerTable& t) { return t.marker_names; },
          [](msk::MarkerTable& t, const std::vector<std::string>& v) {
            Same(3 * v.size(), t.positions.cols(), "marker_names (three columns each)", "columns of positions");
            t.marker_names = v;
          })
      .def_readwrite("data_rate", &msk::MarkerTable::data_rate, "Hz")
      .def_property(
          "time", [](const msk::MarkerTable& t) { return Eigen::VectorXd(t.time); },
          [](msk::MarkerTable& t, const Eigen::VectorXd& v) {
            Same(v.size(), t.positions.rows(), "time", "rows of positions");
            t.time = v;
          },
          "s (a copy)")
      .def_property(
          "positions", [](const msk::MarkerTable& t) { return Eigen::MatrixXd(t.positions); },
          [](msk::MarkerTable& t, const Eigen::MatrixXd& v) {
            t.positions = Shaped(v, t.time.size(), 3 * static_cast<Eigen::Index>(t.marker_names.size()), "positions");
          },
          "Frames × (3 · markers), marker k in columns 3k..3k+2 (a copy).")
      .def_property(
          "units", [](const msk::MarkerTable& t) { return std::string(msk::to_string(t.units)); },
          [](msk::MarkerTable& t, const std::string& u) { t.units = msk::ParseLengthUnit(u); }, "'mm', 'cm' or 'm' (setting it relabels, see convert_units).")
      .def_property_readonly("num_frames", &msk::MarkerTable::num_frames)
      .def(
          "marker", [](const msk::MarkerTable& t, const std::string& name) {
            const int k = t.FindMarker(name);
            if (k < 0) throw std::invalid_argument("no marker '" + name + "' in the table");
            return Eigen::MatrixXd(t.positions.middleCols(3 * k, 3));
          },
          py::arg("name"), "One marker's positions, frames × 3.")
      .def(
          "convert_units", [](msk::MarkerTable& t, const std::string& to) { t.ConvertUnits(msk::ParseLengthUnit(to)); }, py::arg("to"),
          "Rescales the positions to 'mm', 'cm' or 'm'.")
      .def("__repr__", [](const msk::MarkerTable& t) {
        return "<msk.MarkerTable: " + std::to_string(t.num_frames()) + " frames x " + std::to_string(t.num_markers()) + " markers, " +
               msk::to_string(t.units) + ">";
      });
  m.def("read_trc", &msk::ReadTrc, py::arg("path"), "Reads a .trc marker file.");
  m.def(
      "write_trc", [](const std::string& path, const msk::MarkerTable& t, int digits) { msk::WriteTrc(path, t, digits); }, py::arg("path"),
      py::arg("markers"), py::arg("significant_digits") = 17, "Writes a .trc marker file atomically.");
}

}  // namespace bindings
