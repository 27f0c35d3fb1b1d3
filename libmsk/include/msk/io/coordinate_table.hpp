#pragma once
/// @file
/// Between Storage/Motion tables and the model's coordinate vector q. This is where degrees
/// become radians (docs/style.md §3), following OpenSim's convention: with inDegrees=yes only
/// Rotational coordinates are in degrees; Translational and Coupled ones are in SI units even
/// then, both when OpenSim reads and when it writes (reference/opensim-4.6/README.md).

#include <Eigen/Core>

#include "msk/core/table.hpp"
#include "msk/model/model.hpp"

namespace msk {

/// Coordinates along a motion: nq x num_frames, one column per frame, in rad/m. Columns are
/// matched by coordinate name or OpenSim 4 path (".../<name>/value"); coordinates absent from
/// the table take their default value, and every coupler-dependent coordinate is computed
/// from its coupler. Columns that are no coordinate of the model are ignored.
Eigen::MatrixXd CoordinatesFromTable(const Model& model, const Table& table);

/// The column of `table` that CoordinatesFromTable takes coordinate `i` from (the last naming
/// it), or −1 when none does.
int FindCoordinateColumn(const Model& model, const Table& table, int i);

/// The table of a motion (nq x num_frames in rad/m) with OpenSim's unit convention.
Table TableFromCoordinates(const Model& model, const Eigen::VectorXd& time, const Eigen::MatrixXd& q, bool in_degrees);

/// True when OpenSim writes and reads coordinate `i` in degrees in an inDegrees=yes file.
bool IsStoredInDegrees(const Model& model, int i);

}  // namespace msk
