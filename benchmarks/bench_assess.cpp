// Training cost of a Gaussian process against a Bayesian committee machine on the same data:
// GP training is O(N³); a committee of M members of N/M samples costs M·(N/M)³ (thesis App. B).
#include <benchmark/benchmark.h>

#include <cmath>

#include "phri/gauss/committee_machine.hpp"

namespace {

void Data(int n, Eigen::MatrixXd& X, Eigen::VectorXd& y) {
  X = Eigen::VectorXd::LinSpaced(n, 0, 10);
  y = (X.col(0).array().sin() + 0.3 * (2.5 * X.col(0).array()).cos()).matrix();
}

const phri::SeKernel kKernel{0.52, 0.93, 0.008};

void BM_GpTrain(benchmark::State& state) {
  Eigen::MatrixXd X;
  Eigen::VectorXd y;
  Data(static_cast<int>(state.range(0)), X, y);
  for (auto _ : state) benchmark::DoNotOptimize(phri::GaussianProcess(X, y, kKernel).log_marginal_likelihood());
}
BENCHMARK(BM_GpTrain)->Arg(400)->Arg(800)->Arg(1600)->Unit(benchmark::kMillisecond);

// N = 1600 split into M members.
void BM_CommitteeTrain(benchmark::State& state) {
  Eigen::MatrixXd X;
  Eigen::VectorXd y;
  Data(1600, X, y);
  for (auto _ : state) benchmark::DoNotOptimize(phri::CommitteeMachine::Split(X, y, static_cast<int>(state.range(0)), kKernel).num_members());
}
BENCHMARK(BM_CommitteeTrain)->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond);
}  // namespace

BENCHMARK_MAIN();
