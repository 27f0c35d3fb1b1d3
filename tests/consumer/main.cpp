// A downstream project: parses a Storage text with the installed libmsk, places a robot with
// the installed libtrial (which brings libphri), builds a shape with the installed libview, and
// prints a value.
#include <iostream>
#include <msk/io/storage_file.hpp>
#include <phri/core/error.hpp>
#include <trial/placement.hpp>
#include <view/shapes.hpp>
int main() {
  const msk::Table t = msk::ParseStorage("x.sto", "x\nendheader\ntime\ta\n0\t41.5\n");
  // 0.25 m along x, no rotation.
  const phri::Transform X = trial::PlacementFromXyzRpy(0.25, 0, 0, 0, 0, 0);
  std::cout << t.values(0, 0) + 2 * X.translation().x() << "\n";
  return t.values(0, 0) == 41.5 && view::UnitBox().indices.size() == 36 ? 0 : 1;  // a box: 12 triangles
}
