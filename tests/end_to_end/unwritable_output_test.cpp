// Outputs that cannot be written: a folder that cannot be made, a file-size limit hit
// mid-run, and a full disk. Each must end the run with exit code 4 and a message
// naming the path and the reason, leaving no temporary file behind; never a crash.
// Tests may run as root, for whom permission bits stop nothing, so the causes used
// here are ones root meets too.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_fracture.hpp"
#include "support/scratch_folder.hpp"

namespace fs = std::filesystem;

namespace {

using fracture::test::CommandResult;

// `sh -c SCRIPT` with `args` as its positional parameters ($0, $1, ...): the script
// is a fixed text that sets up limits, and every path reaches it as an argument, so
// nothing is spliced into a command line.
CommandResult shell(const std::string& script, std::vector<std::string> args) {
  args.insert(args.begin(), {"sh", "-c", script});
  const fracture::app::ProgramResult r = fracture::app::runProgram(args, true);
  return {r.exitCode, r.output};
}
// The executable with `args` (split at spaces: the test's paths hold none), after
// `prefix` (shell commands that set up limits, ending in `exec`).
CommandResult runFracture(const std::string& args, const std::string& prefix = "") {
  std::vector<std::string> words{FRACTURE_BINARY};
  std::istringstream in(args);
  for (std::string w; in >> w;) words.push_back(w);
  return shell(prefix + " \"$0\" \"$@\"", words);
}

// A small box that renders nothing: PLY frames and run.jsonl are the outputs.
const char* kScene = R"(name: unwritable
duration: 0.1
frame_rate: 30
materials:
  m: {lambda: 1.0e6, mu: 1.0e6, psi: 1, density: 1000}
bodies:
  - shape: {type: box, size: [0.1, 0.1, 0.1]}
    mesh_size: 0.02
    material: m
)";

fs::path scratch(const char* what) {
  const fs::path d = fracture::test::freshScratchFolder(std::string("unwritable_") + what);
  std::ofstream(d / "scene.yaml") << kScene;
  return d;
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// Names in `dir` that are an unfinished atomic write (writeFileAtomically's ".tmp<pid>").
std::string temporaries(const fs::path& dir) {
  std::string found;
  for (const auto& e : fs::directory_iterator(dir))
    if (contains(e.path().filename().string(), ".tmp")) found += e.path().filename().string() + " ";
  return found;
}

}  // namespace

TEST(UnwritableOutput, FolderBelowARegularFileIsReportedWithExitFour) {
  const fs::path d = scratch("file");
  std::ofstream(d / "not_a_folder") << "x";
  const auto r = runFracture("run -q --no-render " + (d / "scene.yaml").string() + " -o " +
                             (d / "not_a_folder" / "out").string());
  EXPECT_EQ(r.exitCode, 4) << r.output;
  EXPECT_TRUE(contains(r.output, "not_a_folder/out: cannot create the output folder")) << r.output;
}

TEST(UnwritableOutput, RegularFileInPlaceOfTheFolderIsReportedWithExitFour) {
  const fs::path d = scratch("in_place");
  std::ofstream(d / "out") << "x";
  const auto r = runFracture("run -q --no-render " + (d / "scene.yaml").string() + " -o " + (d / "out").string());
  EXPECT_EQ(r.exitCode, 4) << r.output;
  EXPECT_TRUE(contains(r.output, "cannot create the output folder")) << r.output;
}

TEST(UnwritableOutput, FolderUnderProcIsReportedWithExitFour) {
  // procfs refuses new entries even to root.
  const fs::path d = scratch("proc");
  const auto r = runFracture("run -q --no-render " + (d / "scene.yaml").string() + " -o /proc/fracture_out");
  EXPECT_EQ(r.exitCode, 4) << r.output;
  EXPECT_TRUE(contains(r.output, "/proc/fracture_out")) << r.output;
}

TEST(UnwritableOutput, WriteFailingMidRunIsReportedAndLeavesNoPartialFile) {
  // RLIMIT_FSIZE makes write() fail with EFBIG once a file passes 8 KB (dash's ulimit
  // counts 512-byte blocks), as a full disk would fail it with ENOSPC; SIGXFSZ is
  // ignored so the write returns the error instead of killing the process. The PLY
  // frames of this mesh are larger than that (the folder is listed on failure).
  const fs::path d = scratch("fsize");
  const auto r = runFracture("run -q --no-render " + (d / "scene.yaml").string() + " -o " + (d / "out").string(),
                             "trap '' XFSZ; ulimit -f 16; exec");
  EXPECT_EQ(r.exitCode, 4) << r.output;
  EXPECT_TRUE(contains(r.output, "cannot write the file: File too large")) << r.output;
  EXPECT_EQ(temporaries(d / "out"), "");
  EXPECT_FALSE(fs::exists(d / "out" / "frame_00000.ply"));
}

TEST(UnwritableOutput, FullDiskIsReportedAndLeavesNoPartialFile) {
  // A 16 KB tmpfs, mounted in a private mount namespace so it vanishes with the
  // shell; the shell lists the folder after the run, since nothing outside sees it.
  if (fracture::app::runProgram({"unshare", "-m", "sh", "-c", "mount -t tmpfs -o size=16k tmpfs /mnt"}).exitCode != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here (needs root with CAP_SYS_ADMIN)";
  const fs::path d = scratch("full");
  const fracture::app::ProgramResult r = fracture::app::runProgram(
      {"unshare", "-m", "sh", "-c",
       "mount -t tmpfs -o size=16k tmpfs /mnt && \"$0\" run -q --no-render \"$1\" -o /mnt/out; rc=$?; echo; "
       "echo listing:; ls -a /mnt/out; exit $rc",
       FRACTURE_BINARY, (d / "scene.yaml").string()},
      true);
  EXPECT_EQ(r.exitCode, 4) << r.output;
  EXPECT_TRUE(contains(r.output, "No space left on device")) << r.output;
  const std::string listing = r.output.substr(r.output.find("listing:"));
  EXPECT_FALSE(contains(listing, ".tmp")) << listing;
}
