// ProbeSet: the time series of the scene's probes, written to
// <out>/probes/<name>.csv.
//
// Semantics (every probe samples one particle field; f64, i32 and u8 fields
// give one column, vec2 fields give two, suffixed _x and _y):
//   point    the weighted average sum_j w(r_j) f_j / sum_j w(r_j) of the field
//            over the non-dummy particles j with r_j = |x_j - at| < radius,
//            w = the MPS weight of Eq. (6) with re = radius (radius 0 means
//            2.1 * spacing). A particle exactly at `at` has infinite weight: the
//            value is then the mean over the particles at distance 0 (the limit
//            of the average). Columns: time, FIELD (or FIELD_x, FIELD_y), count
//            (particles in range). No particle in range: empty value, count 0.
//   line     `samples` points s_k = from + k/(samples-1) (to - from), k = 0..
//            samples-1 (samples = 1: s_0 = from), each averaged like a point
//            probe with the same radius. Columns: time, FIELD_s0, FIELD_s1, ...
//            (vec2: FIELD_s0_x, FIELD_s0_y, ...); empty where no particle is in range.
//   particle the field at the particle whose id (ParticleStore::id(), the index
//            at creation) equals `particle`, found by id, so reordering does not
//            matter. Columns: time, FIELD (or _x, _y); empty if no such particle.
//   body     over the particles whose "region" field equals the region's index
//            (all kinds of that region): the sum and the mean of the field.
//            Columns: time, sum, mean, count (vec2: sum_x, sum_y, mean_x,
//            mean_y, count). No particle: sum 0, mean empty.
//   gauge    a wave gauge at x (common/gauge.hpp): the largest y of the fluid particles with
//            |x_i - x| < spacing, plus spacing/2 (each particle stands for
//            the cell around it), i.e. the free surface's elevation there.
//            Samples no field. Columns: time, elevation, count (fluid
//            particles in the column); none: empty elevation, count 0.
// Non-finite values (a blown-up field) are written as empty cells too: a CSV
// never holds "nan". Numbers are written in shortest round-trip form.
//
// Schedule: a probe samples at its first sample() call and then whenever
// t >= t_first + k * every (k = 1, 2, ...; a relative slack of 1e-6 every
// absorbs round-off in t); every = 0 samples at each call. force = true
// samples every probe now (e.g. the final time) unless it already has a row
// at exactly this t.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "common/check.hpp"
#include "common/particle_store.hpp"
#include "common/scene/scene_spec.hpp"

namespace mpsfsi {

// The complete state of one probe (rows so far and schedule), for
// checkpoints: a ProbeSet restored from state() writes the same CSV bytes and
// samples at the same times as the one it was taken from.
struct ProbeState {
  std::string name;           // the probe's name (restore matches by name)
  bool resolved = false;      // sampled at least once: header and columns known
  int components = 1;         // of the probe's field
  std::string header;         // the CSV header line, with '\n'
  std::string rows_text;      // the CSV rows so far
  std::size_t rows = 0;
  double t_first = 0.0;       // time of the first row
  std::int64_t k = 0;         // next row is due at t_first + k * every
  double next = 0.0;
  double last_t = std::numeric_limits<double>::quiet_NaN();  // time of the last row
  std::vector<double> last_row;  // its values (what last_value() reads)
};

// Every probe's field (and, for a body probe, the "region" field) exists in the store, and
// every check of component 1 reads a probe of a vector field: call it once the physics
// modules have registered their fields, so that `mpsfsi check` and `run` refuse such a
// scene (file:line of the probe or check, key probes[k].field or checks[k].component, and
// the fix) before anything runs.
void validate_probe_fields(const SceneSpec& scene, const ParticleStore& store);

class ProbeSet {
 public:
  // Throws SceneError for a probe that names a region the scene lacks, for
  // two probes with the same name, and for a line probe with samples < 1.
  ProbeSet(const SceneSpec& scene, std::filesystem::path out_dir);
  ~ProbeSet();
  ProbeSet(ProbeSet&&) noexcept;
  ProbeSet& operator=(ProbeSet&&) noexcept;

  // Samples the probes that are due at time t (see the schedule above).
  // Throws std::runtime_error naming the probe, the field and the fields that
  // exist if a probe's field is not in the store (or a body probe finds no
  // "region" field).
  void sample(double t, const ParticleStore& store, bool force = false);

  // Rewrites every CSV that has rows (atomically: a file is always complete);
  // creates <out>/probes if needed. Throws IoError. Call at each output frame
  // and at the end of the run.
  void flush() const;

  std::size_t size() const;
  bool has(const std::string& probe) const;
  // Rows sampled so far.
  std::size_t rows(const std::string& probe) const;
  // The CSV that flush() writes for this probe.
  std::filesystem::path file(const std::string& probe) const;

  // Checkpoint support: the state of every probe, in scene order, and its
  // restoration (by name; a probe of this set without a state keeps its own).
  // restore() throws std::invalid_argument for a name this set does not have.
  std::vector<ProbeState> state() const;
  void restore(const std::vector<ProbeState>& states);

  // The latest sampled value, for checks: point -> the value, particle -> the
  // value, body -> the sum, line -> the mean over the samples that have a
  // value. component: 0 (x) or 1 (y; vec2 fields only). NaN if nothing was
  // sampled or no particle was in range. Throws std::out_of_range for an
  // unknown probe or a component the field does not have.
  double last_value(const std::string& probe, int component = 0) const;

 private:
  struct Probe;
  Probe& get(const std::string& name);
  const Probe& get(const std::string& name) const;
  void sample_one(Probe& p, double t, const ParticleStore& store);
  void append_row(Probe& p, double t);  // p.last_row at time t, to the CSV text

  std::filesystem::path out_dir_;
  double spacing_ = 0.0;  // the scene's l0 (gauge)
  std::vector<Probe> probes_;
};

// One Check per scene.checks entry (CheckSpec -> Check::make) with the final
// value of its probe (ProbeSet::last_value). A check whose probe or component
// does not exist becomes a failing check (measured NaN) whose note says why.
std::vector<Check> evaluate_checks(const SceneSpec& scene, const ProbeSet& probes);

// The schedule's next index after a sample at t: the smallest k' >= k with
// t_first + k' every > t + 1e-6 every. One interval at a time while that is short; an
// `every` far below the step (1e-20 s) took 1e17 of them a step, so the count then
// jumps, and where `every` is below t's rounding k stays (a sample at every step).
std::int64_t next_sample_index(double t_first, std::int64_t k, double every, double t);

}  // namespace mpsfsi
