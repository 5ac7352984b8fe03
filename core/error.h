#pragma once
// Typed host errors. Device code never throws; these are for loaders, writers and launchers.
#include <stdexcept>
#include <string>
#include <vector>

namespace fm {

struct SourceLocation {
  std::string file;
  int line = 0;    // 1-based; 0 when unknown
  int column = 0;  // 1-based
};

struct Diagnostic {
  SourceLocation where;
  std::string key;  // dotted path of the offending key, e.g. objects[0].freeform.degree
  std::string message;

  // file:line:col: key: message
  std::string Format() const;
};

// A scene or clip that cannot be used; carries every problem found, in file order.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& Diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

// A file that could not be read or written; the message carries the library's own text.
class IoError : public std::runtime_error {
 public:
  IoError(std::string path, const std::string& message)
      : std::runtime_error(path + ": " + message), path_(std::move(path)) {}
  const std::string& Path() const { return path_; }

 private:
  std::string path_;
};

// A value outside what an operation accepts (a bad setting passed to the library).
class ValueError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// A CUDA runtime call failed; the message names the launcher's file and line and CUDA's reason.
class CudaError : public std::runtime_error {
 public:
  CudaError(std::string file, int line, const std::string& message)
      : std::runtime_error(file + ":" + std::to_string(line) + ": CUDA: " + message),
        file_(std::move(file)),
        line_(line) {}
  const std::string& File() const { return file_; }
  int Line() const { return line_; }

 private:
  std::string file_;
  int line_;
};

// No CUDA device can render: a build without the CUDA backend, no driver, or no GPU.
class NoDevice : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The caller asked a render to stop.
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("cancelled") {}
};

}  // namespace fm
