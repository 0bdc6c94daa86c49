// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The statistics the benchmarks print.

#ifndef MECCANO_3_BENCHMARK_STATISTICS_H
#define MECCANO_3_BENCHMARK_STATISTICS_H

#include <algorithm>
#include <vector>

inline double median(std::vector<double> x)
{
  std::sort(x.begin(), x.end());
  const std::size_t n = x.size();
  return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

#endif // MECCANO_3_BENCHMARK_STATISTICS_H
