#include "phri/io/phrip_model_file.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "phri/core/error.hpp"

namespace phri {
namespace {

using nlohmann::json;

json MatrixJson(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    json row = json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(row);
  }
  return rows;
}

Eigen::MatrixXd JsonMatrix(const json& j, const std::string& path, const std::string& what, Eigen::Index cols) {
  if (!j.is_array() || j.empty()) throw ParseError(path, what + " must be a non-empty array of rows");
  if (j.size() > 1000000) throw ParseError(path, what + " has " + std::to_string(j.size()) + " rows; at most 1e6 are read");
  Eigen::MatrixXd m(static_cast<Eigen::Index>(j.size()), cols);
  for (size_t r = 0; r < j.size(); ++r) {
    if (!j[r].is_array() || static_cast<Eigen::Index>(j[r].size()) != cols)
      throw ParseError(path, what + ", row " + std::to_string(r) + ": needs " + std::to_string(cols) + " numbers");
    for (Eigen::Index c = 0; c < cols; ++c) {
      const double v = j[r][static_cast<size_t>(c)].get<double>();
      if (!(std::abs(v) <= 1e9)) throw ParseError(path, what + ", row " + std::to_string(r) + ": " + std::to_string(v) + " is not a finite value within ±1e9");
      m(static_cast<Eigen::Index>(r), c) = v;
    }
  }
  if (m.rows() < 2) throw ParseError(path, what + " needs at least 2 samples");
  return m;
}

}  // namespace

void WritePhripModel(std::ostream& out, const PhripModelFile& m) {
  const DmpParameters& p = m.options.dmp;
  json j;
  j["format"] = "phrip-model";
  j["version"] = 1;
  j["options"] = {{"alpha", p.alpha},
                  {"basis", p.num_basis},
                  {"width", p.width},
                  {"rate", p.rate},
                  {"K", p.K},
                  {"learner", m.options.learner == DmpLearner::kLaiRatio ? "lai" : "lstsq"},
                  {"force_samples", m.options.force_samples},
                  {"ridge", m.options.ridge},
                  {"rollout_samples", m.options.rollout_samples}};
  if (p.tau) j["options"]["tau"] = *p.tau;
  if (p.D) j["options"]["D"] = *p.D;
  j["position_labels"] = m.position_labels;
  j["force_labels"] = m.force_labels;
  j["force_variance"] = m.force_variance;
  j["trajectory_variance"] = m.trajectory_variance;
  j["reference"] = MatrixJson(m.reference);
  json demos = json::array();
  for (size_t k = 0; k < m.demonstrations.size(); ++k)
    demos.push_back({{"name", k < m.demonstration_names.size() ? m.demonstration_names[k] : std::to_string(k)},
                     {"positions", MatrixJson(m.demonstrations[k].positions)},
                     {"forces", MatrixJson(m.demonstrations[k].forces)}});
  j["demonstrations"] = demos;
  out << j.dump() << "\n";
}

PhripModelFile ReadPhripModel(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw ParseError(path, "cannot open the pHRIP model");
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string text = ss.str();
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    int line = 1, col = 1;
    for (std::size_t i = 0; i < e.byte && i < text.size(); ++i) text[i] == '\n' ? (++line, col = 1) : ++col;
    throw ParseError(path, line, col, std::string("not valid JSON: ") + e.what());
  } catch (const json::exception& e) {  // e.g. a number too large for a double
    throw ParseError(path, std::string("not valid JSON: ") + e.what());
  }
  PhripModelFile m;
  try {
    if (j.value("format", "") != "phrip-model") throw ParseError(path, "not a pHRIP model (\"format\" is not \"phrip-model\")");
    if (j.value("version", 0) != 1) throw ParseError(path, "unsupported pHRIP model version (this reader knows 1)");
    for (const char* key : {"options", "position_labels", "force_labels", "reference", "demonstrations"})
      if (!j.contains(key)) throw ParseError(path, std::string("missing \"") + key + "\"");
    const json& o = j.at("options");
    DmpParameters& p = m.options.dmp;
    p.alpha = o.value("alpha", p.alpha);
    p.num_basis = o.value("basis", p.num_basis);
    p.width = o.value("width", p.width);
    p.rate = o.value("rate", p.rate);
    p.K = o.value("K", p.K);
    if (o.contains("tau")) p.tau = o.at("tau").get<double>();
    if (o.contains("D")) p.D = o.at("D").get<double>();
    const std::string learner = o.value("learner", "lstsq");
    if (learner != "lai" && learner != "lstsq") throw ParseError(path, "options.learner must be lai or lstsq, not '" + learner + "'");
    m.options.learner = learner == "lai" ? DmpLearner::kLaiRatio : DmpLearner::kLeastSquares;
    m.options.force_samples = o.value("force_samples", m.options.force_samples);
    m.options.ridge = o.value("ridge", m.options.ridge);
    m.options.rollout_samples = o.value("rollout_samples", m.options.rollout_samples);
    // Every option checked before it reaches the DMP or the Gaussian (a zero phase decay or
    // width divides by zero; a million basis functions asks for gigabytes).
    auto in_range = [&](const char* key, double v, double lo, double hi) {
      if (!(v >= lo && v <= hi))
        throw ParseError(path, std::string("options.") + key + " is " + std::to_string(v) + "; expected a value in [" + std::to_string(lo) + ", " +
                                   std::to_string(hi) + "]");
    };
    in_range("alpha", p.alpha, 1e-6, 1e3);
    in_range("basis", p.num_basis, 1, 1000);
    in_range("width", p.width, 1e-6, 1e3);
    in_range("rate", p.rate, 1e-3, 1e5);
    in_range("K", p.K, 1e-6, 1e6);
    if (p.tau) in_range("tau", *p.tau, 1e-6, 1e4);
    if (p.D) in_range("D", *p.D, 0, 1e6);
    in_range("force_samples", m.options.force_samples, 1, 100000);
    in_range("ridge", m.options.ridge, 0, 1e6);
    in_range("rollout_samples", m.options.rollout_samples, 0, 1000000);
    m.position_labels = j.at("position_labels").get<std::vector<std::string>>();
    m.force_labels = j.at("force_labels").get<std::vector<std::string>>();
    m.force_variance = j.value("force_variance", m.force_variance);
    m.trajectory_variance = j.value("trajectory_variance", m.trajectory_variance);
    if (!(m.force_variance > 0 && m.force_variance < 1e12) || !(m.trajectory_variance > 0 && m.trajectory_variance < 1e12))
      throw ParseError(path, "observation variances must be positive and finite");
    const auto n = static_cast<Eigen::Index>(m.position_labels.size()), d = static_cast<Eigen::Index>(m.force_labels.size());
    if (n == 0 || d == 0) throw ParseError(path, "needs at least one position and one force label");
    m.reference = JsonMatrix(j.at("reference"), path, "reference", n);
    for (const json& demo : j.at("demonstrations")) {
      const std::string name = demo.value("name", std::to_string(m.demonstrations.size()));
      if (!demo.contains("positions") || !demo.contains("forces")) throw ParseError(path, "demonstration '" + name + "' needs positions and forces");
      m.demonstration_names.push_back(name);
      m.demonstrations.push_back({JsonMatrix(demo.at("positions"), path, "demonstration '" + name + "' positions", n),
                                  JsonMatrix(demo.at("forces"), path, "demonstration '" + name + "' forces", d)});
    }
    if (m.demonstrations.size() < 2) throw ParseError(path, "needs at least 2 demonstrations");
  } catch (const json::exception& e) {
    throw ParseError(path, std::string("malformed pHRIP model: ") + e.what());
  }
  return m;
}

}  // namespace phri
