// Atomic writes: the final name holds a complete file or nothing, a failed write leaves no
// temporary behind, and every error names the path and the system's reason.
#include "image/atomic_file.h"
#include "image/png_io.h"
#include "test_support.h"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <fstream>
#include <sstream>
#include <vector>

namespace flythrough {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(AtomicFile, WritesTextAndReplacesAnEarlierVersion) {
  test::ScratchDir dir;
  const std::string path = dir.file("cameras.json");
  ASSERT_TRUE(write_file_atomically(path, std::string_view("{\"frames\": []}\n")).has_value());
  EXPECT_EQ(read_text(path), "{\"frames\": []}\n");
  ASSERT_TRUE(write_file_atomically(path, std::string_view("{\"frames\": [1]}\n"), {.sync = true}).has_value());
  EXPECT_EQ(read_text(path), "{\"frames\": [1]}\n");
  EXPECT_TRUE(write_file_atomically(dir.file("empty.txt"), std::string_view()).has_value());
  EXPECT_EQ(read_text(dir.file("empty.txt")), "");
  EXPECT_EQ(test::list_folder(dir.path()), (std::set<std::string>{"cameras.json", "empty.txt"}));
}

TEST(AtomicFile, NewFilesGetTheUsualPermissions) {
  // Same mode a plain open(O_CREAT, 0666) gets: 0666 minus the umask (read here without changing it
  // for good, which is safe because the test runs no other thread).
  const mode_t mask = ::umask(022);
  ::umask(mask);
  test::ScratchDir dir;
  ASSERT_TRUE(write_file_atomically(dir.file("a.txt"), std::string_view("x")).has_value());
  struct stat info {};
  ASSERT_EQ(::stat(dir.file("a.txt").c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0666u & ~mask);
}

TEST(AtomicFile, TemporaryNameIsHiddenInTheSameFolder) {
  const std::string temp = temporary_path_for("out/frames/frame_00012.png");
  const std::string prefix = "out/frames/.frame_00012.png.tmp-" + std::to_string(::getpid()) + "-";
  EXPECT_TRUE(test::starts_with_text(temp, prefix)) << temp;
  EXPECT_EQ(temporary_path_for("f.png").rfind(".f.png.tmp-", 0), 0u) << temporary_path_for("f.png");
}

TEST(AtomicFile, NonexistentFolderFailsNamingThePath) {
  test::ScratchDir dir;
  const std::string path = dir.file("no_such_folder/frame_00000.png");
  const Status status = write_png(path, test::noisy_gradient(8, 8, 3, 1));
  EXPECT_EQ(test::error_text(status), path + ": file: cannot write: cannot create temporary file " +
                                          temporary_path_for(path) + ": No such file or directory");
  EXPECT_TRUE(test::list_folder(dir.path()).empty());
}

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// A link planted under our temporary name is removed, never written through (O_EXCL | O_NOFOLLOW):
// the file it points at keeps its bytes, and the output is a new file.
TEST(AtomicFile, PlantedLinksAtTheTemporaryNameAreNotWrittenThrough) {
  test::ScratchDir dir, outside;
  const std::string victim = outside.file("victim.txt");
  std::ofstream(victim) << "keep";
  const std::string out = dir.file("cameras.json");
  ASSERT_EQ(::link(victim.c_str(), temporary_path_for(out).c_str()), 0);
  ASSERT_TRUE(write_file_atomically(out, std::string_view("new")));
  EXPECT_EQ(file_text(victim), "keep") << "the hard link was written through";
  EXPECT_EQ(file_text(out), "new");
  ASSERT_EQ(::symlink(victim.c_str(), temporary_path_for(out).c_str()), 0);
  ASSERT_TRUE(write_file_atomically(out, std::string_view("newer")));
  EXPECT_EQ(file_text(victim), "keep") << "the symlink was followed";
  EXPECT_EQ(file_text(out), "newer");
  EXPECT_EQ(test::list_folder(dir.path()), std::set<std::string>{"cameras.json"});
}

// Only a regular file (or nothing) at the final name is replaced: a FIFO (standing in for a device
// node, which needs root to make) or a symbolic link stays, and nothing is left beside it.
TEST(AtomicFile, OnlyARegularFileIsReplaced) {
  test::ScratchDir dir;
  const std::string fifo = dir.file("diff.png"), link = dir.file("link.png");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(test::error_text(write_file_atomically(fifo, std::string_view("x"))),
            fifo + ": file: cannot write: a FIFO is in the way (only a regular file is replaced)");
  ASSERT_EQ(::symlink("/dev/null", link.c_str()), 0);
  EXPECT_EQ(test::error_text(write_file_atomically(link, std::string_view("x"))),
            link + ": file: cannot write: a symbolic link is in the way (only a regular file is replaced)");
  EXPECT_EQ(test::error_text(write_file_atomically("/dev/null", std::string_view("x"))),
            "/dev/null: file: cannot write: a device is in the way (only a regular file is replaced)");
  EXPECT_EQ(test::list_folder(dir.path()), (std::set<std::string>{"diff.png", "link.png"}));
}

// The output rule, before anything is written: the final name's kind (lstat) and its folder.
TEST(AtomicFile, CheckOutputFileAppliesTheRuleWithoutWriting) {
  test::ScratchDir dir;
  EXPECT_TRUE(check_output_file(dir.file("new.json")).has_value());
  ASSERT_TRUE(write_file_atomically(dir.file("old.json"), std::string_view("x")).has_value());
  EXPECT_TRUE(check_output_file(dir.file("old.json")).has_value());
  const std::string dangling = dir.file("dangling.json");
  ASSERT_EQ(::symlink(dir.file("nowhere").c_str(), dangling.c_str()), 0);
  EXPECT_EQ(test::error_text(check_output_file(dangling)),
            dangling + ": file: cannot write: a symbolic link is in the way (only a regular file is replaced)");
  EXPECT_EQ(test::error_text(check_output_file("/dev/null")),
            "/dev/null: file: cannot write: a device is in the way (only a regular file is replaced)");
  const std::string missing = dir.file("no/x.json");
  EXPECT_EQ(test::error_text(check_output_file(missing)),
            missing + ": file: cannot write: its folder " + dir.file("no") + " does not exist");
  const std::string under_file = dir.file("old.json/x.json");
  EXPECT_EQ(test::error_text(check_output_file(under_file)),
            under_file + ": file: cannot write: " + dir.file("old.json") + " is not a folder");
  EXPECT_EQ(test::list_folder(dir.path()), (std::set<std::string>{"dangling.json", "old.json"}));
}

// A COLMAP model's three files: the third in the way leaves neither the first two nor a temporary.
TEST(AtomicFile, SeveralFilesAppearTogetherOrNotAtAll) {
  test::ScratchDir dir;
  std::filesystem::create_directory(dir.path() / "points3D.txt");
  const std::vector<FileContent> files{
      {dir.file("cameras.txt"), "c"}, {dir.file("images.txt"), "i"}, {dir.file("points3D.txt"), "p"}};
  EXPECT_EQ(test::error_text(write_files_atomically(files)),
            dir.file("points3D.txt") + ": file: cannot write: a folder is in the way");
  EXPECT_EQ(test::list_folder(dir.path()), std::set<std::string>{"points3D.txt"});
  std::filesystem::remove(dir.path() / "points3D.txt");
  ASSERT_TRUE(write_files_atomically(files, {.sync = true}).has_value());
  EXPECT_EQ(read_text(dir.file("images.txt")), "i");
  EXPECT_EQ(read_text(dir.file("points3D.txt")), "p");
  EXPECT_EQ(test::list_folder(dir.path()), (std::set<std::string>{"cameras.txt", "images.txt", "points3D.txt"}));
}

TEST(AtomicFile, PathsThatAreFoldersFailAndLeaveNoTemporary) {
  test::ScratchDir dir;
  std::filesystem::create_directory(dir.path() / "taken");
  const std::string taken = dir.file("taken");
  const Status status = write_file_atomically(taken, std::string_view("x"));
  // Refused before anything is written (it used to fail only at the rename, with EISDIR).
  EXPECT_EQ(test::error_text(status), taken + ": file: cannot write: a folder is in the way");
  EXPECT_EQ(test::list_folder(dir.path()), std::set<std::string>{"taken"});

  const std::string slash = dir.file("out/");
  EXPECT_EQ(test::error_text(write_file_atomically(slash, std::string_view("x"))),
            slash + ": file: cannot write: the path names a folder, not a file");
  EXPECT_EQ(test::error_text(write_file_atomically("", std::string_view("x"))),
            "cannot write a file with an empty path");
}

// The CLI prints "flythrough: " + message(): the whole line sits in what, so it prints unchanged
// (a file field would go through one_line and be put first).
// The shape of every I/O message: FILE, WHERE "file", what failed (the name is not repeated in it).
TEST(AtomicFile, FailureNamesTheFileWithWhereFile) {
  const Status status = write_file_atomically("/nonexistent-folder/x.png", std::string_view("x"));
  ASSERT_FALSE(status.has_value());
  EXPECT_EQ(status.error().file, "/nonexistent-folder/x.png");
  EXPECT_EQ(status.error().where, "file");
  EXPECT_EQ(status.error().what.rfind("cannot write: cannot create temporary file ", 0), 0u) << status.error().what;
  const Status empty = write_file_atomically("", std::string_view("x"));
  ASSERT_FALSE(empty.has_value());
  EXPECT_EQ(empty.error().message(), "cannot write a file with an empty path");
}

TEST(AtomicFile, ReadOnlyFolderFailsNamingThePath) {
  test::ScratchDir dir;
  std::filesystem::permissions(dir.path(), std::filesystem::perms(0755));
  const std::filesystem::path read_only = dir.path() / "read_only";
  std::filesystem::create_directory(read_only);
  std::filesystem::permissions(read_only, std::filesystem::perms(0555));
  const std::string path = (read_only / "frame_00000.png").string();
  // Root ignores folder permissions, so the child drops to an unprivileged user first.
  const std::string error = test::run_in_child([&]() -> std::string {
    if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) return "cannot drop root";
    return test::error_text(write_png(path, test::noisy_gradient(8, 8, 3, 1)));
  });
  EXPECT_TRUE(test::starts_with_text(error, path + ": file: cannot write: cannot create temporary file ")) << error;
  EXPECT_NE(error.find("Permission denied"), std::string::npos) << error;
  EXPECT_TRUE(test::list_folder(read_only).empty());
}

// Runs `body` in a child whose files may not grow beyond `limit` bytes. With SIGXFSZ ignored the
// kernel cuts the write short at the limit and the next write() fails with EFBIG, as a full disk
// does with ENOSPC.
std::string with_file_size_limit(rlim_t limit, const std::function<std::string()>& body) {
  return test::run_in_child([&]() -> std::string {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit rl{limit, limit};
    if (::setrlimit(RLIMIT_FSIZE, &rl) != 0) return "setrlimit failed";
    return body();
  });
}

TEST(AtomicFile, FileSizeLimitFailsTheWriteLeavesNoPartialFileAndKeepsEarlierFiles) {
  test::ScratchDir dir;
  const rlim_t limit = 64 * 1024;
  const Image small = test::noisy_gradient(64, 64, 3, 4);    // 12 KiB raw: fits compressed or not
  const Image large = test::noisy_gradient(400, 400, 4, 5);  // 625 KiB raw, noise: > 64 KiB as PNG
  ASSERT_GT(encode_png(large)->size(), 2 * limit) << "the large frame must exceed the limit";
  const std::string before = dir.file("frame_00000.png"), too_big = dir.file("frame_00001.png"),
                    after = dir.file("frame_00002.png"), json = dir.file("cameras.json");
  const std::string report = with_file_size_limit(limit, [&]() -> std::string {
    std::string out;
    out += "before:" + test::error_text(write_png(before, small)) + "\n";
    out += "too_big:" + test::error_text(write_png(too_big, large)) + "\n";
    out += "after:" + test::error_text(write_png(after, small)) + "\n";
    out += "json:" + test::error_text(write_file_atomically(json, std::string(limit + 1, ' '))) + "\n";
    return out;
  });
  // One line per write; the temporaries' pid/tid are the child's, so those lines are matched up to
  // them and from the reason on.
  std::vector<std::string> lines;
  for (std::istringstream in(report); std::getline(in, lines.emplace_back());) {}
  lines.pop_back();
  ASSERT_EQ(lines.size(), 4u) << report;
  EXPECT_EQ(lines[0], "before:");
  const auto expect_too_large = [&](const std::string& line, const std::string& label, const std::string& path,
                                    const std::string& temp_name) {
    const std::string start = label + ":" + path + ": file: cannot write: writing " + (dir.path() / temp_name).string();
    EXPECT_TRUE(test::starts_with_text(line, start)) << line;
    EXPECT_TRUE(test::ends_with_text(line, ": File too large")) << line;
  };
  expect_too_large(lines[1], "too_big", too_big, ".frame_00001.png.tmp-");
  EXPECT_EQ(lines[2], "after:") << "a failed write must not break the next one";
  expect_too_large(lines[3], "json", json, ".cameras.json.tmp-");

  EXPECT_EQ(test::list_folder(dir.path()), (std::set<std::string>{"frame_00000.png", "frame_00002.png"}));
  for (const std::string& path : {before, after}) {
    const Result<Image> r = read_png(path);
    ASSERT_TRUE(r.has_value()) << r.error().message();
    EXPECT_EQ(r->pixels, small.pixels) << path;
  }
}

}  // namespace
}  // namespace flythrough
