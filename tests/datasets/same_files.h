#pragma once
// Byte-for-byte comparison of two directory trees, for the determinism tests.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace gaitbench::testing {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every regular file under `root` by relative path, with its bytes.
inline std::map<std::string, std::string> tree(const std::filesystem::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    if (e.is_regular_file()) {
      files[std::filesystem::relative(e.path(), root).string()] = slurp(e.path());
    }
  }
  return files;
}

// Both directories hold the same files with the same bytes.
inline void expect_same_files(const std::filesystem::path& first,
                              const std::filesystem::path& second) {
  const auto a = tree(first);
  const auto b = tree(second);
  EXPECT_EQ(a.size(), b.size()) << first << " vs " << second;
  for (const auto& [name, bytes] : a) {
    ASSERT_TRUE(b.count(name)) << name << " is missing from " << second;
    EXPECT_TRUE(b.at(name) == bytes) << name << " differs";
  }
  for (const auto& [name, bytes] : b)
    EXPECT_TRUE(a.count(name)) << name << " is extra in " << second;
}

}  // namespace gaitbench::testing
