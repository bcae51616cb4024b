// A test's own temporary folder: made fresh before the test (named after the
// process and the test, so parallel ctest runs never share one) and removed
// after it, whatever the test left there.
#pragma once

#include <gtest/gtest.h>

#include <unistd.h>

#include <cctype>
#include <filesystem>
#include <string>
#include <system_error>

namespace twolink::test {

class TempFolderTest : public ::testing::Test {
 protected:
  /// `prefix` names the test file's kind of folder (e.g. "cli", "io").
  explicit TempFolderTest(std::string prefix) : prefix_(std::move(prefix)) {}

  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "." + info->name();
    for (char& c : name)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.') c = '_';
    root_ = std::filesystem::temp_directory_path() /
            ("twolink-test-" + prefix_ + "-" + std::to_string(::getpid()) + "-" + name);
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_);
  }

  void TearDown() override {
    std::error_code ignored;
    std::filesystem::remove_all(root_, ignored);
  }

  std::filesystem::path root_;

 private:
  std::string prefix_;
};

}  // namespace twolink::test
