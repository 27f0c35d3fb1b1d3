// GP regression and classification against scikit-learn 1.9 (tests/fixtures/assess, written by
// scripts/make_assess_fixtures.py), and the committee machine's defining properties.

#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>

#include "msk/io/csv_file.hpp"
#include "phri/gauss/committee_machine.hpp"
#include "phri/gauss/gp_classification.hpp"
#include "phri/gauss/gp_regression.hpp"
#include "support/paths.hpp"

namespace {

msk::CsvTable Fixture(const std::string& name) { return msk::ReadCsv(test::ProjectPath("tests/fixtures/assess/" + name), msk::CsvMissing::kAllowed); }

nlohmann::json Params() {
  std::ifstream f(test::ProjectPath("tests/fixtures/assess/gpr_sklearn_params.json"));
  return nlohmann::json::parse(f);
}

}  // namespace

TEST_CASE("gp regression: log marginal likelihood, its gradient, optimum and predictions equal scikit-learn's") {
  const msk::CsvTable train = Fixture("gpr_train.csv"), pred = Fixture("gpr_sklearn_predict.csv");
  const Eigen::MatrixXd X = train.values.col(0);
  const Eigen::VectorXd y = train.values.col(1);
  const nlohmann::json p = Params();
  // The formula at a fixed point.
  const phri::SeKernel fixed{p["fixed"]["signal_variance"], p["fixed"]["length_scale"], p["fixed"]["noise_variance"]};
  Eigen::Vector3d g;
  const double lml_fixed = phri::LogMarginalLikelihood(X, y, fixed, &g);
  CHECK(lml_fixed == Approx(p["fixed"]["log_marginal_likelihood"].get<double>()).epsilon(1e-10));
  // Gradient against central differences in the log-parameters.
  const double h = 1e-6;
  for (int k = 0; k < 3; ++k) {
    auto at = [&](double s) {
      phri::SeKernel q = fixed;
      double* v[3] = {&q.signal_variance, &q.length_scale, &q.noise_variance};
      *v[k] *= std::exp(s);
      return phri::LogMarginalLikelihood(X, y, q);
    };
    CHECK(g[k] == Approx((at(h) - at(-h)) / (2 * h)).epsilon(1e-6));
  }
  // Optimised from the same start as scikit-learn: the same optimum.
  const phri::GaussianProcess gp = phri::FitGaussianProcess(X, y, phri::SeKernel{1.0, 1.0, 0.1});
  const double lml_sk = p["log_marginal_likelihood"];
  INFO("ours: sf2 " << gp.kernel().signal_variance << " l " << gp.kernel().length_scale << " sn2 " << gp.kernel().noise_variance << " LML "
                    << gp.log_marginal_likelihood() << "; scikit-learn LML " << lml_sk);
  CHECK(gp.log_marginal_likelihood() >= lml_sk - 1e-6);
  CHECK(std::abs(gp.log_marginal_likelihood() - lml_sk) < 1e-6);
  const phri::GpPrediction ours = gp.Predict(pred.values.col(0));
  const Eigen::VectorXd std_y = (ours.variance.array() + gp.kernel().noise_variance).sqrt();  // scikit-learn's std includes the white noise
  const double e_mean = (ours.mean - pred.values.col(1)).cwiseAbs().maxCoeff(), e_std = (std_y - pred.values.col(2)).cwiseAbs().maxCoeff();
  INFO("prediction differences: mean " << e_mean << ", std " << e_std);
  CHECK(e_mean < 1e-6);
  CHECK(e_std < 1e-6);
}

TEST_CASE("gp classification: one-vs-rest Laplace probabilities equal scikit-learn's within 1e-3") {
  const msk::CsvTable train = Fixture("gpc_train.csv"), proba = Fixture("gpc_sklearn_proba.csv");
  const Eigen::MatrixXd X = train.values.leftCols(2);
  const Eigen::VectorXi labels = train.values.col(2).cast<int>();
  const phri::GpClassifier gpc(X, labels, phri::ClassifierKernel{2.0, 1.0});
  const Eigen::MatrixXd P = gpc.ProbabilityOneVsRest(proba.values.leftCols(2));
  const double e = (P - proba.values.rightCols(3)).cwiseAbs().maxCoeff();
  INFO("worst probability difference " << e);
  CHECK(e < 1e-3);
  // The thesis' Monte Carlo softmax: a distribution, and it ranks the training classes right.
  const Eigen::MatrixXd S = gpc.ProbabilitySoftmax(X, 500);
  CHECK((S.rowwise().sum().array() - 1).abs().maxCoeff() < 1e-12);
  int correct = 0;
  for (Eigen::Index i = 0; i < X.rows(); ++i) {
    Eigen::Index c;
    S.row(i).maxCoeff(&c);
    correct += c == labels[i];
  }
  CHECK(correct >= 54);  // of 60, on overlapping clusters
}

TEST_CASE("committee machine: one member is the plain GP, several stay within their members' uncertainty") {
  const msk::CsvTable train = Fixture("gpr_train.csv");
  const Eigen::MatrixXd X = train.values.col(0);
  const Eigen::VectorXd y = train.values.col(1);
  const phri::SeKernel k{Params()["signal_variance"], Params()["length_scale"], Params()["noise_variance"]};
  const Eigen::MatrixXd Xs = Eigen::VectorXd::LinSpaced(50, 0.5, 9.5);
  const phri::GpPrediction plain = phri::GaussianProcess(X, y, k).Predict(Xs);
  const phri::GpPrediction one = phri::CommitteeMachine::Split(X, y, 1, k).Predict(Xs);
  CHECK((one.mean - plain.mean).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((one.variance - plain.variance).cwiseAbs().maxCoeff() < 1e-12);
  // Online: four members added batch by batch (interleaved samples so each covers the domain).
  phri::CommitteeMachine bcm(k);
  for (int m = 0; m < 4; ++m) {
    std::vector<int> idx;
    for (int i = m; i < X.rows(); i += 4) idx.push_back(i);
    Eigen::MatrixXd Xm(idx.size(), 1);
    Eigen::VectorXd ym(idx.size());
    for (size_t i = 0; i < idx.size(); ++i) {
      Xm(static_cast<Eigen::Index>(i), 0) = X(idx[i], 0);
      ym[static_cast<Eigen::Index>(i)] = y[idx[i]];
    }
    bcm.Add(Xm, ym);
  }
  CHECK(bcm.num_members() == 4);
  const phri::GpPrediction c = bcm.Predict(Xs);
  for (int m = 0; m < 4; ++m) {
    const phri::GpPrediction pm = bcm.member(m).Predict(Xs);
    for (Eigen::Index i = 0; i < Xs.rows(); ++i) CHECK(std::abs(c.mean[i] - pm.mean[i]) <= 3 * std::sqrt(pm.variance[i] + k.noise_variance));
  }
  // Combining members only adds information: the committee is at least as certain as its best member.
  for (int m = 0; m < 4; ++m) CHECK((c.variance.array() <= bcm.member(m).Predict(Xs).variance.array() * (1 + 1e-9)).all());
}
