#pragma once

// A folder of its own for one test, removed with everything in it when the test ends.

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>

namespace abt_test
{
struct TempDir
{
  std::filesystem::path path;
  /// `prefix` names the test in the folder's name (/tmp/<prefix>_<pid>_<clock>).
  explicit TempDir(const std::string& prefix = "abt_test")
  {
    path = std::filesystem::temp_directory_path() /
           (prefix + "_" + std::to_string(::getpid()) + "_" +
            std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path / name).string(); }
};

}  // namespace abt_test
