// KHR_draco_mesh_compression: a mesh compressed here with libdraco's encoder decodes to the same
// triangles, within the quantization the encoder was asked for.
#include "gltf_builder.h"
#include "scene/detail/draco_header.h"

#include <draco/compression/encode.h>
#include <draco/mesh/triangle_soup_mesh_builder.h>
#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace flythrough {
namespace {

using namespace flythrough::test;

constexpr int kCells = 10;  // a kCells x kCells grid of quads on z = 0, 0..1 in x and y

struct Encoded {
  std::vector<std::uint8_t> bytes;
  std::size_t points = 0, faces = 0;
  int position_id = 0, normal_id = 0, uv_id = 0;
};

// method: draco::MESH_SEQUENTIAL_ENCODING, MESH_EDGEBREAKER_ENCODING, or -1 for the encoder's choice.
Encoded encode_grid(int method = -1) {
  draco::TriangleSoupMeshBuilder builder;
  builder.Start(kCells * kCells * 2);
  const int pos = builder.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
  const int nrm = builder.AddAttribute(draco::GeometryAttribute::NORMAL, 3, draco::DT_FLOAT32);
  const int uv = builder.AddAttribute(draco::GeometryAttribute::TEX_COORD, 2, draco::DT_FLOAT32);
  int face = 0;
  for (int y = 0; y < kCells; ++y) {
    for (int x = 0; x < kCells; ++x) {
      auto p = [&](int dx, int dy) { return glm::vec3(float(x + dx) / kCells, float(y + dy) / kCells, 0); };
      const glm::vec3 corners[2][3] = {{p(0, 0), p(1, 0), p(1, 1)}, {p(0, 0), p(1, 1), p(0, 1)}};
      for (const auto& tri : corners) {
        const draco::FaceIndex f(face++);
        builder.SetAttributeValuesForFace(pos, f, &tri[0], &tri[1], &tri[2]);
        const glm::vec3 n(0, 0, 1);
        builder.SetAttributeValuesForFace(nrm, f, &n, &n, &n);
        const glm::vec2 t[3] = {{tri[0].x, 1 - tri[0].y}, {tri[1].x, 1 - tri[1].y}, {tri[2].x, 1 - tri[2].y}};
        builder.SetAttributeValuesForFace(uv, f, &t[0], &t[1], &t[2]);
      }
    }
  }
  std::unique_ptr<draco::Mesh> mesh = builder.Finalize();
  draco::Encoder encoder;
  if (method >= 0) encoder.SetEncodingMethod(method);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, 16);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::NORMAL, 10);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::TEX_COORD, 12);
  draco::EncoderBuffer buffer;
  const draco::Status status = encoder.EncodeMeshToBuffer(*mesh, &buffer);
  EXPECT_TRUE(status.ok()) << status.error_msg();
  Encoded e;
  e.bytes.assign(buffer.data(), buffer.data() + buffer.size());
  e.points = mesh->num_points();
  e.faces = mesh->num_faces();
  e.position_id = static_cast<int>(mesh->attribute(pos)->unique_id());
  e.normal_id = static_cast<int>(mesh->attribute(nrm)->unique_id());
  e.uv_id = static_cast<int>(mesh->attribute(uv)->unique_id());
  return e;
}

GltfBuilder draco_scene(const Encoded& e) {
  GltfBuilder b;
  b.doc["extensionsUsed"] = {"KHR_draco_mesh_compression"};
  b.doc["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  const int view = b.view(e.bytes);
  // Attribute and index accessors describe the decoded data and have no buffer view.
  const int pos = b.accessor(-1, kFloat, e.points, "VEC3");
  const int nrm = b.accessor(-1, kFloat, e.points, "VEC3");
  const int uv = b.accessor(-1, kFloat, e.points, "VEC2");
  const int idx = b.accessor(-1, kUInt, e.faces * 3, "SCALAR");
  json prim = {{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv}}},
               {"indices", idx},
               {"extensions",
                {{"KHR_draco_mesh_compression",
                  {{"bufferView", view},
                   {"attributes", {{"POSITION", e.position_id}, {"NORMAL", e.normal_id}, {"TEXCOORD_0", e.uv_id}}}}}}}};
  b.scene({b.node({{"mesh", b.add("meshes", {{"primitives", json::array({prim})}})}})});
  return b;
}

TEST(Draco, DecodesToTheEncodedTriangles) {
  const Encoded e = encode_grid();
  const GltfBuilder b = draco_scene(e);
  for (const bool glb : {false, true}) {
    const Loaded r = glb ? loaded_scene_from_memory(b.glb(), {}, "draco.glb") : load(b);
    ASSERT_TRUE(r) << error_text(r);
    EXPECT_TRUE(r.warnings.empty()) << warnings_text(r);
    ASSERT_EQ(r.scene->primitives.size(), 1u);
    const Primitive& p = r.scene->primitives[0];
    EXPECT_EQ(p.triangle_count(), std::size_t(kCells * kCells * 2));
    EXPECT_EQ(p.vertex_count(), e.points);
    EXPECT_FALSE(p.normals_generated);
    // 16-bit positions over a unit range: error <= 1/65535 per axis; 1e-4 leaves margin.
    constexpr float kPos = 1e-4f;
    for (const glm::vec3& v : p.positions) {
      EXPECT_NEAR(v.x * kCells, std::round(v.x * kCells), kPos * kCells);
      EXPECT_NEAR(v.y * kCells, std::round(v.y * kCells), kPos * kCells);
      EXPECT_NEAR(v.z, 0.0f, kPos);
    }
    EXPECT_NEAR(r.scene->bounds.min.x, 0.0f, kPos);
    EXPECT_NEAR(r.scene->bounds.max.y, 1.0f, kPos);
    // 10-bit octahedral normals: within ~0.2 degrees; 1e-2 on the dot product.
    for (const glm::vec3& n : p.normals) EXPECT_GT(glm::dot(n, glm::vec3(0, 0, 1)), 1 - 1e-2f);
    // Each triangle still faces +Z (winding survives compression).
    for (std::size_t t = 0; t < p.indices.size(); t += 3) {
      const glm::vec3 c = glm::cross(p.positions[p.indices[t + 1]] - p.positions[p.indices[t]],
                                     p.positions[p.indices[t + 2]] - p.positions[p.indices[t]]);
      EXPECT_GT(c.z, 0) << "triangle " << t / 3;
    }
    // 12-bit UVs: v = 1 - y to within 1/4095.
    for (std::size_t i = 0; i < p.vertex_count(); ++i) {
      EXPECT_NEAR(p.texcoords0[i].x, p.positions[i].x, 1e-3f);
      EXPECT_NEAR(p.texcoords0[i].y, 1 - p.positions[i].y, 1e-3f);
    }
  }
}

TEST(Draco, CorruptDataAndBadIdsAreErrors) {
  Encoded e = encode_grid();
  Encoded broken = e;
  broken.bytes.resize(broken.bytes.size() / 3);
  Loaded r = load(draco_scene(broken));
  ASSERT_FALSE(r);
  EXPECT_EQ(r.scene.error().where, "meshes[0].primitives[0].extensions.KHR_draco_mesh_compression");
  EXPECT_NE(r.scene.error().what.find("Draco decoding failed"), std::string::npos) << r.scene.error().message();
  for (std::uint8_t& byte : broken.bytes) byte = 0xA5;  // garbage of the same length
  EXPECT_FALSE(load(draco_scene(broken)));
  Encoded bad_id = e;
  bad_id.normal_id = 42;
  r = load(draco_scene(bad_id));
  ASSERT_FALSE(r);
  EXPECT_NE(r.scene.error().what.find("no attribute with id 42"), std::string::npos) << r.scene.error().message();
}

TEST(DracoHeader, DeclaredCountsAreTheDecodedOnes) {
  for (const int method : {draco::MESH_SEQUENTIAL_ENCODING, draco::MESH_EDGEBREAKER_ENCODING}) {
    const Encoded e = encode_grid(method);
    const Result<detail::DracoCounts> counts = detail::read_draco_counts(e.bytes);
    ASSERT_TRUE(counts) << "method " << method << ": " << counts.error().what;
    EXPECT_EQ(counts->edgebreaker, method == draco::MESH_EDGEBREAKER_ENCODING);
    EXPECT_EQ(counts->faces, e.faces) << "method " << method;
    // Sequential streams store the points; edgebreaker its connectivity's vertices (at least the
    // grid's 121 corners) plus one per split symbol (at most one per face).
    const std::uint64_t corners = (kCells + 1) * (kCells + 1);
    if (method == draco::MESH_SEQUENTIAL_ENCODING) {
      EXPECT_EQ(counts->vertices, e.points);
    } else {
      EXPECT_GE(counts->vertices, corners);
      EXPECT_LE(counts->vertices, corners + e.faces);
    }
  }
}

TEST(DracoHeader, NotDracoTruncatedOrContradictoryHeadersAreErrors) {
  const Encoded e = encode_grid(draco::MESH_EDGEBREAKER_ENCODING);
  std::vector<std::uint8_t> bytes = e.bytes;
  bytes[0] = 'X';
  EXPECT_EQ(detail::read_draco_counts(bytes).error().what, "not a Draco stream (no DRACO header)");
  bytes = e.bytes;
  bytes[7] = 0;  // encoder type 0: a point cloud
  EXPECT_EQ(detail::read_draco_counts(bytes).error().what, "Draco stream is not a triangle mesh (encoder type 0)");
  bytes.assign(e.bytes.begin(), e.bytes.begin() + 13);
  EXPECT_EQ(detail::read_draco_counts(bytes).error().what, "Draco stream ends inside its header");
}

// A stream whose header declares 2^28 faces (the rest unchanged, so the file stays ~1 KB) is
// refused from its header, before libdraco allocates ~13 GB for them.
TEST(Draco, HugeDeclaredCountsAreRefusedBeforeDecoding) {
  Encoded e = encode_grid(draco::MESH_SEQUENTIAL_ENCODING);
  // Bitstream 2.2, no metadata: the face count is the varint right after the 11-byte header.
  ASSERT_EQ(e.bytes[5], 2);
  ASSERT_EQ(e.bytes[6], 2);
  ASSERT_EQ(e.bytes[11], 0x80 | (200 & 0x7f));  // 200 faces: two varint bytes
  ASSERT_EQ(e.bytes[12], 200 >> 7);
  const std::uint8_t huge[] = {0x80, 0x80, 0x80, 0x80, 0x01};  // 2^28
  e.bytes.erase(e.bytes.begin() + 11, e.bytes.begin() + 13);
  e.bytes.insert(e.bytes.begin() + 11, std::begin(huge), std::end(huge));
  const Loaded r = load(draco_scene(e));
  ASSERT_FALSE(r);
  EXPECT_EQ(r.scene.error().where, "meshes[0].primitives[0].extensions.KHR_draco_mesh_compression");
  EXPECT_NE(r.scene.error().what.find("Draco decoder (268435456 faces, 121 vertices declared) needs"),
            std::string::npos)
      << r.scene.error().message();
}

}  // namespace
}  // namespace flythrough
