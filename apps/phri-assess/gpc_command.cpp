// phri-assess gpc: Gaussian process classification (Laplace, one-vs-rest; thesis §2.2.4.4).

#include <cmath>
#include <vector>

#include "base/core/error.hpp"
#include "base/io/csv_file.hpp"
#include "commands.hpp"
#include "phri/gauss/gp_classification.hpp"

namespace phri_assess {
namespace {

// The kernel: as given, or the pair of a log-spaced grid (σ_f² 0.1–100, ℓ over the inputs'
// spread / 30 to × 3) with the largest sum of the one-vs-rest models' Laplace log marginal
// likelihoods.
phri::ClassifierKernel ChooseKernel(const Eigen::MatrixXd& X, const Eigen::VectorXi& labels, int classes, const Inputs& in, double& lml) {
  if (in.signal_variance > 0 && in.length_scale > 0) {
    lml = std::nan("");
    return {in.signal_variance, in.length_scale};
  }
  const double spread = std::max(1e-9, (X.colwise().maxCoeff() - X.colwise().minCoeff()).norm());
  phri::ClassifierKernel best;
  lml = -INFINITY;
  // A value given is the grid's only one along its axis.
  const std::vector<double> signals = in.signal_variance > 0 ? std::vector<double>{in.signal_variance} : std::vector<double>{0.1, 1.0, 10.0, 100.0};
  std::vector<double> lengths;
  for (int j = 0; j <= 8; ++j) lengths.push_back(spread / 30 * std::pow(90.0, j / 8.0));
  if (in.length_scale > 0) lengths = {in.length_scale};
  for (double s : signals)
    for (double l : lengths) {
      const phri::ClassifierKernel k{s, l};
      double sum = 0;
      for (int c = 0; c < classes; ++c) {
        const Eigen::VectorXi y = (labels.array() == c).cast<int>();
        sum += phri::BinaryGpClassifier(X, y, k).log_marginal_likelihood();
        if (classes == 2) break;  // one model says it all
      }
      if (sum > lml) lml = sum, best = k;
    }
  return best;
}

}  // namespace

std::string RunGpc(const Inputs& in) {
  const base::CsvTable t = base::ReadCsv(in.train), q = base::ReadCsv(in.predict);
  const Eigen::Index d = t.values.cols() - 1;
  if (d < 1) throw base::ParseError(in.train, "needs at least one input column and the class label (last column)");
  if (q.values.cols() != d) throw base::ParseError(in.predict, "needs " + std::to_string(d) + " input columns like the training data");
  const Eigen::MatrixXd X = t.values.leftCols(d);
  Eigen::VectorXi labels(X.rows());
  int classes = 0;
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    const double v = t.values(i, d);
    if (!(v >= 0) || v != std::floor(v) || v > 1000)
      throw base::ParseError(in.train, static_cast<int>(i) + 2, 0, "class label " + std::to_string(v) + " is not an integer 0, 1, …");
    labels[i] = static_cast<int>(v);
    classes = std::max(classes, labels[i] + 1);
  }
  for (int c = 0; c < classes; ++c)
    if (!(labels.array() == c).any()) throw base::ParseError(in.train, "class " + std::to_string(c) + " has no training rows (labels are 0 … C−1)");
  if (classes < 2) throw base::ParseError(in.train, "needs at least two classes");
  double lml = 0;
  const phri::ClassifierKernel k = ChooseKernel(X, labels, classes, in, lml);
  const phri::GpClassifier gpc(X, labels, k);
  const Eigen::MatrixXd P = in.method == "softmax" ? gpc.ProbabilitySoftmax(q.values) : gpc.ProbabilityOneVsRest(q.values);
  base::CsvTable out;
  out.labels = q.labels;
  for (int c = 0; c < classes; ++c) out.labels.push_back("p" + std::to_string(c));
  out.labels.push_back("class");
  out.values.resize(q.values.rows(), d + classes + 1);
  out.values.leftCols(d) = q.values;
  out.values.middleCols(d, classes) = P;
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    Eigen::Index c = 0;
    P.row(i).maxCoeff(&c);
    out.values(i, d + classes) = static_cast<double>(c);
  }
  base::WriteCsv(in.output, out);
  return std::to_string(classes) + " classes, " + std::to_string(X.rows()) + " training rows; signal variance " + std::to_string(k.signal_variance) +
         ", length scale " + std::to_string(k.length_scale) + (std::isnan(lml) ? " (given)" : " (largest Laplace evidence " + std::to_string(lml) + ")") +
         "; " + in.method + " probabilities";
}

}  // namespace phri_assess
