#include "tools/io/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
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

std::optional<TempFileName> ParseTempFileName(const std::string& name) {
  // .<stem>.partial-<pid>-<n><extension>, where the extension is empty or starts with '.'.
  static const std::string kMark = ".partial-";
  if (name.size() < 2 || name[0] != '.') return std::nullopt;
  const std::size_t mark = name.rfind(kMark);
  if (mark == std::string::npos || mark < 1) return std::nullopt;
  std::size_t i = mark + kMark.size();
  auto digits = [&](long long& value) {
    const std::size_t begin = i;
    value = 0;
    while (i < name.size() && name[i] >= '0' && name[i] <= '9' && i - begin < 10)
      value = value * 10 + (name[i++] - '0');
    return i > begin;
  };
  long long pid = 0, counter = 0;
  if (!digits(pid) || i >= name.size() || name[i] != '-') return std::nullopt;
  ++i;
  if (!digits(counter)) return std::nullopt;
  const std::string extension = name.substr(i);
  if (!extension.empty() && extension[0] != '.') return std::nullopt;
  if (pid < 1 || pid > 0x7fffffff) return std::nullopt;
  return TempFileName{name.substr(1, mark - 1) + extension, int(pid)};
}

std::vector<std::filesystem::path> RemoveStaleTempFiles(
    const std::filesystem::path& folder, const std::function<bool(const std::string&)>& isOurs) {
  std::vector<std::filesystem::path> removed;
  const std::filesystem::path dir = folder.empty() ? "." : folder;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return removed;
  std::filesystem::directory_iterator it(dir, ec);
  if (ec) throw IoError(dir.string(), "cannot list: " + ec.message());
  for (const std::filesystem::directory_entry& entry : it) {
    const std::optional<TempFileName> temp = ParseTempFileName(entry.path().filename().string());
    if (!temp || !isOurs(temp->targetName)) continue;
    // kill(pid, 0) probes without signalling: ESRCH means no such process (EPERM: it runs).
    if (temp->pid == ::getpid() || ::kill(temp->pid, 0) == 0 || errno != ESRCH) continue;
    if (std::filesystem::remove(entry.path(), ec)) removed.push_back(entry.path());
  }
  return removed;
}

}  // namespace fm
