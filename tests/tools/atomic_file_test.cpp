#include "tools/io/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <optional>

#include "core/error.h"
#include "tests/tools/temp_dir.h"

namespace fm {
namespace {

using test::Names;
using test::ReadText;
using test::TempDir;
using test::WriteText;

TEST(AtomicFile, TempFileSitsBesideTheTargetAndKeepsTheExtension) {
  TempDir dir;
  AtomicFile file(dir / "frame.png");
  EXPECT_EQ(file.TempPath().parent_path(), dir.Path());
  EXPECT_EQ(file.TempPath().extension(), ".png");
  const std::string name = file.TempPath().filename().string();
  EXPECT_EQ(name.rfind(".frame.partial-", 0), 0u) << name;
  EXPECT_TRUE(std::filesystem::is_regular_file(file.TempPath()));
  EXPECT_FALSE(std::filesystem::exists(dir / "frame.png"));
}

TEST(AtomicFile, CommitReplacesTheTarget) {
  TempDir dir;
  WriteText(dir / "out.txt", "old");
  {
    AtomicFile file(dir / "out.txt");
    WriteText(file.TempPath(), "new");
    EXPECT_EQ(ReadText(dir / "out.txt"), "old");
    file.Commit();
  }
  EXPECT_EQ(ReadText(dir / "out.txt"), "new");
  EXPECT_EQ(dir.Names(), Names{"out.txt"});
}

TEST(AtomicFile, UncommittedLeavesTheTargetAndNoTempFile) {
  TempDir dir;
  WriteText(dir / "out.txt", "old");
  {
    AtomicFile file(dir / "out.txt");
    WriteText(file.TempPath(), "new");
  }
  EXPECT_EQ(ReadText(dir / "out.txt"), "old");
  EXPECT_EQ(dir.Names(), Names{"out.txt"});
}

TEST(AtomicFile, TwoWritersOfOneTargetGetDistinctTempFiles) {
  TempDir dir;
  AtomicFile a(dir / "x.exr");
  AtomicFile b(dir / "x.exr");
  EXPECT_NE(a.TempPath(), b.TempPath());
}

TEST(AtomicFile, MovedFromOwnsNothing) {
  TempDir dir;
  std::optional<AtomicFile> moved;
  {
    AtomicFile file(dir / "a.txt");
    moved.emplace(std::move(file));
  }
  EXPECT_EQ(dir.Names().size(), 1u);  // the temp file survived the moved-from object
  moved->Commit();
  EXPECT_EQ(dir.Names(), Names{"a.txt"});
}

TEST(AtomicFile, CreatesMissingParentDirectories) {
  TempDir dir;
  AtomicFile file(dir / "a" / "b" / "out.txt");
  file.Commit();
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "a" / "b" / "out.txt"));
}

TEST(AtomicFile, ParentThatIsAFileThrowsIoErrorNamingTheTarget) {
  TempDir dir;
  WriteText(dir / "blocker", "x");
  const std::filesystem::path target = dir / "blocker" / "out.png";
  try {
    AtomicFile file(target);
    FAIL() << "no IoError";
  } catch (const IoError& e) {
    EXPECT_EQ(e.Path(), target.string());
  }
  EXPECT_EQ(dir.Names(), Names{"blocker"});
  EXPECT_EQ(ReadText(dir / "blocker"), "x");
}

TEST(AtomicFile, CommitOntoADirectoryThrowsAndRemovesTheTempFile) {
  TempDir dir;
  std::filesystem::create_directory(dir / "taken.png");
  WriteText(dir / "taken.png" / "inside", "kept");
  {
    AtomicFile file(dir / "taken.png");
    EXPECT_THROW(file.Commit(), IoError);
  }
  EXPECT_EQ(dir.Names(), Names{"taken.png"});
  EXPECT_EQ(ReadText(dir / "taken.png" / "inside"), "kept");
}

TEST(AtomicFile, CommitTwiceThrows) {
  TempDir dir;
  AtomicFile file(dir / "once.txt");
  file.Commit();
  EXPECT_THROW(file.Commit(), IoError);
}

TEST(ParseTempFileName, GivesTheTargetAndThePid) {
  const std::optional<TempFileName> t = ParseTempFileName(".frame.0003.partial-123-4.png");
  ASSERT_TRUE(t);
  EXPECT_EQ(t->targetName, "frame.0003.png");
  EXPECT_EQ(t->pid, 123);
  const std::optional<TempFileName> bare = ParseTempFileName(".out.partial-9-0");
  ASSERT_TRUE(bare);
  EXPECT_EQ(bare->targetName, "out");
  for (const char* other : {"frame.png", ".frame.png", ".x.partial-.png", ".x.partial-1.png",
                            ".x.partial-1-2png", ".partial-1-2.png", "x.partial-1-2.png"})
    EXPECT_FALSE(ParseTempFileName(other)) << other;
}

TEST(ParseTempFileName, ReadsTheNamesAtomicFileMakes) {
  TempDir dir;
  AtomicFile file(dir / "clip.0007.exr");
  const std::optional<TempFileName> t = ParseTempFileName(file.TempPath().filename().string());
  ASSERT_TRUE(t);
  EXPECT_EQ(t->targetName, "clip.0007.exr");
  EXPECT_EQ(t->pid, int(::getpid()));
}

// A process that has exited and been reaped: its pid names no process (until reused).
int DeadPid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return int(child);
}

TEST(RemoveStaleTempFiles, RemovesOnlyDeadProcessesFilesForOurTargets) {
  TempDir dir;
  const int dead = DeadPid();
  const std::string stale = ".f.0001.partial-" + std::to_string(dead) + "-0.png";
  const std::string staleOther = ".g.partial-" + std::to_string(dead) + "-0.png";
  const std::string live = ".f.0002.partial-" + std::to_string(::getppid()) + "-0.png";
  for (const std::string& name : {stale, staleOther, live, std::string("f.0001.png")})
    WriteText(dir / name, "x");
  AtomicFile mine(dir / "f.0003.png");  // this process's own: never touched
  const std::vector<std::filesystem::path> removed = RemoveStaleTempFiles(
      dir.Path(), [](const std::string& target) { return target.rfind("f.", 0) == 0; });
  EXPECT_EQ(removed, std::vector<std::filesystem::path>{dir / stale});
  Names expected = {staleOther, live, mine.TempPath().filename().string(), "f.0001.png"};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(dir.Names(), expected);
  EXPECT_TRUE(
      RemoveStaleTempFiles(dir / "missing", [](const std::string&) { return true; }).empty());
}

}  // namespace
}  // namespace fm
