// Temporary files beside a destination, so a finished file can be renamed into place atomically.
#pragma once

#include <string>

namespace rad::render {

// Creates a new empty hidden file in the folder of `path` ("dir/.name.part-XXXXXX"), returns its
// name and stores an open descriptor in `*fd`. @throws RenderError naming `path` and the reason.
std::string CreateTempBeside(const std::string& path, int* fd);

// Renames `temp` to `path`, removing `temp` on failure. @throws RenderError.
void CommitTemp(const std::string& temp, const std::string& path);

}  // namespace rad::render
