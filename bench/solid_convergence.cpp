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

// A log-log plot of y against x, one polyline with markers per series, decade grid lines
// and a legend.
std::string svg_loglog(const std::string& title, const std::string& xlabel, const std::string& ylabel,
                       const std::vector<std::pair<std::string, Series>>& series) {
  Series pts;
  for (const auto& [label, s] : series) pts.insert(pts.end(), s.begin(), s.end());
  const double W = 560, H = 400, L = 70, R = 20, T = 40, B = 55;
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (auto [x, y] : pts) {
    x0 = std::min(x0, std::log10(x)); x1 = std::max(x1, std::log10(x));
    y0 = std::min(y0, std::log10(y)); y1 = std::max(y1, std::log10(y));
  }
  x0 = std::floor(x0); x1 = std::ceil(x1); y0 = std::floor(y0); y1 = std::ceil(y1);
  if (x1 <= x0) x1 = x0 + 1;
  if (y1 <= y0) y1 = y0 + 1;
  auto X = [&](double x) { return L + (std::log10(x) - x0) / (x1 - x0) * (W - L - R); };
  auto Y = [&](double y) { return H - B - (std::log10(y) - y0) / (y1 - y0) * (H - T - B); };
  std::ostringstream o;
  o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << W << "' height='" << H << "' font-family='sans-serif' "
    << "font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n";
  o << "<text x='" << W / 2 << "' y='22' text-anchor='middle' font-size='14'>" << title << "</text>\n";
  for (int d = static_cast<int>(x0); d <= static_cast<int>(x1); ++d) {
    const double px = X(std::pow(10.0, d));
    o << "<line x1='" << px << "' y1='" << T << "' x2='" << px << "' y2='" << H - B << "' stroke='#ddd'/>\n";
    o << "<text x='" << px << "' y='" << H - B + 16 << "' text-anchor='middle'>1e" << d << "</text>\n";
  }
  for (int d = static_cast<int>(y0); d <= static_cast<int>(y1); ++d) {
    const double py = Y(std::pow(10.0, d));
    o << "<line x1='" << L << "' y1='" << py << "' x2='" << W - R << "' y2='" << py << "' stroke='#ddd'/>\n";
    o << "<text x='" << L - 6 << "' y='" << py + 4 << "' text-anchor='end'>1e" << d << "</text>\n";
  }
  o << "<rect x='" << L << "' y='" << T << "' width='" << W - L - R << "' height='" << H - T - B
    << "' fill='none' stroke='black'/>\n";
  const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c"};
  for (std::size_t k = 0; k < series.size(); ++k) {
    const char* c = colours[k % 3];
    o << "<polyline fill='none' stroke='" << c << "' stroke-width='2' points='";
    for (auto [x, y] : series[k].second) o << X(x) << ',' << Y(y) << ' ';
    o << "'/>\n";
    for (auto [x, y] : series[k].second) o << "<circle cx='" << X(x) << "' cy='" << Y(y) << "' r='4' fill='" << c << "'/>\n";
    o << "<text x='" << W - R - 8 << "' y='" << T + 16 + 16 * static_cast<double>(k) << "' text-anchor='end' fill='" << c
      << "'>" << series[k].first << "</text>\n";
  }
  o << "<text x='" << (L + W - R) / 2 << "' y='" << H - 15 << "' text-anchor='middle'>" << xlabel << "</text>\n";
  o << "<text x='18' y='" << (T + H - B) / 2 << "' text-anchor='middle' transform='rotate(-90 18 " << (T + H - B) / 2
    << ")'>" << ylabel << "</text>\n</svg>\n";
  return o.str();
}

}  // namespace

int main(int argc, char** argv) {
  // Timed as the mpsfsi binary runs (app/main.cpp).
  mpsfsi::tune_allocator_for_large_arrays();
  mpsfsi::shorten_blas_thread_spin();
  std::filesystem::path out = "runs/solid_convergence";
  bool quick = false;
  for (int k = 1; k < argc; ++k) {
    if (std::strcmp(argv[k], "--quick") == 0) quick = true;
    else out = argv[k];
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
