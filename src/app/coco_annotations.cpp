#include "app/coco_annotations.h"

#include "app/frame_spec.h"
#include "app/render_job.h"

#include "image/atomic_file.h"
#include "image/coco_rle.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace flythrough {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;  // keys in the order written, as COCO files list them

namespace {

struct Runs {
  FrameObject object;
  int x1 = -1, y1 = -1;  // inclusive max corner
  std::vector<std::uint32_t> counts;
  std::uint32_t end = 0;  // column-major index after the last run of 1s
};

void add_run(Runs& r, std::uint32_t start, std::uint32_t length) {
  r.counts.push_back(start - r.end);
  r.counts.push_back(length);
  r.end = start + length;
}

}  // namespace

std::vector<FrameObject> find_frame_objects(const FloatImage& ids, std::span<const std::uint16_t> class_of) {
  const int w = ids.width, h = ids.height;
  std::vector<int> slot(65536, -1);
  std::vector<Runs> found;
  const auto runs_of = [&](std::uint16_t id) -> Runs& {
    if (slot[id] < 0) {
      slot[id] = int(found.size());
      Runs r;
      r.object.box = {id, w, h, 0, 0, 0};  // x, y start past the image: the first pixel lowers them
      r.object.category_id = class_of.empty() ? id : id < class_of.size() ? class_of[id] : 0;
      found.push_back(std::move(r));
    }
    return found[std::size_t(slot[id])];
  };
  std::uint16_t previous = 0;
  std::uint32_t start = 0, index = 0;
  for (int x = 0; x < w; ++x) {
    for (int y = 0; y < h; ++y, ++index) {  // COCO's order: down each column, columns left to right
      const auto id =
          std::uint16_t(std::clamp(ids.pixels[std::size_t(y) * std::size_t(w) + std::size_t(x)], 0.f, 65535.f));
      if (id != previous) {
        if (previous > 0) add_run(runs_of(previous), start, index - start);
        previous = id;
        start = index;
      }
      if (id == 0) continue;
      Runs& r = runs_of(id);
      ObjectBox& b = r.object.box;
      b.x = std::min(b.x, x), b.y = std::min(b.y, y), r.x1 = std::max(r.x1, x), r.y1 = std::max(r.y1, y);
      ++b.pixels;
    }
  }
  if (previous > 0) add_run(runs_of(previous), start, index - start);
  std::sort(found.begin(), found.end(), [](const Runs& a, const Runs& b) { return a.object.box.id < b.object.box.id; });
  std::vector<FrameObject> objects;
  for (Runs& r : found) {
    if (r.end < index) r.counts.push_back(index - r.end);  // the trailing 0s, as pycocotools ends
    r.object.box.w = r.x1 - r.object.box.x + 1;
    r.object.box.h = r.y1 - r.object.box.y + 1;
    r.object.counts = coco_rle_string(r.counts);
    objects.push_back(std::move(r.object));
  }
  return objects;
}

std::vector<int> ids_present(const FloatImage& ids) {
  std::vector<bool> seen(65536, false);
  for (const float v : ids.pixels) seen[std::size_t(std::clamp(v, 0.f, 65535.f))] = true;
  std::vector<int> present;
  for (int id = 1; id < 65535; ++id)  // 65535 is every node past 65534: no one node to draw alone
    if (seen[std::size_t(id)]) present.push_back(id);
  return present;
}

ObjectBox alone_box(const FloatImage& alone, int id) {
  ObjectBox box{id};
  int x0 = alone.width, y0 = alone.height, x1 = -1, y1 = -1;
  for (int y = 0; y < alone.height; ++y)
    for (int x = 0; x < alone.width; ++x) {
      if (alone.pixels[std::size_t(y) * std::size_t(alone.width) + std::size_t(x)] != float(id)) continue;
      x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
      ++box.alone_pixels;
    }
  if (box.alone_pixels > 0) box.alone_x = x0, box.alone_y = y0, box.alone_w = x1 - x0 + 1, box.alone_h = y1 - y0 + 1;
  return box;
}

void add_alone_boxes(std::vector<FrameObject>& objects, const std::vector<ObjectBox>& alone) {
  for (FrameObject& o : objects) {
    const auto found = std::find_if(alone.begin(), alone.end(), [&](const ObjectBox& b) { return b.id == o.box.id; });
    if (found == alone.end()) continue;
    ObjectBox& b = o.box;
    // Drawn alone it covers at least what shows of it (the same depth test, nothing in front).
    b.alone_pixels = std::max(found->alone_pixels, b.pixels);
    b.alone_x = found->alone_x, b.alone_y = found->alone_y, b.alone_w = found->alone_w, b.alone_h = found->alone_h;
  }
}

std::string frame_objects_json(int width, int height, const std::vector<FrameObject>& objects) {
  Json out = {{"width", width}, {"height", height}, {"objects", Json::array()}};
  for (const FrameObject& o : objects) {
    const ObjectBox& b = o.box;
    Json item = {{"id", b.id},
                 {"category_id", o.category_id},
                 {"bbox", {b.x, b.y, b.w, b.h}},
                 {"area", b.pixels},
                 {"segmentation", {{"size", {height, width}}, {"counts", o.counts}}}};
    if (b.alone_pixels > 0) {
      item["bbox_unoccluded"] = {b.alone_x, b.alone_y, b.alone_w, b.alone_h};
      item["area_unoccluded"] = b.alone_pixels;
    }
    out["objects"].push_back(std::move(item));
  }
  return out.dump() + "\n";
}

namespace {

// The file's bytes, sized by the file (never a buffer of the limit); too_large past `limit`.
std::string slurp_limited(const std::string& file, std::uintmax_t limit, bool& too_large) {
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(file, ec);
  too_large = !ec && size > limit;
  if (ec || too_large) return {};
  std::ifstream in(file, std::ios::binary);
  std::string text(std::size_t(size), '\0');
  in.read(text.data(), std::streamsize(size));
  text.resize(std::size_t(in.gcount()));
  return text;
}

// A JSON integer in min..max at `key` of `item`, or an error naming `at`/key.
Result<long long> integer_at(const Json& item, const std::string& at, const char* key, long long min, long long max) {
  const std::string pointer = at + "/" + key;
  if (!item.contains(key)) return fail("", pointer, "missing");
  const Json& v = item[key];
  if (!v.is_number_integer()) return fail("", pointer, "has the wrong type");
  const long long value =
      v.is_number_unsigned() && v.get<unsigned long long>() > (unsigned long long)max ? max + 1 : v.get<long long>();
  if (value < min || value > max)
    return fail("", pointer, "must be an integer in " + std::to_string(min) + ".." + std::to_string(max));
  return value;
}

// [x, y, w, h] of whole numbers in 0..max(width, height) at `key`, into four ints from `first` on
// (ObjectBox's x, y, w, h and alone_x .. alone_h are laid out so).
Status read_box(const Json& item, const std::string& at, const char* key, int width, int height, int& first) {
  const Json box = item.value(key, Json());
  const auto whole = [&](const Json& v) {
    return v.is_number_integer() && v.get<long long>() >= 0 && v.get<long long>() <= std::max(width, height);
  };
  if (!box.is_array() || box.size() != 4 || !std::all_of(box.begin(), box.end(), whole))
    return fail("", at + "/" + key, "must be [x, y, w, h] of whole pixels in the image");
  int* out = &first;
  for (std::size_t i = 0; i < 4; ++i) out[i] = box[i].get<int>();
  return {};
}

// The box, area and mask of the decoded runs; "" when they agree with the object's numbers.
std::string mask_problem(const FrameObject& o, const std::vector<std::uint32_t>& counts, int width, int height) {
  const long long total = (long long)width * height;
  long long at = 0, ones = 0;
  int x0 = width, y0 = height, x1 = -1, y1 = -1;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    if (i % 2 == 1 && counts[i] > 0) {
      const long long first = at, last = at + counts[i] - 1;
      if (last >= total) break;
      ones += counts[i];
      x0 = std::min(x0, int(first / height)), x1 = std::max(x1, int(last / height));
      // A run that crosses a column spans every row.
      y0 = std::min(y0, first / height != last / height ? 0 : int(first % height));
      y1 = std::max(y1, first / height != last / height ? height - 1 : int(last % height));
    }
    at += counts[i];
  }
  if (at != total)
    return "the mask's runs cover " + std::to_string(at) + " pixels, not w * h = " + std::to_string(total);
  if (ones != o.box.pixels) return "area " + std::to_string(o.box.pixels) + " but the mask has " + std::to_string(ones);
  if (ones == 0) return "an object with no pixels";
  if (x0 != o.box.x || y0 != o.box.y || x1 - x0 + 1 != o.box.w || y1 - y0 + 1 != o.box.h)
    return "bbox is not the mask's bounds";
  return "";
}

Result<FrameObject> parse_object(const Json& item, const std::string& at, int width, int height) {
  if (!item.is_object()) return fail("", at, "has the wrong type");
  FrameObject o;
  const auto id = integer_at(item, at, "id", 1, 65535);
  const auto category = integer_at(item, at, "category_id", 0, 65535);
  const auto area = integer_at(item, at, "area", 1, (long long)width * height);
  for (const auto* r : {&id, &category, &area})
    if (!*r) return fail(r->error());
  o.box.id = int(*id), o.category_id = int(*category), o.box.pixels = *area;
  if (Status box = read_box(item, at, "bbox", width, height, o.box.x); !box) return fail(box.error());
  const Json seg = item.value("segmentation", Json());
  if (!seg.is_object() || seg.value("size", Json()) != Json::array({height, width}) || !seg.contains("counts") ||
      !seg["counts"].is_string())
    return fail("", at + "/segmentation", "must be {\"size\": [h, w], \"counts\": RLE string} of this job's size");
  o.counts = seg["counts"].get<std::string>();
  const auto counts = coco_rle_counts(o.counts);
  if (!counts) return fail("", at + "/segmentation/counts", counts.error().where + ": " + counts.error().what);
  if (std::string problem = mask_problem(o, *counts, width, height); !problem.empty()) return fail("", at, problem);
  if (item.contains("area_unoccluded")) {
    const auto alone = integer_at(item, at, "area_unoccluded", o.box.pixels, (long long)width * height);
    if (!alone) return fail(alone.error());
    o.box.alone_pixels = *alone;
    if (Status box = read_box(item, at, "bbox_unoccluded", width, height, o.box.alone_x); !box)
      return fail(box.error());
  }
  return o;
}

}  // namespace

Result<std::vector<FrameObject>> parse_frame_objects(std::string_view text, const std::string& file, int width,
                                                     int height) {
  const Json root = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (root.is_discarded() || !root.is_object()) return fail(file, "(root)", "not a JSON object");
  if (root.value("width", Json()) != Json(width) || root.value("height", Json()) != Json(height))
    return fail(file, "/width",
                "the frame's part is not of the job's size " + std::to_string(width) + "x" + std::to_string(height));
  if (!root.contains("objects") || !root["objects"].is_array()) return fail(file, "/objects", "missing or not a list");
  std::vector<FrameObject> objects;
  for (std::size_t i = 0; i < root["objects"].size(); ++i) {
    const std::string at = "/objects/" + std::to_string(i);
    auto o = parse_object(root["objects"][i], at, width, height);
    if (!o) return fail(file, o.error().where, o.error().what);
    if (!objects.empty() && o->box.id <= objects.back().box.id)
      return fail(file, at + "/id", "ids must be ascending, each once");
    objects.push_back(std::move(*o));
  }
  return objects;
}

Result<std::vector<FrameObject>> read_frame_objects(const std::string& file, int width, int height) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return fail(file, "", "missing");
  bool too_large = false;
  const std::string text = slurp_limited(file, std::uintmax_t(64) << 20, too_large);
  if (too_large) return fail(file, "", "larger than 64 MiB: not a frame's objects file");
  return parse_frame_objects(text, file, width, height);
}

Result<std::map<int, std::vector<FrameObject>>> read_job_objects(const std::string& out_dir,
                                                                 const SequenceRecord& record) {
  auto job = record_frames(record);
  if (!job) return fail(job.error());
  std::map<int, std::vector<FrameObject>> all;
  for (const int k : *job) {
    const std::string file = (fs::path(out_dir) / frame_file_name(k, record.grid_frames, ".objects.json")).string();
    auto objects = read_frame_objects(file, record.width, record.height);
    if (!objects) return fail(objects.error());
    all.emplace(k, std::move(*objects));
  }
  return all;
}

std::map<int, std::vector<ObjectBox>> boxes_of(const std::map<int, std::vector<FrameObject>>& objects) {
  std::map<int, std::vector<ObjectBox>> boxes;
  for (const auto& [k, list] : objects)
    for (const FrameObject& o : list) boxes[k].push_back(o.box);
  for (const auto& [k, list] : objects) boxes.try_emplace(k);  // a frame with no object lists none
  return boxes;
}

namespace {

// The color frame's suffix of a recorded format (output_spec.h's frame_files).
std::string color_suffix(const std::string& format) {
  return format == "exr" ? ".exr" : format == "jpeg" ? ".jpg" : ".png";
}

// One item a line, so the file diffs and greps; each item compact.
void append_list(std::string& out, const char* key, const std::vector<std::string>& items, bool last) {
  out.append("\"").append(key).append("\": [");
  for (std::size_t i = 0; i < items.size(); ++i) out.append(i ? ",\n" : "\n").append(items[i]);
  out += items.empty() ? "]" : "\n]";
  out += last ? "\n" : ",\n";
}

}  // namespace

std::string coco_instances_json(const SequenceRecord& record, const std::map<int, std::vector<FrameObject>>& objects,
                                const std::vector<std::pair<int, std::string>>& object_ids) {
  std::vector<std::string> images, annotations, categories;
  long long next_id = 1;
  for (const auto& [k, list] : objects) {
    images.push_back(Json{
        {"id", k},
        {"file_name", frame_file_name(k, record.grid_frames, color_suffix(record.format))},
        {"width", record.width},
        {"height",
         record.height}}.dump());
    for (const FrameObject& o : list) {
      if (o.category_id == 0) continue;  // a node no class names: background to a detector
      const ObjectBox& b = o.box;
      annotations.push_back(Json{
          {"id", next_id++},
          {"image_id", k},
          {"category_id", o.category_id},
          {"segmentation", {{"size", {record.height, record.width}}, {"counts", o.counts}}},
          {"area", b.pixels},
          {"bbox", {b.x, b.y, b.w, b.h}},
          {"iscrowd", 0}}.dump());
    }
  }
  if (!record.classes.empty()) {
    for (std::size_t c = 0; c < record.classes.size(); ++c)
      categories.push_back(Json{{"id", c + 1}, {"name", record.classes[c].name}}.dump());
  } else {
    for (const auto& [id, name] : object_ids) categories.push_back(Json{{"id", id}, {"name", name}}.dump());
  }
  std::string out = "{\n";
  append_list(out, "images", images, false);
  append_list(out, "annotations", annotations, false);
  append_list(out, "categories", categories, true);
  return out + "}\n";
}

namespace {

// cameras.json's object_ids, the categories of a job without a class table.
Result<std::vector<std::pair<int, std::string>>> recorded_object_ids(const std::string& cameras_text,
                                                                     const std::string& file) {
  const Json root = Json::parse(cameras_text, nullptr, /*allow_exceptions=*/false);
  if (root.is_discarded() || !root.is_object()) return fail(file, "(root)", "not a JSON object");
  std::vector<std::pair<int, std::string>> ids;
  if (!root.contains("object_ids")) return ids;  // a scene with no drawn node
  if (!root["object_ids"].is_object()) return fail(file, "/object_ids", "has the wrong type");
  for (auto item = root["object_ids"].begin(); item != root["object_ids"].end(); ++item) {
    const std::string& key = item.key();
    if (key.empty() || key.size() > 5 || key.find_first_not_of("0123456789") != std::string::npos ||
        std::stoi(key) < 1 || std::stoi(key) > 65535 || !item.value().is_string())
      return fail(file, "/object_ids/" + key, "expected \"<id 1..65535>\": \"<node name>\"");
    ids.emplace_back(std::stoi(key), item.value().get<std::string>());
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

bool every_part_exists(const std::string& out_dir, const SequenceRecord& record, const FrameSet& job) {
  std::error_code ec;
  for (const int k : job)
    if (!fs::is_regular_file(fs::path(out_dir) / frame_file_name(k, record.grid_frames, ".objects.json"), ec))
      return false;
  return true;
}

}  // namespace

Result<bool> join_annotations_if_complete(const std::string& out_dir) {
  auto record = read_sequence_json((fs::path(out_dir) / "sequence.json").string());
  if (!record) return fail(record.error());
  const auto& a = record->annotations;
  if (std::find(a.begin(), a.end(), "coco") == a.end()) return false;
  auto job = record_frames(*record);
  if (!job) return fail(job.error());
  if (!every_part_exists(out_dir, *record, *job)) return false;
  auto objects = read_job_objects(out_dir, *record);
  if (!objects) return fail(objects.error());
  const std::string cameras_file = (fs::path(out_dir) / "cameras.json").string();
  bool too_large = false;
  const std::string cameras = slurp_limited(cameras_file, std::uintmax_t(1) << 30, too_large);
  if (too_large) return fail(cameras_file, "", "larger than 1 GiB");
  auto ids = recorded_object_ids(cameras, cameras_file);
  if (!ids) return fail(ids.error());
  auto with_objects = cameras_json_with_objects(cameras, boxes_of(*objects), record->grid_frames);
  if (!with_objects) return fail(cameras_file, with_objects.error().where, with_objects.error().what);
  const std::string coco = coco_instances_json(*record, *objects, *ids);
  if (Status s = write_file_atomically((fs::path(out_dir) / "coco_instances.json").string(), coco); !s)
    return fail(s.error());
  if (Status s = write_file_atomically(cameras_file, *with_objects); !s) return fail(s.error());
  return true;
}

}  // namespace flythrough
