// phri-assess fitts: per-participant Fitts' law fits (thesis Table 4.1) and per-I_d t-tests (Table 4.2).

#include <cmath>
#include <map>

#include "commands.hpp"
#include "msk/core/error.hpp"
#include "msk/io/csv_file.hpp"
#include "phri/assess/fitts_law.hpp"

namespace phri_assess {
namespace {

int Column(const msk::CsvTable& t, const std::string& name, const std::string& file) {
  const int c = t.FindColumn(name);
  if (c < 0) throw msk::ParseError(file, 1, 0, "no column '" + name + "'");
  return c;
}

}  // namespace

std::string RunFitts(const Inputs& in) {
  const msk::CsvTable t = msk::ReadCsv(in.trials);
  const int cp = Column(t, "participant", in.trials), cd = Column(t, "D", in.trials), cw = Column(t, "W", in.trials);
  const int cmt = t.FindColumn("movement_time");
  int cs = -1, ce = -1;
  if (cmt < 0) {
    cs = Column(t, "start_time", in.trials);
    ce = Column(t, "end_time", in.trials);
  }
  std::map<int, std::pair<std::vector<double>, std::vector<double>>> by;
  for (Eigen::Index r = 0; r < t.values.rows(); ++r) {
    const double mt = cmt >= 0 ? t.values(r, cmt) : t.values(r, ce) - t.values(r, cs);
    if (!(mt > 0)) throw msk::ParseError(in.trials, static_cast<int>(r) + 2, 0, "movement time must be positive");
    const double participant = t.values(r, cp);
    if (!(participant == std::floor(participant) && std::abs(participant) <= 1e9))
      throw msk::ParseError(in.trials, static_cast<int>(r) + 2, 0, "participant must be an integer id");
    auto& v = by[static_cast<int>(participant)];
    try {
      v.first.push_back(phri::IndexOfDifficulty(t.values(r, cd), t.values(r, cw)));
    } catch (const std::invalid_argument& e) {
      throw msk::ParseError(in.trials, static_cast<int>(r) + 2, 0, e.what());
    }
    v.second.push_back(mt);
  }
  std::vector<std::vector<double>> fit_rows, test_rows;
  for (const auto& [p, v] : by) {
    const Eigen::Map<const Eigen::VectorXd> x(v.first.data(), static_cast<Eigen::Index>(v.first.size()));
    const Eigen::Map<const Eigen::VectorXd> y(v.second.data(), static_cast<Eigen::Index>(v.second.size()));
    const phri::FittsFit f = phri::FitFittsLaw(x, y);
    fit_rows.push_back({double(p), f.a, f.b, f.r2, f.p_slope, f.stderr_b, double(f.n)});
    for (const auto& c : phri::TestFittsConditions(f, x, y))
      test_rows.push_back({double(p), c.index_of_difficulty, c.predicted, c.observed_mean, c.test.t, c.test.p, double(c.test.n)});
  }
  msk::WriteCsv(in.output + "_fit.csv", msk::CsvTableFromRows({"participant", "a", "b", "r2", "p_slope", "stderr_b", "n"}, fit_rows));
  msk::WriteCsv(in.output + "_ttest.csv", msk::CsvTableFromRows({"participant", "index_of_difficulty", "predicted", "observed_mean", "t", "p", "n"}, test_rows));
  return std::to_string(fit_rows.size()) + " participants; wrote " + in.output + "_fit.csv and " + in.output + "_ttest.csv";
}

}  // namespace phri_assess
