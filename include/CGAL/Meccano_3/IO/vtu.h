// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// VTK unstructured grid (.vtu) files of tetrahedron soups, with cell and point data, for ParaView.

#ifndef CGAL_MECCANO_3_IO_VTU_H
#define CGAL_MECCANO_3_IO_VTU_H

#include <CGAL/license/Meccano_3.h>

#include <CGAL/Meccano_3/Tetrahedron_soup.h>

#include <array>
#include <cstdint>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Meccano_3 {
namespace IO {

/// \ingroup PkgMeccano3IO
/// A named array of values per cell or per point, with 1 or 3 components.
struct Vtu_data
{
  std::string name;
  int components = 1;
  std::vector<double> values; ///< components * count
};

/// \ingroup PkgMeccano3IO
/// Writes the tetrahedra of `soup` as a VTK XML unstructured grid, binary (raw appended data, little
/// endian as on every machine CGAL runs on), with the given cell and point data.
template <class Point>
bool write_vtu(std::ostream& os, const Tetrahedron_soup<Point>& soup, const std::vector<Vtu_data>& cell_data = {},
               const std::vector<Vtu_data>& point_data = {})
{
  std::vector<std::pair<const void*, std::uint64_t>> blocks; // in the order of their offsets
  std::uint64_t offset = 0;
  auto array = [&](const char* type, const std::string& name, int components, const void* data, std::uint64_t bytes) {
    os << "<DataArray type=\"" << type << "\" Name=\"" << name << "\" NumberOfComponents=\"" << components
       << "\" format=\"appended\" offset=\"" << offset << "\"/>\n";
    blocks.emplace_back(data, bytes);
    offset += sizeof(std::uint64_t) + bytes;
  };
  std::vector<double> coordinates;
  coordinates.reserve(3 * soup.points.size());
  for(const Point& p : soup.points) {
    coordinates.push_back(CGAL::to_double(p.x()));
    coordinates.push_back(CGAL::to_double(p.y()));
    coordinates.push_back(CGAL::to_double(p.z()));
  }
  std::vector<std::int64_t> connectivity, offsets;
  std::vector<std::uint8_t> types(soup.tetrahedra.size(), 10); // VTK_TETRA
  for(const auto& t : soup.tetrahedra) {
    for(std::uint32_t v : t) connectivity.push_back(v);
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
  }
  os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
        "header_type=\"UInt64\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\""
     << soup.points.size() << "\" NumberOfCells=\"" << soup.tetrahedra.size() << "\">\n<Points>\n";
  array("Float64", "Points", 3, coordinates.data(), coordinates.size() * sizeof(double));
  os << "</Points>\n<Cells>\n";
  array("Int64", "connectivity", 1, connectivity.data(), connectivity.size() * sizeof(std::int64_t));
  array("Int64", "offsets", 1, offsets.data(), offsets.size() * sizeof(std::int64_t));
  array("UInt8", "types", 1, types.data(), types.size());
  os << "</Cells>\n<CellData>\n";
  for(const Vtu_data& d : cell_data)
    array("Float64", d.name, d.components, d.values.data(), d.values.size() * sizeof(double));
  os << "</CellData>\n<PointData>\n";
  for(const Vtu_data& d : point_data)
    array("Float64", d.name, d.components, d.values.data(), d.values.size() * sizeof(double));
  os << "</PointData>\n</Piece>\n</UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_";
  for(const auto& [data, bytes] : blocks) {
    os.write(reinterpret_cast<const char*>(&bytes), sizeof bytes);
    os.write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
  }
  os << "\n</AppendedData>\n</VTKFile>\n";
  return bool(os);
}

} // namespace IO
} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_IO_VTU_H
