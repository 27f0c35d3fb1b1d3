#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <sstream>

#include "msk/io/csv_file.hpp"
#include "phri/io/matrix_csv.hpp"
#include "support/paths.hpp"
#include "support/run_tool.hpp"

TEST_CASE("phri-assess fitts and gp reproduce SciPy's and scikit-learn's numbers from the command line") {
  const std::string dir = test::ScratchDir("phri_assess");
  const std::string fx = test::ProjectPath("tests/fixtures/assess");
  auto r = test::RunTool("phri-assess", "fitts --trials " + fx + "/fitts_trials.csv -o " + dir + "/fitts");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const msk::CsvTable ours = msk::ReadCsv(dir + "/fitts_fit.csv", msk::CsvMissing::kAllowed), ref = msk::ReadCsv(fx + "/fitts_scipy_fit.csv", msk::CsvMissing::kAllowed);
  REQUIRE(ours.values.rows() == 10);
  for (const char* c : {"a", "b", "r2", "p_slope", "stderr_b"})
    CHECK(((ours.values.col(ours.GetColumn(c)) - ref.values.col(ref.GetColumn(c))).array().abs() / ref.values.col(ref.GetColumn(c)).array().abs())
              .maxCoeff() < 1e-9);
  test::WriteText(dir + "/xs.csv", "x\n-1\n0.3\n4.4\n7.9\n11\n");
  r = test::RunTool("phri-assess", "gp --train " + fx + "/gpr_train.csv --predict " + fx + "/gpr_sklearn_predict.csv -o " + dir + "/gp.csv");
  // gpr_sklearn_predict.csv has x, mean, std: give only x.
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("needs 1 input columns"));
  const msk::CsvTable sk = msk::ReadCsv(fx + "/gpr_sklearn_predict.csv", msk::CsvMissing::kAllowed);
  std::string xs = "x\n";
  for (Eigen::Index i = 0; i < sk.values.rows(); ++i) xs += std::to_string(sk.values(i, 0)) + "\n";
  test::WriteText(dir + "/xs.csv", xs);
  r = test::RunTool("phri-assess", "gp --train " + fx + "/gpr_train.csv --predict " + dir + "/xs.csv -o " + dir + "/gp.csv");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const msk::CsvTable gp = msk::ReadCsv(dir + "/gp.csv", msk::CsvMissing::kAllowed);
  CHECK((gp.values.col(gp.GetColumn("mean")) - sk.values.col(1)).cwiseAbs().maxCoeff() < 1e-5);  // x printed with 6 decimals
  CHECK((gp.values.col(gp.GetColumn("std")) - sk.values.col(2)).cwiseAbs().maxCoeff() < 1e-5);
}

TEST_CASE("phri-assess lwss: a model path, an identical, a locally changed and a novel path") {
  const std::string dir = test::ScratchDir("phri_assess_lwss");
  Eigen::MatrixXd model(100, 2), local(100, 2), novel(100, 2);
  for (int i = 0; i < 100; ++i) {
    const double s = i / 99.0;
    model.row(i) << s, 0.5 * std::sin(M_PI * s / 2);
    local.row(i) = model.row(i);
    if (s > 0.4 && s < 0.6) local(i, 1) += 0.3 * std::sin(M_PI * (s - 0.4) / 0.2);
    novel.row(i) << s, -0.6 * std::sin(M_PI * s);
  }
  phri::WriteMatrixCsv(dir + "/model.csv", model);
  phri::WriteMatrixCsv(dir + "/local.csv", local);
  phri::WriteMatrixCsv(dir + "/novel.csv", novel);
  const auto r = test::RunTool("phri-assess", "lwss --model " + dir + "/model.csv --paths " + dir + "/model.csv " + dir + "/local.csv " + dir +
                                                  "/novel.csv -o " + dir + "/lwss.csv");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const msk::CsvTable t = msk::ReadCsv(dir + "/lwss.csv", msk::CsvMissing::kAllowed);
  const int l = t.GetColumn("lwss"), e = t.GetColumn("rmse");
  CHECK(t.values(0, l) == Approx(0.01));
  CHECK(t.values(1, l) > 5 * t.values(0, l));  // a 20-sample detour of 100: a run of 8
  CHECK(t.values(2, e) > 2 * t.values(1, e));
}

TEST_CASE("phri-assess fitts --manifests: movement times from simulated trials' robot logs (2.5 cm/s rule) give the fit of the times the generator knows") {
  // Two participants: P09 over the thesis' 3 × 3 distances and widths (a 0.6 s, b 0.3 s/bit),
  // P10 over three of them (a 1.0 s, b 0.1 s/bit).
  const std::string dir = test::ScratchDir("phri_assess_manifests");
  const std::string models = "--model " + test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim") + " --arm-model as-given --robot " +
                             test::ProjectPath("models/sawyer/sawyer.urdf") + " --handle " + test::ProjectPath("models/sawyer/handle.json");
  std::string manifests;
  std::vector<std::string> paths;
  int k = 0;
  for (const char* d : {"0.12", "0.18", "0.24"})
    for (const char* w : {"0.01875", "0.0375", "0.05625"})
      for (const char* who : {"P09", "P10"}) {
        if (std::string(who) == "P10" && std::string(w) != "0.0375") continue;
        const std::string out = dir + "/t" + std::to_string(++k);
        const std::string fitts = std::string(who) == "P09" ? " --fitts-a 0.6 --fitts-b 0.3" : " --fitts-a 1.0 --fitts-b 0.1";
        auto r = test::RunTool("phri-sim", models + " --distance " + d + " --width " + w + " --direction 45 --marker-noise 0 --seed " + std::to_string(k) +
                                               fitts + " --participant-id " + who + " -o " + out);
        INFO(r.err);
        REQUIRE(r.exit_code == 0);
        manifests += (manifests.empty() ? "" : ",") + out + "/trial.json";
        paths.push_back(out + "/trial.json");
      }
  auto r = test::RunTool("phri-assess", "fitts --manifests " + manifests + " -o " + dir + "/fitts");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const msk::CsvTable moves = msk::ReadCsv(dir + "/fitts_movements.csv");
  REQUIRE(moves.values.rows() == 12);
  // Each movement time is the generator's (the minimum-jerk span above 2.5 cm/s) to within a
  // sample of the 100 Hz robot log at either end.
  std::vector<double> truth;
  for (size_t i = 0; i < paths.size(); ++i) {
    const std::string json = test::ReadText(paths[i]);
    const size_t at = json.find("\"movement_time_s\": ");
    REQUIRE(at != std::string::npos);
    truth.push_back(std::stod(json.substr(at + 19)));
    CHECK(moves.values(static_cast<Eigen::Index>(i), moves.GetColumn("movement_time")) == Approx(truth.back()).margin(0.021));
  }
  const msk::CsvTable fit = msk::ReadCsv(dir + "/fitts_fit.csv");
  REQUIRE(fit.values.rows() == 2);
  CHECK_THAT(test::ReadText(dir + "/fitts_participants.md"), Catch::Contains("| 1 | P09 | 9 |") && Catch::Contains("| 2 | P10 | 3 |"));
  // P09's fit against the least-squares line through the true movement times: the same within
  // the 10 ms the log's sampling allows.
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (Eigen::Index i = 0; i < moves.values.rows(); ++i) {
    if (moves.values(i, 0) != 1) continue;
    const double x = std::log2(2 * moves.values(i, 1) / moves.values(i, 2)), y = truth[static_cast<size_t>(i)];
    sx += x, sy += y, sxx += x * x, sxy += x * y, ++n;
  }
  const double b = (n * sxy - sx * sy) / (n * sxx - sx * sx), a = (sy - b * sx) / n;
  INFO("true-time fit a " << a << " b " << b << "; ours a " << fit.values(0, 1) << " b " << fit.values(0, 2));
  CHECK(fit.values(0, 1) == Approx(a).margin(0.02));
  CHECK(fit.values(0, 2) == Approx(b).margin(0.01));
  // The span is ~0.75 of the Fitts duration the generator was given (the minimum-jerk tails are slower than 2.5 cm/s).
  CHECK(b == Approx(0.75 * 0.3).margin(0.03));
  // A manifest without conditions: named, exit 2, nothing written.
  std::string text = test::ReadText(paths[0]);
  text.replace(text.find("\"conditions\""), 12, "\"conditionz\"");
  test::WriteText(dir + "/bare.json", text);
  r = test::RunTool("phri-assess", "fitts --manifests " + dir + "/bare.json," + paths[1] + " -o " + dir + "/bare");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("bare.json") && Catch::Contains("conditions"));
  CHECK_FALSE(test::FileExists(dir + "/bare_fit.csv"));
}

namespace {

// Three Gaussian blobs of `n` points each (σ 0.5), labelled 0, 1, 2.
void Blobs(std::mt19937& rng, int n, std::ostream& features, std::ostream* labels_column, std::vector<int>& truth) {
  std::normal_distribution<double> g(0.0, 0.5);
  const double centres[3][2] = {{0, 0}, {2, 2}, {0, 3}};
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < n; ++i) {
      features << centres[c][0] + g(rng) << ',' << centres[c][1] + g(rng);
      if (labels_column) features << ',' << c;
      features << '\n';
      truth.push_back(c);
    }
}

}  // namespace

TEST_CASE("phri-assess gpc: three classes told apart, probabilities that sum to one") {
  const std::string dir = test::ScratchDir("assess_gpc");
  std::mt19937 rng(4);
  std::ostringstream train, test;
  std::vector<int> train_labels, truth;
  train << "x1,x2,class\n";
  Blobs(rng, 30, train, &train, train_labels);
  test << "x1,x2\n";
  Blobs(rng, 50, test, nullptr, truth);
  test::WriteText(dir + "/train.csv", train.str());
  test::WriteText(dir + "/test.csv", test.str());
  for (const std::string method : {"ovr", "softmax"}) {
    const auto r = test::RunTool("phri-assess", "gpc --train " + dir + "/train.csv --predict " + dir + "/test.csv --method " + method + " -o " + dir +
                                                    "/" + method + ".csv");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const msk::CsvTable out = msk::ReadCsv(dir + "/" + method + ".csv");
    REQUIRE(out.values.rows() == 150);
    REQUIRE(out.labels == std::vector<std::string>{"x1", "x2", "p0", "p1", "p2", "class"});
    int right = 0;
    for (Eigen::Index i = 0; i < out.values.rows(); ++i) {
      CHECK(out.values.row(i).segment(2, 3).sum() == Approx(1.0).margin(1e-9));
      right += static_cast<int>(out.values(i, 5)) == truth[static_cast<std::size_t>(i)];
    }
    CHECK(right >= 140);  // blobs 2.8–3 σ apart: a few points sit across the boundary
  }
  test::WriteText(dir + "/bad.csv", "x1,x2,class\n0,0,0\n1,1,0.5\n");
  const auto bad = test::RunTool("phri-assess", "gpc --train " + dir + "/bad.csv --predict " + dir + "/test.csv -o " + dir + "/bad_out.csv");
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Catch::Contains("bad.csv:3") && Catch::Contains("not an integer"));
  CHECK(!test::FileExists(dir + "/bad_out.csv"));
}

TEST_CASE("phri-assess gp --members K --online: the committee predicts as the full GP without fitting it") {
  const std::string dir = test::ScratchDir("assess_bcm");
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  std::normal_distribution<double> noise(0.0, 0.1);
  std::ostringstream train, test;
  train << "x,y\n";
  for (int i = 0; i < 600; ++i) {
    const double x = u(rng);
    train << x << ',' << std::sin(x) + noise(rng) << '\n';
  }
  test << "x\n";
  for (int i = 0; i < 50; ++i) test << 0.5 + 9.0 * i / 49 << '\n';
  test::WriteText(dir + "/train.csv", train.str());
  test::WriteText(dir + "/test.csv", test.str());
  const auto r = test::RunTool("phri-assess", "gp --train " + dir + "/train.csv --predict " + dir + "/test.csv --members 6 --online -o " + dir + "/bcm.csv");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.err, Catch::Contains("maximum likelihood on 100 of 600 rows") && Catch::Contains("committee of 6, added online"));
  const msk::CsvTable out = msk::ReadCsv(dir + "/bcm.csv");
  double sq = 0;
  for (Eigen::Index i = 0; i < out.values.rows(); ++i) sq += std::pow(out.values(i, 1) - std::sin(out.values(i, 0)), 2);
  CHECK(std::sqrt(sq / static_cast<double>(out.values.rows())) < 0.03);  // noise σ 0.1 over 600 points: the mean is close to sin
}
