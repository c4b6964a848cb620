// The one output rule (issue 27, check_output_file in image/atomic_file.h), end to end: a symbolic
// link, FIFO, folder or device at any file a command writes (export in every format, a video and its
// OUT.cameras.json, path from-* -o, encode -o, render's cameras.json and frames) is exit 2 with one
// line naming it, found before anything is written or drawn; a COLMAP export is whole or absent; a
// scheduler variable with a newline gives a one-line error.
#include "run_command.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>

namespace flythrough::test {
namespace {

namespace fs = std::filesystem;

const std::string kPath = std::string(FLYTHROUGH_SOURCE_DIR) + "/scenes/default.path.json";
const std::string kSmall = " --size 48x27 --fps 1 --samples 1";
const std::string kLink = "a symbolic link is in the way (only a regular file is replaced)";
const std::string kFifo = "a FIFO is in the way (only a regular file is replaced)";
const std::string kDevice = "a device is in the way (only a regular file is replaced)";
const std::string kFolder = "a folder is in the way";

fs::path fresh(const std::string& name) {
  const fs::path dir = test::fresh_dir("ft_outrule", name);
  fs::create_directories(dir);
  return dir;
}

std::string text_of(const fs::path& file) { return slurp(file); }

// Plants each kind at `out` in turn and runs `command_for(out)`: exit 2, the one line naming what is
// in the way, and the planted thing (and a link's target) unchanged. A device node is made where the
// machine lets us (root outside a restricted container); `dev_null` also passes /dev/null itself as
// the output (not for a video: "/dev/null" is not a video name).
template <class Command>
void expect_every_kind_refused(const fs::path& dir, const std::string& name, Command command_for,
                               bool dev_null = true) {
  const fs::path out = dir / name, victim = dir / "victim.txt";
  std::ofstream(victim) << "keep";
  struct Case {
    std::string what;
    std::function<void()> plant;
  };
  const std::vector<Case> cases{
      {kLink, [&] { fs::create_symlink(victim, out); }},
      {kLink, [&] { fs::create_symlink(dir / "missing.txt", out); }},  // dangling: never created
      {kFifo, [&] { ASSERT_EQ(::mkfifo(out.c_str(), 0600), 0); }},
      {kFolder, [&] { fs::create_directory(out); }},
      {kDevice, [&] { ASSERT_EQ(::mknod(out.c_str(), S_IFCHR | 0600, makedev(1, 3)), 0); }},  // /dev/null's
  };
  for (const Case& c : cases) {
    fs::remove_all(out);
    if (c.what == kDevice && ::mknod(out.c_str(), S_IFCHR | 0600, makedev(1, 3)) != 0) continue;  // not allowed
    if (c.what != kDevice) c.plant();
    const CommandResult r = run_flythrough(command_for(out.string()));
    EXPECT_EQ(r.exit_code, 2) << name << ": " << r.err;
    EXPECT_EQ(r.err, "flythrough: " + out.string() + ": file: cannot write: " + c.what + "\n") << name;
    EXPECT_EQ(text_of(victim), "keep") << name << ": a link's target was written";
    EXPECT_FALSE(fs::exists(dir / "missing.txt")) << name << ": a dangling link was written through";
  }
  fs::remove_all(out);
  if (!dev_null) return;
  const CommandResult device = run_flythrough(command_for("/dev/null"));
  EXPECT_EQ(device.exit_code, 2) << name << ": " << device.err;
  EXPECT_EQ(device.err, "flythrough: /dev/null: file: cannot write: " + kDevice + "\n") << name;
}

TEST(OutputRule, ExportInEveryFileFormatRefusesWhatIsInTheWay) {
  const fs::path dir = fresh("export");
  for (const auto& [to, name] :
       {std::pair{"gltf", "move.gltf"}, {"nerfstudio", "camera_path.json"}, {"transforms", "transforms.json"}}) {
    // "/dev/null" is not a .gltf name, refused as such before the rule: the planted device stands in.
    const std::string format = to;
    expect_every_kind_refused(
        dir, name,
        [&](const std::string& out) { return "export '" + kPath + "' --to " + format + " -o '" + out + "'"; },
        format != "gltf");
  }
  const CommandResult missing =
      run_flythrough("export '" + kPath + "' --to transforms -o " + (dir / "no/t.json").string());
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(missing.err, "flythrough: " + (dir / "no/t.json").string() + ": file: cannot write: its folder " +
                             (dir / "no").string() + " does not exist\n");
  fs::remove_all(dir);
}

TEST(OutputRule, ExportColmapWithTheThirdFileInTheWayLeavesNothing) {
  const fs::path dir = fresh("colmap");
  fs::create_directory(dir / "points3D.txt");
  const CommandResult r = run_flythrough("export '" + kPath + "' --to colmap -o '" + dir.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err, "flythrough: " + (dir / "points3D.txt").string() + ": file: cannot write: " + kFolder + "\n");
  EXPECT_EQ(files_in(dir), std::vector<std::string>{"points3D.txt"}) << "cameras.txt or images.txt left behind";
  fs::remove(dir / "points3D.txt");
  ASSERT_EQ(::mkfifo((dir / "images.txt").c_str(), 0600), 0);
  const CommandResult fifo = run_flythrough("export '" + kPath + "' --to colmap -o '" + dir.string() + "'");
  EXPECT_EQ(fifo.exit_code, 2) << fifo.err;
  EXPECT_EQ(files_in(dir), std::vector<std::string>{"images.txt"});
  fs::remove_all(dir);
}

TEST(OutputRule, PathImportOutputRefusesWhatIsInTheWay) {
  const fs::path dir = fresh("import");
  const std::string transforms = (dir / "in.transforms.json").string();
  ASSERT_EQ(run_flythrough("export '" + kPath + "' --to transforms -o '" + transforms + "' --fps 2").exit_code, 0);
  expect_every_kind_refused(dir, "out.path.json", [&](const std::string& out) {
    return "path from-transforms '" + transforms + "' -o '" + out + "'";
  });
  fs::remove_all(dir);
}

// A video and its OUT.cameras.json, for render and encode: refused before the first frame (no
// "frames to render" line, no video), where the cameras file used to fail after the whole render.
TEST(OutputRule, VideoOutputsAreCheckedBeforeTheFirstFrame) {
  const fs::path dir = fresh("video");
  expect_every_kind_refused(
      dir, "clip.mp4",
      [&](const std::string& out) { return "render -o '" + out + "'" + kSmall + " --frames 0-2 --quiet"; },
      /*dev_null=*/false);
  fs::create_directory(dir / "clip.cameras.json");
  const CommandResult r = run_flythrough("render -o '" + (dir / "clip.mp4").string() + "'" + kSmall + " --frames 0-2");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err, "flythrough: " + (dir / "clip.cameras.json").string() + ": file: cannot write: " + kFolder + "\n");
  EXPECT_FALSE(fs::exists(dir / "clip.mp4"));
  fs::remove_all(dir / "clip.cameras.json");

  const fs::path frames = dir / "frames";
  // An even size: encode checks the codec's settings (h264 wants one) before its output.
  ASSERT_EQ(run_flythrough("render -o '" + frames.string() + "' --size 48x28 --fps 1 --samples 1 --frames 0-1 --quiet")
                .exit_code,
            0);
  expect_every_kind_refused(
      dir, "encoded.mp4",
      [&](const std::string& out) { return "encode '" + frames.string() + "' -o '" + out + "' --quiet"; },
      /*dev_null=*/false);
  ASSERT_EQ(::symlink((dir / "victim.txt").c_str(), (dir / "encoded.cameras.json").c_str()), 0);
  const CommandResult cameras =
      run_flythrough("encode '" + frames.string() + "' -o '" + (dir / "encoded.mp4").string() + "'");
  EXPECT_EQ(cameras.exit_code, 2) << cameras.err;
  EXPECT_EQ(cameras.err,
            "flythrough: " + (dir / "encoded.cameras.json").string() + ": file: cannot write: " + kLink + "\n");
  EXPECT_FALSE(fs::exists(dir / "encoded.mp4"));
  fs::remove_all(dir);
}

// render into a folder: cameras.json, sequence.json and this run's frame files are checked before
// anything is drawn or written (a frame in the way used to fail the render after it started).
TEST(OutputRule, RenderFolderOutputsAreCheckedBeforeTheFirstFrame) {
  const fs::path dir = fresh("render");
  for (const std::string name : {"cameras.json", "sequence.json", "frame_00002.png"}) {
    fs::remove_all(dir);
    fs::create_directories(dir / name);
    const CommandResult r = run_flythrough("render -o '" + dir.string() + "'" + kSmall + " --frames 0-2");
    EXPECT_EQ(r.exit_code, 2) << name << ": " << r.err;
    EXPECT_EQ(r.err, "flythrough: " + (dir / name).string() + ": file: cannot write: " + kFolder + "\n");
    EXPECT_EQ(files_in(dir), std::vector<std::string>{name}) << "something was written";
  }
  fs::remove_all(dir);
  fs::create_directories(dir);
  ASSERT_EQ(::symlink("/dev/null", (dir / "frame_00001.depth.png").c_str()), 0);
  const CommandResult pass =
      run_flythrough("render -o '" + dir.string() + "'" + kSmall + " --frames 0-2 --passes color,depth");
  EXPECT_EQ(pass.exit_code, 2) << pass.err;
  EXPECT_EQ(pass.err,
            "flythrough: " + (dir / "frame_00001.depth.png").string() + ": file: cannot write: " + kLink + "\n");
  // A frame this run does not write (not in --frames, or a pass not asked for) is not in its way.
  const CommandResult other = run_flythrough("render -o '" + dir.string() + "'" + kSmall + " --frames 2 --quiet");
  EXPECT_EQ(other.exit_code, 0) << other.err;
  fs::remove_all(dir);
}

TEST(OutputRule, ASchedulerVariableWithANewlineGivesOneLine) {
  const fs::path dir = fresh("chunk");
  const CommandResult r =
      run_program("SLURM_ARRAY_TASK_ID=\"$(printf '0\\nx')\" SLURM_ARRAY_TASK_COUNT=2 " + std::string(FLYTHROUGH_EXE),
                  "render -o '" + dir.string() + "'" + kSmall + " --chunk auto");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("flythrough: --chunk: SLURM_ARRAY_TASK_ID=0\\u000ax, SLURM_ARRAY_TASK_COUNT=2: "),
            std::string::npos)
      << r.err;
  fs::remove_all(dir);
}

// An option's value quoted in an error goes through quoted() as the scheduler's does.
TEST(OutputRule, AnOptionValueWithANewlineGivesOneLine) {
  const CommandResult r = run_flythrough("render -o /tmp/unused --size \"$(printf '4\\nx')\"");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "flythrough: --size: expected WIDTHxHEIGHT with 1..16384 each, got \"4\\u000ax\"\n");
}

}  // namespace
}  // namespace flythrough::test
