// `fracture study`: runs the sweep of app/study/study.hpp and writes study.csv, study.md and
// study.png (log-log error against wall-clock time, drawn by gnuplot when installed).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "app/run/atomic_file.hpp"
#include "app/study/study_command.hpp"
#include "app/scene/scene.hpp"
#include "app/study/study.hpp"
#include "app/run/gnuplot.hpp"
#include "app/run/subprocess.hpp"
#include "sim/error.hpp"

namespace fracture::app {

namespace {

namespace fs = std::filesystem;

std::string num(double v, int precision = 6) {
  if (!std::isfinite(v)) return "";
  std::ostringstream s;
  s << std::setprecision(precision) << v;
  return s.str();
}

std::string csvOf(const Study& study) {
  std::ostringstream s;
  s << "scene,integrator,step_factor,mesh_size_m,elements,step_s,steps,seconds,quantity,unit,measured,exact,error,"
       "status\n";
  for (const StudyRun& r : study.runs)
    for (std::size_t q = 0; q < r.result.quantities.size(); ++q) {
      const Quantity& x = r.result.quantities[q];
      s << study.scene << "," << sim::integratorName(r.integrator) << "," << r.stepFactor << "," << r.meshSize << ","
        << r.result.elements << "," << num(r.result.step) << "," << r.result.steps << "," << num(r.result.seconds, 4)
        << "," << x.name << "," << x.unit << "," << num(x.measured, 9) << "," << num(x.exact, 9) << ","
        << num(r.errors[q], 4) << "," << (r.result.unstable ? "unstable" : "ok") << "\n";
    }
  return s.str();
}

std::string markdownOf(const Study& study, const std::vector<StableStep>& stable) {
  std::ostringstream s;
  s << "# Study: " << study.scene << "\n\n";
  if (!study.references.empty()) {
    s << "Error: relative to the reference, symplectic Euler at " << study.references.front().stepFactor
      << " of its stable bound on the same mesh (the time-stepping error alone):";
    for (const StudyRun& r : study.references)
      for (const Quantity& q : r.result.quantities)
        s << " mesh " << r.meshSize << ", " << r.result.steps << " steps, " << q.name << " " << num(q.measured, 9) << ";";
    s << " exact answers are shown for comparison. ";
  } else {
    s << "Error: relative to the exact answer where there is one, else to the finest run of the same integrator. ";
  }
  s << "Seconds: wall-clock time of the stepping loop (meshing excluded).\n\n";
  s << "| integrator | step factor | mesh size (m) | elements | step (s) | steps | seconds | quantity | measured | "
       "exact | error |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const StudyRun& r : study.runs)
    for (std::size_t q = 0; q < r.result.quantities.size(); ++q) {
      const Quantity& x = r.result.quantities[q];
      s << "| " << sim::integratorName(r.integrator) << " | " << r.stepFactor << " | " << r.meshSize << " | "
        << r.result.elements << " | " << num(r.result.step, 4) << " | " << r.result.steps << " | "
        << num(r.result.seconds, 3) << " | " << x.name << " | "
        << (r.result.unstable ? std::string("unstable") : num(x.measured, 6)) << " | " << num(x.exact, 6) << " | "
        << num(r.errors[q], 3) << " |\n";
    }
  bool anyStopped = false;
  for (const StudyRun& r : study.runs)
    if (!r.result.failure.empty()) {
      if (!anyStopped) s << "\n## Stopped runs\n\n";
      anyStopped = true;
      s << "- " << sim::integratorName(r.integrator) << ", factor " << r.stepFactor << ", mesh " << r.meshSize << ": "
        << r.result.failure << "\n";
    }
  s << "\n## Measured convergence orders\n\nTime: against the smallest factor's run at the finest mesh "
       "(self-convergence). Space: at the smallest factor, against the exact answer (else the finest mesh).\n\n"
       "| integrator | quantity | kind | order | points |\n|---|---|---|---|---|\n";
  for (const StudyOrder& o : study.orders)
    s << "| " << sim::integratorName(o.integrator) << " | " << o.quantity << " | " << o.kind << " | "
      << (std::isfinite(o.order) ? num(o.order, 3) : std::string("n/a")) << " | " << o.points << " |\n";
  if (!stable.empty()) {
    s << "\n## Measured stability bounds\n\nLargest stable step found by bisection (to 0.2%), as a multiple of "
         "World::stableStepBound(); the automatic step uses 0.9 of the bound.\n\n"
         "| integrator | mesh size (m) | bound (s) | measured / bound | measured / automatic | steps per trial | note |\n"
         "|---|---|---|---|---|---|---|\n";
    for (const StableStep& b : stable)
      s << "| " << sim::integratorName(b.integrator) << " | " << b.meshSize << " | " << num(b.bound, 4) << " | "
        << num(b.measuredFactor, 4) << " | " << num(b.measuredFactor / 0.9, 4) << " | " << b.steps << " | " << b.note
        << " |\n";
  }
  return s.str();
}

// A gnuplot script plotting error against seconds, one series per integrator and
// quantity; data blocks are inlined so the script stands alone.
std::string plotScript(const Study& study, const std::string& png) {
  std::ostringstream s;
  // noenhanced: names like symplectic_euler are text, not subscripts.
  s << "set terminal pngcairo size 960,640 noenhanced\nset output " << gnuplotQuoted(png) << "\nset logscale xy\n"
    << "set xlabel 'wall-clock time of the stepping loop (s)'\nset ylabel 'relative error'\n"
    << "set title " << gnuplotQuoted("fracture study: " + study.scene) << "\nset key outside bottom center\nset grid\n";
  std::vector<std::pair<std::string, std::string>> series;  // title, data
  for (const StudyRun& r : study.runs)
    for (std::size_t q = 0; q < r.result.quantities.size(); ++q) {
      if (!(r.errors[q] > 0) || !(r.result.seconds > 0)) continue;
      const std::string title = std::string(sim::integratorName(r.integrator)) + " " + r.result.quantities[q].name;
      auto it = std::find_if(series.begin(), series.end(), [&](const auto& p) { return p.first == title; });
      if (it == series.end()) it = series.insert(series.end(), {title, ""});
      it->second += num(r.result.seconds, 6) + " " + num(r.errors[q], 6) + "\n";
    }
  for (std::size_t i = 0; i < series.size(); ++i) s << "$d" << i << " << EOD\n" << series[i].second << "EOD\n";
  s << "plot ";
  for (std::size_t i = 0; i < series.size(); ++i)
    s << (i ? ", " : "") << "$d" << i << " with points pointsize 1.5 title " << gnuplotQuoted(series[i].first);
  if (series.empty()) s << "1 title 'no finite errors'";
  s << "\n";
  return s.str();
}

}  // namespace

int studyCommand(const StudyOptions& o) {
  const Scene scene = loadScene(o.scene);
  std::vector<sim::Integrator> integrators;
  for (const std::string& name : o.integrators) {
    sim::Integrator i;
    if (!sim::parseIntegrator(name, i))
      throw inputError("--integrators: must be " + sim::integratorNames() + ", got '" + name + "'");
    integrators.push_back(i);
  }
  if (integrators.empty() && scene.integrator) integrators.push_back(*scene.integrator);
  if (integrators.empty())  // method: auto: the two it chooses between
    integrators = {sim::Integrator::SymplecticEuler, sim::Integrator::Imex};
  std::vector<double> meshSizes = o.meshSizes;
  if (meshSizes.empty()) meshSizes.push_back(0);
  const std::string dir = o.output.empty() ? (fs::path("out") / "study" / scene.name).string() : o.output;
  ensureDirectory(dir);

  ProbeSettings base;
  base.structured = o.structured;
  const Study study = runStudy(scene, integrators, o.stepFactors, meshSizes, o.quiet, base, o.referenceFactor);
  std::vector<StableStep> stable;
  if (o.stabilitySteps > 0)
    for (sim::Integrator i : integrators) {
      stable.push_back(measureStableStep(scene, i, meshSizes.front(), o.stabilitySteps, base));
      if (!o.quiet)
        std::cerr << "stable step " << sim::integratorName(i) << ": " << stable.back().measuredFactor
                  << " x the bound " << stable.back().bound << " s " << stable.back().note << "\n";
    }
  const std::string csv = (fs::path(dir) / "study.csv").string(), md = (fs::path(dir) / "study.md").string();
  writeFileAtomically(csv, csvOf(study));
  writeFileAtomically(md, markdownOf(study, stable));
  std::cout << markdownOf(study, stable);
  if (!findProgram("gnuplot")) {
    std::cerr << "fracture study: gnuplot is not installed (apt-get install gnuplot-nox): wrote " << csv << " and "
              << md << " but no plot\n";
    return 0;
  }
  const std::string png = (fs::path(dir) / "study.png").string(), gp = (fs::path(dir) / "study.gp").string();
  writeFileAtomically(gp, plotScript(study, png));
  if (const ProgramResult r = runProgram({"gnuplot", gp}, true); r.exitCode != 0)
    throw Error(ErrorKind::Output, png + ": gnuplot failed on " + gp +
                                       (r.output.empty() ? std::string() : ": " + r.output.substr(0, 400)));
  if (!o.quiet) std::cerr << "wrote " << csv << ", " << md << " and " << png << "\n";
  return 0;
}

}  // namespace fracture::app
