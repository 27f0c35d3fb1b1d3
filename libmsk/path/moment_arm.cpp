#include "msk/path/moment_arm.hpp"

namespace msk {

void CalcPathLengths(const Model& model, const std::vector<const PathDescription*>& paths, const Eigen::Ref<const Eigen::VectorXd>& q,
                     PathWorkspace& ws, Eigen::Ref<Eigen::VectorXd> out) {
  ws.q = q;
  ApplyCouplers(model, ws.q);
  CalcBodyPoses(model, ws.kinematics, ws.q);
  for (size_t m = 0; m < paths.size(); ++m) out[static_cast<Eigen::Index>(m)] = CalcPathLength(model, *paths[m], ws.kinematics, ws.q, ws.nodes);
}

void CalcMomentArms(const Model& model, const std::vector<const PathDescription*>& paths, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const std::vector<int>& coordinates, PathWorkspace& ws, Eigen::Ref<Eigen::MatrixXd> out, double h) {
  const Eigen::Index m = static_cast<Eigen::Index>(paths.size());
  Eigen::VectorXd plus(m), minus(m);
  Eigen::VectorXd qq = q;
  for (size_t c = 0; c < coordinates.size(); ++c) {
    const int i = coordinates[c];
    qq = q;
    qq[i] += h;
    CalcPathLengths(model, paths, qq, ws, plus);
    qq[i] = q[i] - h;
    CalcPathLengths(model, paths, qq, ws, minus);
    out.col(static_cast<Eigen::Index>(c)) = -(plus - minus) / (2 * h);  // r = −dL/dq
  }
}

}  // namespace msk
