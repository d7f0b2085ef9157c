// CgalReferenceMesher.h — CGAL 5.5's Delaunay mesher (Mesh_2) set up as the
// reference RuppertMesh is measured against, shared by the CgalComparison test
// and the benchmark (Testing/Benchmarks/ruppert-bench).
//
//   Constrained_Delaunay_triangulation_2 (Delaunay_mesh_face_base_2,
//   Delaunay_mesh_vertex_base_2, Exact_predicates_inexact_constructions
//   kernel, Exact_predicates_tag so crossing segments are split), the segments
//   inserted as constraints, then refine_Delaunay_mesh_2 with
//   Delaunay_mesh_size_criteria_2(B = sin^2(angle), S) and hole seeds. Only
//   in-domain faces count.
//
// The domain. CGAL meshes what is enclosed by constraints and not reachable
// from a seed: Triangle's meaning of a .poly file, which ours applies with
// HoleRule::Seeds (the default for .poly input in the filter and the tool).
// The seeds are the input's hole points; the comparison runs ours with
// HoleRule::Seeds. Nothing is taken from our mesh.
#pragma once

#include "RuppertMesher.h"

#include <cstdint>
#include <vector>

namespace cgalref
{

struct CgalMesh
{
  std::vector<double> points;
  std::vector<std::uint32_t> triangles; // in-domain faces, counter-clockwise
  std::uint32_t inputVertices = 0;      // vertices after inserting the constraints
  double seconds = 0.0;                 // constraint insertion + refinement (not the seed search)
};

// Mesh `input` with CGAL at the angle bound (degrees) and edge bound S (0: none).
CgalMesh meshWithCgal(const ruppert::MeshInput& input, double angleDegrees, double edgeBound);

} // namespace cgalref
