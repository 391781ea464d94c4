/// \file temp_dir.hpp
/// \brief A fresh, empty folder for a test's outputs, unique to the process,
///        and a file's text read back whole.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace impact::test {

inline std::filesystem::path temp_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("impact-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

/// A file's whole text (empty when it cannot be read).
inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream b;
  b << f.rdbuf();
  return b.str();
}

}  // namespace impact::test
