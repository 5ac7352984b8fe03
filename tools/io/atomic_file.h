#pragma once
// A file that appears at its path whole or not at all: written beside the target under a
// temporary name, then renamed onto it (atomic on POSIX within one file system).
#include <filesystem>
#include <string>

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

}  // namespace fm
