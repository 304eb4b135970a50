#include "solid/fill_ordering.hpp"

#include <algorithm>
#include <numeric>

#include <cholmod.h>

namespace mpsfsi {

namespace {

// The dofs of each particle as CSR (dstart, dofs), in increasing order.
void dofs_of_groups(std::span<const int> group, int groups, std::vector<int>& dstart, std::vector<int>& dofs) {
  const int n = static_cast<int>(group.size());
  dstart.assign(static_cast<std::size_t>(groups) + 1, 0);
  dofs.resize(static_cast<std::size_t>(n));
  for (int d = 0; d < n; ++d) ++dstart[static_cast<std::size_t>(group[static_cast<std::size_t>(d)]) + 1];
  std::partial_sum(dstart.begin(), dstart.end(), dstart.begin());
  std::vector<int> put(dstart.begin(), dstart.end() - 1);
  for (int d = 0; d < n; ++d) dofs[static_cast<std::size_t>(put[static_cast<std::size_t>(group[static_cast<std::size_t>(d)])]++)] = d;
}

// The lower triangle of the particle graph of A's pattern, symmetrised (A may hold one
// triangle, or not be symmetric), without self loops: for each particle u its neighbours
// v > u, sorted and distinct (CHOLMOD reads only that triangle of a symmetric matrix).
void particle_graph(const SparseMatrixD& A, std::span<const int> group, std::span<const int> dstart,
                    std::span<const int> dofs, std::vector<int>& start, std::vector<int>& adj) {
  const int groups = static_cast<int>(dstart.size()) - 1;
  // One direction (the columns of each particle's dofs), then both.
  std::vector<int> s1(static_cast<std::size_t>(groups) + 1, 0), a1, mark(static_cast<std::size_t>(groups), -1);
  a1.reserve(static_cast<std::size_t>(A.nonZeros()) / 3);
  for (int u = 0; u < groups; ++u) {
    for (int q = dstart[static_cast<std::size_t>(u)]; q < dstart[static_cast<std::size_t>(u) + 1]; ++q)
      for (SparseMatrixD::InnerIterator it(A, dofs[static_cast<std::size_t>(q)]); it; ++it) {
        const int v = group[static_cast<std::size_t>(it.row())];
        if (v != u && mark[static_cast<std::size_t>(v)] != u) { mark[static_cast<std::size_t>(v)] = u; a1.push_back(v); }
      }
    s1[static_cast<std::size_t>(u) + 1] = static_cast<int>(a1.size());
  }
  std::vector<int> st(static_cast<std::size_t>(groups) + 1, 0), at(a1.size());
  for (int v : a1) ++st[static_cast<std::size_t>(v) + 1];
  std::partial_sum(st.begin(), st.end(), st.begin());
  {
    std::vector<int> put(st.begin(), st.end() - 1);
    for (int u = 0; u < groups; ++u)
      for (int p = s1[static_cast<std::size_t>(u)]; p < s1[static_cast<std::size_t>(u) + 1]; ++p)
        at[static_cast<std::size_t>(put[static_cast<std::size_t>(a1[static_cast<std::size_t>(p)])]++)] = u;
  }
  start.assign(static_cast<std::size_t>(groups) + 1, 0);
  adj.clear();
  adj.reserve(a1.size());
  std::fill(mark.begin(), mark.end(), -1);
  for (int u = 0; u < groups; ++u) {
    const std::size_t b = adj.size();
    for (int p = s1[static_cast<std::size_t>(u)]; p < s1[static_cast<std::size_t>(u) + 1]; ++p) {
      const int v = a1[static_cast<std::size_t>(p)];
      if (v < u) continue;
      mark[static_cast<std::size_t>(v)] = u;
      adj.push_back(v);
    }
    for (int p = st[static_cast<std::size_t>(u)]; p < st[static_cast<std::size_t>(u) + 1]; ++p) {
      const int v = at[static_cast<std::size_t>(p)];
      if (v > u && mark[static_cast<std::size_t>(v)] != u) { mark[static_cast<std::size_t>(v)] = u; adj.push_back(v); }
    }
    std::sort(adj.begin() + static_cast<std::ptrdiff_t>(b), adj.end());
    start[static_cast<std::size_t>(u) + 1] = static_cast<int>(adj.size());
  }
}

}  // namespace

FillOrdering choose_fill_ordering(const SparseMatrixD& A, std::span<const int> group, std::span<const Vec2> x) {
  FillOrdering out;
  const int groups = static_cast<int>(x.size()), n = static_cast<int>(A.cols());
  if (groups < 2) return out;
  // The sweep: along the longer side of the bounding box, then across.
  Vec2 lo = x[0], hi = x[0];
  for (const Vec2& p : x) { lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)}; hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)}; }
  const bool along_x = hi.x - lo.x >= hi.y - lo.y;
  std::vector<int> sweep(static_cast<std::size_t>(groups));
  std::iota(sweep.begin(), sweep.end(), 0);
  std::stable_sort(sweep.begin(), sweep.end(), [&](int a, int b) {
    const Vec2 &p = x[static_cast<std::size_t>(a)], &q = x[static_cast<std::size_t>(b)];
    return along_x ? (p.x < q.x || (p.x == q.x && p.y < q.y)) : (p.y < q.y || (p.y == q.y && p.x < q.x));
  });
  std::vector<int> dstart, dofs, start, adj;
  dofs_of_groups(group, groups, dstart, dofs);
  particle_graph(A, group, dstart, dofs, start, adj);
  // Flops of the two from CHOLMOD's (simplicial) symbolic analysis of the graph, without
  // the postordering (the sweep is then taken as it is): the two analyses on two threads,
  // each with its own cholmod_common (the graph is only read).
  cholmod_sparse S{};
  S.nrow = S.ncol = static_cast<std::size_t>(groups);
  S.nzmax = adj.size();
  S.p = start.data();
  S.i = adj.data();
  S.stype = -1;  // symmetric: the lower triangle is read
  S.itype = CHOLMOD_INT;
  S.xtype = CHOLMOD_PATTERN;
  S.dtype = CHOLMOD_DOUBLE;
  S.sorted = 1;
  S.packed = 1;
  const auto flops = [&S](int ordering, int* perm) {
    cholmod_common cc;
    cholmod_start(&cc);
    cc.print = 0;
    cc.nmethods = 1;
    cc.postorder = 0;
    cc.supernodal = CHOLMOD_SIMPLICIAL;
    cc.method[0].ordering = ordering;
    cholmod_factor* L = cholmod_analyze_p(&S, perm, nullptr, 0, &cc);
    const bool ok = L != nullptr && cc.status >= CHOLMOD_OK;
    if (L) cholmod_free_factor(&L, &cc);
    const double fl = cc.fl;
    cholmod_finish(&cc);
    return ok ? fl : -1.0;
  };
#pragma omp parallel sections
  {
#pragma omp section
    out.sweep_flops = flops(CHOLMOD_GIVEN, sweep.data());
#pragma omp section
    out.amd_flops = flops(CHOLMOD_AMD, nullptr);
  }
  // A failed analysis (out of memory) leaves the ordering to the solver, as before.
  out.sweep = out.sweep_flops >= 0.0 && out.amd_flops >= 0.0 && out.sweep_flops < out.amd_flops;
  if (!out.sweep) return out;
  // Expand to the dofs: a particle's dofs consecutively, in increasing order.
  out.perm.reserve(static_cast<std::size_t>(n));
  for (int u : sweep)
    for (int q = dstart[static_cast<std::size_t>(u)]; q < dstart[static_cast<std::size_t>(u) + 1]; ++q)
      out.perm.push_back(dofs[static_cast<std::size_t>(q)]);
  return out;
}

}  // namespace mpsfsi
