#include <catch2/catch.hpp>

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
