#include "app/sweep/sweep_table.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/run/atomic_file.hpp"
#include "app/sweep/run_summary.hpp"

namespace fracture::app {

namespace {

std::string number(double v, const char* format = "%.6g") {
  if (!std::isfinite(v)) return "";
  char b[40];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return out + "\"";
}

std::string mdField(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c == '\n' ? ' ' : c);
  return out;
}

// The cells of a row after its values: outcome, then how the run went.
std::vector<std::string> outcomeCells(const SweepRow& r) {
  const bool has = r.ran && r.lastFrame >= 0;
  return {has ? std::to_string(r.fragments) : "",
          has ? std::to_string(r.pieces) : "",
          has ? number(r.energy, "%.4g") : "",
          has ? std::to_string(r.steps) : "",
          has ? number(r.time, "%.4g") : "",
          has ? std::to_string(r.lastFrame) + "/" + std::to_string(r.plannedFrame) : "",
          number(r.seconds, "%.1f"),
          r.exitCode < 0 ? "" : std::to_string(r.exitCode),
          r.exitCode < 0 && !r.ran ? "not run" : r.message};
}

const std::vector<std::string> kOutcomeHeads = {"fragments", "pieces_over_1pct", "energy_J", "steps", "time_s",
                                                "frames", "seconds", "exit_code", "message"};

}  // namespace

std::vector<SweepRow> gatherRows(const SweepSpec& sweep, const VariantRunOptions& options) {
  std::vector<SweepRow> rows;
  for (const SweepVariant& v : sweep.variants) {
    SweepRow r;
    r.name = v.name;
    for (const auto& [key, value] : v.values) r.values.push_back(value);
    const RunSummary s = readRunSummary(sweep.runFolder(v));
    r.ran = s.present;
    r.lastFrame = s.lastFrame;
    r.plannedFrame = plannedFrames(v, options);
    r.fragments = s.fragments;
    r.pieces = s.piecesOverOnePercent;
    r.energy = s.totalEnergy;
    r.time = s.time;
    r.steps = s.steps;
    r.state = s.state;
    const VariantStatus status = readVariantStatus(statusPath(sweep, v));
    r.seconds = status.seconds;
    r.exitCode = status.present ? status.exitCode : -1;
    r.message = status.message;
    if (s.stopped && r.message.empty()) r.message = s.stopReason;
    if (r.exitCode == 0 && r.lastFrame < r.plannedFrame) r.message = "unfinished: run the sweep again to go on";
    rows.push_back(std::move(r));
  }
  return rows;
}

std::string sweepCsv(const SweepSpec& sweep, const std::vector<SweepRow>& rows) {
  std::string text = "variant";
  for (const std::string& k : sweep.keys) text += "," + csvField(k);
  for (const std::string& h : kOutcomeHeads) text += "," + h;
  text += "\n";
  for (const SweepRow& r : rows) {
    text += csvField(r.name);
    for (const std::string& v : r.values) text += "," + csvField(v);
    for (const std::string& c : outcomeCells(r)) text += "," + csvField(c);
    text += "\n";
  }
  return text;
}

std::string sweepMarkdown(const SweepSpec& sweep, const std::vector<SweepRow>& rows) {
  std::string head = "| variant |", rule = "|---|";
  for (const std::string& k : sweep.keys) head += " " + mdField(k) + " |", rule += "---|";
  for (const std::string& h : kOutcomeHeads) head += " " + h + " |", rule += "---|";
  std::string text = head + "\n" + rule + "\n";
  for (const SweepRow& r : rows) {
    text += "| " + mdField(r.name) + " |";
    for (const std::string& v : r.values) text += " " + mdField(v) + " |";
    for (const std::string& c : outcomeCells(r)) text += " " + mdField(c) + " |";
    text += "\n";
  }
  return text;
}

void writeSweepTable(const SweepSpec& sweep, const std::vector<SweepRow>& rows, std::ostream& out) {
  namespace fs = std::filesystem;
  const std::string md = sweepMarkdown(sweep, rows);
  writeFileAtomically((fs::path(sweep.output) / "sweep.csv").string(), sweepCsv(sweep, rows));
  writeFileAtomically((fs::path(sweep.output) / "sweep.md").string(), md);
  out << md << "wrote " << (fs::path(sweep.output) / "sweep.csv").string() << " and sweep.md\n";
}

}  // namespace fracture::app
