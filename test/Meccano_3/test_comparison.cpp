// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The claims of README.md's comparison, held on modest models: Meccano_3's mesh is valid, within the
// tolerance of the input, and its minimum mean ratio is at least that of TetGen (-pq, volume bound
// matched to Meccano_3's mean tetrahedron volume) and of Mesh_3 without optimizers (sizes matched to
// Meccano_3's mean edge length). Deterministic: no timing.

#include "meccano_test_data.h"
#include "other_meshers.h"

#include <CGAL/Meccano_3/Tetrahedron_soup.h>
#include <CGAL/Meccano_3/mesh_quality.h>
#include <CGAL/meccano_mesh_3.h>

#include <gtest/gtest.h>

#include <cstdio>

namespace {

using namespace meccano_test;
namespace M3 = CGAL::Meccano_3;
using Soup3 = M3::Tetrahedron_soup<Point>;

class Comparison : public testing::TestWithParam<std::string>
{};

TEST_P(Comparison, MeccanoMinimumQualityIsAtLeastTetGensAndMesh3s)
{
  const Mesh surface = accepted_file(GetParam());
  const double relative_tolerance = 0.002;
  M3::Default_mesh_complex_3<K>::type c3t3;
  const M3::Meccano_result r = CGAL::meccano_mesh_3(surface, c3t3, M3::parameters::relative_tolerance(relative_tolerance));
  ASSERT_TRUE(r.success()) << r.message;
  Soup3 meccano;
  M3::c3t3_to_tetrahedron_soup(c3t3, meccano);
  const M3::Mesh_quality q = M3::measure_mesh_quality(meccano.points, meccano.tetrahedra);
  ASSERT_TRUE(q.valid());
  EXPECT_LE(M3::two_sided_Hausdorff_distance(meccano.points, meccano.boundary_triangles, surface, 40000), r.tolerance);

  const auto [volume, edge] = meccano_benchmark::mean_volume_and_edge(meccano);
  char switches[64];
  std::snprintf(switches, sizeof switches, "pq1.414a%.3gQ", volume);
  Soup3 tetgen, mesh_3;
  ASSERT_TRUE(meccano_benchmark::tetgen_mesh(surface, switches, tetgen));
  ASSERT_TRUE(meccano_benchmark::mesh_3_mesh<K>(surface, edge, r.tolerance, false, mesh_3));
  const M3::Mesh_quality qt = M3::measure_mesh_quality(tetgen.points, tetgen.tetrahedra);
  const M3::Mesh_quality qm = M3::measure_mesh_quality(mesh_3.points, mesh_3.tetrahedra);
  EXPECT_TRUE(qt.valid() && qm.valid());
  EXPECT_GE(q.min_mean_ratio, qt.min_mean_ratio) << "TetGen " << switches << ": " << qt.tetrahedra << " tetrahedra";
  EXPECT_GE(q.min_mean_ratio, qm.min_mean_ratio) << "Mesh_3: " << qm.tetrahedra << " tetrahedra";
}

INSTANTIATE_TEST_SUITE_P(CGALData, Comparison, testing::Values("bear_bis.off", "blobby.off", "dino.off"),
                         [](const testing::TestParamInfo<std::string>& info) { return model_test_name(info.param); });

} // namespace
