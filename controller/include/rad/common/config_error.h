// Errors in input files (YAML, URDF, MJCF, scenario files): every message names file, line and
// column so that a user can jump straight to the mistake.
#pragma once

#include <stdexcept>
#include <string>

namespace rad {

class ConfigError : public std::runtime_error {
 public:
  // `line` and `column` are 1-based; 0 means unknown (the message then names the file only).
  ConfigError(const std::string& file, int line, int column, const std::string& what);
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] int line() const { return line_; }
  [[nodiscard]] int column() const { return column_; }

 private:
  std::string file_;
  int line_;
  int column_;
};

}  // namespace rad
