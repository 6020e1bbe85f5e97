#include "app/run/plot_command.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/run/atomic_file.hpp"
#include "app/run/gnuplot.hpp"
#include "app/run/run_log.hpp"
#include "app/run/subprocess.hpp"
#include "sim/error.hpp"

namespace fracture::app {

namespace {

// The number after "key": in a run log line (app/run/run_log.cpp writes them flat, keys
// unique per line); false when absent or not a number (null: not finite).
bool field(const std::string& line, const std::string& key, double& out) {
  const std::string tag = "\"" + key + "\":";
  const std::size_t at = line.find(tag);
  if (at == std::string::npos) return false;
  const char* begin = line.c_str() + at + tag.size();
  char* end = nullptr;
  out = std::strtod(begin, &end);
  return end != begin;
}

}  // namespace

RunSeries readRunSeries(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw inputError(path + ": cannot read the run log (is the folder a run's output?)");
  RunSeries s;
  int lineNo = 0;
  for (std::string line; std::getline(in, line);) {
    ++lineNo;
    if (line.rfind("{\"frame\":", 0) != 0) continue;  // the header and a stop line
    double v[8];
    const char* keys[8] = {"time", "kinetic", "elastic", "gravity", "contact", "total", "fragments", "dt"};
    for (int k = 0; k < 8; ++k)
      if (!field(line, keys[k], v[k]))
        throw inputError(path + ":" + std::to_string(lineNo) + ": frame line without a number for \"" + keys[k] + "\"");
    std::vector<double>* columns[8] = {&s.time, &s.kinetic, &s.elastic, &s.gravity, &s.contact, &s.total, &s.fragments,
                                       &s.dt};
    for (int k = 0; k < 8; ++k) columns[k]->push_back(v[k]);
  }
  if (s.time.empty()) throw inputError(path + ": no frame lines: nothing to plot");
  return s;
}

std::string runPlotScript(const RunSeries& s, const std::string& title, const std::string& png) {
  std::ostringstream o;
  o.precision(17);
  o << "set terminal pngcairo size 960,960 noenhanced\nset output " << gnuplotQuoted(png) << "\n"
    << "$run << EOD\n";
  for (std::size_t i = 0; i < s.time.size(); ++i)
    o << s.time[i] << " " << s.kinetic[i] << " " << s.elastic[i] << " " << s.gravity[i] << " " << s.contact[i] << " "
      << s.total[i] << " " << s.fragments[i] << " " << s.dt[i] << "\n";
  o << "EOD\nset multiplot layout 3,1 title " << gnuplotQuoted(title) << "\nset grid\nset key outside right\n"
    << "set xlabel 'simulated time (s)'\nset ylabel 'energy (J)'\n"
    << "plot $run using 1:2 with lines title 'kinetic', '' using 1:3 with lines title 'elastic', "
       "'' using 1:4 with lines title 'gravity', '' using 1:5 with lines title 'contact', "
       "'' using 1:6 with lines linewidth 2 title 'total'\n"
    // One fragment of headroom so a constant count does not lie on the frame.
    << "set ylabel 'fragments'\nset offsets 0, 0, 1, 0\nplot $run using 1:7 with steps title 'fragments'\n"
    << "set offsets 0, 0, 0, 0\nset ylabel 'time step (s)'\nset format y '%g'\n"
    << "plot $run using 1:8 with lines title 'dt'\n"
    << "unset multiplot\n";
  return o.str();
}

int plotCommand(const std::string& dir) {
  namespace fs = std::filesystem;
  const RunSeries series = readRunSeries((fs::path(dir) / "run.jsonl").string());
  if (!findProgram("gnuplot"))
    throw Error(ErrorKind::Output, "fracture plot: gnuplot is not installed (apt-get install gnuplot-nox)");
  const std::string png = (fs::path(dir) / "run.png").string(), gp = (fs::path(dir) / "run.gp").string();
  const std::string tmp = png + ".tmp" + std::to_string(::getpid());
  writeFileAtomically(gp, runPlotScript(series, "fracture run: " + fs::path(dir).filename().string(), tmp));
  // gnuplot writes the picture under a temporary name; renamed into place when complete.
  const ProgramResult r = runProgram({"gnuplot", gp}, true);
  std::error_code ec;
  if (r.exitCode != 0 || !fs::exists(tmp)) {
    fs::remove(tmp, ec);
    throw Error(ErrorKind::Output, png + ": gnuplot failed on " + gp +
                                       (r.output.empty() ? std::string() : ": " + r.output.substr(0, 400)));
  }
  fs::rename(tmp, png, ec);
  if (ec) throw Error(ErrorKind::Output, png + ": cannot rename the finished picture into place: " + ec.message());
  std::cerr << "wrote " << png << " (" << series.time.size() << " frames)\n";
  return 0;
}

}  // namespace fracture::app
