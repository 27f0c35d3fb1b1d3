// One pHRIP inference (DTW phase estimate + conditioning + rollout) at the size: 90
// demonstrations, 3 force DoF x z = 500, 3 DoF x 20 DMP weights, a 100-sample observation
// against a 400-sample reference. For scale (measured here): NumPy 0.33 ms for the posterior
// mean alone (selection), dtaidistance's C DTW 0.26 ms for 100x3 against 400x3.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>

#include "phri/align/dtw.hpp"
#include "phri/mp/phrip.hpp"

namespace {

phri::PhripDemonstration Demo(std::mt19937& rng, int N) {
  std::normal_distribution<double> g(0, 1);
  phri::PhripDemonstration d;
  d.positions.resize(N, 3);
  d.forces.resize(N, 3);
  const Eigen::Vector3d goal(0.2 + 0.02 * g(rng), 0.1 + 0.02 * g(rng), 0.05 * g(rng));
  for (int k = 0; k < N; ++k) {
    const double s = k / double(N - 1), p = 10 * s * s * s - 15 * s * s * s * s + 6 * s * s * s * s * s;
    const double a = (60 * s - 180 * s * s + 120 * s * s * s);
    d.positions.row(k) = (p * goal).transpose();
    d.forces.row(k) = (0.3 * a * goal).transpose() + Eigen::RowVector3d(0.5 * g(rng), 0.5 * g(rng), 0.5 * g(rng));
  }
  return d;
}

struct Setup {
  std::vector<phri::PhripDemonstration> demos;
  std::unique_ptr<phri::Phrip> model;
  Eigen::MatrixXd reference, obs_pos, obs_force;
  Setup() {
    std::mt19937 rng(1);
    for (int j = 0; j < 90; ++j) demos.push_back(Demo(rng, 400));
    phri::PhripOptions o;
    o.dmp.num_basis = 20;
    o.force_samples = 500;
    model = std::make_unique<phri::Phrip>(demos, o);
    reference = demos[0].positions;
    const phri::PhripDemonstration t = Demo(rng, 400);
    obs_pos = t.positions.topRows(100);
    obs_force = t.forces.topRows(100);
  }
};

const Setup& Data() {
  static const Setup s;
  return s;
}

void BM_PhripInferForceOnly(benchmark::State& state) {
  const Setup& s = Data();
  for (auto _ : state)
    benchmark::DoNotOptimize(s.model->Infer(s.obs_pos, s.obs_force, s.reference, phri::PhripObservation::kForceOnly, 1.0).theta.data());
}
BENCHMARK(BM_PhripInferForceOnly)->Unit(benchmark::kMicrosecond);

void BM_DtwOpenEnd100x400(benchmark::State& state) {
  const Setup& s = Data();
  for (auto _ : state) benchmark::DoNotOptimize(phri::OpenEndAlignment(s.obs_pos, s.reference).data());
}
BENCHMARK(BM_DtwOpenEnd100x400)->Unit(benchmark::kMicrosecond);
}  // namespace

BENCHMARK_MAIN();
