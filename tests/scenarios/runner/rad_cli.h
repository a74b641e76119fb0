// Helpers for the runner's tests: run the `rad` program, read its output folders.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace rad::test {

namespace fs = std::filesystem;

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs `rad ARGS` through the shell (ARGS already quoted), optionally feeding `stdin_text`.
inline CommandResult RunRad(const std::string& args, const std::string& stdin_text = "") {
  const fs::path log = fs::path(RAD_TEST_SCRATCH) / ("rad_" + std::to_string(::getpid()) + ".log");
  std::string cmd = std::string("'") + RAD_EXE + "' " + args;
  fs::path input;
  if (!stdin_text.empty()) {
    input = fs::path(RAD_TEST_SCRATCH) / ("rad_" + std::to_string(::getpid()) + ".in");
    std::ofstream(input) << stdin_text;
    cmd += " < '" + input.string() + "'";
  } else {
    cmd += " < /dev/null";
  }
  cmd += " > '" + log.string() + "' 2>&1";
  fs::create_directories(RAD_TEST_SCRATCH);
  const int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  r.output = ss.str();
  std::error_code ec;
  fs::remove(log, ec);
  if (!input.empty()) fs::remove(input, ec);
  return r;
}

inline std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Every regular file under `root`, by path relative to it, with its bytes.
inline std::map<std::string, std::string> ReadTree(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.is_regular_file()) files[fs::relative(e.path(), root).string()] = ReadFile(e.path());
  }
  return files;
}

inline std::vector<nlohmann::json> ReadJsonl(const fs::path& p) {
  std::vector<nlohmann::json> out;
  std::ifstream in(p);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty()) out.push_back(nlohmann::json::parse(line));
  }
  return out;
}

inline nlohmann::json ReadJson(const fs::path& p) { return nlohmann::json::parse(ReadFile(p)); }

// A fresh scratch folder for one test.
inline fs::path Scratch(const std::string& name) {
  fs::path dir = fs::path(RAD_TEST_SCRATCH) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

inline std::string DataFile(const std::string& name) {
  return std::string(RAD_TEST_DATA) + "/" + name;
}

}  // namespace rad::test
