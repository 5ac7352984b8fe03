#include "tools/io/atomic_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <optional>

#include "core/error.h"
#include "tests/tools/temp_dir.h"

namespace fm {
namespace {

using test::ReadText;
using test::TempDir;
using test::WriteText;
using Names = std::vector<std::string>;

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

}  // namespace
}  // namespace fm
