// --annotations coco (app/coco_annotations.h, docs/dataset.md): the RLE masks, decoded by this
// test's own reader (maskApi.c's rleFrString written again here, not the project's decoder), equal
// the id pass; boxes equal the masks' bounds; a box one pixel off is refused; a chunked job's
// joined COCO file equals a one-machine run's byte for byte.
#include "app/coco_annotations.h"
#include "image/coco_rle.h"
#include "image/png_gray.h"
#include "run_command.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace flythrough::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// The test's own COCO reader: compressed string -> counts -> a row-major 0/1 mask of h x w.
std::vector<std::uint8_t> decode_mask(const std::string& s, int h, int w) {
  std::vector<long long> counts;
  for (std::size_t p = 0; p < s.size();) {
    long long x = 0;
    int k = 0;
    bool more = true;
    while (more) {
      const long long c = s[p] - 48;
      x |= (c & 0x1f) << (5 * k);
      more = c & 0x20;
      ++p, ++k;
      if (!more && (c & 0x10)) x |= -1LL << (5 * k);
    }
    if (counts.size() > 2) x += counts[counts.size() - 2];
    counts.push_back(x);
  }
  std::vector<std::uint8_t> mask(std::size_t(h) * w, 2);  // 2: not covered by any run
  long long at = 0;
  for (std::size_t i = 0; i < counts.size(); ++i)
    for (long long n = 0; n < counts[i]; ++n, ++at)
      if (at < (long long)h * w) mask[std::size_t(at % h) * w + std::size_t(at / h)] = i % 2;  // column-major
  EXPECT_EQ(at, (long long)h * w) << "the runs must cover the image exactly";
  return mask;
}

// [x, y, w, h] of the 1s of a row-major mask.
std::vector<int> bounds_of(const std::vector<std::uint8_t>& mask, int h, int w) {
  int x0 = w, y0 = h, x1 = -1, y1 = -1;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (mask[std::size_t(y) * w + x] == 1)
        x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
  return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

FloatImage ids_image(int w, int h, const std::vector<int>& values) {
  FloatImage image = make_float_image(w, h, 1);
  for (std::size_t i = 0; i < values.size(); ++i) image.pixels[i] = float(values[i]);
  return image;
}

TEST(CocoRle, KnownStringsOfPycocotools) {
  // The strings pycocotools 2.0.11's mask.encode(np.asfortranarray(m)) gives for 10 x 1 and 198 x 1
  // masks with these runs (checked once with it; the arithmetic by maskApi.c's rules is beside them).
  const std::vector<std::uint32_t> counts{3, 2, 5};
  EXPECT_EQ(coco_rle_string(counts), "325");
  const std::vector<std::uint32_t> longer{0, 100, 7, 90, 1};
  // 100 = 0b11_00100: groups 4 (more) and 3 -> 'T' '3'; 90 - 100 = -10 -> 22 -> 'F'; 1 - 7 = -6 -> 26 -> 'J'.
  EXPECT_EQ(coco_rle_string(longer), "0T37FJ");
  const auto back = coco_rle_counts("0T37FJ");
  ASSERT_TRUE(back) << back.error().message();
  EXPECT_EQ(*back, longer);
  EXPECT_FALSE(coco_rle_counts("0T"));     // cut inside a count
  EXPECT_FALSE(coco_rle_counts("3\x7f"));  // outside '0'..'o'
}

TEST(CocoRle, ObjectsOfAnIdImageDecodeToItsPixels) {
  // 5 x 4, ids 0 (background), 2, 7; id 7's run crosses from one column into the next.
  const int w = 5, h = 4;
  const std::vector<int> values{0, 2, 2, 0, 7,  //
                                0, 2, 0, 0, 7,  //
                                0, 0, 0, 7, 7,  //
                                0, 0, 0, 7, 0};
  const auto objects = find_frame_objects(ids_image(w, h, values), {});
  ASSERT_EQ(objects.size(), 2u);
  for (const FrameObject& o : objects) {
    const auto mask = decode_mask(o.counts, h, w);
    for (std::size_t i = 0; i < values.size(); ++i) EXPECT_EQ(mask[i], values[i] == o.box.id ? 1 : 0) << i;
    EXPECT_EQ(bounds_of(mask, h, w), (std::vector<int>{o.box.x, o.box.y, o.box.w, o.box.h}));
    EXPECT_EQ(o.box.pixels, std::count(values.begin(), values.end(), o.box.id));
    EXPECT_EQ(o.category_id, o.box.id);  // no class table: one category per node
  }
  EXPECT_EQ((std::vector<int>{objects[1].box.x, objects[1].box.y, objects[1].box.w, objects[1].box.h}),
            (std::vector<int>{3, 0, 2, 4}));
  // With a class table, ids without a class are category 0 (left out of the COCO file).
  const std::vector<std::uint16_t> class_of{0, 0, 1, 0, 0, 0, 0, 0};
  const auto classed = find_frame_objects(ids_image(w, h, values), class_of);
  EXPECT_EQ(classed[0].category_id, 1);
  EXPECT_EQ(classed[1].category_id, 0);
}

// Random id images (runs of every length, long and short, crossing columns): every object's mask
// decodes to its pixels, and the project's decoder reads back the counts the encoder was given.
TEST(CocoRle, RandomIdImagesRoundTrip) {
  std::uint32_t state = 12345;
  const auto next = [&] { return state = state * 1664525u + 1013904223u; };
  for (int round = 0; round < 20; ++round) {
    const int w = 1 + int(next() % 97), h = 1 + int(next() % 61);
    std::vector<int> values(std::size_t(w) * h);
    int id = 0;
    for (int& v : values) {
      if (next() % 16 == 0) id = int(next() % 6) * (int(next() % 3000) + 1);  // a new run, ids up to 15000
      v = id;
    }
    for (const FrameObject& o : find_frame_objects(ids_image(w, h, values), {})) {
      const auto mask = decode_mask(o.counts, h, w);
      for (std::size_t i = 0; i < values.size(); ++i) ASSERT_EQ(mask[i], values[i] == o.box.id ? 1 : 0) << round;
      ASSERT_TRUE(parse_frame_objects(frame_objects_json(w, h, {o}), "f.json", w, h)) << round;
    }
  }
}

// The sensitivity case: the part's reader decodes each mask and refuses a box one pixel off.
TEST(CocoRle, ABoxOnePixelOffIsRefused) {
  const int w = 5, h = 4;
  const std::vector<int> values{0, 2, 2, 0, 0, 0, 2, 0, 0, 7, 0, 0, 0, 7, 7, 0, 0, 0, 7, 0};
  const std::string text = frame_objects_json(w, h, find_frame_objects(ids_image(w, h, values), {}));
  ASSERT_TRUE(parse_frame_objects(text, "f.json", w, h));
  for (int field = 0; field < 4; ++field) {
    for (int delta : {-1, 1}) {
      Json doc = Json::parse(text);
      Json& v = doc["objects"][1]["bbox"][field];
      v = v.get<int>() + delta;
      const auto parsed = parse_frame_objects(doc.dump(), "f.json", w, h);
      ASSERT_FALSE(parsed) << field << " " << delta;
      EXPECT_EQ(parsed.error().message(), "f.json: /objects/1: bbox is not the mask's bounds") << field << delta;
    }
  }
  Json doc = Json::parse(text);
  doc["objects"][0]["area"] = 4;
  EXPECT_EQ(parse_frame_objects(doc.dump(), "f.json", w, h).error().message(),
            "f.json: /objects/0: area 4 but the mask has 3");
  EXPECT_EQ(parse_frame_objects(text, "f.json", w + 1, h).error().message(),
            "f.json: /width: the frame's part is not of the job's size 6x4");
}

// Damaged parts (a frame's objects file) are one-line errors naming the key; verify lists the frame.
TEST(CocoRle, DamagedPartsNameTheKey) {
  const std::string head = R"({"width": 5, "height": 4, "objects": [)";
  const std::pair<std::string, std::string> cases[] = {
      {R"({"width": 5})", "f.json: /width: the frame's part is not of the job's size 5x4"},
      {R"({"width": 5, "height": 4})", "f.json: /objects: missing or not a list"},
      {head + R"(3]})", "f.json: /objects/0: has the wrong type"},
      {head + R"({"id": 0, "category_id": 1, "area": 1}]})", "f.json: /objects/0/id: must be an integer in 1..65535"},
      {head + R"({"id": 1, "category_id": 1, "area": 1, "bbox": [0, 0, 1]}]})",
       "f.json: /objects/0/bbox: must be [x, y, w, h] of whole pixels in the image"},
      {head +
           R"({"id": 1, "category_id": 1, "area": 1, "bbox": [0, 0, 1, 1], "segmentation": {"size": [5, 4], "counts": ""}}]})",
       "f.json: /objects/0/segmentation: must be {\"size\": [h, w], \"counts\": RLE string} of this job's size"},
      {head +
           R"({"id": 1, "category_id": 1, "area": 1, "bbox": [0, 0, 1, 1], "segmentation": {"size": [4, 5], "counts": "0\u007f"}}]})",
       "f.json: /objects/0/segmentation/counts: character 1: not a COCO RLE string"},
      {head +
           R"({"id": 1, "category_id": 1, "area": 1, "bbox": [0, 0, 1, 1], "segmentation": {"size": [4, 5], "counts": "01"}}]})",
       "f.json: /objects/0: the mask's runs cover 1 pixels, not w * h = 20"},
  };
  for (const auto& [text, message] : cases) {
    const auto parsed = parse_frame_objects(text, "f.json", 5, 4);
    ASSERT_FALSE(parsed) << text;
    EXPECT_EQ(parsed.error().message(), message) << text;
  }
  // Ids must be ascending, each once.
  const std::vector<int> values(20, 3);
  Json doc = Json::parse(frame_objects_json(5, 4, find_frame_objects(ids_image(5, 4, values), {})));
  doc["objects"].push_back(doc["objects"][0]);
  EXPECT_EQ(parse_frame_objects(doc.dump(), "f.json", 5, 4).error().message(),
            "f.json: /objects/1/id: ids must be ascending, each once");
}

// Each annotation's mask is the id pass's pixels of its node, its bbox the mask's bounds, its area
// the pixel count; cameras.json lists the same boxes per frame.
TEST(CocoAnnotations, MasksEqualTheIdPass) {
  const fs::path dir = test::fresh_dir("ft_coco", "masks");
  const auto run = run_flythrough("render -o " + dir.string() +
                                  " --size 64x36 --fps 1 --samples 2 --quiet --frames 2-3 --passes color,id"
                                  " --annotations coco");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Json coco = Json::parse(slurp(dir / "coco_instances.json"));
  const Json cameras = Json::parse(slurp(dir / "cameras.json"));
  ASSERT_EQ(coco["images"].size(), 2u);
  EXPECT_EQ(coco["images"][0], Json::parse(R"({"id": 2, "file_name": "frame_00002.png", "width": 64, "height": 36})"));
  EXPECT_EQ(coco["categories"].size(), cameras["object_ids"].size());
  int checked = 0;
  for (int frame = 0; frame < 2; ++frame) {
    const int k = 2 + frame;
    const auto ids = read_png_gray16((dir / ("frame_0000" + std::to_string(k) + ".id.png")).string());
    ASSERT_TRUE(ids) << ids.error().message();
    const Json& boxes = cameras["frames"][frame]["objects"];
    std::size_t listed = 0;
    for (const Json& a : coco["annotations"]) {
      if (a["image_id"] != k) continue;
      const int id = a["category_id"];
      EXPECT_EQ(a["iscrowd"], 0);
      EXPECT_EQ(a["segmentation"]["size"], Json::array({36, 64}));
      const auto mask = decode_mask(a["segmentation"]["counts"], 36, 64);
      long long pixels = 0;
      for (std::size_t i = 0; i < mask.size(); ++i) {
        ASSERT_EQ(mask[i], ids->pixels[i] == id ? 1 : 0) << "frame " << k << " id " << id << " pixel " << i;
        pixels += mask[i];
      }
      EXPECT_EQ(a["area"], pixels);
      EXPECT_EQ(a["bbox"], Json(bounds_of(mask, 36, 64)));
      ASSERT_LT(listed, boxes.size());
      EXPECT_EQ(boxes[listed]["id"], id);
      EXPECT_EQ(boxes[listed]["bbox"], a["bbox"]);
      EXPECT_EQ(boxes[listed++]["pixels"], pixels);
      ++checked;
    }
    EXPECT_EQ(listed, boxes.size());
    // Every id in the pass has its annotation.
    std::vector<std::uint16_t> present(ids->pixels.begin(), ids->pixels.end());
    std::sort(present.begin(), present.end());
    present.erase(std::unique(present.begin(), present.end()), present.end());
    EXPECT_EQ(present.size() - (present.front() == 0 ? 1 : 0), boxes.size());
  }
  EXPECT_GE(checked, 4);  // the default scene shows several nodes in these frames
}

// Two chunks into one folder, joined by verify, give the one-machine run's files byte for byte.
TEST(CocoAnnotations, ChunkedJobJoinsToTheOneMachineFiles) {
  const fs::path dir = test::fresh_dir("ft_coco", "chunks");
  const std::string scene = std::string(FLYTHROUGH_SOURCE_DIR) + "/scenes/default.glb";
  const std::string common = " --size 48x27 --fps 1 --samples 2 --quiet --frames 0-5 --passes color --annotations coco";
  ASSERT_EQ(run_flythrough("render " + scene + " -o " + (dir / "one").string() + common).exit_code, 0);
  const auto first = run_flythrough("render " + scene + " -o " + (dir / "farm").string() + common + " --chunk 0/2");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_FALSE(fs::exists(dir / "farm/coco_instances.json"));  // chunk 1's frames are not there yet
  ASSERT_TRUE(fs::exists(dir / "farm/frame_00002.objects.json"));
  EXPECT_FALSE(fs::exists(dir / "farm/frame_00003.objects.json"));
  const auto partial = run_flythrough("verify " + (dir / "farm").string());
  EXPECT_EQ(partial.exit_code, 1);
  EXPECT_EQ(partial.out, "--frames 3-5\n");
  ASSERT_EQ(run_flythrough("render " + scene + " -o " + (dir / "farm").string() + common + " --chunk 1/2").exit_code,
            0);
  ASSERT_TRUE(fs::exists(dir / "farm/coco_instances.json"));  // the last chunk joined the parts
  fs::remove(dir / "farm/coco_instances.json");               // and verify joins them again
  const auto verified = run_flythrough("verify " + (dir / "farm").string());
  ASSERT_EQ(verified.exit_code, 0) << verified.err;
  for (const char* name : {"coco_instances.json", "cameras.json", "sequence.json"})
    EXPECT_EQ(slurp(dir / "farm" / name), slurp(dir / "one" / name)) << name;
  // verify with the inputs rebuilds cameras.json, boxes included, and finds it equal.
  const auto with_inputs = run_flythrough("verify " + (dir / "farm").string() + " " + scene);
  EXPECT_EQ(with_inputs.exit_code, 0) << with_inputs.err;
}

// --visibility's closed form: quad "Back" (node 0, x and y in -1..1 at z = 0) with quad "Front"
// (node 1, x in 0..2, y in -1.5..1.5, at z = 0.5) in front of its right half, seen from (0, 0, 5)
// along -z: the edge x = 0 projects onto the image's centre line at every depth, so Front hides
// exactly half of Back and visib_fract is 0.5. Tolerance: one pixel column of Back (its
// unoccluded height in pixels) over its unoccluded pixels, where the rasterizer's tie rule at the
// shared edge decides; a centred camera puts no pixel centre on it, so it is exact here.
TEST(CocoAnnotations, VisibleFractionOfAHalfHiddenQuadIsOneHalf) {
  const fs::path dir = test::fresh_dir("ft_coco", "visibility");
  fs::create_directories(dir);
  std::ofstream(dir / "scene.gltf")
      << R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0,1]}],"nodes":[{"name":"Back","mesh":0},{"name":"Front","mesh":0,"translation":[1,0,0.5],"scale":[1,1.5,1]}],"meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],"buffers":[{"byteLength":60,"uri":"data:application/octet-stream;base64,AACAvwAAgL8AAAAAAACAPwAAgL8AAAAAAACAPwAAgD8AAAAAAACAvwAAgD8AAAAAAAABAAIAAAACAAMA"}],"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":48},{"buffer":0,"byteOffset":48,"byteLength":12}],"accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[-1,-1,0],"max":[1,1,0]},{"bufferView":1,"componentType":5123,"count":6,"type":"SCALAR"}]})";
  std::ofstream(dir / "path.json") << R"({"duration": 1, "curve": {"points": [[0, 0, 5], [0, 0, 4]]},
      "orientation": {"mode": "center-of-interest", "center": [0, 0, 0]}})";
  const auto run = run_flythrough("render " + (dir / "scene.gltf").string() + " " + (dir / "path.json").string() +
                                  " -o " + (dir / "out").string() +
                                  " --size 160x90 --fps 1 --samples 2 --quiet --no-check --frames 0"
                                  " --annotations coco --visibility");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Json objects = Json::parse(slurp(dir / "out/cameras.json"))["frames"][0]["objects"];
  ASSERT_EQ(objects.size(), 2u);
  const Json& back = objects[0];
  EXPECT_EQ(back["id"], 1);
  const double alone = back["pixels_unoccluded"], rows = back["bbox_unoccluded"][3];
  EXPECT_NEAR(back["visib_fract"].get<double>(), 0.5, rows / alone);
  EXPECT_NEAR(back["visib_fract"].get<double>(), back["pixels"].get<double>() / alone, 1e-15);
  // Back's visible box is its unoccluded box's left half; Front is not hidden at all.
  EXPECT_EQ(back["bbox"][0], back["bbox_unoccluded"][0]);
  EXPECT_NEAR(back["bbox"][2].get<double>(), back["bbox_unoccluded"][2].get<double>() / 2, 1);
  EXPECT_EQ(objects[1]["visib_fract"], 1.0);
  EXPECT_EQ(objects[1]["bbox"], objects[1]["bbox_unoccluded"]);
}

// A frame's damaged part is a frame to re-render, as a damaged image is.
TEST(CocoAnnotations, VerifyNamesABrokenPart) {
  const fs::path dir = test::fresh_dir("ft_coco", "broken");
  ASSERT_EQ(run_flythrough("render -o " + dir.string() +
                           " --size 48x27 --fps 1 --samples 2 --quiet --frames 0-2 --annotations coco")
                .exit_code,
            0);
  std::ofstream(dir / "frame_00001.objects.json") << R"({"width": 48, "height": 27, "objects": [{"id": 1}]})";
  const auto run = run_flythrough("verify " + dir.string());
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out, "--frames 1\n");
  EXPECT_NE(run.err.find("frame_00001.objects.json: /objects/0/category_id: missing"), std::string::npos) << run.err;
}

// With --classes the categories are the table's classes and a node no class matches is left out.
TEST(CocoAnnotations, ClassTableGivesTheCategories) {
  const fs::path dir = test::fresh_dir("ft_coco", "classes");
  fs::create_directories(dir);
  std::ofstream(dir / "classes.json") << R"({"classes": [{"name": "ground", "nodes": ["Ground"]}]})";
  const auto run = run_flythrough("render -o " + (dir / "out").string() +
                                  " --size 48x27 --fps 1 --samples 2 --quiet --frames 3 --annotations coco --classes " +
                                  (dir / "classes.json").string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Json coco = Json::parse(slurp(dir / "out/coco_instances.json"));
  EXPECT_EQ(coco["categories"], Json::parse(R"([{"id": 1, "name": "ground"}])"));
  ASSERT_EQ(coco["annotations"].size(), 1u);  // the Ground node alone; the others have no class
  EXPECT_EQ(coco["annotations"][0]["category_id"], 1);
  const Json record = Json::parse(slurp(dir / "out/sequence.json"));
  EXPECT_EQ(record["classes"], Json::parse(R"([{"name": "ground", "nodes": ["Ground"]}])"));
  EXPECT_EQ(record["annotations"], Json::parse(R"(["coco"])"));
  // cameras.json still lists every visible node's box.
  EXPECT_GT(Json::parse(slurp(dir / "out/cameras.json"))["frames"][0]["objects"].size(), 1u);
}

// The recorded class table lets verify rebuild a semantic job's cameras.json from the inputs (it
// could not before the table was recorded).
TEST(CocoAnnotations, VerifyRebuildsASemanticJobFromTheRecordedTable) {
  const fs::path dir = test::fresh_dir("ft_coco", "semantic_verify");
  fs::create_directories(dir);
  std::ofstream(dir / "classes.json") << R"({"classes": [{"name": "ground", "nodes": ["Ground"]}]})";
  const std::string scene = std::string(FLYTHROUGH_SOURCE_DIR) + "/scenes/default.glb";
  const auto run = run_flythrough("render " + scene + " -o " + (dir / "out").string() +
                                  " --size 48x27 --fps 1 --samples 2 --quiet --frames 3 --passes color,id,semantic"
                                  " --annotations coco --classes " +
                                  (dir / "classes.json").string());
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto verified = run_flythrough("verify " + (dir / "out").string() + " " + scene);
  EXPECT_EQ(verified.exit_code, 0) << verified.err;
  // A table that differs from the one rendered with is found out through cameras.json's classes.
  std::string record = slurp(dir / "out/sequence.json");
  record.replace(record.find("\"ground\""), 8, "\"grass\" ");
  std::ofstream(dir / "out/sequence.json", std::ios::trunc) << record;
  EXPECT_EQ(run_flythrough("verify " + (dir / "out").string() + " " + scene).exit_code, 1);
}

// --skip-existing re-renders a frame whose part is missing and joins again; --clean knows the parts.
TEST(CocoAnnotations, SkipExistingAndCleanKnowTheParts) {
  const fs::path dir = test::fresh_dir("ft_coco", "resume");
  const std::string render =
      "render -o " + dir.string() + " --size 48x27 --fps 1 --samples 2 --quiet --frames 0-2 --annotations coco";
  ASSERT_EQ(run_flythrough(render).exit_code, 0);
  const std::string joined = slurp(dir / "coco_instances.json");
  fs::remove(dir / "frame_00001.objects.json");
  fs::remove(dir / "coco_instances.json");
  const auto png_time = fs::last_write_time(dir / "frame_00000.png");
  ASSERT_EQ(run_flythrough(render + " --skip-existing").exit_code, 0);
  EXPECT_TRUE(fs::exists(dir / "frame_00001.objects.json"));
  EXPECT_EQ(fs::last_write_time(dir / "frame_00000.png"), png_time);  // frame 0 was kept
  EXPECT_EQ(slurp(dir / "coco_instances.json"), joined);
  std::ofstream(dir / "frame_00099.objects.json") << "{}";  // past this path's 31 frames at --fps 1
  ASSERT_EQ(run_flythrough(render + " --skip-existing --clean").exit_code, 0);
  EXPECT_FALSE(fs::exists(dir / "frame_00099.objects.json"));
}

TEST(CocoAnnotations, BadOptionsAreOneLineErrors) {
  const fs::path dir = test::fresh_dir("ft_coco", "options");
  const auto bad = run_flythrough("render -o " + dir.string() + " --annotations yolo");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err, "flythrough: --annotations: \"yolo\" is not an annotation format (the one is coco)\n");
  const auto vis = run_flythrough("render -o " + dir.string() + " --visibility");
  EXPECT_EQ(vis.exit_code, 2);
  EXPECT_EQ(vis.err,
            "flythrough: --visibility: visible fractions are part of the COCO annotations: add --annotations coco\n");
  const auto video = run_flythrough("render -o " + (dir / "v.mp4").string() + " --annotations coco");
  EXPECT_EQ(video.exit_code, 2);
  EXPECT_EQ(video.err,
            "flythrough: --annotations: not with a video output: annotations name image files; render into a folder\n");
}

}  // namespace
}  // namespace flythrough::test
