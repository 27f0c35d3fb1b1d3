#include <assimp/scene.h>

#include <Eigen/Geometry>

#include <assimp/Importer.hpp>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "msk/io/storage_file.hpp"
#include "support/paths.hpp"
#include "support/run_tool.hpp"

namespace {

const std::string kArm26 = "models/arm26/arm26.osim";
const std::string kIk = "data/arm26_tutorial/InverseKinematics/arm26_InverseKinematics.mot";

int CountNodes(const aiNode* n) {
  int k = 1;
  for (unsigned int i = 0; i < n->mNumChildren; ++i) k += CountNodes(n->mChildren[i]);
  return k;
}

nlohmann::json GlbJson(const std::string& path) {
  const std::string bytes = test::ReadText(path);
  std::uint32_t length = 0;
  std::memcpy(&length, bytes.data() + 12, 4);
  return nlohmann::json::parse(bytes.substr(20, length));
}

// Activations for two of arm26's muscles, rising from 0 to 1 over the motion.
void WriteActivations(const std::string& path, const msk::Table& motion) {
  std::ofstream out(path);
  out << "activations\nversion=1\nnRows=" << motion.num_frames() << "\nnColumns=3\ninDegrees=no\nendheader\ntime\tBIClong\tTRIlong\n";
  const double t0 = motion.time[0], t1 = motion.time[motion.num_frames() - 1];
  for (int f = 0; f < motion.num_frames(); ++f) {
    const double s = (motion.time[f] - t0) / (t1 - t0);
    out << motion.time[f] << '\t' << s << '\t' << 1 - s << '\n';
  }
}

}  // namespace

TEST_CASE("msk-view: the .glb assimp reads back has every node, the motion's length and msk-fk's body poses") {
  const std::string dir = test::ScratchDir("view_fk");
  const std::string model = test::ReferencePath(kArm26), ik = test::ReferencePath(kIk);
  const auto view = test::RunTool("msk-view", "--model " + model + " --coordinates " + ik + " -o " + dir + "/arm.glb");
  INFO(view.err);
  REQUIRE(view.exit_code == 0);
  const auto fk = test::RunTool("msk-fk", "--model " + model + " --coordinates " + ik + " -o " + dir + "/m.trc --bodies " + dir + "/bodies.sto");
  REQUIRE(fk.exit_code == 0);
  const msk::Table motion = msk::ReadStorage(ik), bodies = msk::ReadStorage(dir + "/bodies.sto");

  Assimp::Importer importer;
  const aiScene* s = importer.ReadFile(dir + "/arm.glb", 0);
  INFO(importer.GetErrorString());
  REQUIRE(s);
  const nlohmann::json j = GlbJson(dir + "/arm.glb");
  // assimp adds one root above the glTF scene's roots when there are several.
  const int roots = static_cast<int>(j["scenes"][0]["nodes"].size());
  CHECK(CountNodes(s->mRootNode) == static_cast<int>(j["nodes"].size()) + (roots > 1 ? 1 : 0));
  REQUIRE(s->mNumAnimations == 1);
  const aiAnimation* a = s->mAnimations[0];
  const double tps = a->mTicksPerSecond > 0 ? a->mTicksPerSecond : 1.0;
  CHECK(a->mDuration / tps == Approx(motion.time[motion.num_frames() - 1] - motion.time[0]).margin(1e-4));

  // r_ulna_radius_hand at frame 20: the channel's keys against msk-fk's origin and x-y-z angles.
  const aiNodeAnim* body = nullptr;
  for (unsigned int c = 0; c < a->mNumChannels; ++c)
    if (std::string(a->mChannels[c]->mNodeName.C_Str()) == "body:r_ulna_radius_hand") body = a->mChannels[c];
  REQUIRE(body);
  const int f = 20;
  REQUIRE(body->mNumPositionKeys == static_cast<unsigned int>(motion.num_frames()));
  const aiVector3D p = body->mPositionKeys[f].mValue;
  const int col = bodies.GetColumn("r_ulna_radius_hand_X");
  CHECK(p.x == Approx(bodies.values(f, col)).margin(1e-6));
  CHECK(p.y == Approx(bodies.values(f, col + 1)).margin(1e-6));
  CHECK(p.z == Approx(bodies.values(f, col + 2)).margin(1e-6));
  const aiQuaternion q = body->mRotationKeys[f].mValue;
  const Eigen::Matrix3d ours = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
  const double d2r = M_PI / 180;
  const Eigen::Matrix3d theirs = (Eigen::AngleAxisd(bodies.values(f, col + 3) * d2r, Eigen::Vector3d::UnitX()) *
                                  Eigen::AngleAxisd(bodies.values(f, col + 4) * d2r, Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(bodies.values(f, col + 5) * d2r, Eigen::Vector3d::UnitZ()))
                                     .toRotationMatrix();
  CHECK((ours - theirs).norm() < 1e-6);
}

TEST_CASE("msk-view: bad input exits 2 naming the file and writes nothing") {
  const std::string dir = test::ScratchDir("view_bad");
  const std::string model = test::ReferencePath(kArm26), ik = test::ReferencePath(kIk);
  test::WriteText(dir + "/act.sto", "a\nversion=1\nnRows=1\nnColumns=2\ninDegrees=no\nendheader\ntime\tnobody\n0\t1\n");
  auto r = test::RunTool("msk-view", "--model " + model + " --coordinates " + ik + " --activations " + dir + "/act.sto -o " + dir + "/a.glb");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("act.sto: no column names a muscle of the model"));
  r = test::RunTool("msk-view", "--model " + dir + "/none.osim --coordinates " + ik + " -o " + dir + "/b.glb");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("none.osim"));
  r = test::RunTool("msk-view", "--model " + model + " --coordinates " + ik + " --robot-joints " + ik + " -o " + dir + "/c.glb");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("needs --robot"));
  CHECK(!test::FileExists(dir + "/a.glb"));
  CHECK(!test::FileExists(dir + "/b.glb"));
  CHECK(!test::FileExists(dir + "/c.glb"));
}

TEST_CASE("msk-view: headless Chromium draws the page: a non-blank canvas, the muscles coloured, no script errors") {
  // Chromium and three.js are Debian packages scripts/setup.sh installs; without them this
  // check cannot run and must not pass.
  REQUIRE(std::filesystem::exists("/usr/bin/chromium"));
  const std::string dir = test::ScratchDir("view_browser");
  const std::string model = test::ReferencePath(kArm26), ik = test::ReferencePath(kIk);
  WriteActivations(dir + "/act.sto", msk::ReadStorage(ik));
  const auto view = test::RunTool("msk-view", "--model " + model + " --coordinates " + ik + " --activations " + dir + "/act.sto -o " + dir +
                                                  "/arm.glb --html " + dir + "/viewer.html");
  INFO(view.err);
  REQUIRE(view.exit_code == 0);
  const std::string cmd = "timeout 180 /usr/bin/chromium --headless --no-sandbox --disable-gpu --use-angle=swiftshader --enable-unsafe-swiftshader "
                          "--disable-quic --no-first-run --disable-background-networking --disable-component-update --disable-sync --user-data-dir=" +
                          dir + "/profile --window-size=800,600 --virtual-time-budget=20000 --screenshot=" + dir + "/shot.png --dump-dom 'file://" + dir +
                          "/viewer.html?t=0.5' > " + dir + "/dom.html 2> " + dir + "/chromium.log";
  REQUIRE(std::system(cmd.c_str()) == 0);
  const std::string dom = test::ReadText(dir + "/dom.html");
  std::smatch m;
  REQUIRE(std::regex_search(dom, m, std::regex("data-state=\"done\">rendered nonblank=(\\d+) muscles=(\\d+) duration=([0-9.]+) errors=(\\d+)")));
  INFO(m.str(0));
  CHECK(std::stoi(m[1]) > 100);  // of the 64 × 64 pixels sampled
  CHECK(std::stoi(m[2]) == 6);   // arm26's muscles, each with its activation track
  const msk::Table motion = msk::ReadStorage(ik);
  CHECK(std::stod(m[3]) == Approx(motion.time[motion.num_frames() - 1] - motion.time[0]).margin(1e-3));
  CHECK(std::stoi(m[4]) == 0);
  CHECK(test::FileExists(dir + "/shot.png"));
  // A still (?t=) is drawn once and then left idle, so that the browser's virtual time runs
  // ahead instead of the software renderer redrawing it for the whole budget (88 s → 7 s for
  // the demo's page).
  std::smatch f;
  REQUIRE(std::regex_search(dom, f, std::regex("data-frames=\"(\\d+)\"")));
  CHECK(std::stoi(f[1]) == 1);
}
