#pragma once
// A fresh directory for one test's files, unique across processes (mkdtemp) so that
// test runs side by side (ctest -j, several checkouts, the sanitizer build) never
// share one, and removed with everything in it when the test ends, pass or fail.
#include <gtest/gtest.h>

#include <stdlib.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace rc3d::test {

class TempDir {
 public:
  /// `<system temp dir>/rc3d-<test name>-XXXXXX`; path() is empty if it could not be made.
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = "rc3d-";
    name += info ? std::string(info->test_suite_name()) + "." + info->name() : "test";
    std::string pattern = (std::filesystem::temp_directory_path() / (name + "-XXXXXX")).string();
    if (::mkdtemp(pattern.data())) path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    if (!path_.empty()) std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace rc3d::test
