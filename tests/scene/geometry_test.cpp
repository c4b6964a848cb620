// Strip/fan conversion, flat normals and tangent generation against closed forms.
#include "scene/geometry.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <random>

namespace flythrough {
namespace {

using Indices = std::vector<std::uint32_t>;

TEST(TriangleList, StripFollowsTheSpecOrder) {
  // glTF: strip triangle i = (v[i], v[i+1+i%2], v[i+2-i%2]).
  EXPECT_EQ(triangle_list(Topology::Strip, Indices{0, 1, 2, 3, 4}), (Indices{0, 1, 2, 1, 3, 2, 2, 3, 4}));
  EXPECT_EQ(triangle_list(Topology::Strip, Indices{7, 8}), Indices{});
}

TEST(TriangleList, FanFollowsTheSpecOrder) {
  // glTF: fan triangle i = (v[i+1], v[i+2], v[0]).
  EXPECT_EQ(triangle_list(Topology::Fan, Indices{0, 1, 2, 3, 4}), (Indices{1, 2, 0, 2, 3, 0, 3, 4, 0}));
  EXPECT_EQ(triangle_list(Topology::Fan, Indices{5, 6, 7}), (Indices{6, 7, 5}));
}

TEST(TriangleList, StripKeepsEveryTriangleCounterClockwise) {
  // A zig-zag strip in the XY plane, first triangle counter-clockwise: all must face +Z.
  const std::vector<glm::vec3> p = {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}, {2, 0, 0}, {2, 1, 0}};
  const Indices strip = {1, 0, 3, 2, 5, 4};  // top, bottom, top, ...: (1, 0, 3) is counter-clockwise
  const Indices tris = triangle_list(Topology::Strip, strip);
  ASSERT_EQ(tris.size(), 12u);
  for (std::size_t t = 0; t < tris.size(); t += 3) {
    const glm::vec3 n = glm::cross(p[tris[t + 1]] - p[tris[t]], p[tris[t + 2]] - p[tris[t]]);
    EXPECT_GT(n.z, 0) << "triangle " << t / 3;
  }
}

TEST(FlatNormals, PointTowardTheCounterClockwiseSide) {
  Primitive prim;
  prim.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  prim.texcoords0 = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  prim.indices = {0, 1, 2, 0, 2, 1};  // the first counter-clockwise from +Z, the second clockwise
  compute_flat_normals(prim);
  ASSERT_EQ(prim.positions.size(), 6u);
  ASSERT_EQ(prim.normals.size(), 6u);
  ASSERT_EQ(prim.texcoords0.size(), 6u);
  EXPECT_EQ(prim.indices, (Indices{0, 1, 2, 3, 4, 5}));
  for (int i = 0; i < 3; ++i) EXPECT_EQ(prim.normals[i], glm::vec3(0, 0, 1));
  for (int i = 3; i < 6; ++i) EXPECT_EQ(prim.normals[i], glm::vec3(0, 0, -1));
  // Un-indexing copies each corner's attributes.
  EXPECT_EQ(prim.positions[4], glm::vec3(1, 1, 0));
  EXPECT_EQ(prim.texcoords0[5], glm::vec2(1, 0));
  EXPECT_TRUE(prim.normals_generated);
}

TEST(FlatNormals, DegenerateTriangleGetsAUnitNormal) {
  Primitive prim;
  prim.positions = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}};
  prim.indices = {0, 1, 2};
  compute_flat_normals(prim);
  EXPECT_EQ(prim.normals[0], glm::vec3(0, 0, 1));
}

Primitive quad(const std::vector<glm::vec2>& uv) {
  Primitive prim;
  prim.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  prim.normals.assign(4, glm::vec3(0, 0, 1));
  prim.texcoords0 = uv;
  prim.indices = {0, 1, 2, 0, 2, 3};
  return prim;
}

TEST(Tangents, StandardMappingIsRightHanded) {
  // The usual glTF mapping of an upright quad: u grows with +x, v grows downward (-y).
  Primitive prim = quad({{0, 1}, {1, 1}, {1, 0}, {0, 0}});
  ASSERT_TRUE(generate_tangents(prim, 0));
  for (const glm::vec4& t : prim.tangents) {
    // 1e-6: exact arithmetic on 0/1 coordinates, only the normalization rounds.
    EXPECT_NEAR(t.x, 1, 1e-6f);
    EXPECT_NEAR(t.y, 0, 1e-6f);
    EXPECT_NEAR(t.z, 0, 1e-6f);
    EXPECT_EQ(t.w, 1.0f);  // bitangent cross(n, t) * w = +y = toward decreasing v
  }
}

TEST(Tangents, MirroredMappingFlipsHandedness) {
  Primitive prim = quad({{1, 1}, {0, 1}, {0, 0}, {1, 0}});  // u grows with -x
  ASSERT_TRUE(generate_tangents(prim, 0));
  for (const glm::vec4& t : prim.tangents) {
    EXPECT_NEAR(t.x, -1, 1e-6f);
    EXPECT_EQ(t.w, -1.0f);
  }
}

TEST(Tangents, RandomLinearMappingsGiveTheUDirection) {
  // Positions P = o + a u + b v on a random plane: the tangent is a made perpendicular to the
  // normal, and the handedness follows sign(dot(cross(n, a), -b)).
  std::mt19937 rng(1234);
  std::uniform_real_distribution<float> d(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const glm::vec3 o(d(rng), d(rng), d(rng)), a(d(rng), d(rng), d(rng)), b(d(rng), d(rng), d(rng));
    const glm::vec3 n = glm::normalize(glm::cross(a, b));
    if (!std::isfinite(n.x) || glm::length(glm::cross(a, b)) < 0.05f) continue;  // nearly degenerate
    Primitive prim;
    const std::vector<glm::vec2> uv = {{d(rng), d(rng)}, {d(rng), d(rng)}, {d(rng), d(rng)}};
    for (const glm::vec2& t : uv) prim.positions.push_back(o + a * t.x + b * t.y);
    const glm::vec3 face = glm::cross(prim.positions[1] - prim.positions[0], prim.positions[2] - prim.positions[0]);
    if (glm::length(face) < 0.01f) continue;  // UV triangle too thin for a well-conditioned solve
    prim.normals.assign(3, n);
    prim.texcoords1 = uv;
    prim.indices = {0, 1, 2};
    ASSERT_TRUE(generate_tangents(prim, 1));
    const glm::vec3 expected = glm::normalize(a - n * glm::dot(n, a));
    const float w = glm::dot(glm::cross(n, expected), -b) > 0 ? 1.0f : -1.0f;
    for (const glm::vec4& t : prim.tangents) {
      // 1e-3: single-precision solve of a 2x2 system whose determinant is >= ~0.01.
      EXPECT_NEAR(glm::dot(glm::vec3(t), expected), 1.0f, 1e-3f) << "trial " << trial;
      EXPECT_EQ(t.w, w) << "trial " << trial;
    }
  }
}

TEST(Tangents, RefusesWithoutTheUvSet) {
  Primitive prim = quad({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  EXPECT_FALSE(generate_tangents(prim, 1));
  EXPECT_TRUE(prim.tangents.empty());
}

TEST(Tangents, DegenerateUvsStillGiveUnitPerpendicularTangents) {
  Primitive prim = quad({{0.5f, 0.5f}, {0.5f, 0.5f}, {0.5f, 0.5f}, {0.5f, 0.5f}});
  ASSERT_TRUE(generate_tangents(prim, 0));
  for (const glm::vec4& t : prim.tangents) {
    EXPECT_NEAR(glm::length(glm::vec3(t)), 1.0f, 1e-6f);
    EXPECT_NEAR(t.z, 0.0f, 1e-6f);  // perpendicular to the +Z normal
  }
}

}  // namespace
}  // namespace flythrough
