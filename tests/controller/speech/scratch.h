// A path of the running test's own under the temporary directory: ctest runs each test case as
// its own process, side by side, and files of the same name there would be overwritten mid-test.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace rad::speech::testing {

inline std::string Scratch(const std::string& name) {
  const ::testing::TestInfo* t = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string test = t != nullptr ? std::string(t->test_suite_name()) + "." + t->name() : "";
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / ("rad_" + test);
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

}  // namespace rad::speech::testing
