// A temporary directory of the running test's own: temp_directory_path()/"ped-<suite>-<test>-<pid>-<n>",
// created empty and removed, with everything in it, when the object goes out of scope. Two tests, two
// processes (ctest -j) or two build folders never share a path.
//   const ped::test::TempDir tmp;
//   const std::string csv = tmp / "x.csv";
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>

namespace ped::test {

class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    // Appended piece by piece: GCC 12 warns (-Wrestrict, a false positive) on "literal" + std::string&&.
    std::string name = "ped-";
    if (info) {
      name += sanitized(info->test_suite_name());
      name += '-';
      name += sanitized(info->name());
    } else {
      name += "no_test";
    }
    name += '-';
    name += std::to_string(::getpid());
    name += '-';
    name += std::to_string(counter++);
    path_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;  // never throw from a destructor; a left-over folder is not a test failure
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::string str() const { return path_.string(); }
  /// The path of `name` inside the directory (not created).
  std::string operator/(std::string_view name) const { return (path_ / name).string(); }

 private:
  // Parameterised tests have '/' in their names: keep letters, digits, '_' and '-'.
  static std::string sanitized(std::string s) {
    for (char& c : s)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) c = '_';
    return s;
  }
  std::filesystem::path path_;
};

}  // namespace ped::test
