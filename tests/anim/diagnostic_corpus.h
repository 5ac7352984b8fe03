#pragma once
// Bad-input corpora: a folder under tests/data holding *.yaml files, each beside the exact
// diagnostics it must give in *.expected, one formatted diagnostic a line.
//
// With FM_UPDATE_EXPECTED=1 in the environment, ExpectExactDiagnostics rewrites the .expected
// file from what the reader gave before comparing; review the difference before keeping it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>

#include "core/error.h"

namespace fm::test {

// The stems of the corpus's *.yaml files, sorted; corpus is relative to the source tree.
inline std::vector<std::string> CorpusFiles(const char* corpus) {
  namespace fs = std::filesystem;
  std::vector<std::string> names;
  for (const fs::directory_entry& e : fs::directory_iterator(fs::path(FM_SOURCE_DIR) / corpus))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

inline std::vector<std::string> ReadLines(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

inline std::vector<std::string> FormatAll(const std::vector<Diagnostic>& diagnostics) {
  std::vector<std::string> lines;
  for (const Diagnostic& d : diagnostics) lines.push_back(d.Format());
  return lines;
}

// actual: the formatted diagnostics that reading yaml gave; they must not be empty, and must be
// the lines of expectedPath exactly.
inline void ExpectExactDiagnostics(const std::string& yaml, const std::string& expectedPath,
                                   const std::vector<std::string>& actual) {
  ASSERT_FALSE(actual.empty()) << yaml << " loaded without error";
  if (const char* update = std::getenv("FM_UPDATE_EXPECTED"); update && *update == '1') {
    std::ofstream out(expectedPath);
    for (const std::string& line : actual) out << line << '\n';
  }
  ASSERT_TRUE(std::filesystem::exists(expectedPath)) << expectedPath << " is missing";
  EXPECT_EQ(actual, ReadLines(expectedPath));
}

// Every name has its *.yaml in the corpus, and every *.yaml its *.expected.
inline void ExpectCorpusCovers(const char* corpus, std::initializer_list<const char*> names) {
  namespace fs = std::filesystem;
  const std::vector<std::string> files = CorpusFiles(corpus);
  for (const char* name : names)
    EXPECT_NE(std::find(files.begin(), files.end(), name), files.end()) << name;
  for (const std::string& f : files)
    EXPECT_TRUE(fs::exists(fs::path(FM_SOURCE_DIR) / corpus / (f + ".expected"))) << f;
}

}  // namespace fm::test
