// phri-assess fitts: per-participant Fitts' law fits (thesis Table 4.1) and per-I_d t-tests (Table 4.2),
// from a table of movements or from the trials' manifests (trial/fitts_trials.hpp).

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "base/core/error.hpp"
#include "base/io/atomic_file.hpp"
#include "base/io/csv_file.hpp"
#include "commands.hpp"
#include "phri/assess/fitts_law.hpp"
#include "trial/fitts_trials.hpp"

namespace phri_assess {
namespace {

int Column(const base::CsvTable& t, const std::string& name, const std::string& file) {
  const int c = t.FindColumn(name);
  if (c < 0) throw base::ParseError(file, 1, 0, "no column '" + name + "'");
  return c;
}

// --manifests: the same table as --trials, made from the trials themselves; participants are
// numbered in the order they first appear, and <prefix>_participants.md says who is who.
struct Movements {
  base::CsvTable table;
  std::string participants;  ///< Markdown: number → name
};

Movements TableFromManifests(const Inputs& in) {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  for (const std::string& path : in.manifests) {
    const trial::FittsTrial t = trial::ReadFittsTrial(path);
    const auto at = std::find(names.begin(), names.end(), t.participant);
    const double id = static_cast<double>(at - names.begin()) + 1;  // 1-based; a new name goes at the end
    if (at == names.end()) names.push_back(t.participant);
    rows.push_back({id, t.distance, t.width, t.start, t.end, t.movement_time()});
  }
  const base::CsvTable table = base::CsvTableFromRows({"participant", "D", "W", "start_time", "end_time", "movement_time"}, rows);
  std::ostringstream md;
  md << "| participant | name | trials |\n|---|---|---|\n";
  for (size_t k = 0; k < names.size(); ++k) {
    int n = 0;
    for (const auto& r : rows) n += r[0] == static_cast<double>(k + 1);
    md << "| " << k + 1 << " | " << names[k] << " | " << n << " |\n";
  }
  return {table, md.str()};
}

}  // namespace

std::string RunFitts(const Inputs& in) {
  const Movements from_manifests = in.manifests.empty() ? Movements{} : TableFromManifests(in);
  const std::string trials_file = in.manifests.empty() ? in.trials : in.output + "_movements.csv";
  // A row's error names the CSV line it came from, or the manifest it was made from.
  auto row_error = [&](Eigen::Index r, const std::string& what) {
    return in.manifests.empty() ? base::ParseError(in.trials, static_cast<int>(r) + 2, 0, what)
                                : base::ParseError(in.manifests[static_cast<size_t>(r)], what);
  };
  const base::CsvTable t = in.manifests.empty() ? base::ReadCsv(in.trials) : from_manifests.table;
  const int cp = Column(t, "participant", trials_file), cd = Column(t, "D", trials_file), cw = Column(t, "W", trials_file);
  const int cmt = t.FindColumn("movement_time");
  int cs = -1, ce = -1;
  if (cmt < 0) {
    cs = Column(t, "start_time", trials_file);
    ce = Column(t, "end_time", trials_file);
  }
  std::map<int, std::pair<std::vector<double>, std::vector<double>>> by;
  for (Eigen::Index r = 0; r < t.values.rows(); ++r) {
    const double mt = cmt >= 0 ? t.values(r, cmt) : t.values(r, ce) - t.values(r, cs);
    if (!(mt > 0)) throw row_error(r, "movement time must be positive");
    const double participant = t.values(r, cp);
    if (!(participant == std::floor(participant) && std::abs(participant) <= 1e9))
      throw row_error(r, "participant must be an integer id");
    auto& v = by[static_cast<int>(participant)];
    try {
      v.first.push_back(phri::IndexOfDifficulty(t.values(r, cd), t.values(r, cw)));
    } catch (const std::invalid_argument& e) {
      throw row_error(r, e.what());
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
  // All the files or none.
  base::StagedOutputs out;
  const base::CsvTable fit = base::CsvTableFromRows({"participant", "a", "b", "r2", "p_slope", "stderr_b", "n"}, fit_rows);
  const base::CsvTable test = base::CsvTableFromRows({"participant", "index_of_difficulty", "predicted", "observed_mean", "t", "p", "n"}, test_rows);
  out.Stage(in.output + "_fit.csv", [&](std::ostream& o) { base::WriteCsv(o, fit); });
  out.Stage(in.output + "_ttest.csv", [&](std::ostream& o) { base::WriteCsv(o, test); });
  if (!in.manifests.empty()) {
    out.Stage(in.output + "_movements.csv", [&](std::ostream& o) { base::WriteCsv(o, from_manifests.table); });
    out.Stage(in.output + "_participants.md", [&](std::ostream& o) { o << from_manifests.participants; });
  }
  out.Commit();
  return std::to_string(fit_rows.size()) + " participants; wrote " + in.output + "_fit.csv and " + in.output + "_ttest.csv";
}

}  // namespace phri_assess
