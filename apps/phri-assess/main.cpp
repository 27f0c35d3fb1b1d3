// phri-assess: task-centric assessment (docs/requirements.md §10): Fitts' law over a table of trials, Gaussian
// process regression / Bayesian committee machine predictions, and LWSS scores of paths.

#include <cmath>
#include <map>

#include "cli/tool.hpp"
#include "msk/core/error.hpp"
#include "msk/io/csv_file.hpp"
#include "phri/assess/fitts_law.hpp"
#include "phri/assess/lwss.hpp"
#include "phri/gauss/committee_machine.hpp"
#include "phri/gauss/gp_regression.hpp"
#include "phri/io/matrix_csv.hpp"

namespace {

int Column(const msk::CsvTable& t, const std::string& name, const std::string& file) {
  const int c = t.FindColumn(name);
  if (c < 0) throw msk::ParseError(file, 1, 0, "no column '" + name + "'");
  return c;
}

msk::CsvTable Rows(const std::vector<std::string>& labels, const std::vector<std::vector<double>>& rows) {
  msk::CsvTable t;
  t.labels = labels;
  t.values.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(labels.size()));
  for (size_t r = 0; r < rows.size(); ++r)
    for (size_t c = 0; c < labels.size(); ++c) t.values(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = rows[r][c];
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  cli::Tool tool("phri-assess", "Task-centric assessment: Fitts' law, GP / committee-machine regression, LWSS path scores");
  auto& app = tool.app();
  app.require_subcommand(1);
  std::string trials, output, train, predict, model;
  std::vector<std::string> paths;
  int members = 1, restarts = 5;
  double threshold = -1;
  CLI::App* fitts = app.add_subcommand("fitts", "Per-participant Fitts' law fit and per-I_d t-tests");
  fitts->add_option("--trials", trials, "CSV: participant, D, W, and movement_time or start_time and end_time (s)")->required();
  fitts->add_option("-o,--output", output, "Output prefix: <prefix>_fit.csv and <prefix>_ttest.csv")->required();
  CLI::App* gp = app.add_subcommand("gp", "Fit a GP (SE + white noise, hyper-parameters by maximum likelihood) and predict");
  gp->add_option("--train", train, "CSV: x1..xd, y (last column the output)")->required();
  gp->add_option("--predict", predict, "CSV: x1..xd at which to predict")->required();
  gp->add_option("--members", members, "Bayesian committee machine with this many members (1: plain GP)")->capture_default_str();
  gp->add_option("--restarts", restarts, "Random restarts of the likelihood maximisation")->capture_default_str();
  gp->add_option("-o,--output", output, "CSV: inputs, mean, std (of y, noise included), latent_std")->required();
  CLI::App* lwss = app.add_subcommand("lwss", "LWSS and RMSE of test paths against a model path, and the buffer score g");
  lwss->add_option("--model", model, "Model path (headerless CSV, samples x DoF)")->required();
  lwss->add_option("--paths", paths, "Test paths (headerless CSV each)")->required()->expected(1, 10000);
  lwss->add_option("--threshold", threshold, "Outlier/novel threshold on g (reported when given)");
  lwss->add_option("-o,--output", output, "CSV: path, lwss, rmse, dtw_distance, longest_run")->required();
  return tool.Run(argc, argv, [&]() {
    if (fitts->parsed()) {
      const msk::CsvTable t = msk::ReadCsv(trials);
      const int cp = Column(t, "participant", trials), cd = Column(t, "D", trials), cw = Column(t, "W", trials);
      const int cmt = t.FindColumn("movement_time");
      int cs = -1, ce = -1;
      if (cmt < 0) {
        cs = Column(t, "start_time", trials);
        ce = Column(t, "end_time", trials);
      }
      std::map<int, std::pair<std::vector<double>, std::vector<double>>> by;
      for (Eigen::Index r = 0; r < t.values.rows(); ++r) {
        const double mt = cmt >= 0 ? t.values(r, cmt) : t.values(r, ce) - t.values(r, cs);
        if (!(mt > 0)) throw msk::ParseError(trials, static_cast<int>(r) + 2, 0, "movement time must be positive");
        const double participant = t.values(r, cp);
        if (!(participant == std::floor(participant) && std::abs(participant) <= 1e9))
          throw msk::ParseError(trials, static_cast<int>(r) + 2, 0, "participant must be an integer id");
        auto& v = by[static_cast<int>(participant)];
        try {
          v.first.push_back(phri::IndexOfDifficulty(t.values(r, cd), t.values(r, cw)));
        } catch (const std::invalid_argument& e) {
          throw msk::ParseError(trials, static_cast<int>(r) + 2, 0, e.what());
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
      msk::WriteCsv(output + "_fit.csv", Rows({"participant", "a", "b", "r2", "p_slope", "stderr_b", "n"}, fit_rows));
      msk::WriteCsv(output + "_ttest.csv", Rows({"participant", "index_of_difficulty", "predicted", "observed_mean", "t", "p", "n"}, test_rows));
      tool.Info(std::to_string(fit_rows.size()) + " participants; wrote " + output + "_fit.csv and " + output + "_ttest.csv");
    } else if (gp->parsed()) {
      const msk::CsvTable t = msk::ReadCsv(train), q = msk::ReadCsv(predict);
      const Eigen::Index d = t.values.cols() - 1;
      if (d < 1) throw msk::ParseError(train, "needs at least one input column and the output");
      if (q.values.cols() != d) throw msk::ParseError(predict, "needs " + std::to_string(d) + " input columns like the training data");
      const Eigen::MatrixXd X = t.values.leftCols(d), Xs = q.values;
      const Eigen::VectorXd y = t.values.col(d);
      const phri::GaussianProcess full = phri::FitGaussianProcess(X, y, phri::SeKernel{1.0, 1.0, 0.1}, {}, restarts);
      const phri::SeKernel k = full.kernel();
      const phri::GpPrediction p = members > 1 ? phri::CommitteeMachine::Split(X, y, members, k).Predict(Xs) : full.Predict(Xs);
      std::vector<std::string> labels = q.labels;
      labels.insert(labels.end(), {"mean", "std", "latent_std"});
      msk::CsvTable out;
      out.labels = labels;
      out.values.resize(Xs.rows(), d + 3);
      out.values.leftCols(d) = Xs;
      out.values.col(d) = p.mean;
      out.values.col(d + 1) = (p.variance.array() + k.noise_variance).sqrt();
      out.values.col(d + 2) = p.variance.cwiseSqrt();
      msk::WriteCsv(output, out);
      tool.Info("signal variance " + std::to_string(k.signal_variance) + ", length scale " + std::to_string(k.length_scale) + ", noise variance " +
                std::to_string(k.noise_variance) + ", log marginal likelihood " + std::to_string(full.log_marginal_likelihood()) +
                (members > 1 ? "; committee of " + std::to_string(members) : ""));
    } else {
      const Eigen::MatrixXd z = phri::ReadMatrixCsv(model);
      std::vector<std::vector<double>> rows;
      std::vector<Eigen::MatrixXd> buffer;
      for (size_t i = 0; i < paths.size(); ++i) {
        buffer.push_back(phri::ReadMatrixCsv(paths[i]));
        if (buffer.back().cols() != z.cols()) throw msk::ParseError(paths[i], "has another number of columns than the model " + model);
        const phri::LwssScore s = phri::Lwss(buffer.back(), z);
        rows.push_back({double(i), s.lwss, s.rmse, s.dtw_distance, double(s.longest_run)});
      }
      msk::WriteCsv(output, Rows({"path", "lwss", "rmse", "dtw_distance", "longest_run"}, rows));
      const double g = phri::RmseLwssBuffer(buffer, z);
      std::string verdict;
      if (threshold >= 0) verdict = phri::ClassifyBuffer(g, threshold) == phri::PathVerdict::kOutlier ? ": outlier" : ": novel";
      tool.Info("g(W) = " + std::to_string(g) + " over " + std::to_string(paths.size()) + " paths" + verdict);
    }
    return cli::kExitOk;
  });
}
