// Muscle paths against OpenSim 4.6 on 200 random MoBL-ARMS poses (moment_arms_seed1.csv: 50
// muscles, lengths and −dL/dq about 7 coordinates), and the properties our moment arms must have.

#include "msk/path/moment_arm.hpp"
#include "msk/path/opensim_moment_arm.hpp"

#include <catch2/catch.hpp>
#include <fstream>
#include <map>
#include <sstream>

#include "msk/io/osim_file.hpp"
#include "support/paths.hpp"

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
    std::ifstream f(test::SharedPath("reference/opensim-4.6/mobl/moment_arms_seed1.csv"));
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
    int n = 0, len_ok = 0, ma_n = 0, ma_ok = 0;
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
    if (std::isfinite(e)) a.worst_len = std::max(a.worst_len, e);
    for (int k = 0; k < 7; ++k) {
      if (!(std::abs(r.fdma[k]) <= 0.2)) continue;  // OpenSim's −dL/dq across a wrap transition: undefined
      ++a.ma_n;
      const double d = std::abs(R(0, k) - r.fdma[k]);
      if (d <= 1e-3) ++a.ma_ok;
      a.worst_ma = std::max(a.worst_ma, d);
    }
  }
  std::ostringstream table;
  int n = 0, lok = 0, man = 0, maok = 0;
  table << "muscle   lengths<=0.5mm  worst(mm)  moment arms<=1mm  worst(mm)\n";
  for (const auto& [name, a] : t) {
    char row[160];
    std::snprintf(row, sizeof row, "%-8s %5d/%-5d %10.2f %8d/%-6d %9.2f\n", name.c_str(), a.len_ok, a.n, 1e3 * a.worst_len, a.ma_ok, a.ma_n, 1e3 * a.worst_ma);
    table << row;
    n += a.n;
    lok += a.len_ok;
    man += a.ma_n;
    maok += a.ma_ok;
  }
  WARN(table.str() << "lengths within 0.5 mm: " << lok << "/" << n << "; moment arms within 1 mm: " << maok << "/" << man);
  // Where our geometry and OpenSim's agree by construction (no wrap, cylinders and spheres the
  // straight segment cuts, ellipsoids, the torus-free forearm flexors) the agreement is complete.
  // Since OpenSim's cylinder rule and its reported-length cache are reproduced
  // (PathConvention::kOpenSim) that includes SUP's long way round and the constrained
  // humeral cylinders of CORB, DELT2 and PECM2/3.
  for (const char* name : {"APL", "BRA", "BICshort", "BRD", "ANC", "EPB", "EPL", "FDPL", "FDPM", "FDPR", "FDSI", "FDSM", "FPL", "PQ", "PT", "SUPSP",
                           "TRIlat", "TRImed", "ECRB", "EDCR", "EDCL", "FCR", "EIP", "PL", "SUBSC", "FDPI", "FDSL", "FDSR", "ECU", "EDCI",
                           "SUP", "CORB", "DELT2", "PECM2", "PECM3"}) {
    INFO(name);
    CHECK(t[name].len_ok == t[name].n);
    CHECK(t[name].ma_ok >= 0.99 * t[name].ma_n);
  }
  // The whole model: today's agreement, guarded against regressions (98.1 % / 98.7 %). Issue 4
  // asks for 99 % / 99 %; what remains is mostly OpenSim's diverging ellipsoid and torus results
  // (TMIN, INFSP, ECRL lengths of 0.5–98 m) and the torus and multi-wrap shoulder paths
  // (ECRL, FCU, DELT3, TRIlong; docs/moment_arms.md).
  CHECK(lok >= 0.98 * n);
  CHECK(maok >= 0.985 * man);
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
    // The path OpenSim's forces act along (and static optimisation uses) is smooth away from
    // wrap transitions; the length OpenSim reports is not quite: it also jumps where the number
    // of multi-wrap passes changes (it stops once a pass changes the length by < 0.5 mm).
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
  INFO(off << " of " << samples << " differ by more than 0.05 mm between h = 1e-6 and 1e-4 (" << off_reported << " on the reported length)");
  CHECK(off < 0.01 * samples);           // today 28
  CHECK(off_reported < 0.015 * samples);  // today 110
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
      if (std::isfinite(prev)) worst = std::max(worst, std::abs(R(0, 0) - prev));
      prev = R(0, 0);
    }
    INFO(name << ": largest step-to-step change " << 1e3 * worst << " mm");
    CHECK(worst < 2e-3);
  }
}

namespace {

// Over the samples where our geometry agrees with OpenSim's (our −dL/dq of `reported` within 0.1 mm
// of its −dL/dq): how many of those where its computeMomentArm differs from that by more than
// 1 mm (the moving-point pairs) match, and how many of all, once the moving-point terms it drops
// are added to the −dL/dq of `force` (the path OpenSim applies tension along).
struct OmissionTally {
  int n = 0, fixed = 0, n_all = 0, agree_all = 0;
  double worst = 0;
};

OmissionTally TallyOmission(const msk::Model& reported, const msk::Model& force) {
  msk::PathWorkspace ws(reported), force_ws(force);
  std::vector<const msk::PathDescription*> one(1);
  Eigen::MatrixXd plain(1, 7), R(1, 7);
  OmissionTally t;
  for (const Sample& r : Reference()) {
    one[0] = &reported.muscles[static_cast<size_t>(reported.GetMuscle(r.muscle))].path;
    const Eigen::VectorXd q = Pose(r);
    msk::CalcMomentArms(reported, one, q, Coords(), ws, plain);
    msk::CalcMomentArms(force, one, q, Coords(), force_ws, R);
    msk::AddOpenSimMovingPointOmission(force, one, q, Coords(), force_ws, R);
    for (int k = 0; k < 7; ++k) {
      if (!(std::abs(r.fdma[k]) <= 0.2) || !(std::abs(plain(0, k) - r.fdma[k]) <= 1e-4)) continue;
      ++t.n_all;
      t.agree_all += std::abs(R(0, k) - r.ma[k]) <= 1e-4;
      if (std::abs(r.ma[k] - r.fdma[k]) <= 1e-3) continue;
      ++t.n;
      const double e = std::abs(R(0, k) - r.ma[k]);
      t.fixed += e <= 1e-4;
      t.worst = std::max(t.worst, e);
    }
  }
  return t;
}

}  // namespace

TEST_CASE("paths: OpenSim's computeMomentArm is reproduced by adding the moving-point terms it drops on same-body segments") {
  REQUIRE(Reference().size() == 10000);
  // On geodesic cylinders (whose tangency is exact in OpenSim too wherever they agree) the
  // dropped terms explain the disagreement: today 94.7 % of the discrepant samples, 97.4 % of all.
  msk::Model shortest = Mobl();
  shortest.path_convention = msk::PathConvention::kShortest;
  const OmissionTally g = TallyOmission(shortest, shortest);
  // With OpenSim's cylinder rule the set grows by the multi-wrap shoulder paths, where
  // computeMomentArm follows tangent points its 0.1° slide on a 2 mm chord leaves short of
  // tangency; ours are exact (lengths are stationary there, force directions are not): today
  // 83.6 % and 96.7 %.
  const OmissionTally o = TallyOmission(Mobl(), MoblForcePaths());
  for (const auto& [what, t] : {std::pair<const char*, OmissionTally>{"geodesic cylinders", g}, {"OpenSim's cylinders", o}})
    WARN(what << ": computeMomentArm vs −dL/dq differ by > 1 mm on " << t.n << " samples where our geometry matches OpenSim's; with the dropped terms added "
              << t.fixed << " of them agree within 0.1 mm (worst " << 1e3 * t.worst << " mm); all geometry-matching samples: " << t.agree_all << "/"
              << t.n_all << " within 0.1 mm");
  CHECK(g.n > 1000);
  CHECK(g.fixed >= 0.94 * g.n);
  CHECK(g.agree_all >= 0.97 * g.n_all);
  CHECK(o.n > 1000);
  CHECK(o.fixed >= 0.83 * o.n);
  CHECK(o.agree_all >= 0.965 * o.n_all);
}
