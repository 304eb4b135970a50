#include "common/checkpoint/probe_log.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "common/io/atomic_file.hpp"

namespace mpsfsi {

namespace fs = std::filesystem;

struct ProbeLog::Entry {
  SceneSpec one;            // the scene with only this probe (and its checks)
  std::unique_ptr<ProbeSet> set;
  fs::path final_file;      // DIR/probes/NAME.csv
  fs::path scratch_file;    // what `set` writes
  // ProbeSet's schedule, replayed (probes.hpp).
  std::uint64_t rows = 0;
  double t_first = 0.0;
  long long k = 0;
  double next = 0.0;
  double last_t = std::numeric_limits<double>::quiet_NaN();
  // Text of the rows from before a restart (no header) and the header.
  std::string header, before;
  std::string combined;     // the final file's text at the last flush
  bool set_has_rows = false;
};

namespace {
SceneSpec without_probes(const SceneSpec& scene) {
  SceneSpec s;
  s.file = scene.file;
  s.name = scene.name;
  s.spacing = scene.spacing;
  s.regions = scene.regions;
  return s;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw IoError(p, "read back", errno);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

ProbeLog::ProbeLog(const SceneSpec& scene, const fs::path& out_dir) : scene_(scene), out_dir_(out_dir) {
  const ProbeSet all(scene, out_dir);  // validates the probes exactly as a ProbeSet does
  for (std::size_t i = 0; i < scene.probes.size(); ++i) {
    auto e = std::make_unique<Entry>();
    e->one = without_probes(scene);
    e->one.probes = {scene.probes[i]};
    for (const CheckSpec& c : scene.checks)
      if (c.probe == scene.probes[i].name) e->one.checks.push_back(c);
    e->set = std::make_unique<ProbeSet>(e->one, out_dir / ".probes-work" / std::to_string(i));
    e->final_file = all.file(scene.probes[i].name);
    e->scratch_file = e->set->file(scene.probes[i].name);
    entries_.push_back(std::move(e));
  }
}

ProbeLog::~ProbeLog() = default;

void ProbeLog::sample(double t, const ParticleStore& store, bool force) {
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    Entry& e = *entries_[i];
    const double every = scene_.probes[i].every;
    bool due = e.rows == 0 || every <= 0.0 || t >= e.next - 1e-6 * every;
    if (force) due = true;
    if (e.rows > 0 && t == e.last_t) due = false;
    if (!due) continue;
    e.set->sample(t, store, true);
    e.set_has_rows = true;
    ++e.rows;
    e.last_t = t;
    if (every > 0.0) {
      if (e.rows == 1) e.t_first = t;
      e.k = next_sample_index(e.t_first, e.k, every, t);  // the same schedule as ProbeSet's
      e.next = e.t_first + static_cast<double>(e.k) * every;
    }
  }
}

void ProbeLog::flush() {
  for (auto& ep : entries_) {
    Entry& e = *ep;
    if (e.rows == 0) continue;
    std::string header = e.header, rows;
    if (e.set_has_rows) {
      e.set->flush();
      const std::string text = slurp(e.scratch_file);
      const auto nl = text.find('\n');
      header = text.substr(0, nl == std::string::npos ? text.size() : nl + 1);
      rows = nl == std::string::npos ? std::string() : text.substr(nl + 1);
    }
    e.combined = header + e.before + rows;
    ensure_directory(e.final_file.parent_path());
    write_file_atomic(e.final_file, e.combined);
  }
}

std::vector<Check> ProbeLog::checks() const {
  std::vector<Check> out;
  for (const CheckSpec& c : scene_.checks) {
    const Entry* owner = nullptr;
    for (std::size_t i = 0; i < entries_.size(); ++i)
      if (scene_.probes[i].name == c.probe) owner = entries_[i].get();
    SceneSpec one;
    one.checks = {c};
    if (owner) {
      auto r = evaluate_checks(one, *owner->set);
      out.insert(out.end(), r.begin(), r.end());
    } else {
      const ProbeSet none(one, out_dir_);
      auto r = evaluate_checks(one, none);
      out.insert(out.end(), r.begin(), r.end());
    }
  }
  return out;
}

void ProbeLog::save(StateWriter& w) const {
  w.put<std::uint64_t>(entries_.size());
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const Entry& e = *entries_[i];
    w.put_string(scene_.probes[i].name);
    w.put(e.rows);
    w.put(e.t_first);
    w.put(e.k);
    w.put(e.next);
    w.put(e.last_t);
    w.put_string(e.combined);
  }
}

void ProbeLog::load(StateReader& r) {
  const auto n = r.get<std::uint64_t>();
  if (n != entries_.size())
    r.fail("it has " + std::to_string(n) + " probes, the scene " + std::to_string(entries_.size()));
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    Entry& e = *entries_[i];
    const std::string name = r.get_string();
    if (name != scene_.probes[i].name) r.fail("probe " + std::to_string(i) + " is '" + name + "' in the checkpoint");
    r.get(e.rows);
    r.get(e.t_first);
    r.get(e.k);
    r.get(e.next);
    r.get(e.last_t);
    const std::string text = r.get_string();
    const auto nl = text.find('\n');
    e.header = text.substr(0, nl == std::string::npos ? text.size() : nl + 1);
    e.before = nl == std::string::npos ? std::string() : text.substr(nl + 1);
    e.combined = text;
    // A fresh scratch set: rows after the restart only.
    e.set = std::make_unique<ProbeSet>(e.one, out_dir_ / ".probes-work" / std::to_string(i));
    e.set_has_rows = false;
    std::error_code ec;
    fs::remove(e.scratch_file, ec);
  }
}

}  // namespace mpsfsi
