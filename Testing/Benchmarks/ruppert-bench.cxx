// ruppert-bench — one benchmark case, one mesher, one process.
//
//   ruppert-bench --mesher ours|cgal|ours-vtk --input square-hole|FILE.poly
//                 [-q DEG] [-a AREA] [--max-edge S]
//   ruppert-bench --input square-hole|FILE.poly --write-poly OUT.poly
//
// The first form meshes the input once with the named mesher and prints one
// JSON object on stdout: the case, triangles, vertices, Steiner points, the
// smallest angle reached, the seconds of the timed part and the peak resident
// set of this process (getrusage ru_maxrss). One case per process, so the
// peak is that case's; Testing/Benchmarks/run_benchmarks.py runs the cases and
// makes the table.
//
// What is timed (the input is read and converted before the clock starts, the
// output is measured after it stops):
//   ours      ruppert::generateMesh (the engine alone, its output arrays included);
//   cgal      CGAL 5.5, set up as in Testing/CGAL/TestCgalComparison.cxx:
//             Constrained_Delaunay_triangulation_2 with Delaunay_mesh_face_base_2 /
//             Delaunay_mesh_vertex_base_2 on the Exact_predicates_inexact_constructions
//             kernel; the constraints inserted, the hole seeds found, then
//             refine_Delaunay_mesh_2 with Delaunay_mesh_size_criteria_2(sin^2(angle), S);
//   ours-vtk  vtkRuppertMeshFilter::Update() on a vtkPolyData built in memory
//             beforehand (conversion in and out and the cell/point arrays
//             included: that is the filter's own work).
//
// CGAL bounds edge lengths (S), not areas: -a is ignored by cgal and
// --max-edge by nobody else unless given to them (ours and ours-vtk accept it).
//
// The domain is the same for every mesher: the interior of closed loops, a
// face nested in an even number of loops being a hole, minus faces holding a
// hole point (Data/README.md). Ours applies that rule itself. CGAL meshes what
// is enclosed and not reachable from a seed, so it gets seeds: the hole points
// plus a point inside every face at even nesting depth >= 2 (depth = the least
// number of constraints crossed from the unbounded face, found by a 0-1
// breadth-first search on CGAL's triangulation of the input). --write-poly
// writes the input with the same seeds as hole points, for Triangle, which
// finds holes from hole points only.
#include "RuppertMesher.h"
#include "TrianglePolyFile.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Handle_hash_function.h>
#include <CGAL/version.h>

#ifdef RUPPERT_BENCH_HAS_VTK
#include "vtkRuppertMeshFilter.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>
#endif

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace
{

struct Case
{
  std::string mesher;
  std::string input;      // "square-hole" or a .poly path
  double angle = 20.0;    // degrees
  double maxArea = 0.0;   // 0: none (ours, ours-vtk)
  double maxEdge = 0.0;   // 0: none
  std::string writePoly;  // --write-poly: write the input with hole seeds and stop
};

// What every mesher reports.
struct Result
{
  std::uint64_t inputVertices = 0;
  std::uint64_t inputSegments = 0;
  std::uint64_t vertices = 0;
  std::uint64_t triangles = 0;
  std::uint64_t steinerPoints = 0;
  double minAngle = 0.0;
  double seconds = 0.0;
};

double secondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The reference input: the unit square with the square hole
// [0.4, 0.6]^2 (domain area 0.96), the hole given by a hole point.
ruppert::MeshInput squareWithHole()
{
  ruppert::MeshInput input;
  input.points = { 0, 0, 1, 0, 1, 1, 0, 1, 0.4, 0.4, 0.6, 0.4, 0.6, 0.6, 0.4, 0.6 };
  input.segments = { 0, 1, 1, 2, 2, 3, 3, 0, 4, 5, 5, 6, 6, 7, 7, 4 };
  input.holes = { 0.5, 0.5 };
  return input;
}

ruppert::MeshInput loadInput(const std::string& name)
{
  return name == "square-hole" ? squareWithHole() : ruppert::readPolyFile(name).mesh;
}

// Smallest angle of triangle abc in degrees, from the law of cosines on the
// squared edge lengths (the smallest angle is opposite the shortest edge).
double smallestAngle(double ax, double ay, double bx, double by, double cx, double cy)
{
  const double a2 = (bx - cx) * (bx - cx) + (by - cy) * (by - cy);
  const double b2 = (ax - cx) * (ax - cx) + (ay - cy) * (ay - cy);
  const double c2 = (ax - bx) * (ax - bx) + (ay - by) * (ay - by);
  // Opposite the shortest edge s, between the two others p and q.
  double s2 = a2, p2 = b2, q2 = c2;
  if (b2 < s2)
  {
    s2 = b2;
    p2 = a2;
    q2 = c2;
  }
  if (c2 < s2)
  {
    s2 = c2;
    p2 = a2;
    q2 = b2;
  }
  const double cosine = std::clamp((p2 + q2 - s2) / (2.0 * std::sqrt(p2 * q2)), -1.0, 1.0);
  return std::acos(cosine) * 180.0 / M_PI;
}

// ---- ours: the engine alone ------------------------------------------------

Result runOurs(const ruppert::MeshInput& input, const Case& c)
{
  ruppert::MeshOptions options;
  options.minAngleDegrees = c.angle;
  options.maxArea = c.maxArea;
  options.maxEdgeLength = c.maxEdge;
  const auto start = std::chrono::steady_clock::now();
  const ruppert::MeshOutput out = ruppert::generateMesh(input, options);
  Result r;
  r.seconds = secondsSince(start);
  r.vertices = out.stats.outputVertices;
  r.triangles = out.stats.triangles;
  r.steinerPoints = out.stats.steinerPoints;
  r.minAngle = out.stats.minAngleDegrees;
  return r;
}

// ---- CGAL ------------------------------------------------------------------

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Delaunay_mesh_vertex_base_2<Kernel>;
using FaceBase = CGAL::Delaunay_mesh_face_base_2<Kernel>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
// Exact_predicates_tag: inputs with crossing segments are split by CGAL at the
// (rounded) crossing points.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;
using SizeCriteria = CGAL::Delaunay_mesh_size_criteria_2<Cdt>;
using Point = Cdt::Point;
using FaceHandle = Cdt::Face_handle;

void insertConstraints(Cdt& cdt, const ruppert::MeshInput& input)
{
  std::vector<Point> points;
  points.reserve(input.points.size() / 2);
  for (std::size_t i = 0; i + 1 < input.points.size(); i += 2)
  {
    points.emplace_back(input.points[i], input.points[i + 1]);
  }
  // CGAL merges repeated points but wants a constraint between two different
  // vertices: zero-length segments are left out.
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

// The input's hole points plus one point inside every face of the PSLG at even
// nesting depth >= 2 that holds no region seed (see the top of the file).
std::vector<Point> holeSeeds(const Cdt& cdt, const ruppert::MeshInput& input)
{
  std::vector<Point> seeds;
  for (std::size_t i = 0; i + 1 < input.holes.size(); i += 2)
  {
    seeds.emplace_back(input.holes[i], input.holes[i + 1]);
  }

  // 0-1 breadth-first search: a step across an unconstrained edge keeps the
  // depth (front of the queue), across a constraint adds one (back).
  std::unordered_map<FaceHandle, int, CGAL::Handle_hash_function> depth;
  std::deque<FaceHandle> queue{ cdt.infinite_face() };
  depth[cdt.infinite_face()] = 0;
  while (!queue.empty())
  {
    const FaceHandle f = queue.front();
    queue.pop_front();
    const int d = depth[f];
    for (int i = 0; i < 3; ++i)
    {
      const FaceHandle g = f->neighbor(i);
      const bool crossesSegment = cdt.is_constrained(Cdt::Edge(f, i));
      const int dg = d + (crossesSegment ? 1 : 0);
      const auto it = depth.find(g);
      if (it == depth.end() || dg < it->second)
      {
        depth[g] = dg;
        if (crossesSegment)
        {
          queue.push_back(g);
        }
        else
        {
          queue.push_front(g);
        }
      }
    }
  }

  // Faces of the PSLG: triangles joined across unconstrained edges. One seed
  // per even-depth face, at the centroid of its first triangle.
  std::unordered_map<FaceHandle, int, CGAL::Handle_hash_function> component;
  std::vector<FaceHandle> firstTriangle;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
  {
    if (component.count(f))
    {
      continue;
    }
    const int id = int(firstTriangle.size());
    firstTriangle.push_back(f);
    component[f] = id;
    std::vector<FaceHandle> stack{ f };
    while (!stack.empty())
    {
      const FaceHandle h = stack.back();
      stack.pop_back();
      for (int i = 0; i < 3; ++i)
      {
        const FaceHandle g = h->neighbor(i);
        if (!cdt.is_infinite(g) && !cdt.is_constrained(Cdt::Edge(h, i)) && !component.count(g))
        {
          component[g] = id;
          stack.push_back(g);
        }
      }
    }
  }
  std::vector<bool> keptByRegionSeed(firstTriangle.size(), false);
  for (const ruppert::RegionSeed& r : input.regions)
  {
    const FaceHandle f = cdt.locate(Point(r.x, r.y));
    if (f != FaceHandle() && !cdt.is_infinite(f))
    {
      keptByRegionSeed[component[f]] = true;
    }
  }
  for (std::size_t id = 0; id < firstTriangle.size(); ++id)
  {
    const FaceHandle f = firstTriangle[id];
    const int d = depth[f];
    if (d >= 2 && d % 2 == 0 && !keptByRegionSeed[id])
    {
      const Point& a = f->vertex(0)->point();
      const Point& b = f->vertex(1)->point();
      const Point& c = f->vertex(2)->point();
      seeds.emplace_back((a.x() + b.x() + c.x()) / 3.0, (a.y() + b.y() + c.y()) / 3.0);
    }
  }
  return seeds;
}

Result runCgal(const ruppert::MeshInput& input, const Case& c)
{
  Cdt cdt;
  const auto start = std::chrono::steady_clock::now();
  insertConstraints(cdt, input);
  const std::size_t inputVertices = cdt.number_of_vertices();
  const std::vector<Point> seeds = holeSeeds(cdt, input);
  const double sine = std::sin(c.angle * M_PI / 180.0);
  CGAL::refine_Delaunay_mesh_2(cdt, seeds.begin(), seeds.end(), SizeCriteria(sine * sine, c.maxEdge));
  Result r;
  r.seconds = secondsSince(start);

  r.vertices = cdt.number_of_vertices();
  r.steinerPoints = r.vertices - inputVertices;
  r.minAngle = 180.0;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
  {
    if (!f->is_in_domain())
    {
      continue;
    }
    ++r.triangles;
    const Point& a = f->vertex(0)->point();
    const Point& b = f->vertex(1)->point();
    const Point& p = f->vertex(2)->point();
    r.minAngle = std::min(r.minAngle, smallestAngle(a.x(), a.y(), b.x(), b.y(), p.x(), p.y()));
  }
  return r;
}

// The input with the hole seeds CGAL would get, for Triangle.
void writePolyWithSeeds(const ruppert::MeshInput& input, const std::string& path)
{
  Cdt cdt;
  insertConstraints(cdt, input);
  ruppert::MeshInput withSeeds = input;
  withSeeds.holes.clear();
  for (const Point& p : holeSeeds(cdt, input))
  {
    withSeeds.holes.push_back(p.x());
    withSeeds.holes.push_back(p.y());
  }
  ruppert::writePolyFile(path, withSeeds);
}

// ---- ours-vtk: vtkRuppertMeshFilter ----------------------------------------

#ifdef RUPPERT_BENCH_HAS_VTK
double fieldValue(vtkFieldData* fieldData, const char* name)
{
  vtkDataArray* array = fieldData ? fieldData->GetArray(name) : nullptr;
  if (!array || array->GetNumberOfTuples() < 1)
  {
    throw std::runtime_error(std::string("the filter's output has no field data array ") + name);
  }
  return array->GetTuple1(0);
}

Result runOursVtk(const ruppert::MeshInput& input, const Case& c)
{
  // The PSLG as the filter takes it: points in z = 0, one line per segment,
  // seeds as field data (what vtkTrianglePolyReader would give).
  vtkNew<vtkPolyData> pslg;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(vtkIdType(input.points.size() / 2));
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    points->SetPoint(i, input.points[2 * i], input.points[2 * i + 1], 0.0);
  }
  pslg->SetPoints(points);
  vtkNew<vtkCellArray> lines;
  for (std::size_t s = 0; s + 1 < input.segments.size(); s += 2)
  {
    const vtkIdType ends[2] = { vtkIdType(input.segments[s]), vtkIdType(input.segments[s + 1]) };
    lines->InsertNextCell(2, ends);
  }
  pslg->SetLines(lines);
  if (!input.holes.empty())
  {
    vtkNew<vtkDoubleArray> holes;
    holes->SetName("HolePoints");
    holes->SetNumberOfComponents(2);
    for (std::size_t i = 0; i + 1 < input.holes.size(); i += 2)
    {
      holes->InsertNextTuple2(input.holes[i], input.holes[i + 1]);
    }
    pslg->GetFieldData()->AddArray(holes);
  }
  if (!input.regions.empty())
  {
    vtkNew<vtkDoubleArray> regions;
    regions->SetName("RegionSeeds");
    regions->SetNumberOfComponents(4);
    for (const ruppert::RegionSeed& r : input.regions)
    {
      const double tuple[4] = { r.x, r.y, r.attribute, r.maxArea };
      regions->InsertNextTuple(tuple);
    }
    pslg->GetFieldData()->AddArray(regions);
  }

  vtkNew<vtkRuppertMeshFilter> filter;
  filter->SetInputData(pslg);
  filter->SetMinimumAngle(c.angle);
  filter->SetMaximumArea(c.maxArea);
  filter->SetMaximumEdgeLength(c.maxEdge);
  const auto start = std::chrono::steady_clock::now();
  filter->Update();
  Result r;
  r.seconds = secondsSince(start);

  vtkUnstructuredGrid* mesh = filter->GetOutput();
  if (!mesh || mesh->GetNumberOfCells() == 0)
  {
    throw std::runtime_error("vtkRuppertMeshFilter gave an empty output");
  }
  vtkFieldData* stats = mesh->GetFieldData();
  r.vertices = std::uint64_t(mesh->GetNumberOfPoints());
  r.triangles = std::uint64_t(mesh->GetNumberOfCells());
  r.steinerPoints = std::uint64_t(fieldValue(stats, "SteinerPoints"));
  r.minAngle = fieldValue(stats, "MinAngleReached");
  return r;
}
#endif

// ---- Command line ----------------------------------------------------------

[[noreturn]] void usage(const std::string& problem)
{
  if (!problem.empty())
  {
    std::fprintf(stderr, "ruppert-bench: %s\n", problem.c_str());
  }
  std::fprintf(problem.empty() ? stdout : stderr,
    "usage: ruppert-bench --mesher ours|cgal|ours-vtk --input square-hole|FILE.poly [-q DEG] [-a AREA] "
    "[--max-edge S]\n"
    "       ruppert-bench --input square-hole|FILE.poly --write-poly OUT.poly\n");
  std::exit(problem.empty() ? 0 : 2);
}

double number(const char* text, const char* option)
{
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(value) || value < 0.0)
  {
    usage(std::string(option) + ": expected a number >= 0, found '" + text + "'");
  }
  return value;
}

Case parseArguments(int argc, char** argv)
{
  Case c;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help")
    {
      usage("");
    }
    if (i + 1 >= argc)
    {
      usage(arg + " needs a value");
    }
    const char* value = argv[++i];
    if (arg == "--mesher")
    {
      c.mesher = value;
    }
    else if (arg == "--input")
    {
      c.input = value;
    }
    else if (arg == "-q")
    {
      c.angle = number(value, "-q");
    }
    else if (arg == "-a")
    {
      c.maxArea = number(value, "-a");
    }
    else if (arg == "--max-edge")
    {
      c.maxEdge = number(value, "--max-edge");
    }
    else if (arg == "--write-poly")
    {
      c.writePoly = value;
    }
    else
    {
      usage("unknown option " + arg);
    }
  }
  if (c.input.empty())
  {
    usage("--input is required");
  }
  if (c.writePoly.empty() && c.mesher != "ours" && c.mesher != "cgal" && c.mesher != "ours-vtk")
  {
    usage("--mesher must be ours, cgal or ours-vtk");
  }
  return c;
}

std::string jsonString(const std::string& text)
{
  std::string out = "\"";
  for (const char ch : text)
  {
    if (ch == '"' || ch == '\\')
    {
      out += '\\';
    }
    out += ch;
  }
  return out + "\"";
}

} // namespace

int main(int argc, char** argv)
{
  const Case c = parseArguments(argc, argv);
  try
  {
    const ruppert::MeshInput input = loadInput(c.input);
    if (!c.writePoly.empty())
    {
      writePolyWithSeeds(input, c.writePoly);
      return 0;
    }
    Result r;
    if (c.mesher == "ours")
    {
      r = runOurs(input, c);
    }
    else if (c.mesher == "cgal")
    {
      r = runCgal(input, c);
    }
    else
    {
#ifdef RUPPERT_BENCH_HAS_VTK
      r = runOursVtk(input, c);
#else
      throw std::runtime_error("this build has no VTK module (RUPPERT_BUILD_VTK=OFF): ours-vtk is not available");
#endif
    }
    r.inputVertices = input.points.size() / 2;
    r.inputSegments = input.segments.size() / 2;

    rusage usage{};
    getrusage(RUSAGE_SELF, &usage); // ru_maxrss: kilobytes on Linux
    std::printf("{\"mesher\": %s, \"input\": %s, \"angle\": %.17g, \"max_area\": %.17g, \"max_edge\": %.17g, "
                "\"input_vertices\": %llu, \"input_segments\": %llu, \"vertices\": %llu, \"triangles\": %llu, "
                "\"steiner_points\": %llu, \"min_angle\": %.6f, \"seconds\": %.6f, \"peak_rss_kb\": %ld, "
                "\"cgal_version\": %s}\n",
      jsonString(c.mesher).c_str(), jsonString(c.input).c_str(), c.angle, c.maxArea, c.maxEdge,
      (unsigned long long)r.inputVertices, (unsigned long long)r.inputSegments, (unsigned long long)r.vertices,
      (unsigned long long)r.triangles, (unsigned long long)r.steinerPoints, r.minAngle, r.seconds,
      long(usage.ru_maxrss), jsonString(CGAL_VERSION_STR).c_str());
    return 0;
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "ruppert-bench: %s\n", e.what());
    return 1;
  }
}
