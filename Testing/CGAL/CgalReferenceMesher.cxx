// CgalReferenceMesher.cxx — see CgalReferenceMesher.h.
#include "CgalReferenceMesher.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Handle_hash_function.h>

#include <chrono>
#include <cmath>
#include <deque>
#include <unordered_map>
#include <utility>

namespace cgalref
{
namespace
{
double secondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Delaunay_mesh_vertex_base_2<Kernel>;
using FaceBase = CGAL::Delaunay_mesh_face_base_2<Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
// Exact_predicates_tag: Data/crossing-segments.poly has crossing segments,
// which CGAL splits at (rounded) intersection points.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;
using SizeCriteria = CGAL::Delaunay_mesh_size_criteria_2<Cdt>;
using Point = Cdt::Point;
using FaceHandle = Cdt::Face_handle;
using VertexHandle = Cdt::Vertex_handle;



// Seeds for CGAL's "not in domain" marking: the input's hole points. CGAL
// meshes what constraints enclose and no seed reaches, which is Triangle's
// meaning of a .poly file (ruppert::HoleRule::Seeds).
std::vector<Point> holeSeeds(const ruppert::MeshInput& input)
{
  std::vector<Point> seeds;
  for (std::size_t i = 0; i + 1 < input.holes.size(); i += 2)
  {
    seeds.emplace_back(input.holes[i], input.holes[i + 1]);
  }
  return seeds;
}

// The input's points and segments as CGAL constraints. CGAL merges repeated
// points into one vertex but expects a constraint to join two different
// vertices: zero-length segments are left out.
void insertInput(Cdt& cdt, const ruppert::MeshInput& input)
{
  std::vector<Point> points;
  for (std::size_t i = 0; i + 1 < input.points.size(); i += 2)
  {
    points.emplace_back(input.points[i], input.points[i + 1]);
  }
  std::vector<std::pair<std::size_t, std::size_t>> constraints;
  for (std::size_t s = 0; s + 1 < input.segments.size(); s += 2)
  {
    const std::size_t a = input.segments[s], b = input.segments[s + 1];
    if (points[a] != points[b])
    {
      constraints.emplace_back(a, b);
    }
  }
  cdt.insert_constraints(points.begin(), points.end(), constraints.begin(), constraints.end());
}

} // namespace

CgalMesh meshWithCgal(const ruppert::MeshInput& input, double angleDegrees, double sizeBound)
{
  CgalMesh mesh;
  Cdt cdt;
  auto start = std::chrono::steady_clock::now();
  insertInput(cdt, input);
  mesh.seconds = secondsSince(start);
  mesh.inputVertices = std::uint32_t(cdt.number_of_vertices());

  const std::vector<Point> seeds = holeSeeds(input);

  const double sine = std::sin(angleDegrees * M_PI / 180.0);
  start = std::chrono::steady_clock::now();
  CGAL::refine_Delaunay_mesh_2(cdt, seeds.begin(), seeds.end(), SizeCriteria(sine * sine, sizeBound));
  mesh.seconds += secondsSince(start);

  std::unordered_map<VertexHandle, std::uint32_t, CGAL::Handle_hash_function> index;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
  {
    if (!f->is_in_domain())
    {
      continue;
    }
    for (int i = 0; i < 3; ++i) // CGAL's faces are counter-clockwise
    {
      const VertexHandle v = f->vertex(i);
      auto it = index.find(v);
      if (it == index.end())
      {
        it = index.emplace(v, std::uint32_t(mesh.points.size() / 2)).first;
        mesh.points.push_back(v->point().x());
        mesh.points.push_back(v->point().y());
      }
      mesh.triangles.push_back(it->second);
    }
  }
  return mesh;
}


} // namespace cgalref
