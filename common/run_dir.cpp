#include "common/run_dir.hpp"

#include <algorithm>
#include <cmath>
#include <system_error>

#include "common/driver.hpp"
#include "common/io/atomic_file.hpp"

namespace mpsfsi {

namespace fs = std::filesystem;

// Taken before anything in the directory is read or removed (a running run's files stay).
void take_lock(const fs::path& out, std::optional<RunLock>& lock) {
  lock.emplace(out);
  if (!lock->held())
    throw UsageError("another mpsfsi run is writing to '" + out.string() + "' (it holds " +
                     (out / RunLock::kFile).string() + "); wait for it to end, or choose another --out");
}

// Output directory policy: a directory that holds anything is only reused with
// --overwrite, and then only our own outputs are removed first: the driver's, the
// modules' (named MODULE_*: fluid_ppe.csv, solid_probe.csv, ...; of every module built,
// not only this scene's, since the earlier run may have had others) and our hidden
// scratch files. Other files stay (a .git, a user's notes); it once removed every
// hidden file, and kept an earlier run's fluid_ppe.csv beside a new run's summary.
void prepare_out_dir(const fs::path& out, bool overwrite, const std::vector<std::string>& modules,
                     std::optional<RunLock>& lock) {
  std::error_code ec;
  if (fs::exists(out, ec)) {
    if (!fs::is_directory(out, ec))
      throw UsageError("--out '" + out.string() + "' exists and is not a directory; choose another --out");
    take_lock(out, lock);
    bool empty = true;
    for (const auto& e : fs::directory_iterator(out, ec)) empty = empty && e.path().filename() == RunLock::kFile;
    if (!empty) {
      if (!overwrite)
        throw UsageError("output directory '" + out.string() +
                         "' is not empty; pass --overwrite to replace its results or choose another --out");
      for (const auto& e : fs::directory_iterator(out, ec)) {
        const auto name = e.path().filename().string();
        const auto ext = e.path().extension().string();
        bool ours = name == "vtk" || name == "probes" || name == "checkpoint" || name == "summary.json" ||
                    name == "scene.used.yaml" || ext == ".pvd" || name == ".probes-work" ||
                    (name.starts_with(".") && name.find(".tmp-") != std::string::npos);
        for (const auto& m : modules) ours = ours || name.starts_with(m + "_");
        if (ours) fs::remove_all(e.path(), ec);
      }
    }
  }
  ensure_directory(out);
  if (!lock) take_lock(out, lock);
  ensure_directory(out / "vtk");
}

// The first time of a schedule of `every` (frames, checkpoints) after t, from `next`.
// One interval at a time as long as that is short; an `every` far below the step
// (1e-20 s) spun for ever at one step, so it then jumps to the next multiple, or past t
// where `every` is below t's rounding (an output at every step).
double next_after(double next, double every, double t) {
  const double limit = t * (1.0 + 1e-9);
  for (int n = 0; n < 64 && next <= limit; ++n) next += every;
  if (next <= limit)
    next = std::max(every * (std::floor(limit / every) + 1.0), std::nextafter(limit, HUGE_VAL));
  return next;
}

void remove_stale_temporaries(const fs::path& out, const fs::path& checkpoints) {
  for (const fs::path& d : {out, out / "vtk", out / "probes", checkpoints}) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(d, ec)) {
      const std::string f = e.path().filename().string();
      if (f.starts_with(".") && f.find(".tmp-") != std::string::npos) fs::remove(e.path(), ec);
    }
  }
}

}  // namespace mpsfsi
