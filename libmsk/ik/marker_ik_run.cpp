#include "msk/ik/marker_ik_run.hpp"

#include <algorithm>
#include <cmath>

namespace msk {

const std::vector<std::string>& IkErrorLabels() {
  static const std::vector<std::string> labels = {"total_squared_error", "marker_error_RMS", "marker_error_max", "worst_marker", "iterations",
                                                  "status"};
  return labels;
}

IkTrajectory RunMarkerIk(MarkerIk& ik, int frames, const Eigen::VectorXd& q_start, int num_markers,
                         const std::function<void(int, Eigen::Matrix3Xd&)>& targets_of, const IkRunOptions& options) {
  IkTrajectory out;
  out.q.resize(q_start.size(), frames);
  out.errors.resize(frames, static_cast<Eigen::Index>(IkErrorLabels().size()));
  Eigen::VectorXd q = q_start;
  Eigen::Matrix3Xd targets = Eigen::Matrix3Xd::Constant(3, num_markers, std::nan(""));
  for (int f = 0; f < frames; ++f) {
    targets_of(f, targets);
    const IkFrameResult r = f == 0 && options.search_first_frame ? ik.SolveFromStarts(targets, q) : ik.Solve(targets, q);
    out.q.col(f) = q;
    out.errors.row(f) << r.total_squared_error, r.rms_error, r.max_error, r.worst_marker, r.iterations, static_cast<int>(r.status);
    if (r.status != Status::kOk) ++out.failed;
    out.worst_rms = std::max(out.worst_rms, r.rms_error);
    out.worst_max = std::max(out.worst_max, r.max_error);
    if (options.on_frame) options.on_frame(f, r, q);
  }
  return out;
}

}  // namespace msk
