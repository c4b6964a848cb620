// `render --annotations coco` (docs/dataset.md): per frame, the objects of the id pass (each node's
// visible pixels: bounds, count and COCO RLE mask, image/coco_rle.h) go to frame_N.objects.json on an
// encoder thread, from the pixels in memory; once every frame of the job is there, the job's files
// are joined from them: OUTDIR/coco_instances.json (COCO's instance format, as pycocotools loads it)
// and cameras.json's per-frame "objects". A chunk writes only its frames' parts, so whichever chunk
// finishes last, or `flythrough verify`, joins them, and a chunked job's files equal a one-machine
// run's byte for byte (they are made from the same parts by the same code).
//
//   std::vector<FrameObject> objects = find_frame_objects(frame.object, class_of);   // encoder thread
//   write_file_atomically(file, frame_objects_json(w, h, objects));
//   auto joined = join_annotations_if_complete(out_dir);   // true: coco_instances.json written
#pragma once

#include "app/cameras_json.h"
#include "app/output_spec.h"
#include "app/sequence.h"

#include "base/error.h"
#include "image/float_image.h"

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace flythrough {

struct FrameObject {
  ObjectBox box;        // id pass value, visible bounds and pixel count (and --visibility's)
  int category_id = 0;  // the class (--classes; 0: none, left out of the COCO file), else the id
  std::string counts;   // COCO compressed RLE of the visible pixels, column-major
};

// Every id pass value > 0 in `ids` (1 channel, top row first), ascending: category from `class_of`
// (index: id; empty: the id itself). One row-major pass for the bounds and counts, one column-major
// pass for the runs.
std::vector<FrameObject> find_frame_objects(const FloatImage& ids, std::span<const std::uint16_t> class_of);

// --visibility: the ids > 0 of an id pass, ascending (which nodes to draw alone), and the box of
// `id`'s pixels in an image of that node drawn alone (alone_* fields set; alone_pixels 0: none).
std::vector<int> ids_present(const FloatImage& ids);
ObjectBox alone_box(const FloatImage& alone, int id);
// Each object's alone_* fields from the box of the same id in `alone`.
void add_alone_boxes(std::vector<FrameObject>& objects, const std::vector<ObjectBox>& alone);

// frame_N.objects.json: {"width", "height", "objects": [{"id", "category_id", "bbox", "area",
// "segmentation": {"size": [h, w], "counts"}} ...]}, one line.
std::string frame_objects_json(int width, int height, const std::vector<FrameObject>& objects);

// Reads one back, checked against the job's size: every key typed, ids ascending, and the mask
// decoded: its runs cover w * h pixels and give the file's area and bbox. Errors name the JSON pointer.
Result<std::vector<FrameObject>> parse_frame_objects(std::string_view text, const std::string& file, int width,
                                                     int height);
Result<std::vector<FrameObject>> read_frame_objects(const std::string& file, int width, int height);  // <= 64 MiB

// The objects of every frame of the record's job (all parts must be there and whole).
Result<std::map<int, std::vector<FrameObject>>> read_job_objects(const std::string& out_dir,
                                                                 const SequenceRecord& record);
std::map<int, std::vector<ObjectBox>> boxes_of(const std::map<int, std::vector<FrameObject>>& objects);

// coco_instances.json's text: images (id = frame number, the color file's name, the size),
// annotations (ids 1, 2, ... in frame then object order; iscrowd 0), categories: the recorded class
// table's classes, else one per drawn node from cameras.json's object_ids (`object_ids`).
std::string coco_instances_json(const SequenceRecord& record, const std::map<int, std::vector<FrameObject>>& objects,
                                const std::vector<std::pair<int, std::string>>& object_ids);

// When OUTDIR's sequence.json records --annotations coco and every frame of its job has its part:
// writes coco_instances.json and cameras.json with objects (atomically) and returns true; false
// when a part is missing (a chunk still running); an error for a broken part or folder.
Result<bool> join_annotations_if_complete(const std::string& out_dir);

}  // namespace flythrough
