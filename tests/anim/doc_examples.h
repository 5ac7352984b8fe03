#pragma once
// The complete examples in a format reference: every ```yaml block that starts with `format: 1`.
#include <istream>
#include <string>
#include <vector>

namespace fm::test {

inline std::vector<std::string> CompleteYamlExamples(std::istream& in) {
  std::vector<std::string> blocks;
  std::string line, block;
  bool inYaml = false;
  while (std::getline(in, line)) {
    if (!inYaml && line == "```yaml") {
      inYaml = true;
      block.clear();
    } else if (inYaml && line == "```") {
      inYaml = false;
      if (block.rfind("format: 1", 0) == 0) blocks.push_back(block);
    } else if (inYaml) {
      block += line + "\n";
    }
  }
  return blocks;
}

}  // namespace fm::test
