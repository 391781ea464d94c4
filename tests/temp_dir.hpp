/// \file temp_dir.hpp
/// \brief A fresh, empty folder for a test's outputs, unique to the process.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

namespace impact::test {

inline std::filesystem::path temp_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("impact-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace impact::test
