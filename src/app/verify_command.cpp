// `flythrough verify OUTDIR [SCENE] [PATH]`: is OUTDIR the whole render job its sequence.json
// records? Every frame of the job must exist, decode, and have the recorded size and channels;
// given SCENE and PATH (the positional rules of `render`), their hashes and cameras.json must match
// too. The frames to re-render are printed as one --frames spec on stdout. Exit 0 complete,
// 1 incomplete or made from other inputs, 2 cannot check (no or unreadable sequence.json, bad inputs).
#include "app/cameras_json.h"
#include "app/chunks.h"
#include "app/coco_annotations.h"
#include "app/command.h"
#include "app/dataset_render.h"
#include "app/exit_codes.h"
#include "app/option_checks.h"
#include "app/render_job.h"
#include "app/render_inputs.h"
#include "app/sequence.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace flythrough {

namespace {

namespace fs = std::filesystem;

struct VerifyOptions {
  std::string out_dir;
  std::vector<std::string> inputs;
  int scene_index = -1;
  std::vector<std::string> animations;  // --animation as given to render: the orbit is framed over them
};

// Problem lines past this many are counted, not printed: the --frames spec names them all.
constexpr int kMaxListed = 20;

// The record's --format and --passes as options, and as render checked them.
OutputOptions record_output_options(const SequenceRecord& record) {
  std::string passes;
  for (const std::string& pass : record.passes) passes += (passes.empty() ? "" : ",") + pass;
  return OutputOptions{record.format, 90, passes, record.annotations.empty() ? "" : record.annotations.front()};
}
Result<OutputSpec> record_spec(const SequenceRecord& record) {
  return parse_output_spec(record_output_options(record), record.channels == 4);
}

// The frames of the job that are not finished (every file of the frame: dataset_render.h), each
// reported on stderr (up to kMaxListed), as runs. Past kMaxFrameRuns runs (a folder of scattered
// frames) the whole job is the answer: its --frames with --skip-existing re-renders only what is missing.
struct Unfinished {
  FrameSet frames;
  long long count = 0;
};
Unfinished unfinished_frames(const std::string& out_dir, const SequenceRecord& record, const OutputSpec& spec,
                             const FrameSet& job) {
  FrameSetBuilder bad;
  long long count = 0;
  for (const int k : job) {
    const std::string problem = frame_files_problem(out_dir, k, record.grid_frames, spec, record.width, record.height,
                                                    record.channels, /*cheap=*/false);
    if (problem.empty()) continue;
    if (count < kMaxListed) std::cerr << "flythrough: " << problem << "\n";
    if (bad.runs() <= kMaxFrameRuns) bad.add(k);
    ++count;
  }
  if (count > kMaxListed)
    std::cerr << "flythrough: ... and " << count - kMaxListed << " more frames missing or broken\n";
  return {bad.runs() > kMaxFrameRuns ? job : bad.take(), count};
}

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Given inputs: do their hashes and the cameras.json they give match the folder? Exit code.
int check_inputs(const VerifyOptions& o, const SequenceRecord& record, const FrameSet& job) {
  const std::string size = std::to_string(record.width) + "x" + std::to_string(record.height);
  // The job's --arc-length, if it had one: the cameras depend on it.
  auto arguments = check_arguments({o.inputs, size, "grey", false, record.arc_length});
  // The job's aspect: an orbit of a scene alone is framed for the size it was rendered at.
  const double aspect = double(record.width) / record.height;
  const LoadOptions load{o.scene_index, record.fps, true,         arguments ? arguments->arc_length : std::nullopt,
                         false,         aspect,     o.animations, ""};
  auto inputs = arguments ? load_inputs(arguments->files, load) : Result<LoadedInputs>(fail(arguments.error()));
  if (!inputs) {
    std::cerr << "flythrough: " << inputs.error().message() << "\n";
    return kExitBadInput;
  }
  int code = kExitOk;
  const auto same = [&](const InputIdentity& given, const InputIdentity& recorded, const char* what) {
    if (given.hash == recorded.hash) return;
    std::cerr << "flythrough: " << o.out_dir << ": rendered from " << what << " " << quoted(recorded.name) << " ("
              << recorded.hash << "), not " << quoted(given.name) << " (" << given.hash << ")\n";
    code = kExitRuntime;
  };
  same(inputs->scene_identity, record.scene, "scene");
  same(inputs->path_identity, record.path, "path");
  if (code != kExitOk) return code;
  const OutputOptions output = record_output_options(record);
  if (output.passes.find("semantic") != std::string::npos && record.classes.empty()) {
    std::cerr << "flythrough: " << o.out_dir << ": a job with the semantic pass is verified without inputs "
              << "(its record, from an older flythrough, has no class table, so cameras.json cannot be rebuilt)\n";
    return kExitBadInput;
  }
  DatasetOptions options;
  options.output = output;
  options.recorded_classes = record.classes;  // the class table as the job had it
  auto dataset = plan_dataset(options, record.channels == 4, *inputs, job);
  if (!dataset) {
    std::cerr << "flythrough: " << dataset.error().message() << "\n";
    return kExitBadInput;
  }
  std::string expected = cameras_json(inputs->path, record.fps, record.width, record.height, job, record.grid_frames,
                                      dataset_fields(*dataset, inputs->scene));
  if (dataset->spec.coco) {  // the boxes come from the frames' parts, which run_verify has read
    auto objects = read_job_objects(o.out_dir, record);
    auto with = objects ? cameras_json_with_objects(expected, boxes_of(*objects), record.grid_frames)
                        : Result<std::string>(fail(objects.error()));
    expected = with ? *with : std::string();
  }
  if (inputs->frame_count != record.grid_frames || slurp(fs::path(o.out_dir) / "cameras.json") != expected) {
    std::cerr << "flythrough: " << (fs::path(o.out_dir) / "cameras.json").string()
              << ": does not match what these inputs give\n";
    return kExitRuntime;
  }
  return kExitOk;
}

int run_verify(const VerifyOptions& o) {
  const std::string record_file = (fs::path(o.out_dir) / "sequence.json").string();
  auto record = read_sequence_json(record_file);
  if (!record) {
    std::cerr << "flythrough: " << record.error().message() << "\n";
    return kExitBadInput;
  }
  auto job = record_frames(*record);
  if (!job || job->size() != record->frame_count) {
    std::cerr << "flythrough: " << record_file
              << ": /frames: " << (job ? "does not hold frame_count frames" : job.error().what) << "\n";
    return kExitBadInput;
  }
  const auto spec = record_spec(*record);
  if (!spec) {
    std::cerr << "flythrough: " << record_file << ": /" << (spec.error().where == "--format" ? "format" : "passes")
              << ": " << spec.error().what << "\n";
    return kExitBadInput;
  }
  const Unfinished bad = unfinished_frames(o.out_dir, *record, *spec, *job);
  if (bad.count > 0) {
    std::cerr << "flythrough: " << o.out_dir << ": " << bad.count << " of " << job->size()
              << " frames missing or broken; re-render them with:\n";
    std::cout << "--frames " << frame_spec_text(bad.frames) << "\n";
    return kExitRuntime;
  }
  // --annotations coco: the chunks' parts are joined here (the farm's finish job runs verify).
  if (const auto joined = join_annotations_if_complete(o.out_dir); !joined) {
    std::cerr << "flythrough: " << joined.error().message() << "\n";
    return kExitRuntime;
  }
  if (!o.inputs.empty()) {
    if (const int code = check_inputs(o, *record, *job); code != kExitOk) return code;
  } else if (!fs::exists(fs::path(o.out_dir) / "cameras.json")) {
    std::cerr << "flythrough: " << o.out_dir << ": cameras.json missing\n";
    return kExitRuntime;
  }
  std::cout << "flythrough: " << o.out_dir << ": complete: " << job->size() << " frames, " << record->width << "x"
            << record->height << (o.inputs.empty() ? "" : ", from the given scene and path") << "\n";
  return kExitOk;
}

}  // namespace

void add_verify_command(CLI::App& app, Command& command) {
  auto o = std::make_shared<VerifyOptions>();
  CLI::App* sub = app.add_subcommand(
      "verify", "Check that OUTDIR holds every frame of its render job (sequence.json); print what to re-render");
  sub->formatter(std::make_shared<UsageLine>("flythrough verify OUTDIR [SCENE] [PATH] [OPTIONS]"));
  sub->add_option("outdir", o->out_dir, "The render's output folder")->required();
  sub->add_option("inputs", o->inputs, "[SCENE] [PATH] as given to render: also check their hashes and cameras.json")
      ->expected(0, 2);
  sub->add_option("--scene", o->scene_index, "Which scene of the glTF file, as given to render")
      ->check(integer_in(0, 1 << 30));
  sub->add_option("--animation", o->animations, "The --animation choices given to render (they frame a scene's orbit)");
  add_examples(sub, {{"flythrough verify out", "is every frame of the job there and whole?"},
                     {"flythrough verify out model.glb my.json", "and were they rendered from these inputs?"}});
  sub->callback([&command, o] { command.run = [o] { return run_verify(*o); }; });
}

}  // namespace flythrough
