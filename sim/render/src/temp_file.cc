#include "temp_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include "rad/render/image.h"

namespace rad::render {

std::string CreateTempBeside(const std::string& path, int* fd) {
  if (path.empty()) throw RenderError("output path is empty");
  const std::filesystem::path target(path);
  if (!target.has_filename() || std::filesystem::is_directory(target)) {
    throw RenderError("cannot write '" + path + "': it names a folder, not a file");
  }
  const std::filesystem::path folder =
      target.parent_path().empty() ? std::filesystem::path(".") : target.parent_path();
  std::string pattern = (folder / ("." + target.filename().string() + ".part-XXXXXX")).string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  *fd = mkstemp(name.data());
  if (*fd < 0) {
    const int error = errno;
    throw RenderError("cannot write '" + path + "': cannot create a file in folder '" +
                      folder.string() + "' (" + std::strerror(error) +
                      "); check that the folder exists and is writable");
  }
  ::fchmod(*fd, 0644);  // mkstemp makes it private; a finished image is an ordinary file
  return std::string(name.data());
}

void CommitTemp(const std::string& temp, const std::string& path) {
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    std::remove(temp.c_str());
    throw RenderError("cannot move the finished file into place as '" + path + "' (" +
                      std::strerror(error) + ")");
  }
}

}  // namespace rad::render
