#pragma once
// Helpers of the io tests: a self-removing temp folder, the data folder, the tele3d binary.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace t3d::test {

struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::random_device rd;
    path = std::filesystem::temp_directory_path() /
           ("tele3d-io-test-" + std::to_string(getpid()) + "-" + std::to_string(rd()));
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::filesystem::path operator/(const std::string& s) const { return path / s; }
};

// TELE3D_DATA (default ../shared/data relative to the source tree); empty when absent.
inline std::filesystem::path data_dir() {
  const char* env = std::getenv("TELE3D_DATA");
  std::filesystem::path p = env && *env ? env : "../shared/data";
  return std::filesystem::is_directory(p) ? p : std::filesystem::path();
}

inline void write_bytes(const std::filesystem::path& p, const std::string& bytes) {
  std::ofstream f(p, std::ios::binary);
  f << bytes;
}

inline std::string read_bytes(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

}  // namespace t3d::test

#define T3D_REQUIRE_DATA(dir)                                                              \
  const std::filesystem::path dir = ::t3d::test::data_dir();                               \
  if (dir.empty()) GTEST_SKIP() << "TELE3D_DATA not found (set TELE3D_DATA to the shared " \
                                   "data folder to run this test)"
