// msk-emg stats: one-way ANOVA over named columns and Pearson/Spearman correlations of column
// pairs, written as rows of (test, quantity, value) like SciPy's reference table.

#include <cstdio>

#include "commands.hpp"
#include "msk/core/error.hpp"
#include "msk/emg/statistics.hpp"
#include "msk/io/atomic_file.hpp"
#include "msk/io/csv_file.hpp"

namespace msk_emg {

std::string RunStats(const Inputs& in) {
  const msk::CsvTable t = msk::ReadCsv(in.input);
  auto column = [&](const std::string& name) {
    const int c = t.FindColumn(name);
    if (c < 0) throw msk::ParseError(in.input, 1, 0, "no column '" + name + "'");
    return Eigen::VectorXd(t.values.col(c));
  };
  struct Row {
    std::string test, quantity;
    double value;
  };
  std::vector<Row> rows;
  if (!in.anova.empty()) {
    std::vector<Eigen::VectorXd> groups;
    std::string args;
    for (const auto& g : in.anova) {
      groups.push_back(column(g));
      args += (args.empty() ? "" : ",") + g;
    }
    const msk::Anova a = msk::OneWayAnova(groups);
    const std::string test = "f_oneway(" + args + ")";
    rows.push_back({test, "F", a.F});
    rows.push_back({test, "p", a.p});
    rows.push_back({test, "df_between", double(a.df_between)});
    rows.push_back({test, "df_within", double(a.df_within)});
  }
  for (const auto& pair : in.correlate) {
    const auto colon = pair.find(':');
    if (colon == std::string::npos) throw std::invalid_argument("--correlate takes x:y pairs, got '" + pair + "'");
    const std::string x = pair.substr(0, colon), y = pair.substr(colon + 1);
    const msk::Correlation p = msk::Pearson(column(x), column(y)), s = msk::Spearman(column(x), column(y));
    rows.push_back({"pearsonr(" + x + "," + y + ")", "r", p.r});
    rows.push_back({"pearsonr(" + x + "," + y + ")", "p", p.p});
    rows.push_back({"spearmanr(" + x + "," + y + ")", "rho", s.r});
    rows.push_back({"spearmanr(" + x + "," + y + ")", "p", s.p});
  }
  if (rows.empty()) throw std::invalid_argument("nothing to compute: give --anova and/or --correlate");
  msk::WriteFileAtomically(in.output, [&](std::ostream& o) {
    o << "test,quantity,value\n";
    char buf[64];
    for (const Row& r : rows) {
      std::snprintf(buf, sizeof buf, "%.17g", r.value);
      o << '"' << r.test << "\"," << r.quantity << ',' << buf << '\n';
    }
  });
  return std::to_string(rows.size()) + " results written to " + in.output;
}

}  // namespace msk_emg
