// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading TetGen's .node/.ele output files into a tetrahedron soup (for measuring TetGen's meshes).

#ifndef MECCANO_3_BENCHMARK_TETGEN_FILES_H
#define MECCANO_3_BENCHMARK_TETGEN_FILES_H

#include <CGAL/Meccano_3/Tetrahedron_soup.h>

#include <fstream>
#include <sstream>
#include <string>

namespace meccano_benchmark {

// The next line that is not empty or a comment.
inline bool data_line(std::istream& is, std::istringstream& line)
{
  std::string s;
  while(std::getline(is, s)) {
    const auto hash = s.find('#');
    if(hash != std::string::npos) s.erase(hash);
    if(s.find_first_not_of(" \t\r") == std::string::npos) continue;
    line.clear();
    line.str(s);
    return true;
  }
  return false;
}

// `base` is the path without extension (armadillo.1 for armadillo.1.node and armadillo.1.ele).
template <class Point>
bool read_tetgen(const std::string& base, CGAL::Meccano_3::Tetrahedron_soup<Point>& soup)
{
  std::ifstream node(base + ".node"), ele(base + ".ele");
  std::istringstream line;
  std::size_t n = 0, dim = 0, attributes = 0, markers = 0;
  if(!node || !data_line(node, line) || !(line >> n >> dim >> attributes >> markers) || dim != 3) return false;
  long long first = -1;
  for(std::size_t i = 0; i < n; ++i) {
    long long id;
    double x, y, z;
    if(!data_line(node, line) || !(line >> id >> x >> y >> z)) return false;
    if(i == 0) first = id; // TetGen numbers from 0 or from 1
    soup.points.emplace_back(x, y, z);
  }
  std::size_t t = 0, corners = 0;
  if(!ele || !data_line(ele, line) || !(line >> t >> corners) || corners < 4) return false;
  for(std::size_t i = 0; i < t; ++i) {
    long long id, v[4];
    if(!data_line(ele, line) || !(line >> id >> v[0] >> v[1] >> v[2] >> v[3])) return false;
    std::array<std::uint32_t, 4> tet;
    for(int k = 0; k < 4; ++k) {
      if(v[k] - first < 0 || static_cast<std::size_t>(v[k] - first) >= n) return false;
      tet[k] = static_cast<std::uint32_t>(v[k] - first);
    }
    soup.tetrahedra.push_back(tet);
  }
  soup.boundary_triangles = CGAL::Meccano_3::boundary_faces(soup.tetrahedra);
  return true;
}

} // namespace meccano_benchmark

#endif
