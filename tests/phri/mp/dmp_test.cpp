// DMP learning and rollout against the thesis author's own code (reference/lai-dmp, run under
// Octave): every intermediate and output of every case, within 1e-9 relative.

#include "phri/mp/dmp.hpp"

#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>

#include "phri/io/matrix_csv.hpp"
#include "support/paths.hpp"
#include "support/worst.hpp"

namespace {

const char* kCases[] = {"a_example_p5", "b_p20", "b_p50", "c_K130", "d_tau05_rbf20_w05", "e_tau05_learn_only"};

std::string Lai(const std::string& f) { return test::ReferencePath("reference/lai-dmp/" + f); }

double Rel(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  REQUIRE(a.rows() == b.rows());
  REQUIRE(a.cols() == b.cols());
  return ((a - b).array().abs() / b.array().abs().max(1.0)).maxCoeff();
}

nlohmann::json Inputs(const std::string& c) {
  std::ifstream f(Lai("cases/" + c + "/inputs.json"));
  return nlohmann::json::parse(f);
}

}  // namespace

TEST_CASE("dmp: every reference case, learning and rollout, equals the author's code within 1e-9") {
  const Eigen::MatrixXd demo = phri::ReadMatrixCsv(Lai("learn_pos.csv"));
  for (const char* c : kCases) {
    INFO(c);
    const std::string dir = std::string("cases/") + c + "/";
    const nlohmann::json in = Inputs(c);
    const auto& le = in["learning"]["effective"];
    const auto& passed = in["learning"]["init_options_passed"];
    phri::DmpParameters p;
    p.alpha = le["alpha"];
    p.num_basis = le["numrbf"];
    p.width = le["width"];
    p.rate = le["datafreq"];
    p.K = le["K"];
    if (passed.contains("tauval")) p.tau = passed["tauval"].get<double>();
    const phri::DmpLearned L = phri::LearnDmp(demo, p);
    CHECK(L.tau == Approx(le["tauval"].get<double>()).epsilon(1e-15));
    CHECK(L.D == le["D"].get<double>());
    double worst = 0;
    worst = test::Worst(worst, Rel(L.phase, phri::ReadMatrixCsv(Lai(dir + "learn_phase.csv"))));
    worst = test::Worst(worst, Rel(L.centres, phri::ReadMatrixCsv(Lai(dir + "centers.csv"))));
    worst = test::Worst(worst, Rel(L.inv_var, phri::ReadMatrixCsv(Lai(dir + "rbf_inv_var.csv"))));
    worst = test::Worst(worst, Rel(L.psi, phri::ReadMatrixCsv(Lai(dir + "learn_psi.csv"))));
    worst = test::Worst(worst, Rel(L.velocity, phri::ReadMatrixCsv(Lai(dir + "learn_vel_fd.csv"))));
    worst = test::Worst(worst, Rel(L.acceleration, phri::ReadMatrixCsv(Lai(dir + "learn_accel_fd.csv"))));
    worst = test::Worst(worst, Rel(L.forcing, phri::ReadMatrixCsv(Lai(dir + "learn_forcing.csv"))));
    worst = test::Worst(worst, Rel(L.weights, phri::ReadMatrixCsv(Lai(dir + "weights.csv"))));
    phri::DmpRolloutOptions o;
    if (in["generation"]["run_options_passed"].contains("tauval")) o.tau = in["generation"]["run_options_passed"]["tauval"].get<double>();
    const Eigen::MatrixXd obs = phri::ReadMatrixCsv(Lai(dir + "obs_pos.csv")), ref = phri::ReadMatrixCsv(Lai(dir + "ref_pos.csv"));
    const phri::DmpRollout r = phri::RolloutDmp(L, static_cast<int>(ref.rows()), obs, ref.row(ref.rows() - 1).transpose(), o);
    CHECK(r.tau == Approx(in["generation"]["effective"]["tauval"].get<double>()).epsilon(1e-15));
    worst = test::Worst(worst, Rel(r.phase, phri::ReadMatrixCsv(Lai(dir + "run_phase.csv"))));
    worst = test::Worst(worst, Rel(r.psi, phri::ReadMatrixCsv(Lai(dir + "run_psi.csv"))));
    worst = test::Worst(worst, Rel(r.forcing, phri::ReadMatrixCsv(Lai(dir + "run_forcing.csv"))));
    worst = test::Worst(worst, Rel(r.position, phri::ReadMatrixCsv(Lai(dir + "gen_pos.csv"))));
    worst = test::Worst(worst, Rel(r.velocity, phri::ReadMatrixCsv(Lai(dir + "gen_vel.csv"))));
    worst = test::Worst(worst, Rel(r.acceleration, phri::ReadMatrixCsv(Lai(dir + "gen_accel.csv"))));
    INFO("worst relative difference " << worst);
    CHECK(worst < 1e-9);
  }
}

TEST_CASE("dmp: the least-squares learner satisfies the normal equations of the generator's forcing") {
  const Eigen::MatrixXd demo = phri::ReadMatrixCsv(Lai("learn_pos.csv"));
  phri::DmpParameters p;
  const phri::DmpLearned L = phri::LearnDmp(demo, p, phri::DmpLearner::kLeastSquares);
  Eigen::MatrixXd Phi = L.psi;
  for (Eigen::Index i = 0; i < Phi.rows(); ++i) Phi.row(i) *= L.phase[i] / (L.psi.row(i).sum() + 1e-3);
  const Eigen::MatrixXd g = Phi.transpose() * (L.forcing - Phi * L.weights);
  CHECK(g.cwiseAbs().maxCoeff() < 1e-8 * (Phi.transpose() * L.forcing).cwiseAbs().maxCoeff());
  // It fits the forcing target at least as well as the per-basis ratio does.
  const phri::DmpLearned R = phri::LearnDmp(demo, p, phri::DmpLearner::kLaiRatio);
  CHECK((L.forcing - Phi * L.weights).norm() <= (R.forcing - Phi * R.weights).norm());
}

TEST_CASE("dmp: bad shapes are errors") {
  const Eigen::MatrixXd demo = Eigen::MatrixXd::Random(50, 2);
  const phri::DmpLearned L = phri::LearnDmp(demo, phri::DmpParameters{});
  CHECK_THROWS_WITH(phri::RolloutDmp(L, 60, Eigen::MatrixXd::Zero(5, 3), Eigen::VectorXd::Zero(2)), Catch::Contains("columns"));
  CHECK_THROWS_WITH(phri::RolloutDmp(L, 4, Eigen::MatrixXd::Zero(5, 2), Eigen::VectorXd::Zero(2)), Catch::Contains("longer than the rollout"));
  CHECK_THROWS_WITH(phri::LearnDmp(Eigen::MatrixXd::Zero(2, 2), phri::DmpParameters{}), Catch::Contains("at least 3"));
}
