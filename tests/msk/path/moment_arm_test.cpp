// Muscle paths against OpenSim 4.6 on 200 random MoBL-ARMS poses (moment_arms_seed1.csv: 50
// muscles, lengths and −dL/dq about 7 coordinates), and the properties our moment arms must have.

#include "msk/path/moment_arm.hpp"
#include "msk/path/opensim_moment_arm.hpp"

#include <catch2/catch.hpp>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "msk/io/osim_file.hpp"
#include "support/paths.hpp"
#include "support/worst.hpp"

namespace {

const char* kCoords[7] = {"elv_angle", "shoulder_elv", "shoulder_rot", "elbow_flexion", "pro_sup", "deviation", "flexion"};

const msk::Model& Mobl() {
  static const msk::Model m = msk::ReadOsim(test::ProjectPath("models/mobl_arms/MOBL_ARMS_41.osim"));
  return m;
}

// The same model, its paths at the length OpenSim's forces act along (PathConvention::kOpenSimPath).
const msk::Model& MoblForcePaths() {
  static const msk::Model m = [] {
    msk::Model c = Mobl();
    c.path_convention = msk::ForcePathConvention(c.path_convention);
    return c;
  }();
  return m;
}

std::vector<int> Coords() {
  std::vector<int> c;
  for (const char* n : kCoords) c.push_back(Mobl().GetCoordinate(n));
  return c;
}

struct Sample {
  int pose;
  std::string muscle;
  Eigen::VectorXd q;  // the 7 independent coordinates
  double length;
  Eigen::VectorXd fdma;
  Eigen::VectorXd ma;  // OpenSim's computeMomentArm
};

const std::vector<Sample>& Reference() {
  static const std::vector<Sample> rows = [] {
    std::vector<Sample> out;
    std::ifstream f(test::ReferencePath("reference/opensim-4.6/mobl/moment_arms_seed1.csv"));
    std::string line;
    std::getline(f, line);
    while (std::getline(f, line)) {
      std::stringstream s(line);
      std::vector<std::string> c;
      std::string x;
      while (std::getline(s, x, ',')) c.push_back(x);
      Sample r;
      r.pose = std::stoi(c[0]);
      r.q.resize(7);
      for (int k = 0; k < 7; ++k) r.q[k] = std::stod(c[1 + k]);
      r.muscle = c[8];
      r.length = c[9] == "nan" ? NAN : std::stod(c[9]);
      r.fdma.resize(7);
      for (int k = 0; k < 7; ++k) r.fdma[k] = std::stod(c[17 + k]);
      r.ma.resize(7);
      for (int k = 0; k < 7; ++k) r.ma[k] = std::stod(c[10 + k]);
      out.push_back(r);
    }
    return out;
  }();
  return rows;
}

Eigen::VectorXd Pose(const Sample& r) {
  Eigen::VectorXd q = Mobl().DefaultCoordinates();
  const std::vector<int> c = Coords();
  for (int k = 0; k < 7; ++k) q[c[static_cast<size_t>(k)]] = r.q[k];
  msk::ApplyCouplers(Mobl(), q);
  return q;
}

}  // namespace

TEST_CASE("paths: lengths and moment arms against OpenSim 4.6 on 200 poses x 50 muscles (per-muscle table)") {
  const msk::Model& m = Mobl();
  const auto& ref = Reference();
  REQUIRE(ref.size() == 10000);
  msk::PathWorkspace ws(m);
  std::vector<const msk::PathDescription*> one(1);
  Eigen::VectorXd L(1);
  Eigen::MatrixXd R(1, 7);
  struct Tally {
    int n = 0, len_ok = 0, ma_n = 0, ma_ok = 0, ma_over5 = 0;
    double worst_len = 0, worst_ma = 0;
  };
  std::map<std::string, Tally> t;
  for (const Sample& r : ref) {
    one[0] = &m.muscles[static_cast<size_t>(m.GetMuscle(r.muscle))].path;
    const Eigen::VectorXd q = Pose(r);
    msk::CalcPathLengths(m, one, q, ws, L);
    msk::CalcMomentArms(m, one, q, Coords(), ws, R);
    Tally& a = t[r.muscle];
    ++a.n;
    const double e = std::abs(L[0] - r.length);
    if (e <= 0.5e-3) ++a.len_ok;
    if (std::isfinite(e)) a.worst_len = test::Worst(a.worst_len, e);
    for (int k = 0; k < 7; ++k) {
      if (!(std::abs(r.fdma[k]) <= 0.2)) continue;  // OpenSim's −dL/dq across a wrap transition: undefined
      ++a.ma_n;
      const double d = std::abs(R(0, k) - r.fdma[k]);
      if (d <= 1e-3) ++a.ma_ok;
      if (!(d <= 5e-3)) ++a.ma_over5;
      a.worst_ma = test::Worst(a.worst_ma, d);
    }
  }
  std::ostringstream table;
  int n = 0, lok = 0, man = 0, maok = 0, over5 = 0;
  table << "muscle   lengths<=0.5mm  worst(mm)  moment arms<=1mm  worst(mm)\n";
  for (const auto& [name, a] : t) {
    char row[160];
    std::snprintf(row, sizeof row, "%-8s %5d/%-5d %10.2f %8d/%-6d %9.2f\n", name.c_str(), a.len_ok, a.n, 1e3 * a.worst_len, a.ma_ok, a.ma_n, 1e3 * a.worst_ma);
    table << row;
    n += a.n;
    lok += a.len_ok;
    man += a.ma_n;
    maok += a.ma_ok;
    over5 += a.ma_over5;
  }
  WARN(table.str() << "lengths within 0.5 mm: " << lok << "/" << n << "; moment arms within 1 mm: " << maok << "/" << man << "; worse than 5 mm: " << over5);
  // Where OpenSim's procedures are reproduced completely (its cylinder rule, tangency slide and
  // reported-length cache, its ellipsoid "hybrid" plane and tangent-point search, its torus
  // search point, to the last bits where a search's stop depends on them) the agreement is
  // complete: every length of every muscle but three, multi-wrap shoulder paths included. The
  // three: TMIN's and INFSP's OpenSim lengths of 0.7–98 m (its ellipsoid iteration and cylinder
  // slide running away, docs/moment_arms.md) and DELT3's pose where OpenSim returns NaN.
  for (const auto& [name, a] : t) {
    if (name == "TMIN" || name == "INFSP" || name == "DELT3") continue;
    INFO(name);
    CHECK(a.len_ok == a.n);
    CHECK(a.ma_ok >= 0.98 * a.ma_n);
  }
  // The whole model, issue 4's acceptance: 99 % of lengths within 0.5 mm (today 99.85 %, all
  // but OpenSim's non-lengths above) and of moment arms within 1 mm of OpenSim's −dL/dq (today
  // every one), none worse than 5 mm. (Before the cylinder slide, the torus search and the
  // ellipsoid's nearest points were reproduced as OpenSim computes them: 46 worse than 5 mm.)
  CHECK(lok >= 0.998 * n);
  CHECK(maok >= 0.9999 * man);
  CHECK(over5 == 0);
  // The geodesic convention stays what it was (a consistent length, not OpenSim's).
  {
    msk::Model shortest = m;
    shortest.path_convention = msk::PathConvention::kShortest;
    msk::PathWorkspace sws(shortest);
    int ok = 0;
    for (const Sample& r : ref) {
      one[0] = &shortest.muscles[static_cast<size_t>(shortest.GetMuscle(r.muscle))].path;
      msk::CalcPathLengths(shortest, one, Pose(r), sws, L);
      ok += std::abs(L[0] - r.length) <= 0.5e-3;
    }
    INFO("shortest-path convention: " << ok << "/" << n << " lengths within 0.5 mm");
    CHECK(ok >= 0.92 * n);
    CHECK(ok < lok);
  }
}

TEST_CASE("paths: moment arms are -dL/dq — step-size independent where the path is smooth, DELT3 always finite") {
  const msk::Model& m = Mobl();
  const auto& ref = Reference();
  msk::PathWorkspace ws(m);
  std::vector<const msk::PathDescription*> one(1);
  Eigen::MatrixXd R6(1, 7), R4(1, 7);
  Eigen::VectorXd L(1);
  msk::PathWorkspace force_ws(MoblForcePaths());
  int samples = 0, off = 0, off_reported = 0;
  for (size_t i = 0; i < ref.size(); i += 7) {  // a spread subset
    const Sample& r = ref[i];
    one[0] = &m.muscles[static_cast<size_t>(m.GetMuscle(r.muscle))].path;
    const Eigen::VectorXd q = Pose(r);
    // Both conventions follow OpenSim's rules, smooth away from wrap transitions and the steps of
    // its multi-wrap tangency slide (0.1°); the reported length also jumps where the number of
    // wrapping passes changes (it stops once a pass changes the length by < 0.5 mm).
    msk::CalcMomentArms(MoblForcePaths(), one, q, Coords(), force_ws, R6, 1e-6);
    msk::CalcMomentArms(MoblForcePaths(), one, q, Coords(), force_ws, R4, 1e-4);
    for (int k = 0; k < 7; ++k) {
      ++samples;
      off += std::abs(R6(0, k) - R4(0, k)) > 0.05e-3;  // a wrap transition inside ±1e-4 rad
    }
    msk::CalcMomentArms(m, one, q, Coords(), ws, R6, 1e-6);
    msk::CalcMomentArms(m, one, q, Coords(), ws, R4, 1e-4);
    for (int k = 0; k < 7; ++k) off_reported += std::abs(R6(0, k) - R4(0, k)) > 0.05e-3;
  }
  WARN(off << " of " << samples << " differ by more than 0.05 mm between h = 1e-6 and 1e-4 (" << off_reported << " on the reported length)");
  CHECK(off < 0.01 * samples);           // today 19: OpenSim's 0.1° tangency slide is step-wise
  CHECK(off_reported < 0.01 * samples);  // today 45
  for (const Sample& r : ref) {
    if (r.muscle != "DELT3") continue;
    one[0] = &m.muscles[static_cast<size_t>(m.GetMuscle("DELT3"))].path;
    msk::CalcPathLengths(m, one, Pose(r), ws, L);
    CHECK(std::isfinite(L[0]));
  }
}

TEST_CASE("paths: a 0.1-degree sweep of elbow flexion gives continuous moment arms for the elbow muscles") {
  const msk::Model& m = Mobl();
  msk::PathWorkspace ws(m);
  const int c = m.GetCoordinate("elbow_flexion");
  const std::vector<int> coords{c};
  for (const char* name : {"BIClong", "BICshort", "BRA", "BRD", "TRIlong", "TRIlat", "TRImed", "ANC", "PT"}) {
    std::vector<const msk::PathDescription*> one{&m.muscles[static_cast<size_t>(m.GetMuscle(name))].path};
    Eigen::VectorXd q = m.DefaultCoordinates();
    Eigen::MatrixXd R(1, 1);
    double prev = NAN, worst = 0;
    for (double deg = m.coordinates[static_cast<size_t>(c)].range_min * 180 / M_PI; deg <= m.coordinates[static_cast<size_t>(c)].range_max * 180 / M_PI;
         deg += 0.1) {
      q[c] = deg * M_PI / 180;
      msk::CalcMomentArms(m, one, q, coords, ws, R);
      if (std::isfinite(prev)) worst = test::Worst(worst, std::abs(R(0, 0) - prev));
      prev = R(0, 0);
    }
    INFO(name << ": largest step-to-step change " << 1e3 * worst << " mm");
    CHECK(worst < 2e-3);
  }
}

namespace {

// Over the samples where our geometry agrees with OpenSim's (our −dL/dq within 0.1 mm of its
// −dL/dq): how many of those where its computeMomentArm differs from that by more than 1 mm
// match our reproduction of what it computes, and how many of all.
struct AppliedTally {
  int n = 0, fixed = 0, n_all = 0, agree_all = 0;
  double worst = 0;
};

AppliedTally TallyApplied(const msk::Model& m) {
  msk::PathWorkspace ws(m), applied_ws(m);
  std::vector<const msk::PathDescription*> one(1);
  Eigen::MatrixXd plain(1, 7), R(1, 7);
  AppliedTally t;
  for (const Sample& r : Reference()) {
    one[0] = &m.muscles[static_cast<size_t>(m.GetMuscle(r.muscle))].path;
    const Eigen::VectorXd q = Pose(r);
    msk::CalcMomentArms(m, one, q, Coords(), ws, plain);
    msk::CalcOpenSimAppliedMomentArms(m, one, q, Coords(), applied_ws, R);
    for (int k = 0; k < 7; ++k) {
      if (!(std::abs(r.fdma[k]) <= 0.2) || !(std::abs(plain(0, k) - r.fdma[k]) <= 1e-4)) continue;
      ++t.n_all;
      t.agree_all += std::abs(R(0, k) - r.ma[k]) <= 1e-4;
      if (std::abs(r.ma[k] - r.fdma[k]) <= 1e-3) continue;
      ++t.n;
      const double e = std::abs(R(0, k) - r.ma[k]);
      t.fixed += e <= 1e-4;
      t.worst = test::Worst(t.worst, e);
    }
  }
  return t;
}

}  // namespace

TEST_CASE("paths: OpenSim's computeMomentArm is the work of tension along its contacts held in their bodies, reproduced") {
  REQUIRE(Reference().size() == 10000);
  // computeMomentArm applies the tension as point forces at the path's contacts, frozen in their
  // bodies, along the directions it reads (stale for multi-wrap tangent points), plus moving-point
  // terms on different-body segments only. −dL/dq also moves the contacts; the two agree only
  // where that motion leaves the length unchanged to first order, which OpenSim's placements
  // (ellipsoid plane through c1, torus tube at its search point, 0.1° cylinder slide) and its
  // same-body moving points do not. Today every sample, discrepant or not, within 2.3e-10 m
  // (97.1 % and 99.8 % before the slide, the torus search and the ellipsoid's nearest points
  // were OpenSim's).
  const AppliedTally o = TallyApplied(Mobl());
  WARN("computeMomentArm vs −dL/dq differ by > 1 mm on " << o.n << " samples where our geometry matches OpenSim's; reproduced within 0.1 mm: " << o.fixed
       << " (worst " << 1e3 * o.worst << " mm); all geometry-matching samples: " << o.agree_all << "/" << o.n_all << " within 0.1 mm");
  CHECK(o.n > 1000);
  CHECK(o.fixed == o.n);
  CHECK(o.agree_all == o.n_all);
  CHECK(o.worst < 1e-8);
}

TEST_CASE("paths: 0.1-degree sweeps of every independent coordinate give moment arms continuous wherever OpenSim's are") {
  // tests/fixtures/opensim_sweeps (scripts/make_sweep_fixture.py): each independent coordinate
  // swept over its range in 0.1° steps from one base pose; listed are the (coordinate, step,
  // muscle) where OpenSim 4.6's own −dL/dq changes by more than 2 mm to the next step — its
  // wrap transitions, and the steps its multi-wrap iteration and tangency slide put into its
  // lengths. Everywhere else ours should not change by more than 2 mm either. Today 37 of
  // 549 516 neighbouring steps do: where our wrap lifts off a few tenths of a degree from where
  // OpenSim's does (LAT1 at shoulder_elv 154.9°: OpenSim's at step 1549, ours at 1553, with the
  // moment arm rising steeply before both), TMIN about shoulder_rot and ECRL/EDCM about flexion
  // (torus). Guarded at that count; issue 4 asks for none.
  const msk::Model& m = Mobl();
  std::set<std::string> jumps;
  std::ifstream f(test::ProjectPath("tests/fixtures/opensim_sweeps/moment_arm_jumps.csv"));
  REQUIRE(f.good());
  for (std::string line; std::getline(f, line);)
    if (!line.empty() && line[0] != '#') jumps.insert(line);
  REQUIRE(jumps.size() > 100);
  const double base[7] = {0.6, 0.9, 0.3, 1.0, 0.2, 0.05, 0.1};
  const double step = 0.1 * M_PI / 180;
  std::vector<const msk::PathDescription*> paths;
  for (const msk::Muscle& mu : m.muscles) paths.push_back(&mu.path);
  msk::PathWorkspace ws(m);
  int compared = 0, bad = 0;
  std::ostringstream worst;
  for (int ci = 0; ci < 7; ++ci) {
    const int c = m.GetCoordinate(kCoords[ci]);
    const msk::Coordinate& co = m.coordinates[static_cast<size_t>(c)];
    const int n = static_cast<int>(std::floor((co.range_max - co.range_min) / step + 1e-9)) + 1;
    Eigen::VectorXd q = m.DefaultCoordinates();
    for (int k = 0; k < 7; ++k) q[m.GetCoordinate(kCoords[k])] = base[k];
    Eigen::MatrixXd R(static_cast<Eigen::Index>(paths.size()), 1), prev;
    for (int k = 0; k < n; ++k) {
      q[c] = co.range_min + k * step;
      msk::CalcMomentArms(m, paths, q, {c}, ws, R);
      if (k > 0)
        for (size_t j = 0; j < paths.size(); ++j) {
          if (jumps.count(std::string(kCoords[ci]) + "," + std::to_string(k - 1) + "," + m.muscles[j].name)) continue;
          ++compared;
          const double d = std::abs(R(static_cast<Eigen::Index>(j), 0) - prev(static_cast<Eigen::Index>(j), 0));
          if (!(d <= 2e-3)) {
            if (bad < 12) worst << kCoords[ci] << " step " << k - 1 << " " << m.muscles[j].name << ": " << 1e3 * d << " mm\n";
            ++bad;
          }
        }
      prev = R;
    }
  }
  INFO(bad << " of " << compared << " neighbouring steps where OpenSim's moment arm is continuous jump by more than 2 mm in ours:\n" << worst.str());
  CHECK(compared > 500000);
  // Issue 4's acceptance: none. (37 before the cylinder slide and the torus search were
  // reproduced to the last bits, 6 before the search took OpenSim's constant Jacobian step.)
  CHECK(bad == 0);
}

TEST_CASE("paths: each of OpenSim's wrap rules alone reproduces its lengths (one surface active at a time)") {
  // tests/fixtures/opensim_single_wrap (scripts/make_single_wrap_fixture.py): OpenSim 4.6's length
  // of every muscle with one of its wrap objects active at a time, 50 poses each. The multi-wrap
  // iteration still runs (the path's other wraps count, inactive), but no surface moves another's
  // end points, so each rule — cylinder with its slide, ellipsoid, sphere, torus — is compared on
  // its own. Where OpenSim has a length (DELT3 is NaN at pose 41) all agree within 0.5 mm: what
  // remains against the full reference is the interplay of several surfaces on one path.
  msk::Model m = Mobl();
  std::map<int, Eigen::VectorXd> poses;
  for (const Sample& r : Reference())
    if (r.pose < 50 && !poses.count(r.pose)) poses[r.pose] = Pose(r);
  std::ifstream f(test::ProjectPath("tests/fixtures/opensim_single_wrap/lengths.csv"));
  REQUIRE(f.good());
  std::string line;
  std::getline(f, line);
  msk::PathWorkspace ws(m);
  Eigen::VectorXd L(1);
  std::map<std::string, std::pair<int, int>> by_shape;  // within 0.5 mm, compared
  int nan_refs = 0, within_10um = 0;
  double worst = 0;
  std::string worst_at;
  while (std::getline(f, line)) {
    std::stringstream s(line);
    std::string muscle, wrap, pose, length;
    std::getline(s, muscle, ',');
    std::getline(s, wrap, ',');
    std::getline(s, pose, ',');
    std::getline(s, length, ',');
    const msk::PathDescription& p = m.muscles[static_cast<size_t>(m.GetMuscle(muscle))].path;
    std::vector<char> saved;
    std::string shape;
    for (const msk::PathWrap& w : p.wraps) {
      msk::WrapObject& o = m.wrap_objects[static_cast<size_t>(w.wrap_object)];
      saved.push_back(o.active);
      if (o.name == wrap) shape = msk::to_string(o.shape);
      else o.active = false;
    }
    msk::CalcPathLengths(m, {&p}, poses.at(std::stoi(pose)), ws, L);
    for (size_t k = 0; k < p.wraps.size(); ++k) m.wrap_objects[static_cast<size_t>(p.wraps[k].wrap_object)].active = saved[k];
    const double ref = length == "nan" ? NAN : std::stod(length);
    if (!std::isfinite(ref)) {
      ++nan_refs;
      CHECK(std::isfinite(L[0]));
      continue;
    }
    const double e = std::abs(L[0] - ref);
    auto& t = by_shape[shape];
    t.first += e <= 0.5e-3;
    ++t.second;
    within_10um += e <= 1e-5;
    if (e > worst) {
      worst = e;
      worst_at = muscle + " over " + wrap + " at pose " + pose;
    }
  }
  std::ostringstream s;
  for (const auto& [shape, t] : by_shape) s << shape << ": " << t.first << "/" << t.second << " within 0.5 mm\n";
  WARN(s.str() << within_10um << " within 0.01 mm; worst " << 1e3 * worst << " mm (" << worst_at << "); " << nan_refs << " samples where OpenSim's length is NaN");
  CHECK(by_shape.size() == 4);
  int total = 0;
  for (const auto& [shape, t] : by_shape) {
    INFO(shape);
    CHECK(t.first == t.second);
    total += t.second;
  }
  // Each rule reproduced as OpenSim computes it: every sample within 0.01 mm (today the worst is
  // 5e-11 m; 0.44 mm on ECRL's torus before its search took OpenSim's Jacobian step, 0.11 mm on
  // TRIlonghh before the ellipsoid took OpenSim's nearest points and its 298-blade fan).
  CHECK(within_10um == total);
  CHECK(nan_refs <= 1);
}
