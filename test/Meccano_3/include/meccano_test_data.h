// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// CGAL's data set as the tests see it: the directory and the closed genus-zero models (one list, kept
// in test/Meccano_3/CMakeLists.txt).

#ifndef MECCANO_3_TEST_DATA_H
#define MECCANO_3_TEST_DATA_H

#include "generated_shapes.h"

#include <CGAL/Meccano_3/surface_diagnosis.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cstdint>
#include <cctype>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace meccano_test {

using Mesh = CGAL::Surface_mesh<Point>;

// The data set's folder: the environment's MECCANO_DATA_DIR (ctest sets it), else MECCANO_DATA_DIR,
// relative to the test's folder, so that the compiled tests do not depend on where the build tree
// is (a compiler cache then serves any clone).
inline std::string data_path(const std::string& name)
{
  const char* dir = std::getenv("MECCANO_DATA_DIR");
  return std::string(dir && *dir ? dir : MECCANO_DATA_DIR) + "/" + name;
}

inline std::vector<std::string> genus_zero_models()
{
  std::vector<std::string> names;
  std::istringstream list(MECCANO_GENUS_ZERO_MODELS);
  for(std::string name; std::getline(list, name, ';');)
    if(!name.empty()) names.push_back(name);
  return names;
}

// A GoogleTest name for a parameterized test on a data file: its name with '_' for other characters.
inline std::string model_test_name(const std::string& file)
{
  std::string n = file;
  for(char& c : n)
    if(!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

// A surface as flat arrays, the form the partition takes.
struct Arrays
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

inline Arrays arrays_of(const Mesh& m)
{
  Arrays a;
  for(auto v : vertices(m)) a.points.push_back({m.point(v).x(), m.point(v).y(), m.point(v).z()});
  for(auto f : faces(m)) {
    std::array<std::uint32_t, 3> t;
    int i = 0;
    for(auto v : vertices_around_face(halfedge(f, m), m)) t[i++] = static_cast<std::uint32_t>(v);
    a.triangles.push_back(t);
  }
  return a;
}

// An accepted surface from a soup (the tests' generated shapes go through the input check too).
inline Mesh accepted(const Soup& s)
{
  Mesh m;
  const auto d = CGAL::Meccano_3::diagnose_polygon_soup(s.points, s.polygons, m);
  if(!d.accepted()) throw std::runtime_error(d.message);
  return m;
}

inline Mesh accepted_file(const std::string& name)
{
  Mesh m;
  const auto d = CGAL::Meccano_3::diagnose_surface_file(data_path(name), m);
  if(!d.accepted()) throw std::runtime_error(name + ": " + d.message);
  return m;
}

} // namespace meccano_test

#endif
