// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer target of the input layer: any bytes, read as the file format they look like (OFF, PLY,
// STL or OBJ) and diagnosed. Any status is fine; a crash, a sanitizer report, an escaping exception
// or a hang is a defect.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Meccano_3/surface_diagnosis.h>
#include <CGAL/Surface_mesh.h>

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

namespace {

// The extension a reader is chosen by, from the first bytes as a person would guess it.
const char* extension_for(const std::uint8_t* data, std::size_t size)
{
  auto starts = [&](const char* word) { return size >= std::strlen(word) && std::memcmp(data, word, std::strlen(word)) == 0; };
  if(starts("ply")) return ".ply";
  if(starts("solid") || size >= 84) {
    bool text = true;
    for(std::size_t i = 0; i < size && i < 84 && text; ++i) text = data[i] == '\n' || data[i] == '\r' || data[i] == '\t' || (data[i] >= 32 && data[i] < 127);
    if(!text) return ".stl";
  }
  for(std::size_t i = 0; i + 2 < size && i < 8; ++i)
    if(std::memcmp(data + i, "OFF", 3) == 0) return ".off";
  return starts("solid") ? ".stl" : ".obj";
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string path = "/tmp/meccano_fuzz_" + std::to_string(getpid()) + extension_for(data, size);
  {
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    file.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  CGAL::Surface_mesh<CGAL::Epick::Point_3> surface;
  const CGAL::Meccano_3::Surface_diagnosis d = CGAL::Meccano_3::diagnose_surface_file(path, surface);
  if(d.accepted() && num_faces(surface) == 0) { // accepted means a surface
    std::fprintf(stderr, "accepted with no face: %s\n", d.message.c_str());
    __builtin_trap();
  }
  std::remove(path.c_str());
  return 0;
}
