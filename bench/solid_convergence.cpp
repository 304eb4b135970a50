// Error against particles and against run time for the cantilever and the tensile
// plate (issue 3, "Error against run time"; the paper's Fig. 7 with run time added).
// Runs each case scene over a resolution ladder (--set spacing=...) through the solid
// module, and writes OUT/solid_convergence.csv plus log-log SVG plots
// OUT/<case>_error_vs_particles.svg and OUT/<case>_error_vs_time.svg.
// Usage: bench_solid_convergence [OUT] [--quick]   (scripts/solid_convergence.sh)
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <initializer_list>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/allocator_tuning.hpp"
#include "common/blas_spin.hpp"
#include "common/io/svg_plot.hpp"
#include "common/neighbour_search.hpp"
#include "common/phase_timer.hpp"
#include "common/physics.hpp"
#include "common/scene/scene_spec.hpp"
#include "solid/register_solid.hpp"

using namespace mpsfsi;

namespace {

double cpu() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Row {
  std::string name, model;
  double spacing = 0, error = 0, wall = 0, cpu_s = 0;
  std::size_t particles = 0;
};

// model "cases": the scene as it is (surface: ghost); "trapezoid" and "literal": the
// scene with the overrides `sets_of_model` (surface: trapezoid with distribution:
// consistent, and the paper's literal model).
Row run(const std::string& scene, const std::string& name, const std::string& check, double spacing,
        const std::string& model, const std::vector<std::string>& model_sets) {
  Row r;
  r.name = name;
  r.model = model;
  r.spacing = spacing;
  std::ostringstream sp;
  sp.precision(17);
  sp << "spacing=" << spacing;
  std::vector<std::string> sets{sp.str()};
  sets.insert(sets.end(), model_sets.begin(), model_sets.end());
  const auto w0 = std::chrono::steady_clock::now();
  const double c0 = cpu();
  SceneSpec s = load_scene(scene, sets);
  ParticleStore p;
  build_particles(s, p);
  PhysicsRegistry reg;
  register_solid(reg);
  NeighbourSearch ns;
  PhaseTimers timers;
  RunContext ctx{s, p, ns, timers, {}, 0.0, 0};
  auto phys = reg.create(s.physics.at(0), s);
  phys->setup(ctx);
  phys->step(ctx, s.time.dt);
  std::vector<Check> checks;
  phys->checks(ctx, checks);
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  r.cpu_s = cpu() - c0;
  r.particles = p.size();
  for (const auto& c : checks)
    if (c.name == check) r.error = c.error;
  std::printf("%-14s %-8s spacing %-10g particles %-7zu error %-12.5g wall %.3f s cpu %.3f s\n", name.c_str(),
              model.c_str(), spacing, r.particles, r.error, r.wall, r.cpu_s);
  std::fflush(stdout);
  return r;
}

using Series = std::vector<std::pair<double, double>>;

// A log-log plot of y against x, one polyline with markers per series (common/io/svg_plot).
std::string svg_loglog(const std::string& title, const std::string& xlabel, const std::string& ylabel,
                       const std::vector<std::pair<std::string, Series>>& series) {
  std::vector<PlotSeries> plot;
  for (const auto& [label, s] : series) plot.push_back({label, s, true});
  return svg_plot({title, xlabel, ylabel, true, true}, plot);
}

}  // namespace

int main(int argc, char** argv) {
  // Timed as the mpsfsi binary runs (app/main.cpp).
  mpsfsi::tune_allocator_for_large_arrays();
  mpsfsi::shorten_blas_thread_spin();
  std::filesystem::path out = "runs/solid_convergence";
  bool quick = false;
  const char* usage = "usage: bench_solid_convergence [OUT] [--quick]\n"
                      "  OUT      output folder (default runs/solid_convergence)\n"
                      "  --quick  a short ladder (2 spacings per case)\n";
  bool have_out = false;
  for (int k = 1; k < argc; ++k) {
    if (std::strcmp(argv[k], "--quick") == 0) {
      quick = true;
    } else if (std::strcmp(argv[k], "--help") == 0 || std::strcmp(argv[k], "-h") == 0) {
      std::fputs(usage, stdout);
      return 0;
    } else if (argv[k][0] == '-') {  // a mistyped option became a folder named after it
      std::fprintf(stderr, "bench_solid_convergence: unknown option '%s'\n%s", argv[k], usage);
      return 2;
    } else if (have_out) {
      std::fprintf(stderr, "bench_solid_convergence: more than one OUT ('%s', '%s')\n%s", out.c_str(), argv[k], usage);
      return 2;
    } else {
      out = argv[k];
      have_out = true;
    }
  }
  std::filesystem::create_directories(out);
  // The repository root from this file's path (bench/ has no source-dir definition).
  const std::string cases = std::filesystem::path(__FILE__).parent_path().parent_path().string() + "/cases/";
  std::vector<Row> rows;
  std::vector<double> cl = {1.0 / 4, 1.0 / 6, 1.0 / 8, 1.0 / 12, 1.0 / 16, 1.0 / 24, 1.0 / 32};
  std::vector<double> tp = {2.0, 1.0, 0.5, 0.25};
  if (quick) { cl = {1.0 / 4, 1.0 / 8}; tp = {2.0, 1.0}; }
  const std::vector<std::string> models{"cases", "trapezoid", "literal"};
  // The overrides of each model: surface, and the distribution of the traction boundaries
  // (cantilever: boundary 1; tensile plate: boundaries 2 and 3).
  const auto sets_of_model = [](const std::string& model, std::initializer_list<int> tractions) {
    std::vector<std::string> v;
    if (model == "cases") return v;
    v.push_back("physics.0.solid.surface=" + model);
    for (int b : tractions)
      v.push_back("physics.0.solid.boundaries." + std::to_string(b) +
                  (model == "trapezoid" ? ".distribution=consistent" : ".distribution=edge"));
    return v;
  };
  try {
    for (const std::string& model : models) {
      for (double s : cl)
        rows.push_back(run(cases + "cantilever/scene.yaml", "cantilever", "solid.cantilever_tip_deflection", s, model,
                           sets_of_model(model, {1})));
      for (double s : tp)
        rows.push_back(run(cases + "tensile_plate/scene.yaml", "tensile_plate", "solid.tensile_plate_fe_max_error", s, model,
                           sets_of_model(model, {2, 3})));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_solid_convergence: %s\n", e.what());
    return 1;
  }
  std::ofstream csv(out / "solid_convergence.csv");
  csv << "# error: cantilever |v_tip - Timoshenko|/Timoshenko; tensile_plate max|u - u_FE|/max ux_FE on x = 32\n";
  csv << "# wall_s, cpu_s: scene load + particles + bonds + assembly + factorisation + solve + stresses + checks\n";
  csv << "# model: cases = the case scene (surface: ghost); trapezoid = surface: trapezoid with distribution: consistent;"
         " literal = the paper's model\n";
  csv << "case,model,spacing,particles,error,wall_s,cpu_s\n";
  for (const auto& r : rows)
    csv << r.name << ',' << r.model << ',' << r.spacing << ',' << r.particles << ',' << r.error << ',' << r.wall << ','
        << r.cpu_s << '\n';
  for (const std::string name : {"cantilever", "tensile_plate"}) {
    std::vector<std::pair<std::string, Series>> ep, et;
    for (const std::string& model : models) {
      Series a, b;
      for (const auto& r : rows)
        if (r.name == name && r.model == model && r.error > 0) {
          a.emplace_back(static_cast<double>(r.particles), r.error);
          b.emplace_back(std::max(r.wall, 1e-4), r.error);
        }
      const std::string label = model == "cases"       ? "ghost surfaces (cases)"
                                : model == "trapezoid" ? "trapezoid + consistent"
                                                       : "literal (paper)";
      ep.emplace_back(label, a);
      et.emplace_back(label, b);
    }
    std::ofstream(out / (name + "_error_vs_particles.svg")) << svg_loglog(name + ": error against particles", "particles", "relative error", ep);
    std::ofstream(out / (name + "_error_vs_time.svg")) << svg_loglog(name + ": error against wall time", "wall time (s)", "relative error", et);
  }
  std::printf("wrote %s\n", (out / "solid_convergence.csv").string().c_str());
  return 0;
}
