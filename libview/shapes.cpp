#include "view/shapes.hpp"

#include <cmath>

namespace view {
namespace {
constexpr float kPiF = 3.14159265358979f;

std::uint32_t Add(Mesh& m, const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
  m.positions.push_back(p);
  m.normals.push_back(n);
  return static_cast<std::uint32_t>(m.positions.size() - 1);
}
void Tri(Mesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c) { m.indices.insert(m.indices.end(), {a, b, c}); }

// A surface of revolution about +y through the profile (radius, y) pairs, with the normals of
// each profile edge (flat shading along the profile, smooth around).
void Revolve(Mesh& m, const std::vector<std::pair<float, float>>& profile, int segments) {
  for (std::size_t k = 0; k + 1 < profile.size(); ++k) {
    const auto [r0, y0] = profile[k];
    const auto [r1, y1] = profile[k + 1];
    const float dr = r1 - r0, dy = y1 - y0;
    const float len = std::hypot(dr, dy);
    if (len == 0) continue;
    const float nr = dy / len, ny = -dr / len;  // outward normal of the edge in the (r, y) plane
    const std::uint32_t base = static_cast<std::uint32_t>(m.positions.size());
    for (int s = 0; s <= segments; ++s) {
      const float a = 2 * kPiF * static_cast<float>(s) / static_cast<float>(segments);
      const float c = std::cos(a), si = std::sin(a);
      Add(m, {r0 * c, y0, -r0 * si}, Eigen::Vector3f(nr * c, ny, -nr * si).normalized());
      Add(m, {r1 * c, y1, -r1 * si}, Eigen::Vector3f(nr * c, ny, -nr * si).normalized());
    }
    for (int s = 0; s < segments; ++s) {
      const std::uint32_t i = base + 2 * static_cast<std::uint32_t>(s);
      Tri(m, i, i + 2, i + 1);
      Tri(m, i + 1, i + 2, i + 3);
    }
  }
}
}  // namespace

Mesh UnitSphere(int rings, int segments) {
  Mesh m;
  m.name = "sphere";
  for (int r = 0; r <= rings; ++r) {
    const float t = kPiF * static_cast<float>(r) / static_cast<float>(rings);
    for (int s = 0; s <= segments; ++s) {
      const float a = 2 * kPiF * static_cast<float>(s) / static_cast<float>(segments);
      const Eigen::Vector3f p(std::sin(t) * std::cos(a), std::cos(t), -std::sin(t) * std::sin(a));
      Add(m, p, p);
    }
  }
  const std::uint32_t w = static_cast<std::uint32_t>(segments + 1);
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const std::uint32_t i = static_cast<std::uint32_t>(r) * w + static_cast<std::uint32_t>(s);
      Tri(m, i, i + w, i + 1);
      Tri(m, i + 1, i + w, i + w + 1);
    }
  return m;
}

Mesh UnitCylinder(int segments, bool centred) {
  Mesh m;
  m.name = "cylinder";
  const float y0 = centred ? -0.5f : 0.0f, y1 = y0 + 1.0f;
  Revolve(m, {{0.0f, y0}, {1.0f, y0}, {1.0f, y1}, {0.0f, y1}}, segments);
  return m;
}

Mesh UnitBox() {
  Mesh m;
  m.name = "box";
  for (int axis = 0; axis < 3; ++axis)
    for (int sign = -1; sign <= 1; sign += 2) {
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = static_cast<float>(sign);
      const Eigen::Vector3f u = Eigen::Vector3f::Unit((axis + 1) % 3), v = n.cross(u);
      const std::uint32_t a = Add(m, n - u - v, n), b = Add(m, n + u - v, n), c = Add(m, n + u + v, n), d = Add(m, n - u + v, n);
      Tri(m, a, b, c);
      Tri(m, a, c, d);
    }
  return m;
}

Mesh UnitArrow(float shaft, float head, float head_length, int segments) {
  Mesh m;
  m.name = "arrow";
  const float neck = 1.0f - head_length;
  Revolve(m, {{0.0f, 0.0f}, {shaft, 0.0f}, {shaft, neck}, {head, neck}, {0.0f, 1.0f}}, segments);
  return m;
}

}  // namespace view
