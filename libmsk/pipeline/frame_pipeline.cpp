#include "msk/pipeline/frame_pipeline.hpp"

#include <stdexcept>

namespace msk {

FramePipeline::FramePipeline(const Model& model, std::vector<IkMarkerTask> markers, FramePipelineOptions options)
    : model_(model),
      options_(std::move(options)),
      ik_(model, std::move(markers), {}, options_.ik),
      id_(model, options_.id),
      so_(model, options_.so) {
  if (!(options_.frame_period > 0)) throw std::invalid_argument("frame pipeline: the frame period must be positive");
  if (options_.lag < 1) throw std::invalid_argument("frame pipeline: the derivative lag must be at least 1 frame");
  const size_t n = static_cast<size_t>(2 * options_.lag + 1);
  for (int k = -options_.lag; k <= options_.lag; ++k) S2_ += k * k, S4_ += static_cast<double>(k) * k * k * k;
  const Eigen::Index nq = model.num_coordinates();
  window_q_.assign(n, Eigen::VectorXd::Zero(nq));
  window_t_.assign(n, 0.0);
  window_ik_.assign(n, IkFrameResult{});
  sum_q_.resize(nq);
  sum_kq_.resize(nq);
  sum_k2q_.resize(nq);
  out_.q.resize(nq);
  out_.qdot.resize(nq);
  out_.qddot.resize(nq);
  out_.tau.resize(nq);
  Reset(model.DefaultCoordinates());
}

void FramePipeline::Reset(const Eigen::Ref<const Eigen::VectorXd>& q0) {
  if (q0.size() != model_.num_coordinates()) throw std::invalid_argument("frame pipeline: q0 has the wrong size");
  q_ = q0;
  filled_ = 0;
  newest_ = -1;
  out_.ready = false;
}

const FrameOutput& FramePipeline::Step(double time, const Eigen::Ref<const Eigen::Matrix3Xd>& markers, const std::vector<AppliedLoad>& loads,
                                       const Eigen::VectorXd& held) {
  const int n = 2 * options_.lag + 1, L = options_.lag;
  newest_ = (newest_ + 1) % n;
  const size_t slot = static_cast<size_t>(newest_);
  window_ik_[slot] = ik_.Solve(markers, q_);  // q_: the previous solution in, this frame's out
  window_q_[slot] = q_;
  window_t_[slot] = time;
  filled_ = std::min(filled_ + 1, n);
  out_.ready = filled_ == n;
  if (!out_.ready) return out_;
  // Savitzky–Golay quadratic over k = −L…L, k = L the newest (module comment).
  sum_q_.setZero();
  sum_kq_.setZero();
  sum_k2q_.setZero();
  for (int k = -L; k <= L; ++k) {
    const Eigen::VectorXd& q = window_q_[static_cast<size_t>((newest_ - L + k + 2 * n) % n)];
    sum_q_ += q;
    sum_kq_ += k * q;
    sum_k2q_ += (k * k) * q;
  }
  const size_t centre = static_cast<size_t>((newest_ - L + n) % n);
  const double T = options_.frame_period;
  out_.time = window_t_[centre];
  out_.ik = window_ik_[centre];
  out_.q = window_q_[centre];
  out_.qdot = sum_kq_ / (T * S2_);
  out_.qddot = (2.0 / (T * T) / (n * S4_ - S2_ * S2_)) * (n * sum_k2q_ - S2_ * sum_q_);
  id_.Calc(out_.q, out_.qdot, out_.qddot, loads, out_.tau);
  so_.Solve(out_.q, out_.qdot, out_.tau, held, out_.so);
  return out_;
}

}  // namespace msk
