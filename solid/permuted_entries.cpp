#include "solid/permuted_entries.hpp"

#include <stdexcept>

namespace mpsfsi {

std::vector<int> positions(std::span<const int> perm) {
  std::vector<int> pos(perm.size(), -1);
  for (std::size_t k = 0; k < perm.size(); ++k) {
    const int r = perm[k];
    if (r < 0 || static_cast<std::size_t>(r) >= perm.size() || pos[static_cast<std::size_t>(r)] >= 0)
      throw std::logic_error("band or envelope factorisation: perm is not a permutation");
    pos[static_cast<std::size_t>(r)] = static_cast<int>(k);
  }
  return pos;
}

}  // namespace mpsfsi
