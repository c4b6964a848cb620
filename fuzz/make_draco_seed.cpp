// Writes fuzz/seeds/scene/draco.glb: a small grid compressed with libdraco's encoder, as a GLB whose
// primitive uses KHR_draco_mesh_compression, so the scene fuzzer's corpus reaches the Draco path
// without sample models. Python cannot encode Draco, hence this tool (built in the fuzz build).
//
//   build-fuzz/fuzz/make_draco_seed fuzz/seeds/scene/draco.glb
#include <draco/compression/encode.h>
#include <draco/mesh/triangle_soup_mesh_builder.h>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace {

constexpr int kCells = 3;  // a kCells x kCells grid of quads: 18 triangles, small enough to mutate

void append_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

// GLB 2.0: header, JSON chunk (space padded), BIN chunk (zero padded).
std::vector<std::uint8_t> glb(std::string json, std::vector<std::uint8_t> bin) {
  while (json.size() % 4) json += ' ';
  while (bin.size() % 4) bin.push_back(0);
  std::vector<std::uint8_t> out;
  append_u32(out, 0x46546C67);
  append_u32(out, 2);
  append_u32(out, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
  append_u32(out, static_cast<std::uint32_t>(json.size()));
  append_u32(out, 0x4E4F534A);
  out.insert(out.end(), json.begin(), json.end());
  append_u32(out, static_cast<std::uint32_t>(bin.size()));
  append_u32(out, 0x004E4942);
  out.insert(out.end(), bin.begin(), bin.end());
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_draco_seed OUT.glb\n");
    return 2;
  }
  draco::TriangleSoupMeshBuilder builder;
  builder.Start(kCells * kCells * 2);
  const int pos = builder.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
  const int nrm = builder.AddAttribute(draco::GeometryAttribute::NORMAL, 3, draco::DT_FLOAT32);
  const int uv = builder.AddAttribute(draco::GeometryAttribute::TEX_COORD, 2, draco::DT_FLOAT32);
  int face = 0;
  for (int y = 0; y < kCells; ++y) {
    for (int x = 0; x < kCells; ++x) {
      auto p = [&](int dx, int dy) {
        return std::vector<float>{float(x + dx) / kCells, float(y + dy) / kCells, 0.1f * float((x + y) % 2)};
      };
      const std::vector<float> tris[2][3] = {{p(0, 0), p(1, 0), p(1, 1)}, {p(0, 0), p(1, 1), p(0, 1)}};
      for (const auto& tri : tris) {
        const draco::FaceIndex f(face++);
        builder.SetAttributeValuesForFace(pos, f, tri[0].data(), tri[1].data(), tri[2].data());
        const float n[3] = {0, 0, 1};
        builder.SetAttributeValuesForFace(nrm, f, n, n, n);
        const float t[3][2] = {{tri[0][0], 1 - tri[0][1]}, {tri[1][0], 1 - tri[1][1]}, {tri[2][0], 1 - tri[2][1]}};
        builder.SetAttributeValuesForFace(uv, f, t[0], t[1], t[2]);
      }
    }
  }
  const std::unique_ptr<draco::Mesh> mesh = builder.Finalize();
  draco::Encoder encoder;
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, 14);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::NORMAL, 10);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::TEX_COORD, 12);
  draco::EncoderBuffer buffer;
  const draco::Status status = encoder.EncodeMeshToBuffer(*mesh, &buffer);
  if (!status.ok()) {
    std::fprintf(stderr, "make_draco_seed: %s\n", status.error_msg());
    return 1;
  }
  const std::vector<std::uint8_t> bin(buffer.data(), buffer.data() + buffer.size());
  const auto id = [&](int a) { return mesh->attribute(a)->unique_id(); };
  const std::size_t points = mesh->num_points(), faces = mesh->num_faces();

  using nlohmann::json;
  const json doc = {
      {"asset", {{"version", "2.0"}, {"generator", "flythrough fuzz/make_draco_seed.cpp"}}},
      {"extensionsUsed", {"KHR_draco_mesh_compression"}},
      {"extensionsRequired", {"KHR_draco_mesh_compression"}},
      {"buffers", {{{"byteLength", bin.size()}}}},
      {"bufferViews", {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", bin.size()}}}},
      {"accessors",
       {{{"componentType", 5126}, {"count", points}, {"type", "VEC3"}, {"min", {0, 0, 0}}, {"max", {1, 1, 0.1}}},
        {{"componentType", 5126}, {"count", points}, {"type", "VEC3"}},
        {{"componentType", 5126}, {"count", points}, {"type", "VEC2"}},
        {{"componentType", 5125}, {"count", faces * 3}, {"type", "SCALAR"}}}},
      {"meshes",
       {{{"primitives",
          {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}}},
            {"indices", 3},
            {"extensions",
             {{"KHR_draco_mesh_compression",
               {{"bufferView", 0},
                {"attributes", {{"POSITION", id(pos)}, {"NORMAL", id(nrm)}, {"TEXCOORD_0", id(uv)}}}}}}}}}}}}},
      {"nodes", {{{"mesh", 0}}}},
      {"scenes", {{{"nodes", {0}}}}},
      {"scene", 0}};
  const std::vector<std::uint8_t> bytes = glb(doc.dump(), bin);
  std::ofstream(argv[1], std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  std::printf("make_draco_seed: %zu points, %zu faces, %zu bytes -> %s\n", points, faces, bytes.size(), argv[1]);
  return 0;
}
