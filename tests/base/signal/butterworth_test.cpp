// Butterworth designs of every band against the closed-form magnitude response of the
// bilinear-transformed prototype: with Ω(ω) = 4 tan(ω/2) (edges pre-warped the same way),
//   low  |H|² = 1/(1 + (Ω/Ωc)^{2N}),      high |H|² = 1/(1 + (Ωc/Ω)^{2N}),
//   band |H|² = 1/(1 + ((Ω² − Ω0²)/(Ω B))^{2N}),  stop |H|² = 1/(1 + ((Ω B)/(Ω² − Ω0²))^{2N}).

#include <catch2/catch.hpp>
#include <complex>

#include "base/signal/butterworth.hpp"
#include "base/signal/linear_filter.hpp"
#include "base/io/csv_file.hpp"
#include "support/paths.hpp"
#include "support/worst.hpp"

namespace {

double Magnitude2(const base::TransferFunction& tf, double w) {
  std::complex<double> num = 0, den = 0;
  for (Eigen::Index k = 0; k < tf.b.size(); ++k) num += tf.b[k] * std::polar(1.0, -w * k);
  for (Eigen::Index k = 0; k < tf.a.size(); ++k) den += tf.a[k] * std::polar(1.0, -w * k);
  return std::norm(num / den);
}

double Warp(double f, double fs) { return 4 * std::tan(M_PI * f / fs); }

}  // namespace

TEST_CASE("butterworth: low, high, band-pass and band-stop responses equal the analytic magnitude") {
  const double fs = 1000;
  double worst = 0;
  for (int N : {1, 2, 3, 4}) {  // beyond, a narrow band-stop's (b, a) form loses digits (use SciPy's, below)
    const auto lp = base::DesignButterworth(N, base::FilterBand::kLowPass, fs, 40);
    const auto hp = base::DesignButterworth(N, base::FilterBand::kHighPass, fs, 20);
    const auto bp = base::DesignButterworth(N, base::FilterBand::kBandPass, fs, 20, 450);
    const auto bs = base::DesignButterworth(N, base::FilterBand::kBandStop, fs, 60, 180);
    CHECK(lp.a.size() == N + 1);
    CHECK(bp.a.size() == 2 * N + 1);
    CHECK(lp.a[0] == 1);
    for (double f = 1; f < 499; f += 7.3) {
      const double w = 2 * M_PI * f / fs, W = Warp(f, fs);
      const double r_lp = W / Warp(40, fs), r_hp = Warp(20, fs) / W;
      const double W0 = std::sqrt(Warp(20, fs) * Warp(450, fs)), B = Warp(450, fs) - Warp(20, fs);
      const double S0 = std::sqrt(Warp(60, fs) * Warp(180, fs)), SB = Warp(180, fs) - Warp(60, fs);
      const double r_bp = (W * W - W0 * W0) / (W * B), r_bs = (W * SB) / (W * W - S0 * S0);
      worst = test::Worst({worst, std::abs(Magnitude2(lp, w) - 1 / (1 + std::pow(r_lp, 2 * N))),
                        std::abs(Magnitude2(hp, w) - 1 / (1 + std::pow(r_hp, 2 * N))),
                        std::abs(Magnitude2(bp, w) - 1 / (1 + std::pow(r_bp, 2 * N))),
                        std::abs(Magnitude2(bs, w) - 1 / (1 + std::pow(r_bs, 2 * N)))});
    }
    // Half power at the edges.
    CHECK(Magnitude2(lp, 2 * M_PI * 40 / fs) == Approx(0.5).margin(1e-9));
    CHECK(Magnitude2(hp, 2 * M_PI * 20 / fs) == Approx(0.5).margin(1e-9));
  }
  INFO("worst |H|² error " << worst);
  CHECK(worst < 1e-9);
}

TEST_CASE("butterworth: every band and order up to 8 equals scipy.signal.butter (tests/fixtures/scipy)") {
  const base::CsvTable t = base::ReadCsv(test::ProjectPath("tests/fixtures/scipy/butter_designs.csv"), base::CsvMissing::kAllowed);
  const base::FilterBand bands[4] = {base::FilterBand::kLowPass, base::FilterBand::kHighPass, base::FilterBand::kBandPass,
                                    base::FilterBand::kBandStop};
  double worst = 0;
  int designs = 0;
  for (Eigen::Index r = 0; r < t.values.rows();) {
    const auto v = [&](const char* c) { return t.values(r, t.FindColumn(c)); };
    const int design = static_cast<int>(v("design"));
    const base::TransferFunction tf =
        base::DesignButterworth(static_cast<int>(v("order")), bands[static_cast<int>(v("band"))], v("fs"), v("low"), v("high"));
    Eigen::Index k = 0;
    for (; r + k < t.values.rows() && t.values(r + k, 0) == design; ++k) {
      REQUIRE(k < tf.a.size());
      const double b = t.values(r + k, t.FindColumn("b")), a = t.values(r + k, t.FindColumn("a"));
      // Relative to the largest coefficient of the same polynomial (b's span many decades).
      worst = test::Worst({worst, std::abs(tf.b[k] - b) / tf.b.cwiseAbs().maxCoeff(), std::abs(tf.a[k] - a) / tf.a.cwiseAbs().maxCoeff()});
    }
    CHECK(k == tf.a.size());
    r += k;
    ++designs;
  }
  INFO(designs << " designs, worst coefficient difference " << worst << " of the largest");
  CHECK(designs == 36);
  CHECK(worst < 1e-12);
}

TEST_CASE("butterworth: the sampling rate too low for the filter, or a bad band, is an error") {
  CHECK_THROWS_WITH(base::DesignButterworth(4, base::FilterBand::kLowPass, 100, 60), Catch::Contains("sampling rate is too low"));
  CHECK_THROWS_WITH(base::DesignButterworth(4, base::FilterBand::kBandPass, 1000, 20, 600), Catch::Contains("upper band edge"));
  CHECK_THROWS_WITH(base::DesignButterworth(4, base::FilterBand::kBandPass, 1000, 200, 100), Catch::Contains("above the lower"));
  CHECK_THROWS_WITH(base::DesignButterworth(0, base::FilterBand::kLowPass, 1000, 4), Catch::Contains("order"));
}

TEST_CASE("filtfilt: zero phase, unit DC gain, and too-short signals are errors") {
  const auto lp = base::DesignButterworth(4, base::FilterBand::kLowPass, 1000, 10);
  // A slow sine passes with no phase shift and |H|⁴ amplitude (forward and back).
  Eigen::VectorXd x(4000);
  for (int n = 0; n < 4000; ++n) x[n] = 2.0 + std::sin(2 * M_PI * 2.0 * n / 1000.0);
  const Eigen::VectorXd y = base::FiltFilt(lp, x);
  const double H2 = 1 / (1 + std::pow(std::tan(M_PI * 2 / 1000) / std::tan(M_PI * 10 / 1000), 8));
  double worst = 0;
  for (int n = 1000; n < 3000; ++n) worst = test::Worst(worst, std::abs(y[n] - (2.0 + H2 * std::sin(2 * M_PI * 2.0 * n / 1000.0))));
  INFO("interior error " << worst);
  CHECK(worst < 1e-6);
  CHECK_THROWS_WITH(base::FiltFilt(lp, Eigen::VectorXd::Zero(15)), Catch::Contains("needs more than 15"));
}
