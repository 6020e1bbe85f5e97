#include "app/run/checkpoint.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/run/atomic_file.hpp"
#include "sim/error.hpp"
#include "sim/state_archive.hpp"

namespace fracture::app {

namespace {

constexpr char kMagic[8] = {'F', 'R', 'A', 'C', 'C', 'K', 'P', 'T'};
constexpr std::size_t kHeaderBytes = sizeof kMagic + sizeof(std::uint32_t) + 2 * sizeof(std::uint64_t);

bool readWhole(const std::string& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  out = s.str();
  return !in.bad();
}

void put64(std::string& s, std::uint64_t v) { s.append(reinterpret_cast<const char*>(&v), sizeof v); }
std::uint64_t get64(const std::string& s, std::size_t at) {
  std::uint64_t v;
  std::memcpy(&v, s.data() + at, sizeof v);
  return v;
}

}  // namespace

std::string hex(std::uint64_t v) {
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(v));
  return b;
}

const std::string& buildIdentity() {
  static const std::string id = [] {
    std::string exe, out = FRACTURE_VERSION;
    if (readWhole("/proc/self/exe", exe)) out += "+" + hex(sim::fnv1a64(exe));
    return out;
  }();
  return id;
}

std::uint64_t stateHash(const sim::World& world) {
  sim::StateWriter w;
  world.saveState(w);
  return sim::fnv1a64(w.bytes());
}

CheckpointIdentity identityFor(const std::string& scenePath, const sim::World& builtWorld) {
  std::string scene;
  if (!readWhole(scenePath, scene)) throw inputError(scenePath + ": cannot read the scene file");
  return {buildIdentity(), sim::fnv1a64(scene), stateHash(builtWorld)};
}

std::string checkpointBytes(const CheckpointIdentity& id, const CheckpointRun& run, const sim::World& world) {
  sim::StateWriter p;
  p.string(id.build);
  p.value(id.sceneFile);
  p.value(id.initialState);
  p.value(run.lastFrame);
  p.value(run.checkpointEvery);
  p.value(run.width);
  p.value(run.height);
  p.value(run.spp);
  p.value(run.backend);
  p.value<std::uint8_t>(run.render);
  // One byte for the mesh formats, bit 0 PLY (what older checkpoints hold), 1 VTU, 2 OBJ.
  p.value<std::uint8_t>(std::uint8_t(run.ply | run.vtu << 1 | run.obj << 2));
  p.string(run.runLog);
  p.value<std::uint64_t>(run.stageSeconds.size());
  for (const auto& [name, s] : run.stageSeconds) {
    p.string(name);
    p.value(s);
  }
  sim::StateWriter w;
  world.saveState(w);
  p.string(w.bytes());
  const std::string payload = p.take();
  std::string out(kMagic, sizeof kMagic);
  out.append(reinterpret_cast<const char*>(&kCheckpointFormat), sizeof kCheckpointFormat);
  put64(out, payload.size());
  put64(out, sim::fnv1a64(payload));
  return out + payload;
}

void writeCheckpoint(const std::string& dir, const CheckpointIdentity& id, const CheckpointRun& run,
                     const sim::World& world) {
  namespace fs = std::filesystem;
  const std::string path = (fs::path(dir) / kCheckpointFile).string();
  const std::string bytes = checkpointBytes(id, run, world);
  // Keep the one before under its own name: a hard link then a rename, so it is complete
  // whenever it exists. Best effort (a file system without hard links keeps only one).
  if (fs::exists(path)) {
    const std::string previous = (fs::path(dir) / kPreviousCheckpointFile).string();
    const std::string link = previous + ".tmp" + std::to_string(::getpid());
    ::unlink(link.c_str());
    if (::link(path.c_str(), link.c_str()) == 0 && ::rename(link.c_str(), previous.c_str()) != 0)
      ::unlink(link.c_str());
  }
  writeFileAtomically(path, bytes);
}

LoadedCheckpoint readCheckpoint(const std::string& where, const CheckpointIdentity& expected) {
  namespace fs = std::filesystem;
  LoadedCheckpoint c;
  c.path = fs::is_directory(where) ? (fs::path(where) / kCheckpointFile).string() : where;
  const auto refuse = [&](const std::string& why) -> Error {
    return inputError(c.path + ": cannot resume: " + why);
  };
  std::string file;
  if (!fs::exists(c.path)) {
    const std::string previous = (fs::path(c.path).parent_path() / kPreviousCheckpointFile).string();
    throw refuse(std::string("no checkpoint there (a run writes one with --checkpoint-every N, or when interrupted)") +
                 (fs::exists(previous) ? "; " + previous + " holds an older one: rename it to " + kCheckpointFile +
                                             " to resume from it"
                                       : ""));
  }
  if (!readWhole(c.path, file)) throw refuse("cannot read the file");
  if (file.size() < sizeof kMagic || std::memcmp(file.data(), kMagic, sizeof kMagic) != 0)
    throw refuse("not a fracture checkpoint (it does not start with FRACCKPT)");
  if (file.size() < kHeaderBytes)
    throw refuse("the file is truncated (" + std::to_string(file.size()) + " bytes, shorter than the header)");
  std::uint32_t format;
  std::memcpy(&format, file.data() + sizeof kMagic, sizeof format);
  if (format != kCheckpointFormat)
    throw refuse("checkpoint format version " + std::to_string(format) + ", this build reads version " +
                 std::to_string(kCheckpointFormat));
  const std::uint64_t size = get64(file, sizeof kMagic + 4), hash = get64(file, sizeof kMagic + 12);
  if (file.size() - kHeaderBytes != size)
    throw refuse("the file is truncated or has trailing bytes: " + std::to_string(file.size() - kHeaderBytes) +
                 " payload bytes where the header says " + std::to_string(size));
  const std::string_view payload = std::string_view(file).substr(kHeaderBytes);
  if (sim::fnv1a64(payload) != hash) throw refuse("the file is corrupt (its content hash does not match)");

  sim::StateReader p(payload, c.path);
  const std::string build = p.string();
  if (build != expected.build)
    throw refuse("it was written by fracture build " + build + ", this is build " + expected.build +
                 " (another build may round differently); resume with the build that wrote it, or run again "
                 "without --resume");
  const std::uint64_t sceneFile = p.value<std::uint64_t>(), initial = p.value<std::uint64_t>();
  if (sceneFile != expected.sceneFile)
    throw refuse("it was written for another scene file (scene hash " + hex(sceneFile) + ", this scene's is " +
                 hex(expected.sceneFile) + "): resume with the scene file the run was started with");
  if (initial != expected.initialState)
    throw refuse("the scene file is the same but its initial state differs (hash " + hex(initial) + ", now " +
                 hex(expected.initialState) + "): a mesh file it reads has changed");
  CheckpointRun& r = c.run;
  p.value(r.lastFrame);
  p.value(r.checkpointEvery);
  p.value(r.width);
  p.value(r.height);
  p.value(r.spp);
  p.value(r.backend);
  r.render = p.value<std::uint8_t>() != 0;
  const std::uint8_t meshFormats = p.value<std::uint8_t>();
  r.ply = meshFormats & 1;
  r.vtu = meshFormats & 2;
  r.obj = meshFormats & 4;
  r.runLog = p.string();
  const std::uint64_t stages = p.value<std::uint64_t>();
  p.expect(stages <= p.remaining(), "too many stage times");
  for (std::uint64_t i = 0; i < stages; ++i) {
    std::string name = p.string();
    r.stageSeconds[name] = p.value<double>();
  }
  c.world = p.string();
  p.expect(p.remaining() == 0, "bytes left over after the world state");
  p.expect(r.lastFrame >= 0, "no frame written before it");
  return c;
}

void restoreWorld(const LoadedCheckpoint& c, sim::World& world) {
  sim::StateReader in(c.world, c.path);
  world.loadState(in);
  in.expect(in.remaining() == 0, "bytes left over after the world state");
  world.times.clear();
  for (const auto& [name, s] : c.run.stageSeconds) world.times.add(name, s);
}

}  // namespace fracture::app
