#pragma once
/// @file
/// The Cartesian target-reaching task of thesis §4.8, generated (docs/intent_evaluation.md,
/// "The block task"): from one start the person moves the handle, in the robot's horizontal
/// plane, to the end zone of one of four workspace configurations built from blocks
/// (Fig 4.19–4.20; the geometry here is ours, laid out in the same spirit: the blocks force
/// paths of different shapes and lengths to different zones). Demonstrations and test trials
/// are recorded through the handle's physics like the intent trials (intent_trials.hpp).
///
/// A path runs through the start, one or two via points that keep it clear of the blocks and
/// the end zone's centre (each via point and the end drawn about its nominal place), as a
/// natural cubic spline in the chord-length parameter u, timed u(t) by minimum jerk over a
/// duration that grows with the path's length: T = (0.8 s + L / 0.3 m/s)·U(1 − s, 1 + s), the
/// pace spread s 0.1 unless given.

#include <Eigen/Core>
#include <random>
#include <string>
#include <vector>

#include "phri/mp/intent_trials.hpp"

namespace phri {

/// An axis-aligned rectangle of the plane, m.
struct Block {
  Eigen::Vector2d centre{0, 0}, half{0, 0};
  bool Contains(const Eigen::Vector2d& p) const { return ((p - centre).cwiseAbs() - half).maxCoeff() < 0; }
};

struct BlockConfiguration {
  std::string name;
  std::vector<Eigen::Vector2d> via;  ///< nominal via points between the start (origin) and the zone
  Eigen::Vector2d zone{0, 0};        ///< end zone centre, m
  double zone_radius = 0.03;         ///< m
  std::vector<Block> blocks;
};

/// The four configurations (our geometry; docs/intent_evaluation.md lists it).
std::vector<BlockConfiguration> BlockConfigurations();

/// One recorded trial to configuration `label` (its index in `configurations`).
IntentTrial GenerateBlockTrial(const std::vector<BlockConfiguration>& configurations, int label, const HandlePhysics& physics, std::mt19937_64& rng,
                               std::normal_distribution<double>& normal, double pace_spread = 0.1);

/// Whether any of `path`'s rows lies inside one of the configuration's blocks.
bool TouchesBlock(const BlockConfiguration& configuration, const Eigen::Ref<const Eigen::MatrixXd>& path);

}  // namespace phri
