#include "common/io/probes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/gauge.hpp"
#include "common/io/atomic_file.hpp"
#include "common/io/csv_number.hpp"
#include "common/kernel.hpp"

namespace mpsfsi {

namespace fs = std::filesystem;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Read access to one field as doubles, whatever its stored type.
struct FieldView {
  FieldType type = FieldType::f64;
  const void* data = nullptr;
  int components = 1;

  double get(std::size_t i, int c) const {
    switch (type) {
      case FieldType::f64: return static_cast<const double*>(data)[i];
      case FieldType::vec2: {
        const Vec2& v = static_cast<const Vec2*>(data)[i];
        return c == 0 ? v.x : v.y;
      }
      case FieldType::i32: return static_cast<const std::int32_t*>(data)[i];
      case FieldType::u8: return static_cast<const std::uint8_t*>(data)[i];
    }
    return kNaN;
  }
};

std::string where(const ProbeSpec& p) {
  std::string s = "probe '" + p.name + "'";
  if (!p.loc.file.empty()) {
    s += " (" + p.loc.file;
    if (p.loc.line > 0) {
      s += ':';
      s += std::to_string(p.loc.line);
    }
    s += ")";
  }
  return s;
}

FieldView view_of(const ParticleStore& store, const ProbeSpec& spec, const std::string& field) {
  for (const FieldInfo& f : store.fields())
    if (f.name == field) return FieldView{f.type, f.data, field_components(f.type)};
  std::string list;
  for (const FieldInfo& f : store.fields()) list += (list.empty() ? "" : ", ") + f.name;
  throw std::runtime_error(where(spec) + ": field '" + field +
                           "' does not exist in this run; the fields are: " + list +
                           "; change the probe's field to one of them");
}

// Out of line, so that SceneError's inline message code is compiled once.
// GCC 12 reports a false -Wrestrict inside std::string's operator+ as used by
// SceneError::format (GCC bug 105329); it is silenced here only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wrestrict"
#endif
[[noreturn, gnu::noinline]] void throw_scene_error(const SourceLoc& loc, const std::string& key,
                                                   const std::string& what) {
  throw SceneError(loc, key, what);
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

}  // namespace

struct ProbeSet::Probe {
  ProbeSpec spec;
  std::size_t index = 0;   // in scene.probes
  double radius = 0.0;     // point, line: averaging radius re
  int region = -1;         // body: region index
  std::vector<Vec2> sample_points;  // line
  fs::path file;

  // Set at the first sample, when the field's type is known.
  bool resolved = false;
  int components = 1;
  std::string header;
  std::string rows_text;
  std::size_t rows = 0;

  // Schedule.
  double t_first = 0.0;
  double next = 0.0;
  std::int64_t k = 0;
  double last_t = kNaN;

  // The latest row without its time: the values in column order.
  std::vector<double> last_row;
  std::size_t cached_index = 0;  // particle: where the id was last found
};

ProbeSet::ProbeSet(const SceneSpec& scene, fs::path out_dir) : out_dir_(std::move(out_dir)), spacing_(scene.spacing) {
  probes_.reserve(scene.probes.size());
  for (std::size_t i = 0; i < scene.probes.size(); ++i) {
    const ProbeSpec& s = scene.probes[i];
    const std::string key = "probes[" + std::to_string(i) + "]";
    for (const Probe& other : probes_)
      if (other.spec.name == s.name)
        throw_scene_error(s.loc, key + ".name",
                         "a second probe is named '" + s.name + "'; give every probe its own name");
    Probe p;
    p.spec = s;
    p.index = i;
    p.radius = s.radius > 0.0 ? s.radius : 2.1 * scene.spacing;
    p.file = out_dir_ / "probes" / (s.name + ".csv");  // a file name: validate_scene
    if (s.type == ProbeType::line) {
      if (s.samples < 1)
        throw_scene_error(s.loc, key + ".samples",
                         "a line probe needs samples >= 1, got " + std::to_string(s.samples));
      for (int k = 0; k < s.samples; ++k) {
        const double a = s.samples == 1 ? 0.0 : static_cast<double>(k) / (s.samples - 1);
        p.sample_points.push_back(s.from + a * (s.to - s.from));
      }
    }
    if (s.type == ProbeType::body) {
      for (std::size_t r = 0; r < scene.regions.size(); ++r)
        if (scene.regions[r].name == s.region) p.region = static_cast<int>(r);
      if (p.region < 0) {
        std::string list;
        for (const RegionSpec& r : scene.regions) list += (list.empty() ? "" : ", ") + r.name;
        throw_scene_error(s.loc, key + ".region",
                         "no region is named '" + s.region + "'; the regions are: " +
                             (list.empty() ? std::string("(none)") : list));
      }
    }
    probes_.push_back(std::move(p));
  }
}

ProbeSet::~ProbeSet() = default;
ProbeSet::ProbeSet(ProbeSet&&) noexcept = default;
ProbeSet& ProbeSet::operator=(ProbeSet&&) noexcept = default;

ProbeSet::Probe& ProbeSet::get(const std::string& name) {
  for (Probe& p : probes_)
    if (p.spec.name == name) return p;
  throw std::out_of_range("no probe is named '" + name + "'");
}
const ProbeSet::Probe& ProbeSet::get(const std::string& name) const {
  return const_cast<ProbeSet*>(this)->get(name);
}

std::size_t ProbeSet::size() const { return probes_.size(); }

bool ProbeSet::has(const std::string& probe) const {
  for (const Probe& p : probes_)
    if (p.spec.name == probe) return true;
  return false;
}
std::size_t ProbeSet::rows(const std::string& probe) const { return get(probe).rows; }
fs::path ProbeSet::file(const std::string& probe) const { return get(probe).file; }

void ProbeSet::sample(double t, const ParticleStore& store, bool force) {
  for (Probe& p : probes_) {
    const double every = p.spec.every;
    bool due;
    if (p.rows == 0 || every <= 0.0) {
      due = true;
    } else {
      due = t >= p.next - 1e-6 * every;
    }
    if (force) due = true;
    if (p.rows > 0 && t == p.last_t) due = false;  // never two rows at one time
    if (!due) continue;
    sample_one(p, t, store);
    if (every > 0.0) {
      if (p.rows == 1) p.t_first = t;
      // Next scheduled time after t (multiples of every from the first sample).
      p.k = next_sample_index(p.t_first, p.k, every, t);
      p.next = p.t_first + static_cast<double>(p.k) * every;
    }
  }
}

namespace {

// Weighted MPS average (Eq. 6 weights, re = radius) of `f` at point x over the
// candidate particles; returns the particle count in range. out[c] = NaN if none.
std::size_t weighted_average(const Vec2& x, double radius, std::span<const Vec2> pos,
                             const std::vector<std::uint32_t>& candidates, const FieldView& f,
                             double* out) {
  double wsum = 0.0, wv[2] = {0.0, 0.0};
  std::size_t count = 0, coincident = 0;
  double cv[2] = {0.0, 0.0};
  const int nc = std::min(f.components, 2);  // scalar or vec2: at most 2 components
  for (std::uint32_t j : candidates) {
    const double r = norm(pos[j] - x);
    if (r >= radius) continue;
    ++count;
    if (r == 0.0) {  // w = +inf: the limit of the average is the mean at r = 0
      ++coincident;
      for (int c = 0; c < nc; ++c) cv[c] += f.get(j, c);
      continue;
    }
    const double w = weight(r, radius);
    wsum += w;
    for (int c = 0; c < nc; ++c) wv[c] += w * f.get(j, c);
  }
  for (int c = 0; c < nc; ++c) {
    if (coincident > 0)
      out[c] = cv[c] / static_cast<double>(coincident);
    else
      out[c] = count > 0 && wsum > 0.0 ? wv[c] / wsum : kNaN;
  }
  return count;
}

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double l2 = norm2(ab);
  double s = l2 > 0.0 ? dot(p - a, ab) / l2 : 0.0;
  s = s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
  return norm(p - (a + s * ab));
}

}  // namespace

void ProbeSet::sample_one(Probe& p, double t, const ParticleStore& store) {
  const ProbeSpec& s = p.spec;
  if (s.type == ProbeType::gauge) {
    if (!p.resolved) {
      p.components = 1;
      p.header = "time,elevation,count\n";
      p.resolved = true;
    }
    const GaugeReading g = read_gauge(store.kind(), store.position(), s.x, spacing_);
    p.last_row = {g.count > 0 ? g.elevation : kNaN, static_cast<double>(g.count)};
    append_row(p, t);
    return;
  }
  const FieldView f = view_of(store, s, s.field);
  const int nc = f.components;
  const std::string suffix[2] = {nc == 2 ? "_x" : "", "_y"};

  if (!p.resolved) {
    p.components = nc;
    std::string h = "time";
    switch (s.type) {
      case ProbeType::point:
      case ProbeType::particle:
        for (int c = 0; c < nc; ++c) h += "," + s.field + suffix[c];
        if (s.type == ProbeType::point) h += ",count";
        break;
      case ProbeType::line:
        for (std::size_t k = 0; k < p.sample_points.size(); ++k)
          for (int c = 0; c < nc; ++c) h += "," + s.field + "_s" + std::to_string(k) + suffix[c];
        break;
      case ProbeType::body:
        for (int c = 0; c < nc; ++c) h += ",sum" + suffix[c];
        for (int c = 0; c < nc; ++c) h += ",mean" + suffix[c];
        h += ",count";
        break;
      case ProbeType::gauge:  // handled above
        break;
    }
    p.header = h + "\n";
    p.resolved = true;
  } else if (nc != p.components) {
    throw std::runtime_error(where(s) + ": field '" + s.field + "' changed its type during the run");
  }

  std::vector<double>& row = p.last_row;
  row.clear();
  const std::span<const Vec2> pos = store.position();
  const std::span<const Kind> kind = store.kind();
  const std::size_t n = store.size();

  switch (s.type) {
    case ProbeType::point: {
      std::vector<std::uint32_t> cand;
      for (std::size_t j = 0; j < n; ++j)
        if (kind[j] != Kind::dummy && norm2(pos[j] - s.at) < p.radius * p.radius)
          cand.push_back(static_cast<std::uint32_t>(j));
      double v[2];
      const std::size_t count = weighted_average(s.at, p.radius, pos, cand, f, v);
      for (int c = 0; c < nc; ++c) row.push_back(v[c]);
      row.push_back(static_cast<double>(count));
      break;
    }
    case ProbeType::line: {
      // One pass: the non-dummy particles within radius of the segment.
      std::vector<std::uint32_t> cand;
      for (std::size_t j = 0; j < n; ++j)
        if (kind[j] != Kind::dummy && distance_to_segment(pos[j], s.from, s.to) < p.radius)
          cand.push_back(static_cast<std::uint32_t>(j));
      for (const Vec2& x : p.sample_points) {
        double v[2];
        weighted_average(x, p.radius, pos, cand, f, v);
        for (int c = 0; c < nc; ++c) row.push_back(v[c]);
      }
      break;
    }
    case ProbeType::particle: {
      const auto id = store.id();
      std::size_t found = n;
      if (p.cached_index < n && id[p.cached_index] == s.particle) {
        found = p.cached_index;
      } else {
        for (std::size_t j = 0; j < n; ++j)
          if (id[j] == s.particle) { found = j; break; }
      }
      if (found < n) p.cached_index = found;
      for (int c = 0; c < nc; ++c) row.push_back(found < n ? f.get(found, c) : kNaN);
      break;
    }
    case ProbeType::body: {
      if (!store.has_field("region"))
        throw std::runtime_error(where(s) + ": body probes need the particle field 'region', "
                                 "which this run does not have (build_particles registers it)");
      const auto region = store.field<std::int32_t>("region");
      double sum[2] = {0.0, 0.0};
      std::size_t count = 0;
      for (std::size_t j = 0; j < n; ++j) {
        if (region[j] != p.region) continue;
        ++count;
        for (int c = 0; c < nc; ++c) sum[c] += f.get(j, c);
      }
      for (int c = 0; c < nc; ++c) row.push_back(sum[c]);
      for (int c = 0; c < nc; ++c) row.push_back(count > 0 ? sum[c] / static_cast<double>(count) : kNaN);
      row.push_back(static_cast<double>(count));
      break;
    }
    case ProbeType::gauge:  // handled above
      break;
  }
  append_row(p, t);
}

void ProbeSet::append_row(Probe& p, double t) {
  append_csv_number(p.rows_text, t);
  for (double v : p.last_row) {
    p.rows_text += ',';
    append_csv_number(p.rows_text, v);
  }
  p.rows_text += '\n';
  ++p.rows;
  p.last_t = t;
}

void ProbeSet::flush() const {
  bool any = false;
  for (const Probe& p : probes_) any = any || p.resolved;
  if (!any) return;
  ensure_directory(out_dir_ / "probes");
  for (const Probe& p : probes_) {
    if (!p.resolved) continue;
    std::string text;
    text.reserve(p.header.size() + p.rows_text.size());
    text += p.header;
    text += p.rows_text;
    write_file_atomic(p.file, text);
  }
}

std::vector<ProbeState> ProbeSet::state() const {
  std::vector<ProbeState> out;
  out.reserve(probes_.size());
  for (const Probe& p : probes_) {
    ProbeState st;
    st.name = p.spec.name;
    st.resolved = p.resolved;
    st.components = p.components;
    st.header = p.header;
    st.rows_text = p.rows_text;
    st.rows = p.rows;
    st.t_first = p.t_first;
    st.k = p.k;
    st.next = p.next;
    st.last_t = p.last_t;
    st.last_row = p.last_row;
    out.push_back(std::move(st));
  }
  return out;
}

void ProbeSet::restore(const std::vector<ProbeState>& states) {
  for (const ProbeState& st : states)
    if (!has(st.name)) throw std::invalid_argument("cannot restore probe '" + st.name + "': the scene has no such probe");
  for (const ProbeState& st : states) {
    Probe& p = get(st.name);
    p.resolved = st.resolved;
    p.components = st.components;
    p.header = st.header;
    p.rows_text = st.rows_text;
    p.rows = st.rows;
    p.t_first = st.t_first;
    p.k = st.k;
    p.next = st.next;
    p.last_t = st.last_t;
    p.last_row = st.last_row;
    p.cached_index = 0;
  }
}

double ProbeSet::last_value(const std::string& probe, int component) const {
  const Probe& p = get(probe);
  if (!p.resolved) return kNaN;
  if (component < 0 || component >= p.components)
    throw std::out_of_range("probe '" + probe + "': component " + std::to_string(component) +
                            " does not exist; field '" + p.spec.field + "' has " +
                            std::to_string(p.components) + " component(s) (0 = x, 1 = y)");
  const auto& row = p.last_row;
  switch (p.spec.type) {
    case ProbeType::point:
    case ProbeType::particle:
    case ProbeType::body:   // sum columns come first
    case ProbeType::gauge:  // the elevation
      return row[static_cast<std::size_t>(component)];
    case ProbeType::line: {
      double sum = 0.0;
      std::size_t m = 0;
      for (std::size_t k = 0; k < p.sample_points.size(); ++k) {
        const double v = row[k * static_cast<std::size_t>(p.components) + static_cast<std::size_t>(component)];
        if (std::isfinite(v)) { sum += v; ++m; }
      }
      return m > 0 ? sum / static_cast<double>(m) : kNaN;
    }
  }
  return kNaN;
}

std::int64_t next_sample_index(double t_first, std::int64_t k, double every, double t) {
  const double slack = t + 1e-6 * every;
  const auto due = [&](std::int64_t i) { return t_first + static_cast<double>(i) * every <= slack; };
  for (int n = 0; n < 64 && due(k); ++n) ++k;
  if (!due(k)) return k;
  const double j = std::floor((slack - t_first) / every) + 1.0;
  if (!(j < 1e15)) return k;  // below t's rounding: no later multiple to find
  k = std::max(k, static_cast<std::int64_t>(j) - 1);
  while (due(k)) ++k;
  return k;
}

std::vector<Check> evaluate_checks(const SceneSpec& scene, const ProbeSet& probes) {
  std::vector<Check> out;
  for (const CheckSpec& c : scene.checks) {
    double measured = kNaN;
    std::string note;
    if (!probes.has(c.probe)) {
      note = "probe '" + c.probe + "' does not exist";
    } else {
      try {
        measured = probes.last_value(c.probe, c.component);
        note = "final value of probe '" + c.probe + "'" + (c.component == 1 ? " (y component)" : "");
        if (!std::isfinite(measured)) note += "; no value (nothing sampled or no particle in range)";
      } catch (const std::out_of_range& e) {
        note = e.what();
      }
    }
    out.push_back(Check::make(c.name, measured, c.reference, c.tolerance, c.relative, note));
  }
  return out;
}

}  // namespace mpsfsi
