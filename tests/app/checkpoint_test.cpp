// Checkpoints and resume through the real executable: a run stopped at a checkpoint (by
// a frame limit, by SIGINT, or by SIGKILL) and resumed gives the same bytes as one that
// never stopped; bad checkpoints are refused with exit 2; whatever a SIGKILL leaves on
// disk is complete or clearly temporary.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <thread>

#include "app/run/checkpoint.hpp"
#include "app/scene/scene.hpp"
#include "app/run/world_builder.hpp"
#include "render/png_io.hpp"
#include "sim/state_archive.hpp"
#include "support/run_fracture.hpp"
#include "support/file_text.hpp"
#include "support/scratch_folder.hpp"

namespace fs = std::filesystem;
using fracture::test::runFracture;

namespace {

// A small slab_pull: clamped at its left end, flung right, tears at the clamp within a
// few frames (nodes_split > 0 in the log, checked below), with self contact between the
// pieces (TetContact's cached pairs and margin are part of the state).
const char* kTearScene = R"(name: tear
duration: 0.006
frame_rate: 1000
gravity: [0, 0, 0]
materials:
  clay: {lambda: 2.65e6, mu: 3.97e6, phi: 2.64, psi: 3.97, density: 1013, toughness: 5}
bodies:
  - name: slab
    shape: {type: box, size: [0.12, 0.04, 0.02]}
    mesh_size: 0.02
    material: clay
    position: [0.06, 0, 0.1]
    velocity: [4, 0, 0]
    fixed:
      - box: {min: [-1, -1, -1], max: [0.005, 1, 1]}
)";

// Two boxes, one dropped on the other on a frictional floor, hit by a dynamic sphere:
// ground, tet-tet and rigid-body contact state (stiffness caches, largest step, the
// sphere's momentum) all carry over.
const char* kObstacleScene = R"(name: pile
duration: 0.02
frame_rate: 200
materials:
  m: {lambda: 1.0e6, mu: 1.0e6, psi: 5, density: 1000}
bodies:
  - name: low
    shape: {type: box, size: [0.1, 0.1, 0.05]}
    mesh_size: 0.05
    material: m
    position: [0, 0, 0.026]
  - name: high
    shape: {type: box, size: [0.06, 0.06, 0.04]}
    mesh_size: 0.04
    material: m
    position: [0.01, 0, 0.072]
    velocity: [0.5, 0, -1]
obstacles:
  - type: plane
    friction: 0.4
  - type: sphere
    radius: 0.03
    motion: dynamic
    density: 2000
    position: [-0.085, 0, 0.03]  # 5 mm from the low box (it started 5 mm inside before the start check covered spheres)
    velocity: [3, 0, 0]
    friction: 0.2
)";

const std::string kRender = " -q --resolution 48x32 --spp 1 ";

fs::path scratch(const std::string& what) { return fracture::test::freshScratchFolder("ckpt_" + what); }

using fracture::test::slurp;

// run.jsonl without its timing fields (stage_seconds, the only wall-clock values).
std::vector<std::string> logLines(const fs::path& dir) {
  std::vector<std::string> out;
  std::istringstream in(slurp(dir / "run.jsonl"));
  const std::regex timing(",\"stage_seconds\":\\{[^}]*\\}");
  for (std::string line; std::getline(in, line);) out.push_back(std::regex_replace(line, timing, ""));
  return out;
}

std::string lastStateHash(const fs::path& dir) {
  std::smatch m;
  std::string text = slurp(dir / "run.jsonl"), last;
  const std::regex state("\"state\":\"([0-9a-f]{16})\"");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), state); it != std::sregex_iterator(); ++it)
    last = (*it)[1];
  return last;
}

std::string frameName(int f, const char* ext) {
  char b[32];
  std::snprintf(b, sizeof b, "frame_%05d.%s", f, ext);
  return b;
}

// Every frame file of `a` and `b` equal, frames 0..last present in both; logs equal
// apart from timing.
void expectSameRun(const fs::path& a, const fs::path& b, int last, bool png) {
  for (int f = 0; f <= last; ++f)
    for (const char* ext : {"ply", "png"}) {
      if (!png && std::string(ext) == "png") continue;
      ASSERT_TRUE(fs::exists(a / frameName(f, ext))) << a / frameName(f, ext);
      ASSERT_TRUE(fs::exists(b / frameName(f, ext))) << b / frameName(f, ext);
      EXPECT_TRUE(slurp(a / frameName(f, ext)) == slurp(b / frameName(f, ext))) << frameName(f, ext) << " differs";
    }
  EXPECT_FALSE(fs::exists(b / frameName(last + 1, "ply")));
  const auto la = logLines(a), lb = logLines(b);
  ASSERT_EQ(la.size(), lb.size());
  for (std::size_t i = 0; i < la.size(); ++i) EXPECT_EQ(la[i], lb[i]) << "run.jsonl line " << i;
  EXPECT_FALSE(lastStateHash(a).empty());
  EXPECT_EQ(lastStateHash(a), lastStateHash(b));
}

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

}  // namespace

TEST(Checkpoint, ResumedTearingRunMatchesTheUninterruptedOne) {
  const fs::path dir = scratch("tear");
  std::ofstream(dir / "tear.yaml") << kTearScene;
  const std::string scene = (dir / "tear.yaml").string();
  ASSERT_EQ(0, runFracture("run" + kRender + scene + " -o " + (dir / "full").string()).exitCode);
  // The scene does tear, and after the checkpoint frame: the resumed part has fracture.
  const std::string full = slurp(dir / "full" / "run.jsonl");
  ASSERT_NE(full.find("\"frame\":6,"), std::string::npos);  // 0.006 s at 1000 frames/s
  const std::regex split("\"frame\":([0-9]+),[^\n]*\"nodes_split\":([1-9][0-9]*)");
  int firstSplitFrame = -1;
  for (auto it = std::sregex_iterator(full.begin(), full.end(), split); it != std::sregex_iterator(); ++it)
    if (firstSplitFrame < 0) firstSplitFrame = std::stoi((*it)[1]);
  ASSERT_GE(firstSplitFrame, 0) << "the test scene must fracture\n" << full;

  // Stopped by a frame limit at a checkpoint, then resumed to the scene's end.
  const auto first = runFracture("run" + kRender + scene + " --frames 2 --checkpoint-every 2 -o " +
                                 (dir / "part").string());
  ASSERT_EQ(0, first.exitCode) << first.output;
  ASSERT_TRUE(fs::exists(dir / "part" / "checkpoint.bin"));
  const auto resumed = runFracture("run " + scene + " --resume " + (dir / "part").string());
  ASSERT_EQ(0, resumed.exitCode) << resumed.output;
  expectSameRun(dir / "full", dir / "part", 6, true);
  EXPECT_LE(firstSplitFrame, 6);
}

// --profile after --resume covers this process only: its steps and its seconds, against
// its own wall time (the checkpoint carries the earlier run's stage seconds for run.jsonl).
TEST(Checkpoint, AResumedRunsProfileCoversItsOwnStepsAndSeconds) {
  const fs::path dir = scratch("profile");
  std::ofstream(dir / "tear.yaml") << kTearScene;
  const std::string scene = (dir / "tear.yaml").string();
  const auto stepsIn = [](const std::string& out) {
    std::smatch m;
    EXPECT_TRUE(std::regex_search(out, m, std::regex("\ntotal +[0-9.]+ +\\(([0-9]+) steps"))) << out;
    return m.empty() ? -1LL : std::stoll(m[1]);
  };
  const auto full = runFracture("run -q --no-render --profile " + scene + " -o " + (dir / "full").string());
  ASSERT_EQ(0, full.exitCode) << full.output;
  const auto part = runFracture("run -q --no-render --profile " + scene + " --frames 2 --checkpoint-every 2 -o " +
                                (dir / "part").string());
  ASSERT_EQ(0, part.exitCode) << part.output;
  const auto rest = runFracture("run -q --no-render --profile " + scene + " --resume " + (dir / "part").string());
  ASSERT_EQ(0, rest.exitCode) << rest.output;
  EXPECT_NE(rest.output.find("profile of this run only (frames 3 to 6)"), std::string::npos) << rest.output;
  // The same steps in all (the run is deterministic), split between the two processes.
  EXPECT_EQ(stepsIn(part.output) + stepsIn(rest.output), stepsIn(full.output));
  EXPECT_GT(stepsIn(rest.output), 0);
  // Every share, "other" included, lies in [0, 100]%: no earlier seconds against this wall.
  const std::regex share(" (-?[0-9]+\\.[0-9])%");
  int shares = 0;
  for (auto it = std::sregex_iterator(rest.output.begin(), rest.output.end(), share); it != std::sregex_iterator();
       ++it, ++shares) {
    const double percent = std::stod((*it)[1]);
    EXPECT_GE(percent, 0.0) << rest.output;
    EXPECT_LE(percent, 100.0) << rest.output;
  }
  EXPECT_GE(shares, 4) << rest.output;
}

TEST(Checkpoint, SigintWritesACheckpointMidFrameAndItsResumeCommandMatches) {
  const fs::path dir = scratch("sigint");
  std::ofstream(dir / "tear.yaml") << kTearScene;
  const std::string scene = (dir / "tear.yaml").string();
  // Long enough that the signal arrives well before the end.
  const pid_t pid = spawn({"run", "-q", "--no-render", scene, "--frames", "400", "-o", (dir / "cut").string()},
                          dir / "err.txt");
  for (int i = 0; i < 600 && !fs::exists(dir / "cut" / "frame_00001.ply"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  kill(pid, SIGINT);
  ASSERT_EQ(waitExit(pid), 6);
  const std::string err = slurp(dir / "err.txt");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(err, m, std::regex("frames 0 to ([0-9]+) are in"))) << err;
  const int last = std::stoi(m[1]);
  ASSERT_TRUE(std::regex_search(err, m, std::regex("resume with: (.*) --frames 400"))) << err;
  const std::string command = m[1];
  EXPECT_NE(command.find(" run " + scene + " --resume " + (dir / "cut").string()), std::string::npos) << command;
  EXPECT_NE(slurp(dir / "cut" / "run.jsonl").find("\"exit_code\":6"), std::string::npos);
  // The printed command, two frames further than the checkpoint; the reference run stops there too.
  const int until = last + 2;
  // Run as printed, word by word (the test's paths hold no spaces), without a shell.
  std::vector<std::string> words;
  std::istringstream printed(command + " -q --frames " + std::to_string(until));
  for (std::string w; printed >> w;) words.push_back(w);
  ASSERT_EQ(0, fracture::app::runProgram(words).exitCode);
  ASSERT_EQ(0, runFracture("run -q --no-render " + scene + " --frames " + std::to_string(until) + " -o " +
                           (dir / "ref").string())
                   .exitCode);
  expectSameRun(dir / "ref", dir / "cut", until, false);
}

TEST(Checkpoint, ResumedRunWithObstaclesAndFrictionMatches) {
  const fs::path dir = scratch("pile");
  std::ofstream(dir / "pile.yaml") << kObstacleScene;
  const std::string scene = (dir / "pile.yaml").string();
  ASSERT_EQ(0, runFracture("run" + kRender + scene + " -o " + (dir / "full").string()).exitCode);
  ASSERT_EQ(0, runFracture("run" + kRender + scene + " --frames 2 --checkpoint-every 2 -o " + (dir / "part").string())
                   .exitCode);
  // --threads 1 on resume: the state is the same for any thread count.
  const auto resumed = runFracture("--threads 1 run -q " + scene + " --resume " + (dir / "part").string());
  ASSERT_EQ(0, resumed.exitCode) << resumed.output;
  expectSameRun(dir / "full", dir / "part", 4, true);
}

// The tearing slab under imex: the viscous solve starts from the last answers
// (sim/implicit_viscosity.cpp, the warm start), which the checkpoint must carry, or the
// resumed solve starts elsewhere and ends other bits (within its tolerance).
TEST(Checkpoint, ResumedImexRunWithItsWarmStartMatches) {
  const fs::path dir = scratch("imex");
  std::string text = kTearScene;
  text += "integrator: {method: imex}\n";
  std::ofstream(dir / "tear.yaml") << text;
  const std::string scene = (dir / "tear.yaml").string();
  ASSERT_EQ(0, runFracture("run" + kRender + scene + " -o " + (dir / "full").string()).exitCode);
  ASSERT_NE(slurp(dir / "full" / "run.jsonl").find("\"integrator\":\"imex\""), std::string::npos);
  ASSERT_EQ(0, runFracture("run" + kRender + scene + " --frames 3 --checkpoint-every 3 -o " + (dir / "part").string())
                   .exitCode);
  const auto resumed = runFracture("run -q " + scene + " --resume " + (dir / "part").string());
  ASSERT_EQ(0, resumed.exitCode) << resumed.output;
  expectSameRun(dir / "full", dir / "part", 6, false);
}

TEST(Checkpoint, BadCheckpointsAreRefusedWithExitTwo) {
  const fs::path dir = scratch("bad");
  std::ofstream(dir / "tear.yaml") << kTearScene;
  std::string other = kTearScene;
  other.replace(other.find("toughness: 5"), 12, "toughness: 6");
  std::ofstream(dir / "other.yaml") << other;
  const std::string scene = (dir / "tear.yaml").string();
  ASSERT_EQ(0, runFracture("run -q --no-render " + scene + " --frames 1 --checkpoint-every 1 -o " +
                           (dir / "good").string())
                   .exitCode);
  const std::string good = slurp(dir / "good" / "checkpoint.bin");
  ASSERT_GT(good.size(), 100u);
  const auto tryResume = [&](const std::string& sceneFile, const std::string& bytes) {
    fs::remove_all(dir / "try");
    fs::create_directories(dir / "try");
    std::ofstream(dir / "try" / "checkpoint.bin", std::ios::binary) << bytes;
    return runFracture("run -q --no-render " + sceneFile + " --resume " + (dir / "try").string());
  };
  struct Case {
    const char* what;
    std::string scene, bytes, message;
  };
  std::string corrupt = good;
  corrupt[good.size() / 2] ^= 0x40;
  // Another build: the build identity (the payload's first string) edited, the content
  // hash recomputed so only the identity check can catch it.
  std::string build = good;
  const std::size_t idAt = 28 + 8;  // header, then the string's length
  build[idAt] = build[idAt] == 'X' ? 'Y' : 'X';
  const std::uint64_t h = fracture::sim::fnv1a64(std::string_view(build).substr(28));
  std::memcpy(build.data() + 20, &h, sizeof h);
  const std::vector<Case> cases = {
      {"another scene", (dir / "other.yaml").string(), good, "it was written for another scene file"},
      {"truncated", scene, good.substr(0, good.size() - 1000), "the file is truncated"},
      {"header only", scene, good.substr(0, 10), "the file is truncated"},
      {"corrupt", scene, corrupt, "the file is corrupt"},
      {"another build", scene, build, "it was written by fracture build X"},
      {"not a checkpoint", scene, "hello, world\n", "not a fracture checkpoint"},
  };
  for (const Case& c : cases) {
    const auto r = tryResume(c.scene, c.bytes);
    EXPECT_EQ(r.exitCode, 2) << c.what << ": " << r.output;
    EXPECT_NE(r.output.find("cannot resume: " + c.message), std::string::npos) << c.what << ": " << r.output;
    // Refused before anything was written.
    EXPECT_FALSE(fs::exists(dir / "try" / "frame_00001.ply")) << c.what;
  }
  fs::remove_all(dir / "empty");
  fs::create_directories(dir / "empty");
  const auto none = runFracture("run -q --no-render " + scene + " --resume " + (dir / "empty").string());
  EXPECT_EQ(none.exitCode, 2);
  EXPECT_NE(none.output.find("no checkpoint there"), std::string::npos) << none.output;
  // Asking for other render settings than the frames so far were made with is refused too.
  const auto spp = runFracture("run -q --spp 3 " + scene + " --resume " + (dir / "good").string());
  EXPECT_EQ(spp.exitCode, 2);
  EXPECT_NE(spp.output.find("a resumed run renders the same way"), std::string::npos) << spp.output;
}

namespace {

// True for the names the atomic writers give files before their rename.
bool temporaryName(const std::string& name) {
  return std::regex_match(name, std::regex(".*\\.tmp[0-9]+(_[0-9]+)?"));
}

// PLY header counts against the file (ASCII, app/run/ply_writer.hpp): one line a vertex
// and one a face after the header, the last one ended.
bool plyComplete(const std::string& bytes) {
  const std::size_t end = bytes.find("end_header\n");
  std::smatch v, f;
  const std::string header = bytes.substr(0, end);
  if (bytes.rfind("ply\n", 0) != 0 || end == std::string::npos ||
      !std::regex_search(header, v, std::regex("element vertex ([0-9]+)")) ||
      !std::regex_search(header, f, std::regex("element face ([0-9]+)")))
    return false;
  const std::size_t lines = std::count(bytes.begin() + std::ptrdiff_t(end) + 11, bytes.end(), '\n');
  return lines == std::stoull(v[1]) + std::stoull(f[1]) && bytes.back() == '\n';
}

// Loads a checkpoint file in this process (the build identity taken from the file, since
// this test is another executable) into a world built from the scene; returns the frame
// it holds and the hash of the state it restores, "" if it does not load.
std::pair<int, std::string> loadCheckpoint(const fs::path& file, const std::string& scenePath) {
  using namespace fracture;
  const std::string bytes = slurp(file);
  std::uint64_t n = 0;
  if (bytes.size() < 36) return {-1, ""};
  std::memcpy(&n, bytes.data() + 28, sizeof n);
  app::Scene scene = app::loadScene(scenePath);
  sim::World world = std::move(app::buildWorld(scene).world);
  app::CheckpointIdentity id = app::identityFor(scenePath, world);
  id.build = bytes.substr(36, n);
  try {
    const app::LoadedCheckpoint c = app::readCheckpoint(file.string(), id);
    app::restoreWorld(c, world);
    return {c.run.lastFrame, app::hex(app::stateHash(world))};
  } catch (const std::exception& e) {  // Error(Input): it does not load
    ADD_FAILURE() << file << ": " << e.what();
    return {-1, ""};
  }
}

std::string stateAtFrame(const fs::path& dir, int frame) {
  std::smatch m;
  const std::string text = slurp(dir / "run.jsonl");
  const std::regex line("\\{\"frame\":" + std::to_string(frame) + ",[^\n]*\"state\":\"([0-9a-f]{16})\"");
  return std::regex_search(text, m, line) ? std::string(m[1]) : "";
}

}  // namespace

TEST(Checkpoint, WhateverSigkillLeavesIsCompleteOrTemporaryAndResumes) {
  const fs::path dir = scratch("kill");
  std::ofstream(dir / "tear.yaml") << kTearScene;
  const std::string scene = (dir / "tear.yaml").string();
  ASSERT_EQ(0, runFracture("run" + kRender + scene + " -o " + (dir / "ref").string()).exitCode);
  const auto refLines = logLines(dir / "ref");
  // Kill points: during start-up, around the first frames, and just after checkpoints
  // appear (while the next frame and checkpoint are being written).
  struct Point {
    const char* waitFor;  // file to appear first ("" none)
    int delayMs;
  };
  const std::vector<Point> points = {{"", 30}, {"frame_00000.ply", 0}, {"frame_00001.png", 3},
                                     {"checkpoint.bin", 0}, {"checkpoint.prev.bin", 7}, {"checkpoint.prev.bin", 40}};
  int resumedRuns = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    SCOPED_TRACE("kill point " + std::to_string(i));
    const fs::path out = dir / ("k" + std::to_string(i));
    const pid_t pid = spawn({"run", "-q", "--resolution", "48x32", "--spp", "1", "--checkpoint-every", "1", scene,
                             "-o", out.string()},
                            dir / "err.txt");
    // Up to 30 s for the file: under AddressSanitizer on a loaded machine the first
    // checkpoint took over 3 s (the earlier limit), and the kill came before it.
    if (*points[i].waitFor)
      for (int t = 0; t < 30000 && !fs::exists(out / points[i].waitFor); ++t) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    std::this_thread::sleep_for(std::chrono::milliseconds(points[i].delayMs));
    kill(pid, SIGKILL);
    waitExit(pid);
    if (!fs::exists(out)) continue;
    bool checkpoint = false;
    int files = 0, temporaries = 0;
    for (const auto& e : fs::directory_iterator(out)) {
      const std::string name = e.path().filename().string();
      const std::string bytes = slurp(e.path());
      ++files;
      if (temporaryName(name)) ++temporaries;
      if (name == ".lock" || temporaryName(name)) continue;  // a temporary is never taken for output
      if (name.ends_with(".png")) {
        EXPECT_NO_THROW({
          const auto png = fracture::render::readPng(e.path().string());
          EXPECT_EQ(png.image.width, 48);
        }) << name;
        EXPECT_TRUE(bytes == slurp(dir / "ref" / name)) << name;
      } else if (name.ends_with(".ply")) {
        EXPECT_TRUE(plyComplete(bytes)) << name;
        EXPECT_TRUE(bytes == slurp(dir / "ref" / name)) << name;
      } else if (name == "run.jsonl") {
        const auto lines = logLines(out);
        ASSERT_LE(lines.size(), refLines.size());
        for (std::size_t l = 0; l < lines.size(); ++l) EXPECT_EQ(lines[l], refLines[l]) << "line " << l;
      } else if (name == "render.yaml" || name == "obstacles.ply") {  // the render manifest, whole
        EXPECT_TRUE(bytes == slurp(dir / "ref" / name)) << name;
      } else if (name == "checkpoint.bin" || name == "checkpoint.prev.bin") {
        // It loads, and holds exactly the uninterrupted run's state at its frame.
        const auto [frame, state] = loadCheckpoint(e.path(), scene);
        ASSERT_GE(frame, 0) << name;
        EXPECT_EQ(state, stateAtFrame(dir / "ref", frame)) << name << " at frame " << frame;
        checkpoint = checkpoint || name == "checkpoint.bin";
      } else {
        ADD_FAILURE() << "unexpected file " << name;
      }
    }
    std::cout << "kill point " << i << ": " << files << " files, " << temporaries << " temporary, "
              << (checkpoint ? "a checkpoint" : "no checkpoint") << "\n";
    if (!checkpoint) continue;
    // The next run (the resume) clears the temporaries and finishes the same run.
    const auto r = runFracture("run -q " + scene + " --resume " + out.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    ++resumedRuns;
    for (const auto& e : fs::directory_iterator(out)) EXPECT_FALSE(temporaryName(e.path().filename().string())) << e.path();
    expectSameRun(dir / "ref", out, 6, true);
  }
  EXPECT_GE(resumedRuns, 2);  // the checkpoint kill points leave one
}
