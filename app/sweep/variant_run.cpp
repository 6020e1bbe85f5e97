#include "app/sweep/variant_run.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/run/atomic_file.hpp"
#include "app/run/checkpoint.hpp"
#include "app/run/run_log.hpp"
#include "app/scene/scene.hpp"
#include "app/sweep/run_summary.hpp"
#include "sim/state_archive.hpp"

namespace fracture::app {

namespace fs = std::filesystem;

std::string statusPath(const SweepSpec& sweep, const SweepVariant& v) {
  return (fs::path(sweep.output) / "status" / (v.name + ".json")).string();
}

std::string logPath(const SweepSpec& sweep, const SweepVariant& v) {
  return (fs::path(sweep.output) / "logs" / (v.name + ".log")).string();
}

VariantStatus readVariantStatus(const std::string& path) {
  VariantStatus s;
  std::ifstream in(path);
  std::ostringstream text;
  if (!in || !(text << in.rdbuf())) return s;
  try {  // JSON, which yaml-cpp reads
    const YAML::Node n = YAML::Load(text.str());
    s.exitCode = n["exit_code"].as<int>();
    s.message = n["message"].as<std::string>();
    s.seconds = n["seconds"].as<double>();
    s.attempts = n["attempts"].as<int>();
    s.scene = n["scene"].as<std::string>();
    s.present = true;
  } catch (const YAML::Exception&) {
    s = VariantStatus{};
  }
  return s;
}

void writeVariantStatus(const std::string& path, const VariantStatus& s) {
  ensureDirectory(fs::path(path).parent_path().string());
  writeFileAtomically(path, "{\"exit_code\":" + std::to_string(s.exitCode) + ",\"message\":" + jsonString(s.message) +
                                ",\"seconds\":" + jsonNumber(s.seconds) + ",\"attempts\":" +
                                std::to_string(s.attempts) + ",\"scene\":" + jsonString(s.scene) + "}\n");
}

int plannedFrames(const SweepVariant& v, const VariantRunOptions& o) {
  if (o.frames >= 0) return o.frames;
  return parseScene(v.sceneText, v.name + ".yaml").frameCount();
}

std::string sceneHash(const SweepVariant& v) { return hex(sim::fnv1a64(v.sceneText)); }

bool variantDone(const SweepSpec& sweep, const SweepVariant& v, const VariantRunOptions& o) {
  const VariantStatus status = readVariantStatus(statusPath(sweep, v));
  if (!status.present || status.exitCode != 0 || status.scene != sceneHash(v)) return false;
  const RunSummary s = readRunSummary(sweep.runFolder(v));
  return s.present && !s.stopped && s.lastFrame >= plannedFrames(v, o);
}

bool hasCheckpoint(const SweepSpec& sweep, const SweepVariant& v) {
  return fs::is_regular_file(fs::path(sweep.runFolder(v)) / kCheckpointFile);
}

std::vector<std::string> runArguments(const SweepSpec& sweep, const SweepVariant& v, const VariantRunOptions& o,
                                      bool resume) {
  std::vector<std::string> args = {o.program, "run", sweep.scenePath(v), "-q", "--checkpoint-every",
                                   std::to_string(o.checkpointEvery)};
  if (resume) args.insert(args.end(), {"--resume", sweep.runFolder(v)});
  if (o.frames >= 0) args.insert(args.end(), {"--frames", std::to_string(o.frames)});
  if (!o.render) args.push_back("--no-render");
  if (o.threads > 0) args.insert(args.end(), {"--threads", std::to_string(o.threads)});
  return args;
}

std::string lastErrorLine(const std::string& log, long long from) {
  std::ifstream in(log);
  in.seekg(from);
  std::string line, last;
  while (std::getline(in, line))
    if (line.rfind("fracture: ", 0) == 0) last = line.substr(10);
  return last;
}

}  // namespace fracture::app
