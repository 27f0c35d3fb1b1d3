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

TEST_CASE("lwss: identical paths score ~0, a local change has low RMSE but high LWSS, a novel path both high") {
  const Eigen::MatrixXd model = Path(200);
  const phri::LwssScore same = phri::Lwss(Path(200), model);
  const phri::LwssScore local = phri::Lwss(Path(200, 0.3), model);
  const phri::LwssScore novel = phri::Lwss(Path(200, 0, true), model);
  INFO("identical " << same.lwss << "/" << same.rmse << ", local " << local.lwss << "/" << local.rmse << ", novel " << novel.lwss << "/" << novel.rmse);
  CHECK(same.lwss == Approx(1.0 / 200));
  CHECK(same.rmse == 0);
  CHECK(local.lwss > 10 * same.lwss);
  CHECK(local.rmse < 0.1);
  CHECK(novel.rmse > 2 * local.rmse);
  CHECK(novel.lwss > 10 * same.lwss);
  // The buffered score separates a repeated local change (outlier) from a novel path.
  const double g_local = phri::RmseLwssBuffer({Path(200, 0.3), Path(200, 0.25), Path(200, 0.3)}, model);
  const double g_novel = phri::RmseLwssBuffer({Path(200, 0, true), Path(200, 0, true), Path(200, 0, true)}, model);
  INFO("g local " << g_local << ", g novel " << g_novel);
  CHECK(g_novel > 3 * g_local);
  const double threshold = std::sqrt(g_local * g_novel);
  CHECK(phri::ClassifyBuffer(g_local, threshold) == phri::PathVerdict::kOutlier);
  CHECK(phri::ClassifyBuffer(g_novel, threshold) == phri::PathVerdict::kNovel);
}
