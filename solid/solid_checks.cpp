// SolidPhysics::checks and ::finish: the case checks of the solid (Timoshenko beam, FE
// reference, creep bar, beam frequency, energy, creep crack) written to summary.json, and
// the case reports (probe CSV, creep-crack Φ(t/t_f) CSV and SVG). docs/solid.md, "Cases".
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>
#include <sstream>
#include <string>

#include "common/io/atomic_file.hpp"
#include "common/io/svg_plot.hpp"
#include "common/reference_curve.hpp"
#include "solid/analytic.hpp"
#include "solid/solid_physics.hpp"

namespace mpsfsi {

namespace {

// The frequency check needs this many probe samples (one per step) per theoretical period.
constexpr double kMinSamplesPerPeriod = 20.0;

// Zero crossings (upward) of v(t) − mean, linear interpolation; frequency in Hz (0 with
// fewer than two crossings); `crossings` their number.
double measured_frequency(const std::vector<std::pair<double, double>>& s, int& crossings) {
  crossings = 0;
  if (s.size() < 4) return 0.0;
  double mean = 0.0;
  for (const auto& [t, v] : s) mean += v;
  mean /= static_cast<double>(s.size());
  std::vector<double> up;
  for (std::size_t k = 1; k < s.size(); ++k) {
    const double a = s[k - 1].second - mean, b = s[k].second - mean;
    if (a < 0.0 && b >= 0.0) up.push_back(s[k - 1].first + (s[k].first - s[k - 1].first) * (-a) / (b - a));
  }
  crossings = static_cast<int>(up.size());
  if (up.size() < 2) return 0.0;
  return static_cast<double>(up.size() - 1) / (up.back() - up.front());
}

// The creep crack's Φ(t/t_f) of Eq. (35): Φ = 0.25 (ζ - ζ0)/ζ0, ζ the opening series, ζ0
// its first (elastic) value; t_f the fracture time, or the last time when there was none.
Curve creep_crack_phi(const std::vector<std::pair<double, double>>& zeta, std::optional<double> fracture_time) {
  Curve c;
  if (zeta.empty()) return c;
  const double tf = fracture_time ? *fracture_time : zeta.back().first;
  const double z0 = zeta.front().second;
  for (const auto& [t, z] : zeta) {
    c.x.push_back(t / tf);
    c.y.push_back(0.25 * (z - z0) / z0);
  }
  return c;
}

}  // namespace

void SolidPhysics::checks(const RunContext&, std::vector<Check>& out) const {
  if (!model_) return;
  const auto& b = model_->bonds();
  const auto u = model_->displacement();
  if (cfg_.timoshenko.enabled) {
    const auto& c = cfg_.timoshenko;
    const std::size_t tip = nearest(c.origin + Vec2{c.L, 0.0});
    const MaterialSpec& ms = *mat_[tip];
    const TimoshenkoBeam beam{c.P, c.L, c.h, ms.young, ms.poisson, cfg_.plane};
    const Vec2 xt = b.x0[tip] - c.origin;
    out.push_back(Check::make("solid.cantilever_tip_deflection", u[tip].y, beam.displacement(xt.x, xt.y).y, c.tolerance, true,
                              "v(L, 0) against Timoshenko PL^3/(3EI) + (1+nu)PLh^2/(4EI) (refdata README); "
                              "issue 3 asks <= 1% from about 200 particles"));
    double es = 0.0, et = 0.0;
    int points = 0;
    const double margin = c.edge_margin * l0_;
    for (std::size_t k = 0; k < b.size(); ++k) {
      const Vec2 x = b.x0[k] - c.origin;
      if (std::abs(x.x - c.stress_x) > 0.5 * l0_) continue;
      if (std::abs(x.y) > 0.5 * c.h - margin + 1e-9 * l0_) continue;
      const Sym2& s = model_->stress()[k];
      es = std::max(es, std::abs(s.xx - beam.sigma_xx(x.x, x.y)));
      et = std::max(et, std::abs(s.xy - beam.tau_xy(x.y)));
      ++points;
    }
    const double smax = std::abs(beam.sigma_xx(c.stress_x, 0.5 * c.h));
    const double tmax = std::abs(beam.tau_xy(0.0));
    // Fewer than 3 particles away from the edges (e.g. only y = 0, where σx = 0): no
    // profile to compare, so the check cannot pass.
    const bool enough = points >= 3;
    const std::string where = " on x = stress_x, |y| <= h/2 - margin (" + std::to_string(points) + " particles" +
                              (enough ? ")" : "; too few: refine or lower edge_margin)");
    out.push_back(Check::make("solid.cantilever_sigma_xx", enough ? es / smax : 1e300, 0.0, c.stress_tolerance, false,
                              "max |sigma_x - theory| / max|sigma_x theory|" + where));
    out.push_back(Check::make("solid.cantilever_tau_xy", enough ? et / tmax : 1e300, 0.0, c.stress_tolerance, false,
                              "max |tau_xy - theory| / tau_max" + where));
  }
  if (cfg_.fe_reference.enabled) {
    const auto& c = cfg_.fe_reference;
    double err = 0.0, umax = 0.0;
    const std::size_t centre = nearest(c.origin);
    int matched = 0;
    for (const auto& [y, ux, uy] : c.rows) {
      const std::size_t k = nearest(Vec2{c.x, y});
      if (norm(b.x0[k] - Vec2{c.x, y}) > 0.5 * l0_) continue;  // no particle at this y
      const Vec2 d = u[k] - u[centre];
      err = std::max({err, std::abs(d.x - ux), std::abs(d.y - uy)});
      umax = std::max(umax, std::abs(ux));
      ++matched;
    }
    // umax > 0: a reference with ux = 0 throughout is refused with the scene.
    const std::string file = std::filesystem::path(c.file).filename().string();
    out.push_back(Check::make("solid.tensile_plate_fe_max_error", matched > 0 ? err / umax : 1e300, 0.0,
                              c.tolerance, false,
                              "max over the edge of |u - u_FE| / max|ux_FE| (" + std::to_string(matched) +
                                  " reference points of " + std::to_string(c.rows.size()) + "; " + file +
                                  (matched > 0 ? ")" : "; no row has a particle within l0/2 of (x, y): not "
                                                       "evaluated)")));
  }
  if (cfg_.creep_bar.enabled && !series_.empty()) {
    const auto& c = cfg_.creep_bar;
    const MaterialSpec& ms = *mat_[probe_k_];
    // The bar's material law (setup checked a given yield_stress against it); below
    // the yield stress the bar does not creep.
    const double over = std::max(0.0, c.stress - ms.yield_stress);
    double err = 0.0;
    for (const auto& [t, v] : series_) {
      if (t <= 0.0) continue;
      const double ref = c.length * (c.stress / ms.young + ms.fluidity * over * t);
      err = std::max(err, std::abs(std::abs(v) - ref) / std::abs(ref));
    }
    out.push_back(Check::make("solid.viscoplastic_bar_end_displacement", err, 0.0, c.tolerance, false,
                              "max over output times of |u - l[s/E + gamma (s - sY) t]| / u_ref"));
  }
  if (cfg_.frequency.enabled) {
    const auto& c = cfg_.frequency;
    const MaterialSpec& ms = *mat_[probe_k_];
    const double E = cfg_.plane == Plane::stress ? ms.young : ms.young / (1.0 - ms.poisson * ms.poisson);
    const double I = c.h * c.h * c.h / 12.0, A = c.h, beta_l = 1.8751040687119611;
    const double f_eb = beta_l * beta_l / (2.0 * 3.14159265358979323846) *
                        std::sqrt(E * I / (ms.density * A * std::pow(c.L, 4)));
    const double nan = std::numeric_limits<double>::quiet_NaN();
    int crossings = 0;
    const double f = measured_frequency(series_, crossings);
    const double t_end = series_.empty() ? 0.0 : series_.back().first - series_.front().first;
    std::string note = "first bending frequency against Euler-Bernoulli clamped-free (1.8751^2/2pi) "
                       "sqrt(EI/(rho A L^4)); " + std::to_string(crossings) + " upward zero crossings of v(t) at `at`";
    char buf[240];
    // One sample per step: under kMinSamplesPerPeriod per period the zero crossings alias
    // (dt = 0.1 s: 1.83 Hz measured against 7.98 Hz).
    const double per_period = series_.size() >= 2 && t_end > 0.0
                                  ? static_cast<double>(series_.size() - 1) / (t_end * f_eb) : 0.0;
    const bool aliased = series_.size() >= 2 && per_period < kMinSamplesPerPeriod;
    if (aliased) {
      std::snprintf(buf, sizeof buf,
                    ": the probe is sampled once per step, %.3g samples per period (fewer than %g), so the frequency "
                    "aliases and is not evaluated; lower time.dt to %.3g s or less",
                    per_period, kMinSamplesPerPeriod, 1.0 / (f_eb * kMinSamplesPerPeriod));
      note += buf;
    } else if (crossings < 2) {
      std::snprintf(buf, sizeof buf, ": fewer than two, so no period; run at least two periods (t >= %.3g s)",
                    2.0 / f_eb);
      note += buf;
    }
    out.push_back(Check::make("solid.cantilever_first_frequency", crossings >= 2 && !aliased ? f : nan, f_eb,
                              c.tolerance, true, note));
    // Issue 3: no energy growth over energy_periods (20) periods of the measured
    // oscillation; a shorter run is not evaluated.
    double growth = 0.0;
    if (!energy_.empty() && energy_.front().second > 0.0)
      for (const auto& [t, e] : energy_) growth = std::max(growth, e / energy_.front().second - 1.0);
    const double periods = aliased ? t_end * f_eb : crossings >= 2 ? t_end * f : 0.0;
    std::snprintf(buf, sizeof buf, "max over time of E(t)/E(0) - 1, E = kinetic + elastic, over %.2f periods", periods);
    std::string enote = buf;
    if (periods < c.energy_periods * (1.0 - 1e-9)) {
      std::snprintf(buf, sizeof buf,
                    ": fewer than energy_periods (%g), so the check is not evaluated (growth so far %.3g); run to "
                    "t >= %.3g s",
                    c.energy_periods, growth, c.energy_periods / (f > 0.0 && !aliased ? f : f_eb));
      enote += buf;
      growth = nan;
    }
    out.push_back(Check::make("solid.energy_growth", growth, 0.0, c.energy_tolerance, false, enote));
  }
  if (cfg_.creep_crack.enabled) {
    out.push_back(Check::make("solid.creep_crack_fractured", fracture_time_ ? 1.0 : 0.0, 1.0, 0.0, false,
                              fracture_time_ ? "fracture at t_f = " + std::to_string(*fracture_time_)
                                             : std::string("no fracture within the run")));
    if (!cfg_.creep_crack.reference_file.empty()) {
      int points = 0;
      const double rms = rms_difference(creep_crack_phi(series_, fracture_time_), cfg_.creep_crack.reference, points);
      const bool ok = fracture_time_ && points > 0;
      out.push_back(Check::make(
          "solid.creep_crack_master_curve", ok ? rms : 1e300, 0.0, cfg_.creep_crack.tolerance, false,
          "RMS of Phi(t/t_f) - Phi_ref at the reference's points (" + std::to_string(points) + " of " +
              std::to_string(cfg_.creep_crack.reference.x.size()) + " within the run; " +
              (fracture_time_ ? std::string() : std::string("no fracture, so no t_f; ")) +
              std::filesystem::path(cfg_.creep_crack.reference_file).filename().string() + ")"));
    }
  }
}

void SolidPhysics::finish(RunContext& ctx) {
  if (ctx.out_dir.empty() || series_.empty()) return;
  std::ostringstream os;
  os.precision(10);
  if (cfg_.creep_crack.enabled) {
    const Curve phi = creep_crack_phi(series_, fracture_time_);
    os << "# creep crack: zeta = opening of the probe particles a, b along a->b; zeta0 = the elastic value "
          "at the first step; Phi = 0.25 (zeta - zeta0)/zeta0 (Eq. 35); t_f = fracture time\n";
    os << "t,t_over_tf,zeta,Phi\n";
    for (std::size_t k = 0; k < series_.size(); ++k)
      os << series_[k].first << ',' << phi.x[k] << ',' << series_[k].second << ',' << phi.y[k] << '\n';
    write_file_atomic(ctx.out_dir / "solid_creep_crack.csv", os.str());
    std::vector<PlotSeries> plot(1);
    plot[0].label = "computed, Eq. (35)";
    for (std::size_t k = 0; k < phi.x.size(); ++k) plot[0].points.emplace_back(phi.x[k], phi.y[k]);
    if (const auto& ref = cfg_.creep_crack.reference; !cfg_.creep_crack.reference_file.empty()) {
      PlotSeries r{std::filesystem::path(cfg_.creep_crack.reference_file).filename().string(), {}, true};
      for (std::size_t k = 0; k < ref.x.size(); ++k) r.points.emplace_back(ref.x[k], ref.y[k]);
      plot.push_back(std::move(r));
    }
    write_file_atomic(ctx.out_dir / "solid_creep_crack.svg",
                      svg_plot({"creep crack: normalised opening (Eq. 35) against t/t_f", "t / t_f",
                                "Phi = 0.25 (zeta - zeta0)/zeta0"},
                               plot));
  } else {
    os << "t,value\n";
    for (const auto& [t, v] : series_) os << t << ',' << v << '\n';
    write_file_atomic(ctx.out_dir / "solid_probe.csv", os.str());
  }
}

}  // namespace mpsfsi
