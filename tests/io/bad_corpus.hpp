// The bad-input corpus (tests/data/bad/, sub-folders included) with each file's pinned error
// line from tests/data/bad/expected.txt; shared by the reader's and the tool's tests.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "test_util.hpp"

namespace flightpath::test {

struct BadDocument {
  std::string name;      ///< Relative to tests/data/bad, "/"-separated.
  std::string path;      ///< Absolute.
  std::string text;      ///< The bytes, NULs included.
  std::string expected;  ///< "WHERE: WHAT" when read under `name`; empty when no line names it.
};

struct BadCorpus {
  std::vector<BadDocument> documents;        ///< Sorted by name.
  std::vector<std::string> lines_unmatched;  ///< Lines of expected.txt naming no file.
};

inline BadCorpus bad_corpus() {
  const std::filesystem::path root = source_path("tests/data/bad");
  std::map<std::string, std::string> expected;
  std::ifstream in(root / "expected.txt");
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const std::size_t colon = line.find(": ");
    expected[line.substr(0, colon)] = colon == std::string::npos ? "" : line.substr(colon + 2);
  }
  BadCorpus corpus;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".json") continue;
    BadDocument d;
    d.name = entry.path().lexically_relative(root).generic_string();
    d.path = entry.path().string();
    d.text = read_file(d.path);
    const auto it = expected.find(d.name);
    if (it != expected.end()) {
      d.expected = it->second;
      expected.erase(it);
    }
    corpus.documents.push_back(std::move(d));
  }
  std::sort(corpus.documents.begin(), corpus.documents.end(),
            [](const BadDocument& a, const BadDocument& b) { return a.name < b.name; });
  for (const auto& [name, line] : expected) corpus.lines_unmatched.push_back(name + ": " + line);
  return corpus;
}

}  // namespace flightpath::test
