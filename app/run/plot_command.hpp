#pragma once
// `fracture plot DIR`: DIR/run.png from DIR/run.jsonl, drawn by gnuplot (run from an
// argument list): the energies, the fragment count and the time step against
// simulated time, one panel each.
#include <string>
#include <vector>

namespace fracture::app {

struct RunSeries {
  std::vector<double> time, kinetic, elastic, gravity, contact, total, fragments, dt;
};
// The frame lines of a run log; Error(Input) naming the file and line when one is not
// a frame line this program wrote.
RunSeries readRunSeries(const std::string& runLogPath);
// The gnuplot script drawing `series` into `png`.
std::string runPlotScript(const RunSeries& series, const std::string& title, const std::string& png);

// Returns the exit code: 0 written; Error(Input) without a run log, Error(Output) when
// gnuplot is missing or fails.
int plotCommand(const std::string& dir);

}  // namespace fracture::app
