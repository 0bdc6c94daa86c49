// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MECCANO_3_INTERNAL_DISJOINT_SETS_H
#define CGAL_MECCANO_3_INTERNAL_DISJOINT_SETS_H

#include <cstdint>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Meccano_3 {
namespace internal {

// Union-find over 0..n-1 in one flat array (CGAL::Union_find allocates a node per element).
class Disjoint_sets
{
public:
  explicit Disjoint_sets(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0u); }

  std::uint32_t find(std::uint32_t i)
  {
    while(parent_[i] != i) {
      parent_[i] = parent_[parent_[i]]; // path halving
      i = parent_[i];
    }
    return i;
  }

  // Joins the sets of a and b; the smaller root becomes the representative, so results do not
  // depend on the order of the calls for a given set of pairs.
  void unite(std::uint32_t a, std::uint32_t b)
  {
    a = find(a);
    b = find(b);
    if(a < b) parent_[b] = a;
    else if(b < a) parent_[a] = b;
  }

private:
  std::vector<std::uint32_t> parent_;
};

} // namespace internal
} // namespace Meccano_3
} // namespace CGAL

#endif
