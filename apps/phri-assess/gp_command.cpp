// phri-assess gp: Gaussian process regression (SE + white noise) or a Bayesian committee machine.

#include "base/core/error.hpp"
#include "base/io/csv_file.hpp"
#include "commands.hpp"
#include "phri/gauss/committee_machine.hpp"
#include "phri/gauss/gp_regression.hpp"

namespace phri_assess {

std::string RunGp(const Inputs& in) {
  const base::CsvTable t = base::ReadCsv(in.train), q = base::ReadCsv(in.predict);
  const Eigen::Index d = t.values.cols() - 1;
  if (d < 1) throw base::ParseError(in.train, "needs at least one input column and the output");
  if (q.values.cols() != d) throw base::ParseError(in.predict, "needs " + std::to_string(d) + " input columns like the training data");
  const Eigen::MatrixXd X = t.values.leftCols(d), Xs = q.values;
  const Eigen::VectorXd y = t.values.col(d);
  const Eigen::Index n = X.rows();
  if (in.members > n) throw base::ParseError(in.train, std::to_string(n) + " rows cannot make " + std::to_string(in.members) + " committee members");
  // With a committee the hyper-parameters come from the first member's rows only (thesis
  // App. B: the committee exists so that nothing costs O(N³)); a plain GP fits all of them.
  const Eigen::Index first = in.members > 1 ? n / in.members : n;
  const phri::GaussianProcess fitted = phri::FitGaussianProcess(X.topRows(first), y.head(first), phri::SeKernel{1.0, 1.0, 0.1}, {}, in.restarts);
  const phri::SeKernel k = fitted.kernel();
  phri::GpPrediction p;
  if (in.members <= 1) {
    p = fitted.Predict(Xs);
  } else if (in.online) {
    // Online: the rows arrive in file order, one batch per member, each added as it comes.
    phri::CommitteeMachine bcm(k);
    for (int m = 0; m < in.members; ++m) {
      const Eigen::Index begin = n * m / in.members, end = n * (m + 1) / in.members;
      bcm.Add(X.middleRows(begin, end - begin), y.segment(begin, end - begin));
    }
    p = bcm.Predict(Xs);
  } else {
    p = phri::CommitteeMachine::Split(X, y, in.members, k).Predict(Xs);
  }
  std::vector<std::string> labels = q.labels;
  labels.insert(labels.end(), {"mean", "std", "latent_std"});
  base::CsvTable out;
  out.labels = labels;
  out.values.resize(Xs.rows(), d + 3);
  out.values.leftCols(d) = Xs;
  out.values.col(d) = p.mean;
  out.values.col(d + 1) = (p.variance.array() + k.noise_variance).sqrt();
  out.values.col(d + 2) = p.variance.cwiseSqrt();
  base::WriteCsv(in.output, out);
  return "signal variance " + std::to_string(k.signal_variance) + ", length scale " + std::to_string(k.length_scale) + ", noise variance " +
         std::to_string(k.noise_variance) + " (maximum likelihood on " + std::to_string(first) + " of " + std::to_string(n) + " rows)" +
         (in.members > 1 ? "; committee of " + std::to_string(in.members) + (in.online ? ", added online" : "") : "");
}

}  // namespace phri_assess
