#include "view/glb_writer.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <catch2/catch.hpp>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "support/paths.hpp"
#include "view/shapes.hpp"

namespace {

view::Scene MovingBox() {
  view::Scene s;
  for (int k = 0; k <= 10; ++k) s.times.push_back(0.1 * k);
  view::Mesh box = view::UnitBox();
  box.material = s.AddMaterial(view::MakeMaterial("red", {1, 0, 0, 1}));
  const int mesh = s.AddMesh(box);
  const int root = s.AddNode(view::MakeNode("root", -1));
  const int mover = s.AddNode(view::MakeNode("mover", root, mesh));
  view::Node still = view::MakeNode("still", root, mesh);
  still.translation = {0, 1, 0};
  s.AddNode(still);
  auto& t = s.TrackOf(mover, view::TrackPath::kTranslation).values;
  for (double time : s.times) t.insert(t.end(), {static_cast<float>(time), 0.0f, static_cast<float>(-2 * time)});
  s.materials[0].activation.assign(s.times.size(), 0.5f);
  return s;
}

nlohmann::json JsonChunk(const std::string& bytes) {
  std::uint32_t length = 0;
  std::memcpy(&length, bytes.data() + 12, 4);
  return nlohmann::json::parse(bytes.substr(20, length));
}

}  // namespace

TEST_CASE("glb: the container is what glTF 2.0 §4.4 lays out, every accessor inside its view") {
  const std::string path = test::ScratchDir("glb_layout") + "/box.glb";
  const view::GlbSummary summary = view::WriteGlb(MovingBox(), path);
  const std::string bytes = test::ReadText(path);
  REQUIRE(bytes.size() == summary.bytes);
  CHECK(bytes.substr(0, 4) == "glTF");
  std::uint32_t version = 0, total = 0, json_length = 0, bin_length = 0;
  std::memcpy(&version, bytes.data() + 4, 4);
  std::memcpy(&total, bytes.data() + 8, 4);
  std::memcpy(&json_length, bytes.data() + 12, 4);
  CHECK(version == 2);
  CHECK(total == bytes.size());
  CHECK(json_length % 4 == 0);
  CHECK(bytes.substr(16, 4) == "JSON");
  std::memcpy(&bin_length, bytes.data() + 20 + json_length, 4);
  CHECK(bytes.substr(24 + json_length, 3) == std::string("BIN"));
  CHECK(20 + json_length + 8 + bin_length == total);
  const nlohmann::json j = JsonChunk(bytes);
  CHECK(j["buffers"][0]["byteLength"] == bin_length);
  for (const auto& a : j["accessors"]) {
    const auto& v = j["bufferViews"][a["bufferView"].get<int>()];
    const int width = a["type"] == "SCALAR" ? 1 : a["type"] == "VEC3" ? 3 : 4;
    CHECK(v["byteOffset"].get<int>() % 4 == 0);
    CHECK(a["count"].get<int>() * width * 4 <= v["byteLength"].get<int>());
    CHECK(v["byteOffset"].get<int>() + v["byteLength"].get<int>() <= static_cast<int>(bin_length));
    REQUIRE(a.contains("min"));
  }
  // The time accessor's range is the scene's, and the material carries its activations.
  const auto& anim = j["animations"][0];
  const auto& input = j["accessors"][anim["samplers"][0]["input"].get<int>()];
  CHECK(input["min"][0].get<double>() == Approx(0.0));
  CHECK(input["max"][0].get<double>() == Approx(1.0));
  CHECK(j["materials"][0]["extras"]["activation"].size() == 11);
  CHECK(j["scenes"][0]["nodes"].size() == 1);
  CHECK(j["nodes"][0]["children"].size() == 2);
}

TEST_CASE("glb: assimp reads back the nodes, mesh, animation length and keys") {
  const std::string path = test::ScratchDir("glb_assimp") + "/box.glb";
  view::WriteGlb(MovingBox(), path);
  Assimp::Importer importer;
  const aiScene* s = importer.ReadFile(path, 0);
  INFO(importer.GetErrorString());
  REQUIRE(s);
  CHECK(s->mNumMeshes == 1);
  CHECK(s->mMeshes[0]->mNumFaces == 12);
  REQUIRE(s->mRootNode->FindNode("mover"));
  const aiNode* still = s->mRootNode->FindNode("still");
  REQUIRE(still);
  CHECK(still->mTransformation.b4 == Approx(1.0));
  REQUIRE(s->mNumAnimations == 1);
  const aiAnimation* a = s->mAnimations[0];
  const double tps = a->mTicksPerSecond > 0 ? a->mTicksPerSecond : 1.0;
  CHECK(a->mDuration / tps == Approx(1.0).margin(1e-6));
  REQUIRE(a->mNumChannels == 1);
  const aiNodeAnim* c = a->mChannels[0];
  CHECK(std::string(c->mNodeName.C_Str()) == "mover");
  REQUIRE(c->mNumPositionKeys == 11);
  CHECK(c->mPositionKeys[7].mValue.x == Approx(0.7f));
  CHECK(c->mPositionKeys[7].mValue.z == Approx(-1.4f));
  CHECK(c->mPositionKeys[7].mTime / tps == Approx(0.7).margin(1e-6));
}

TEST_CASE("glb: an inconsistent scene is refused and no file is left") {
  const std::string dir = test::ScratchDir("glb_bad");
  view::Scene s = MovingBox();
  s.tracks[0].values.pop_back();
  CHECK_THROWS_WITH(view::WriteGlb(s, dir + "/a.glb"), Catch::Contains("track translation of node 'mover' has 32 values for 11 frames"));
  s = MovingBox();
  s.times[5] = s.times[4];
  CHECK_THROWS_WITH(view::WriteGlb(s, dir + "/b.glb"), Catch::Contains("animation times must increase (frame 5)"));
  s = MovingBox();
  s.meshes[0].indices.push_back(999), s.meshes[0].indices.push_back(0), s.meshes[0].indices.push_back(1);
  CHECK_THROWS_WITH(view::WriteGlb(s, dir + "/c.glb"), Catch::Contains("indexes past its positions"));
  CHECK(std::filesystem::is_empty(dir));
}
