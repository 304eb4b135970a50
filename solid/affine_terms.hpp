// An affine function of the unknowns, Σ coef · x[index] + c, as a list of terms: the
// ghost surfaces (solid/ghost_surface.cpp) build each ghost's displacement, D and R this
// way from the real particles' dofs.
#pragma once

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace mpsfsi {

// Over dofs, or over particles for D and R; `compact` merges the terms of one index.
struct Affine {
  std::vector<std::pair<int, double>> terms;
  double c = 0.0;
  void add(const Affine& a, double f) {
    for (const auto& [i, v] : a.terms) terms.emplace_back(i, f * v);
    c += f * a.c;
  }
  static Affine unit(int i) {
    Affine a;
    a.terms.emplace_back(i, 1.0);
    return a;
  }
  static Affine constant(double c) {
    Affine a;
    a.c = c;
    return a;
  }
  void compact() {
    std::sort(terms.begin(), terms.end());
    std::size_t out = 0;
    for (std::size_t k = 0; k < terms.size(); ++k) {
      if (out > 0 && terms[out - 1].first == terms[k].first) terms[out - 1].second += terms[k].second;
      else terms[out++] = terms[k];
    }
    terms.resize(out);
  }
};

}  // namespace mpsfsi
