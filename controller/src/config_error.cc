#include "rad/common/config_error.h"

namespace rad {
namespace {

std::string Locate(const std::string& file, int line, int column, const std::string& what) {
  std::string where = file;
  if (line > 0) where.append(":").append(std::to_string(line));
  if (line > 0 && column > 0) where.append(":").append(std::to_string(column));
  where.append(": ").append(what);
  return where;
}

}  // namespace

ConfigError::ConfigError(const std::string& file, int line, int column, const std::string& what)
    : std::runtime_error(Locate(file, line, column, what)),
      file_(file),
      line_(line),
      column_(column) {}

}  // namespace rad
