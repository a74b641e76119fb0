#include "data_paths.h"

#include <unistd.h>

#include <array>
#include <filesystem>

namespace rad::app {
namespace {

DataPaths FromSourceTree() {
  const std::string root = RAD_SOURCE_DIR;
  return {RAD_MODELS_DIR,
          RAD_HW_CONFIG_DIR,
          root + "/scripts",
          root + "/scenarios/paper",
          root + "/scenarios/emergent",
          root + "/results/reference/paper.yaml"};
}

// PREFIX/share/rad for PREFIX/bin/rad; empty when the program's path cannot be read.
std::string InstalledShare() {
  std::array<char, 4096> buffer{};
  const ssize_t n = readlink("/proc/self/exe", buffer.data(), buffer.size() - 1);
  if (n <= 0) return {};
  const std::filesystem::path exe(std::string(buffer.data(), static_cast<std::size_t>(n)));
  return (exe.parent_path().parent_path() / "share" / "rad").string();
}

// An installed program reads the data installed beside it (even while the source tree it was
// built from is still there); a program in a build tree reads the source tree.
DataPaths Resolve() {
  const std::string share = InstalledShare();
  if (share.empty() || !std::filesystem::is_directory(share + "/models")) return FromSourceTree();
  return {share + "/models", share + "/hw",       share + "/scripts",
          share + "/paper",  share + "/emergent", share + "/reference/paper.yaml"};
}

}  // namespace

const DataPaths& Data() {
  static const DataPaths kPaths = Resolve();
  return kPaths;
}

}  // namespace rad::app
