// Interrupts, the output lock and the element budget, through the real executable.
#include <gtest/gtest.h>

#include "support/run_fracture.hpp"
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>
#include "support/file_text.hpp"
#include "support/scratch_folder.hpp"

namespace fs = std::filesystem;

namespace {

const char* kLongScene = R"(name: long
duration: 100
frame_rate: 10
materials:
  m: {lambda: 1.0e6, mu: 1.0e6, psi: 1, density: 1000}
bodies:
  - shape: {type: box, size: [0.1, 0.1, 0.1]}
    mesh_size: 0.03
    material: m
    position: [0, 0, 0.2]
obstacles:
  - type: plane
)";

fs::path scratch(const char* what) { return fracture::test::scratchFolder(what); }

// Starts the binary with stderr to a file; returns its pid.
pid_t spawn(const std::vector<std::string>& args, const fs::path& errFile) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::freopen(errFile.c_str(), "w", stderr);
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(FRACTURE_BINARY));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(FRACTURE_BINARY, argv.data());
    _exit(127);
  }
  return pid;
}

int waitExit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

using fracture::test::slurp;

// Waits until the run has written its first frame (so it is inside the frame loop).
void waitForFrame(const fs::path& dir) {
  for (int i = 0; i < 600 && !fs::exists(dir / "frame_00000.ply"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
}

}  // namespace

TEST(RunGuard, SigintStopsAtAStepBoundaryKeepingFrames) {
  const fs::path dir = scratch("sigint");
  std::ofstream(dir / "long.yaml") << kLongScene;
  const pid_t pid = spawn({"run", "-q", "--no-render", (dir / "long.yaml").string(), "-o", (dir / "out").string()},
                          dir / "err.txt");
  waitForFrame(dir / "out");
  kill(pid, SIGINT);
  EXPECT_EQ(waitExit(pid), 6);  // ErrorKind::Interrupted
  const std::string err = slurp(dir / "err.txt");
  EXPECT_NE(err.find("interrupted at t = "), std::string::npos) << err;
  EXPECT_TRUE(fs::exists(dir / "out" / "frame_00000.ply"));
  EXPECT_NE(slurp(dir / "out" / "run.jsonl").find("\"exit_code\":6"), std::string::npos);
  // Nothing half-written is left behind: no temporary files.
  for (const auto& e : fs::directory_iterator(dir / "out"))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

TEST(RunGuard, SecondRunIntoTheSameFolderIsRefused) {
  const fs::path dir = scratch("lock");
  std::ofstream(dir / "long.yaml") << kLongScene;
  const std::vector<std::string> args = {"run", "-q", "--no-render", (dir / "long.yaml").string(), "-o",
                                         (dir / "out").string()};
  const pid_t first = spawn(args, dir / "err1.txt");
  waitForFrame(dir / "out");
  const pid_t second = spawn(args, dir / "err2.txt");
  EXPECT_EQ(waitExit(second), 4);  // ErrorKind::Output
  EXPECT_NE(slurp(dir / "err2.txt").find("another fracture run (pid "), std::string::npos) << slurp(dir / "err2.txt");
  kill(first, SIGTERM);
  EXPECT_EQ(waitExit(first), 6);
}

TEST(RunGuard, ElementBudgetStopsTheRun) {
  const fs::path dir = scratch("budget");
  std::string scene = kLongScene;
  // Above the estimate made before meshing (4.5 x 1e-3 / 0.03^3 = 167 elements, which a
  // budget of 10 refuses as an input error: app/mesh_io/meshing.hpp) and below gmsh's
  // count, so the mesh is made and the world's budget stops the run.
  scene.insert(scene.find("materials:"), "limits: {max_elements: 200}\n");
  std::ofstream(dir / "b.yaml") << scene;
  const auto [code, out] = fracture::test::runFracture("check " + (dir / "b.yaml").string());
  EXPECT_EQ(code, 5) << out;  // ErrorKind::Budget
  EXPECT_NE(out.find("past the budget limits.max_elements = 200"), std::string::npos) << out;
}
