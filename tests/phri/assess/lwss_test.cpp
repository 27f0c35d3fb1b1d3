#include "phri/assess/lwss.hpp"

#include <catch2/catch.hpp>
#include <cmath>

namespace {

// A planar path of n samples: a quarter arc, optionally with a local detour or a different route.
Eigen::MatrixXd Path(int n, double detour = 0, bool novel = false) {
  Eigen::MatrixXd p(n, 2);
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / (n - 1);
    if (novel) {
      p.row(i) << s, -0.6 * std::sin(M_PI * s);  // the other side
    } else {
      p.row(i) << s, 0.5 * std::sin(M_PI * s / 2);
      if (detour > 0 && s > 0.4 && s < 0.6) p(i, 1) += detour * std::sin(M_PI * (s - 0.4) / 0.2);  // a local excursion
    }
  }
  return p;
}

}  // namespace

TEST_CASE("lwss: identical paths score ~0, a local change has low RMSE but high LWSS, a novel path both high (raw and z-normalised)") {
  const Eigen::MatrixXd model = Path(200);
  for (const bool z : {false, true}) {
    phri::LwssOptions o;
    o.z_normalise = z;
    const phri::LwssScore same = phri::Lwss(Path(200), model, o);
    const phri::LwssScore local = phri::Lwss(Path(200, 0.3), model, o);
    const phri::LwssScore novel = phri::Lwss(Path(200, 0, true), model, o);
    INFO((z ? "z-normalised" : "raw") << ": identical " << same.lwss << "/" << same.rmse << ", local " << local.lwss << "/" << local.rmse << ", novel "
                                      << novel.lwss << "/" << novel.rmse);
    CHECK(same.lwss == Approx(1.0 / 200));
    CHECK(same.rmse == 0);
    CHECK(local.lwss > 10 * same.lwss);
    CHECK(local.rmse < (z ? 0.5 : 0.1));  // m raw; standard deviations z-normalised
    CHECK(novel.rmse > 2 * local.rmse);
    CHECK(novel.lwss > 10 * same.lwss);
    // The buffered score separates a repeated local change (outlier) from a novel path.
    const double g_local = phri::RmseLwssBuffer({Path(200, 0.3), Path(200, 0.25), Path(200, 0.3)}, model, o);
    const double g_novel = phri::RmseLwssBuffer({Path(200, 0, true), Path(200, 0, true), Path(200, 0, true)}, model, o);
    INFO("g local " << g_local << ", g novel " << g_novel);
    CHECK(g_novel > 3 * g_local);
    const double threshold = std::sqrt(g_local * g_novel);
    CHECK(phri::ClassifyBuffer(g_local, threshold) == phri::PathVerdict::kOutlier);
    CHECK(phri::ClassifyBuffer(g_novel, threshold) == phri::PathVerdict::kNovel);
  }
}

TEST_CASE("lwss: z-normalised (the default, thesis Appendix C) the scores do not change when the paths are drawn larger or moved, raw they do") {
  const Eigen::MatrixXd model = Path(200), local = Path(200, 0.3);
  const Eigen::MatrixXd big_model = (10 * model).rowwise() + Eigen::RowVector2d(3, -2), big_local = (10 * local).rowwise() + Eigen::RowVector2d(3, -2);
  const phri::LwssScore a = phri::Lwss(local, model), b = phri::Lwss(big_local, big_model);
  CHECK(b.lwss == Approx(a.lwss));
  CHECK(b.rmse == Approx(a.rmse).epsilon(1e-9));
  CHECK(b.longest_run == a.longest_run);
  phri::LwssOptions raw;
  raw.z_normalise = false;
  const phri::LwssScore ra = phri::Lwss(local, model, raw), rb = phri::Lwss(big_local, big_model, raw);
  CHECK(rb.rmse == Approx(10 * ra.rmse).epsilon(1e-9));
  // A path moved 5 cm is the same shape: z-normalised it scores as the path itself.
  const phri::LwssScore moved = phri::Lwss(model.rowwise() + Eigen::RowVector2d(0, 0.05), model);
  CHECK(moved.rmse == Approx(0).margin(1e-12));
}
