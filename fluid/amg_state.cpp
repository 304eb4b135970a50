#include "fluid/amg_state.hpp"

#include <cstdint>
#include <exception>
#include <string>
#include <utility>
#include <vector>

namespace mpsfsi {

namespace {

void put_csr(StateWriter& w, const AmgCsr& m) {
  w.put<std::uint64_t>(m.rows);
  w.put<std::uint64_t>(m.cols);
  w.put_vector(m.start);
  w.put_vector(m.column);
  w.put_vector(m.value);
}

AmgCsr get_csr(StateReader& r) {
  AmgCsr m;
  m.rows = static_cast<std::size_t>(r.get<std::uint64_t>());
  m.cols = static_cast<std::size_t>(r.get<std::uint64_t>());
  r.get_vector(m.start);
  r.get_vector(m.column);
  r.get_vector(m.value);
  return m;
}

}  // namespace

void save_amg_hierarchy(StateWriter& w, const AmgHierarchy& h) {
  w.put<std::uint8_t>(h.empty() ? 0 : 1);
  if (h.empty()) return;
  w.put<std::uint64_t>(h.fine_rows());
  w.put<std::uint64_t>(h.coarse().size());
  for (std::size_t k = 0; k < h.coarse().size(); ++k) {
    put_csr(w, h.interpolation()[k]);
    put_csr(w, h.coarse()[k]);
  }
}

void load_amg_hierarchy(StateReader& r, AmgHierarchy& h) {
  h = AmgHierarchy(h.relax_weight(), h.cycle());
  if (r.get<std::uint8_t>() == 0) return;
  const auto fine = r.get<std::uint64_t>();
  const auto levels = r.get<std::uint64_t>();
  // Each level's record is at least two pairs of sizes and six vector lengths.
  if (levels > r.remaining() / (10 * sizeof(std::uint64_t))) r.fail("more AMG levels than the data holds");
  std::vector<AmgCsr> coarse, interpolation;
  for (std::uint64_t k = 0; k < levels; ++k) {
    interpolation.push_back(get_csr(r));
    coarse.push_back(get_csr(r));
  }
  try {
    h.set(std::move(coarse), std::move(interpolation), static_cast<std::size_t>(fine));
  } catch (const std::exception& e) {
    h = AmgHierarchy(h.relax_weight(), h.cycle());
    r.fail(std::string("the AMG hierarchy does not fit together (") + e.what() + ")");
  }
}

void save_rebuild_count(StateWriter& w, const AmgRebuildPolicy& p) {
  const AmgRebuildPolicy::Count c = p.count();
  w.put<std::uint8_t>(c.built ? 1 : 0);
  w.put<std::int32_t>(c.fresh);
  w.put<std::int32_t>(c.solves);
  w.put<std::int32_t>(c.extra);
}

void load_rebuild_count(StateReader& r, AmgRebuildPolicy& p) {
  AmgRebuildPolicy::Count c;
  c.built = r.get<std::uint8_t>() != 0;
  c.fresh = r.get<std::int32_t>();
  c.solves = r.get<std::int32_t>();
  c.extra = r.get<std::int32_t>();
  try {
    p.restore(c);
  } catch (const std::exception& e) {
    r.fail(e.what());
  }
}

}  // namespace mpsfsi
