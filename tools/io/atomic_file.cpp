#include "tools/io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <system_error>
#include <utility>

#include "core/error.h"

namespace fm {
namespace {

// Only makes temporary names unique within this process; the pid separates processes.
std::atomic<unsigned> tempCounter{0};

std::filesystem::path TempNameBeside(const std::filesystem::path& target) {
  std::string name = ".";  // appended piecewise: "literal" + string trips GCC 12's -Wrestrict
  name += target.stem().string();
  name += ".partial-";
  name += std::to_string(::getpid());
  name += "-";
  name += std::to_string(tempCounter++);
  name += target.extension().string();
  return target.parent_path() / name;
}

}  // namespace

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  if (target_.filename().empty() || target_.filename() == "." || target_.filename() == "..")
    throw IoError(target_.string(), "not a file name");
  const std::filesystem::path parent = target_.parent_path();
  if (!parent.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(parent, ec);
    if (ec)
      throw IoError(target_.string(),
                    "cannot create directory " + parent.string() + ": " + ec.message());
  }
  // O_EXCL: never reuse a name another writer holds. 0666 and the umask give the mode a plain
  // new file would have, which the target inherits on rename.
  for (int attempt = 0;; ++attempt) {
    std::filesystem::path candidate = TempNameBeside(target_);
    const int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      temp_ = std::move(candidate);
      return;
    }
    const int error = errno;
    if (error != EEXIST || attempt >= 100)
      throw IoError(target_.string(),
                    "cannot create " + candidate.string() + ": " + std::strerror(error));
  }
}

AtomicFile::~AtomicFile() { Discard(); }

AtomicFile::AtomicFile(AtomicFile&& other) noexcept
    : target_(std::move(other.target_)), temp_(std::exchange(other.temp_, {})) {}

AtomicFile& AtomicFile::operator=(AtomicFile&& other) noexcept {
  if (this != &other) {
    Discard();
    target_ = std::move(other.target_);
    temp_ = std::exchange(other.temp_, {});
  }
  return *this;
}

void AtomicFile::Commit() {
  if (temp_.empty()) throw IoError(target_.string(), "already committed");
  std::error_code ec;
  std::filesystem::rename(temp_, target_, ec);
  if (ec)
    throw IoError(target_.string(), "cannot replace with " + temp_.string() + ": " + ec.message());
  temp_.clear();
}

void AtomicFile::Discard() noexcept {
  if (temp_.empty()) return;
  std::error_code ec;
  std::filesystem::remove(temp_, ec);  // nothing more to do if it is already gone
  temp_.clear();
}

}  // namespace fm
