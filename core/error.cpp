#include "error.h"

namespace fm {
namespace {

std::string Join(const std::vector<Diagnostic>& diagnostics) {
  std::string all;
  for (const Diagnostic& d : diagnostics) {
    if (!all.empty()) all += '\n';
    all += d.Format();
  }
  return all;
}

}  // namespace

std::string Diagnostic::Format() const {
  std::string s = where.file;
  if (where.line > 0) {
    s += ':';
    s += std::to_string(where.line);
    s += ':';
    s += std::to_string(where.column);
  }
  s += ": ";
  if (!key.empty()) {
    s += key;
    s += ": ";
  }
  s += message;
  return s;
}

ConfigError::ConfigError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(Join(diagnostics)), diagnostics_(std::move(diagnostics)) {}

}  // namespace fm
