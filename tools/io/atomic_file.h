#pragma once
// A file that appears at its path whole or not at all: written beside the target under a
// temporary name, then renamed onto it (atomic on POSIX within one file system).
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace fm {

class AtomicFile {
 public:
  // Creates any missing parent directories of `target`, then an empty temporary file beside it,
  // named .<stem>.partial-<pid>-<n><extension> so format detection by extension still works.
  // Throws IoError naming `target` when either cannot be created.
  explicit AtomicFile(std::filesystem::path target);
  // Removes the temporary file unless committed.
  ~AtomicFile();
  AtomicFile(AtomicFile&& other) noexcept;
  AtomicFile& operator=(AtomicFile&& other) noexcept;
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::filesystem::path& Target() const { return target_; }
  // Where the content goes until Commit.
  const std::filesystem::path& TempPath() const { return temp_; }

  // Renames the temporary file onto the target, replacing any file there. Throws IoError.
  void Commit();

 private:
  void Discard() noexcept;

  std::filesystem::path target_;
  std::filesystem::path temp_;  // empty once committed or moved from
};

// What a temporary name says: the name of the target it was made for, in the same folder, and
// the process that made it. Nothing for a name AtomicFile does not make.
struct TempFileName {
  std::string targetName;
  int pid = 0;
};
std::optional<TempFileName> ParseTempFileName(const std::string& fileName);

// Removes from `folder` the temporary files of processes that no longer run on this machine (a
// run killed before it could clean up) whose target name `isOurs` accepts; the files of a
// running process are never touched. Returns the paths removed. Throws IoError naming the folder
// when it cannot be listed; a missing folder has nothing to remove.
std::vector<std::filesystem::path> RemoveStaleTempFiles(
    const std::filesystem::path& folder, const std::function<bool(const std::string&)>& isOurs);

}  // namespace fm
