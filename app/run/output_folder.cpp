#include "app/run/output_folder.hpp"

#include <filesystem>

#include "app/run/frame_output.hpp"
#include "sim/error.hpp"

namespace fracture::app {

void checkOutputFolder(const std::string& dir, bool resumed) {
  namespace fs = std::filesystem;
  const bool runWroteIt = resumed || fs::exists(fs::path(dir) / kRunLogFile);
  std::error_code ec;
  fs::directory_iterator entries(dir, ec);
  if (ec) throw Error(ErrorKind::Output, dir + ": cannot read the output folder: " + ec.message());
  for (const auto& entry : entries) {
    const std::string name = entry.path().filename().string();
    if (frameNumber(name, frameExtensions()) < 0 && name != "video.mp4") continue;
    if (!entry.is_regular_file() || entry.is_symlink())
      throw inputError(entry.path().string() + ": is not a file but is named like a run's output (frame_NNNNN.png, "
                       ".ply, video.mp4), so the run can neither replace nor remove it: move it away or choose "
                       "another output folder with -o");
    if (!runWroteIt)
      throw inputError(dir + ": holds " + name + " but no " + kRunLogFile +
                       ", so no fracture run wrote it and a new run would delete it: choose an empty output folder "
                       "with -o (or the scene's output:) or move the files away");
  }
}

void removeRunFile(const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::remove(path, ec);
  if (ec) throw Error(ErrorKind::Output, path.string() + ": cannot remove the last run's file: " + ec.message());
}

}  // namespace fracture::app
