// MpsFluid: the measurements behind its checks (hydrostatic wall pressure,
// dam-break front, wave height) and the per-step PPE log.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numbers>
#include <string>

#include "common/gauge.hpp"
#include "common/io/atomic_file.hpp"
#include "common/io/csv_number.hpp"
#include "common/scene/scene_error.hpp"
#include "fluid/fluid_measure.hpp"
#include "fluid/moving_wall.hpp"
#include "fluid/mps_fluid.hpp"

namespace mpsfsi {

void MpsFluid::accumulate_checks(RunContext& ctx) {
  const double t = records_.back().time;
  ParticleStore& ps = ctx.particles;
  auto pos = ps.position();
  if (cfg_.hydrostatic.enabled && t >= cfg_.hydrostatic.average_from) {
    auto sum = ps.field<double>("fluid_pressure_sum");
    auto p = ps.field<double>("pressure");
    auto surface = ps.field<std::uint8_t>("free_surface");
    for (std::size_t i = 0; i < ps.size(); ++i) sum[i] += p[i];
    double ys = 0.0;
    int c = 0;
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (role_[i] == Role::fluid && surface[i]) { ys += pos[i].y; ++c; }
    surface_sum_ += c > 0 ? ys / c : 0.0;
    ++hydro_samples_;
  }
  if (cfg_.dam_break.enabled) {
    const NeighbourList& nd = ctx.neighbours.list(h_n_);
    // Band of two spacings above the floor; at least 2 neighbours (not a lone drop).
    front_.emplace_back(t, leading_edge(nd, role_, pos, cfg_.dam_break.floor_y, 2.0 * l0_, 2, l0_));
  }
  if (cfg_.wave.enabled) gauge_.emplace_back(t, read_gauge(ps.kind(), pos, cfg_.wave.gauge_x, l0_).elevation);
}

// At setup: what each check measures against is the scene's (SceneError at the key
// otherwise, before anything runs).
void MpsFluid::check_the_checks(const ParticleStore& ps) const {
  // The hydrostatic check's profile and bottom band must hold wall particles of its
  // region (the walls of a hydrostatic tank do not move): an empty box gave NaN at the
  // end of the run without a reason.
  if (cfg_.hydrostatic.enabled) {
    const HydrostaticCheckConfig& hc = cfg_.hydrostatic;
    const auto pos = ps.position();
    const auto kind = ps.kind();
    const auto region = ps.field<std::int32_t>("region");
    // The profile is read below the water's surface (hydrostatic_result): a y_min above
    // it left no particle, and a NaN without a reason.
    double surface = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (role_[i] == Role::fluid) surface = std::max(surface, pos[i].y + 0.5 * l0_);
    int profile = 0, bottom = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (kind[i] != Kind::wall || region[i] != hc.wall_region_index) continue;
      const Vec2 x = pos[i];
      profile += x.x >= hc.x_min && x.x <= hc.x_max && x.y >= hc.y_min && x.y < surface ? 1 : 0;
      bottom += x.y >= hc.bottom_y_min && x.y <= hc.bottom_y_max && x.x >= hc.bottom_x_min && x.x <= hc.bottom_x_max;
    }
    if (profile == 0 || bottom == 0) {
      char box[160];
      if (profile == 0)
        std::snprintf(box, sizeof box, "profile box (x_min .. x_max, y_min <= y < the water's surface %.4g m)",
                      surface);
      else
        std::snprintf(box, sizeof box, "bottom band (bottom_x_min .. bottom_x_max, bottom_y_min .. bottom_y_max)");
      (profile == 0 ? hc.profile_place : hc.bottom_place)
          .fail(std::string("no wall particle of region '") + hc.wall_region + "' lies in the " + box +
                "; put it on the wall's inner layer (a wall layer's centre is l0/2 .. 3 l0/2 outside the water)");
    }
  }
  // The dam-break references are for a column L wide (from wall_x) and 2L high: the
  // water as built must be that column, within half a spacing (each particle carries
  // the l0 x l0 square around it).
  if (cfg_.dam_break.enabled) {
    const DamBreakCheckConfig& dc = cfg_.dam_break;
    double xmax = -std::numeric_limits<double>::infinity(), ymin = std::numeric_limits<double>::infinity();
    double ymax = -ymin;
    const auto pos = ps.position();
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (role_[i] == Role::fluid) {
        xmax = std::max(xmax, pos[i].x);
        ymin = std::min(ymin, pos[i].y);
        ymax = std::max(ymax, pos[i].y);
      }
    // The front is sought within 2 l0 above floor_y, the bottom fluid row: it must be the
    // water's (a floor_y above the water counted splashes as the front, one below it found none).
    if (!(std::abs(ymin - dc.floor_y) <= 0.5 * l0_)) {
      char buf[240];
      std::snprintf(buf, sizeof buf,
                    "the water's bottom row is at y = %.4g m, not at floor_y %.4g m (the front is sought within 2 l0 "
                    "above it); give the bottom row's y",
                    ymin, dc.floor_y);
      dc.floor_place.fail(buf);
    }
    const double width = xmax + 0.5 * l0_ - dc.wall_x, height = ymax - ymin + l0_;
    if (!(std::abs(width - dc.column_width) <= 0.5 * l0_ && std::abs(height - 2.0 * dc.column_width) <= 0.5 * l0_)) {
      char buf[300];
      std::snprintf(buf, sizeof buf,
                    "the water is %.4g m wide (from wall_x %.4g m) and %.4g m high, not the column L = %.4g m wide "
                    "and 2L high that the references are for; give the column's width (or wall_x), or make the "
                    "water region L x 2L",
                    width, dc.wall_x, height, dc.column_width);
      dc.width_place.fail(buf);
    }
  }
  // The wave check's theory is for the still-water depth h it is given: it must be the
  // tank's at the gauge (the water's surface, l0/2 above the top particles, minus the bed
  // surface floor_y), within half a spacing. A changed tank with the check's h left as
  // it was compared the run with another tank's wave.
  if (cfg_.wave.enabled) {
    const WaveCheckConfig& wc = cfg_.wave;
    const double d0 = read_gauge(ps.kind(), ps.position(), wc.gauge_x, l0_).elevation - wc.floor_y;
    if (!std::isfinite(d0))
      wc.gauge_place.fail("no fluid particle within a spacing of gauge_x at the start: put the gauge over the water");
    if (!(std::abs(d0 - wc.depth) <= 0.5 * l0_)) {
      char buf[240];
      std::snprintf(buf, sizeof buf,
                    "the still water at gauge_x is %.4g m deep (its surface above the bed surface floor_y %.4g m), "
                    "not %.4g m; give the tank's depth (or floor_y)",
                    d0, wc.floor_y, wc.depth);
      wc.depth_place.fail(buf);
    }
  }
}

MpsFluid::HydrostaticResult MpsFluid::hydrostatic_result(const RunContext& ctx) const {
  HydrostaticResult r;
  const auto& hc = cfg_.hydrostatic;
  // NaN (a failing check) unless measured.
  r.profile_rms = r.bottom_error = r.bottom_pressure = r.bottom_reference = std::numeric_limits<double>::quiet_NaN();
  if (!hc.enabled || hydro_samples_ == 0) return r;
  const ParticleStore& ps = ctx.particles;
  auto pos = ps.position();
  auto sum = ps.field<double>("fluid_pressure_sum");
  auto region = ps.field<std::int32_t>("region");
  auto kind = ps.kind();
  r.samples = hydro_samples_;
  // Each particle carries the l0 x l0 square around it, so the water reaches
  // half a spacing above the centres of the surface particles.
  r.surface_y = surface_sum_ / hydro_samples_ + 0.5 * l0_;
  const double rg = rho_ * norm(g_);
  double se2 = 0.0, ymin = std::numeric_limits<double>::infinity();
  double pb = 0.0, yb = 0.0;
  int nb = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (kind[i] != Kind::wall || region[i] != hc.wall_region_index) continue;
    const double pm = sum[i] / hydro_samples_;
    const Vec2 x = pos[i];
    if (x.x >= hc.x_min && x.x <= hc.x_max && x.y >= hc.y_min && x.y < r.surface_y) {
      const double e = pm - rg * (r.surface_y - x.y);
      se2 += e * e;
      ymin = std::min(ymin, x.y);
      ++r.profile_points;
    }
    if (x.y >= hc.bottom_y_min && x.y <= hc.bottom_y_max && x.x >= hc.bottom_x_min && x.x <= hc.bottom_x_max) {
      pb += pm;
      yb += x.y;
      ++nb;
    }
  }
  if (r.profile_points > 0) r.profile_rms = std::sqrt(se2 / r.profile_points) / (rg * (r.surface_y - ymin));
  if (nb > 0) {
    r.bottom_pressure = pb / nb;
    r.bottom_reference = rg * (r.surface_y - yb / nb);
    r.bottom_error = std::abs(r.bottom_pressure - r.bottom_reference) / r.bottom_reference;
  }
  return r;
}

// The fluid's kinetic energy after settling: its mean over [late_from, end]
// against its peak over [0, peak_until] (the settling of the initial lattice),
// from the step records. NaN (failing) when a window has no steps or a record
// has no energy (a run restarted from a checkpoint older than version 3).
Check MpsFluid::kinetic_energy_check() const {
  const auto& hc = cfg_.hydrostatic;
  double peak = 0.0, late = 0.0;
  int n_peak = 0, n_late = 0;
  bool known = true;
  for (const auto& r : records_) {
    // Times are sums of steps: a step that ends within 1e-9 s of a window's
    // edge belongs to the window.
    if (r.time <= hc.energy_peak_until + 1e-9) { peak = std::max(peak, r.kinetic_energy); ++n_peak; }
    if (r.time >= hc.energy_late_from - 1e-9) { late += r.kinetic_energy; ++n_late; }
    known = known && std::isfinite(r.kinetic_energy);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "mean kinetic energy of the fluid over [%g s, end] (%.6g J/m, %d steps) divided by its peak over "
                "[0, %g s] (%.6g J/m, %d steps): it must decay after settling",
                hc.energy_late_from, n_late > 0 ? late / n_late : nan, n_late, hc.energy_peak_until, peak, n_peak);
  std::string note = buf;
  if (n_late == 0 || n_peak == 0)
    note += "; a window has no steps: the run ends at " + csv_number(records_.empty() ? 0.0 : records_.back().time) +
            " s, so run past late_from (time.end) or move the windows";
  if (!known) note += "; a step record has no kinetic energy (restarted from a checkpoint older than version 3)";
  const double ratio = known && n_peak > 0 && n_late > 0 && peak > 0.0 ? late / n_late / peak : nan;
  return Check::make("fluid.hydrostatic.kinetic_energy_decay", ratio, 0.0, hc.energy_max_ratio, false, note);
}

void MpsFluid::checks(const RunContext& ctx, std::vector<Check>& out) const {
  out.push_back(Check::make("fluid.dt_limit_violations", static_cast<double>(dt_violations_), 0.0, 0.0, false,
                            "steps whose Courant number (max " + std::to_string(max_courant_) +
                                ") or dt broke the limits of the fluid section; must be 0"));
  std::size_t unconverged = 0;
  for (const auto& r : records_) unconverged += r.converged ? 0 : 1;
  out.push_back(Check::make("fluid.ppe_unconverged_steps", static_cast<double>(unconverged), 0.0, 0.0, false,
                            "steps whose PPE did not reach the tolerance within max_iterations"));
  if (cfg_.hydrostatic.enabled) {
    const HydrostaticResult h = hydrostatic_result(ctx);
    // No sample: the run ended before average_from (a shortened run).
    const std::string unsampled =
        h.samples > 0 ? std::string()
                      : "; no step to average: the run ends at " +
                            csv_number(records_.empty() ? 0.0 : records_.back().time) + " s, before average_from " +
                            csv_number(cfg_.hydrostatic.average_from) + " s";
    out.push_back(Check::make("fluid.hydrostatic.wall_profile_rms", h.profile_rms, 0.0, cfg_.hydrostatic.tolerance,
                              false,
                              "RMS over the wall profile of (time-averaged p - rho g (y_s - y)), divided by rho g H; "
                              "y_s the mean height of the surface particles + l0/2" + unsampled));
    out.push_back(Check::make("fluid.hydrostatic.bottom_pressure", h.bottom_pressure, h.bottom_reference,
                              cfg_.hydrostatic.tolerance, true,
                              "time-averaged pressure of the bottom wall layer against rho g (y_s - y_b)" + unsampled));
    if (cfg_.hydrostatic.energy_enabled) out.push_back(kinetic_energy_check());
  }
  if (cfg_.dam_break.enabled && !front_.empty()) {
    const auto& dc = cfg_.dam_break;
    const FrontGeometry geo{dc.column_width, dc.wall_x, norm(g_), dc.t_max};
    const std::string what = "RMS(Z - Z_ref)/RMS(Z_ref) for T <= t_max, Z = (front - wall_x)/L, T = t sqrt(2g/L)";
    // "c reference points". A run that ends before the last of those with T <= t_max
    // (a shortened run) compares only its start: the check then fails (measured NaN),
    // and the note gives the partial RMS and how many points it reached.
    const double t_end = front_.back().first * std::sqrt(2.0 * norm(g_) / dc.column_width);
    auto points_note = [&](const Curve& ref, int c, double& rms) {
      int eligible = 0;
      for (const double T : ref.x) eligible += T > 0.0 && T <= dc.t_max ? 1 : 0;
      std::string n = "; " + std::to_string(c) + " reference points";
      if (c < eligible) {
        char buf[240];
        std::snprintf(buf, sizeof buf,
                      " of the %d with T <= t_max: the run ends at T = %.3g, so the check is not evaluated (RMS over "
                      "those %d: %.4g); run to T = t_max",
                      eligible, t_end, c, rms);
        n += buf;
        rms = std::numeric_limits<double>::quiet_NaN();
      }
      return n;
    };
    std::string note = what;
    double err = std::numeric_limits<double>::quiet_NaN();
    try {
      const Curve ref = read_curve_csv(dc.reference_file);
      int c = 0;
      err = front_rms(front_, ref, geo, 1.0, c);
      note += points_note(ref, c, err);
      // Diagnostic only (docs/fluid.md, "Dam break: the front's shape against
      // the references"): the time factor, 1 to 1.5, that fits best, when it
      // fits to less than half the error.
      double best = err, best_s = 1.0;
      for (int q = 1; q <= 100; ++q) {
        const double s = 1.0 + 0.005 * q;
        int cs = 0;
        const double e = front_rms(front_, ref, geo, s, cs);
        if (cs == c && e < best) { best = e; best_s = s; }
      }
      if (c > 0 && best < 0.5 * err) {
        char buf[200];
        std::snprintf(buf, sizeof buf,
                      "; the front has the reference's shape but runs %.3fx faster: with the reference's time "
                      "axis divided by that, the RMS would be %.4f (scripts/dam_break_fit.py)",
                      best_s, best);
        note += buf;
      }
    } catch (const std::exception& e) {
      note = e.what();
    }
    out.push_back(Check::make("fluid.dam_break.front_rms", err, 0.0, dc.tolerance, false, note));
    for (const auto& extra : dc.also_against) {
      double e = std::numeric_limits<double>::quiet_NaN();
      std::string n = what + "; against " + extra.file;
      try {
        int c = 0;
        const Curve ref = read_curve_csv(extra.file);
        e = front_rms(front_, ref, geo, 1.0, c);
        n += points_note(ref, c, e);
      } catch (const std::exception& ex) {
        n = ex.what();
      }
      out.push_back(Check::make("fluid.dam_break.front_rms_" + extra.name, e, 0.0, extra.tolerance, false, n));
    }
  }
  if (cfg_.wave.enabled && !cfg_.moving_walls.empty()) {
    const auto& wc = cfg_.wave;
    double hi = -std::numeric_limits<double>::infinity(), lo = std::numeric_limits<double>::infinity();
    int in_window = 0, read = 0;
    for (const auto& [t, y] : gauge_)
      if (t >= wc.window_from && t <= wc.window_to) {
        ++in_window;
        if (!std::isfinite(y)) continue;  // no fluid particle at the gauge at that step
        ++read;
        hi = std::max(hi, y);
        lo = std::min(lo, y);
      }
    const auto& mw = cfg_.moving_walls.front();
    // The stroke is 2|A|: a negative amplitude is the same piston half a period later.
    const double href = piston_wave_height(2.0 * std::abs(mw.amplitude), piston_omega(mw), wc.depth, norm(g_));
    std::string note = "crest-to-trough height at the gauge in the window vs linear piston wave-maker theory";
    const double t_end = gauge_.empty() ? 0.0 : gauge_.back().first;
    // A window cut short by the end of the run would be judged on part of it (a quick look
    // with a smaller time.end passed): not evaluated, as the dam break's check.
    const bool short_run = t_end < wc.window_to * (1.0 - 1e-9);
    if (in_window == 0)
      note += "; no step in the window: the run ends at " + csv_number(t_end) + " s, before window_from " +
              csv_number(wc.window_from) + " s";
    else if (short_run)
      note += "; not evaluated: the run ends at " + csv_number(t_end) + " s, before window_to " +
              csv_number(wc.window_to) + " s (the part of the window it reached reads " + csv_number(hi - lo) +
              " m); run to time.end >= window_to";
    else if (read == 0)
      note += "; no fluid particle within a spacing of gauge_x at any step of the window: put the gauge over the water";
    else if (read < in_window)
      note += "; " + std::to_string(in_window - read) + " of " + std::to_string(in_window) +
              " steps had no fluid particle at the gauge and were left out";
    out.push_back(Check::make("fluid.wave.height",
                              read > 0 && !short_run ? hi - lo : std::numeric_limits<double>::quiet_NaN(),
                              href, wc.tolerance, true, note));
  }
}

void MpsFluid::finish(RunContext& ctx) {
  if (ctx.out_dir.empty()) return;
  // Numbers as every CSV of a run writes them (common/io/csv_number.hpp);
  // each file written atomically, and a file that cannot be written is an
  // IoError naming it (exit 1).
  std::string text = "time,dt,unknowns,surface,iterations,residual,converged,collisions,courant,kinetic_energy\n";
  for (const auto& r : records_)
    text += csv_number(r.time) + ',' + csv_number(r.dt) + ',' + std::to_string(r.unknowns) + ',' +
            std::to_string(r.surface) + ',' + std::to_string(r.iterations) + ',' + csv_number(r.residual) + ',' +
            (r.converged ? "1" : "0") + ',' + std::to_string(r.collisions) + ',' + csv_number(r.courant) + ',' +
            csv_number(r.kinetic_energy) + '\n';
  write_file_atomic(ctx.out_dir / "fluid_ppe.csv", text);
  auto history = [&](const char* file, const char* header, const std::vector<std::pair<double, double>>& h) {
    if (h.empty()) return;
    std::string t = header;
    for (const auto& [a, b] : h) t += csv_number(a) + ',' + csv_number(b) + '\n';
    write_file_atomic(ctx.out_dir / file, t);
  };
  history("fluid_front.csv", "time,front_x\n", front_);
  history("fluid_gauge.csv", "time,elevation_y\n", gauge_);
}

}  // namespace mpsfsi
