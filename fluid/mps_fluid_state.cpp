// MpsFluid: checkpoint state (Physics::save_state / load_state). The order
// below is the format; bump kStateVersion when it changes. Records are
// written field by field (no struct padding in the checkpoint, so that equal
// states give equal bytes).
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "fluid/mps_fluid.hpp"

namespace mpsfsi {

namespace {

// 2 (session 9): the PPE solver's name and its kept state follow the
// records below (PpeSolver::save_state). Version 1 streams, which end before
// them, are still read: the solver then starts afresh, as it did then.
// 3 (session 22): the records' kinetic energies follow the solver's state.
// Version 1 and 2 streams end before them; their records then carry NaN (a
// kinetic-energy check over them cannot be evaluated, and says so).
constexpr std::uint32_t kStateVersion = 3;

void put_history(StateWriter& w, const std::vector<std::pair<double, double>>& h) {
  w.put<std::uint64_t>(h.size());
  for (const auto& [t, v] : h) {
    w.put(t);
    w.put(v);
  }
}

void get_history(StateReader& r, std::vector<std::pair<double, double>>& h) {
  const auto n = r.get<std::uint64_t>();
  if (n > r.remaining() / (2 * sizeof(double))) r.fail("a history longer than the data");
  h.resize(static_cast<std::size_t>(n));
  for (auto& [t, v] : h) {
    r.get(t);
    r.get(v);
  }
}

}  // namespace

void MpsFluid::save_state(StateWriter& w) const {
  w.put(kStateVersion);
  w.put<std::uint64_t>(particles_);
  w.put_vector(list_positions_);
  w.put<std::uint64_t>(records_.size());
  for (const FluidStepRecord& rec : records_) {
    w.put(rec.time);
    w.put(rec.dt);
    w.put<std::int32_t>(rec.iterations);
    w.put(rec.residual);
    w.put<std::uint8_t>(rec.converged ? 1 : 0);
    w.put<std::uint64_t>(rec.unknowns);
    w.put<std::uint64_t>(rec.surface);
    w.put<std::uint64_t>(rec.collisions);
    w.put(rec.courant);
  }
  put_history(w, front_);
  put_history(w, gauge_);
  w.put(surface_sum_);
  w.put<std::int32_t>(hydro_samples_);
  w.put<std::uint64_t>(dt_violations_);
  w.put(max_courant_);
  w.put_string(solver_->name());
  solver_->save_state(w);
  std::vector<double> energy(records_.size());
  for (std::size_t k = 0; k < records_.size(); ++k) energy[k] = records_[k].kinetic_energy;
  w.put_vector(energy);
}

void MpsFluid::load_state(StateReader& r) {
  const auto version = r.get<std::uint32_t>();
  if (version < 1 || version > kStateVersion)
    r.fail("fluid state version " + std::to_string(version) + ", this build reads 1 to " + std::to_string(kStateVersion));
  const auto particles = r.get<std::uint64_t>();
  if (particles != particles_)
    r.fail("fluid state for " + std::to_string(particles) + " particles, the run has " + std::to_string(particles_));
  r.get_vector(list_positions_);
  if (list_positions_.size() != particles_)
    r.fail("neighbour positions for " + std::to_string(list_positions_.size()) + " particles, the run has " +
           std::to_string(particles_));
  const auto nrec = r.get<std::uint64_t>();
  // A record is 4 doubles, an int32, a byte and 3 uint64 (61 bytes): a count
  // beyond the data is corrupt.
  constexpr std::size_t kRecordBytes =
      4 * sizeof(double) + sizeof(std::int32_t) + sizeof(std::uint8_t) + 3 * sizeof(std::uint64_t);
  if (nrec > r.remaining() / kRecordBytes) r.fail("more step records than the data holds");
  records_.resize(static_cast<std::size_t>(nrec));
  for (FluidStepRecord& rec : records_) {
    r.get(rec.time);
    r.get(rec.dt);
    rec.iterations = r.get<std::int32_t>();
    r.get(rec.residual);
    rec.converged = r.get<std::uint8_t>() != 0;
    rec.unknowns = static_cast<std::size_t>(r.get<std::uint64_t>());
    rec.surface = static_cast<std::size_t>(r.get<std::uint64_t>());
    rec.collisions = static_cast<std::size_t>(r.get<std::uint64_t>());
    r.get(rec.courant);
  }
  get_history(r, front_);
  get_history(r, gauge_);
  r.get(surface_sum_);
  hydro_samples_ = r.get<std::int32_t>();
  dt_violations_ = static_cast<std::size_t>(r.get<std::uint64_t>());
  r.get(max_courant_);
  if (version >= 2) {
    const std::string solver = r.get_string();
    if (solver != solver_->name())
      r.fail("the fluid state is for the PPE solver '" + solver + "', this run's physics.fluid.solver is '" +
             solver_->name() + "'; restart with the solver the checkpoint was written with");
    solver_->load_state(r);
  }
  if (version >= 3) {
    std::vector<double> energy;
    r.get_vector(energy);
    if (energy.size() != records_.size())
      r.fail("kinetic energies for " + std::to_string(energy.size()) + " steps, the state has " +
             std::to_string(records_.size()) + " step records");
    for (std::size_t k = 0; k < records_.size(); ++k) records_[k].kinetic_energy = energy[k];
  } else {
    for (FluidStepRecord& rec : records_) rec.kinetic_energy = std::numeric_limits<double>::quiet_NaN();
  }
  rebuild_pending_ = true;
}

}  // namespace mpsfsi
