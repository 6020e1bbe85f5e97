#pragma once
// Files that are either complete or absent: written under a temporary name in the
// same folder, flushed to disk, then renamed over the target.
#include <string>
#include <string_view>

namespace fracture::app {

// Throws Error(Output) naming the path and the reason (unwritable folder, full disk).
void writeFileAtomically(const std::string& path, std::string_view content);
void ensureDirectory(const std::string& path);

}  // namespace fracture::app
