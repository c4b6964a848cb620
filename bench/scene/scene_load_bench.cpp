// Load-time benchmark: generates a ~1M-triangle GLB (a displaced grid with positions, normals and
// UVs, uint32 indices), writes it to the temp folder and times load_scene on it. Prints the numbers;
// asserts nothing. Usage: scene_load_bench [grid_cells_per_side=708] [runs=5] [flat]
// "flat" leaves NORMAL out, so the loader un-indexes the mesh and computes flat normals.
#include "scene/detail/glb.h"
#include "scene/load_scene.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

int main(int argc, char** argv) {
  const int cells = argc > 1 ? std::max(1, std::atoi(argv[1])) : 708;  // 708^2 * 2 = 1,002,528 triangles
  const int runs = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  const bool flat = argc > 3 && std::string(argv[3]) == "flat";
  const int side = cells + 1;
  const std::size_t vertices = std::size_t(side) * std::size_t(side);
  std::vector<float> interleaved;  // position(3) normal(3) uv(2)
  interleaved.reserve(vertices * 8);
  for (int y = 0; y < side; ++y) {
    for (int x = 0; x < side; ++x) {
      const float u = float(x) / float(cells), v = float(y) / float(cells);
      const float h = 0.05f * std::sin(12.0f * u) * std::cos(9.0f * v);
      interleaved.insert(interleaved.end(), {u, h, v, 0.0f, 1.0f, 0.0f, u, v});
    }
  }
  std::vector<std::uint32_t> indices;
  indices.reserve(std::size_t(cells) * std::size_t(cells) * 6);
  for (int y = 0; y < cells; ++y) {
    for (int x = 0; x < cells; ++x) {
      const std::uint32_t a = std::uint32_t(y * side + x), b = a + 1, c = a + std::uint32_t(side), d = c + 1;
      indices.insert(indices.end(), {a, c, b, b, c, d});
    }
  }
  std::vector<std::uint8_t> bin(interleaved.size() * 4 + indices.size() * 4);
  std::memcpy(bin.data(), interleaved.data(), interleaved.size() * 4);
  std::memcpy(bin.data() + interleaved.size() * 4, indices.data(), indices.size() * 4);
  using nlohmann::json;
  const std::size_t vbytes = interleaved.size() * 4;
  json doc = {
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", json::array({{{"nodes", {0}}}})},
      {"nodes", json::array({{{"mesh", 0}}})},
      {"meshes",
       json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}}},
                                                  {"indices", 3}}})}}})},
      {"buffers", json::array({{{"byteLength", bin.size()}}})},
      {"bufferViews", json::array({{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", vbytes}, {"byteStride", 32}},
                                   {{"buffer", 0}, {"byteOffset", vbytes}, {"byteLength", indices.size() * 4}}})},
      {"accessors",
       json::array(
           {{{"bufferView", 0},
             {"componentType", 5126},
             {"count", vertices},
             {"type", "VEC3"},
             {"min", {0, -0.05, 0}},
             {"max", {1, 0.05, 1}}},
            {{"bufferView", 0}, {"byteOffset", 12}, {"componentType", 5126}, {"count", vertices}, {"type", "VEC3"}},
            {{"bufferView", 0}, {"byteOffset", 24}, {"componentType", 5126}, {"count", vertices}, {"type", "VEC2"}},
            {{"bufferView", 1}, {"componentType", 5125}, {"count", indices.size()}, {"type", "SCALAR"}}})},
  };
  if (flat) doc["meshes"][0]["primitives"][0]["attributes"].erase("NORMAL");
  const std::vector<std::uint8_t> glb = flythrough::write_glb(doc.dump(), bin);
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("flythrough-bench-" + std::to_string(::getpid()) + ".glb");
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(glb.data()), std::streamsize(glb.size()));

  std::printf("grid %dx%d: %zu vertices, %zu triangles, GLB %.1f MiB\n", cells, cells, vertices, indices.size() / 3,
              double(glb.size()) / (1 << 20));
  double best = 1e9, sum = 0;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const flythrough::Result<flythrough::Scene> r = flythrough::load_scene(path);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!r) {
      std::fprintf(stderr, "load failed: %s\n", r.error().message().c_str());
      std::filesystem::remove(path);
      return 1;
    }
    if (i == 0) std::printf("%s", flythrough::describe(*r).c_str());
    best = std::min(best, s);
    sum += s;
  }
  std::printf("load_scene: best %.3f s, mean %.3f s over %d runs\n", best, sum / runs, runs);
  std::filesystem::remove(path);
  return 0;
}
