// phri-assess gp: Gaussian process regression (SE + white noise) or a Bayesian committee machine.

#include "commands.hpp"
#include "msk/core/error.hpp"
#include "msk/io/csv_file.hpp"
#include "phri/gauss/committee_machine.hpp"
#include "phri/gauss/gp_regression.hpp"

namespace phri_assess {

std::string RunGp(const Inputs& in) {
  const msk::CsvTable t = msk::ReadCsv(in.train), q = msk::ReadCsv(in.predict);
  const Eigen::Index d = t.values.cols() - 1;
  if (d < 1) throw msk::ParseError(in.train, "needs at least one input column and the in.output");
  if (q.values.cols() != d) throw msk::ParseError(in.predict, "needs " + std::to_string(d) + " input columns like the training data");
  const Eigen::MatrixXd X = t.values.leftCols(d), Xs = q.values;
  const Eigen::VectorXd y = t.values.col(d);
  const phri::GaussianProcess full = phri::FitGaussianProcess(X, y, phri::SeKernel{1.0, 1.0, 0.1}, {}, in.restarts);
  const phri::SeKernel k = full.kernel();
  const phri::GpPrediction p = in.members > 1 ? phri::CommitteeMachine::Split(X, y, in.members, k).Predict(Xs) : full.Predict(Xs);
  std::vector<std::string> labels = q.labels;
  labels.insert(labels.end(), {"mean", "std", "latent_std"});
  msk::CsvTable out;
  out.labels = labels;
  out.values.resize(Xs.rows(), d + 3);
  out.values.leftCols(d) = Xs;
  out.values.col(d) = p.mean;
  out.values.col(d + 1) = (p.variance.array() + k.noise_variance).sqrt();
  out.values.col(d + 2) = p.variance.cwiseSqrt();
  msk::WriteCsv(in.output, out);
  return "signal variance " + std::to_string(k.signal_variance) + ", length scale " + std::to_string(k.length_scale) + ", noise variance " +
            std::to_string(k.noise_variance) + ", log marginal likelihood " + std::to_string(full.log_marginal_likelihood()) +
            (in.members > 1 ? "; committee of " + std::to_string(in.members) : "");
}

}  // namespace phri_assess
