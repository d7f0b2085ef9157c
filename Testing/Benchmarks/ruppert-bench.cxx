// ruppert-bench — one benchmark case, one mesher, one process.
//
//   ruppert-bench --mesher ours|cgal|ours-vtk --input square-hole|FILE.poly
//                 [-q DEG] [-a AREA] [--max-edge S] [--repeat N]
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
// The domain is the same for every mesher: Triangle's meaning of a .poly
// file, every face enclosed by segments minus the faces holding a hole point
// (Data/README.md). Ours applies it with HoleRule::Seeds (the filter's
// HoleDetection Seeds), CGAL meshes what is enclosed and not reachable from a
// seed, given the hole points. --write-poly writes the input as a .poly file
// for Triangle.
#include "CgalReferenceMesher.h"
#include "RuppertMesher.h"
#include "TrianglePolyFile.h"

#include <CGAL/version.h>

#ifdef RUPPERT_BENCH_HAS_VTK
#include "vtkRuppertMeshFilter.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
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
#include <map>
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
  int threads = 1;        // -j: MeshOptions::threads (ours), NumberOfThreads (ours-vtk)
  // --placement: SteinerPlacement (ours, ours-vtk); the engine's default unless given.
  ruppert::SteinerPlacement placement = ruppert::MeshOptions().placement;
  bool relocate = true; // --no-relocation: MeshOptions::relocateSteinerPoints off (ours, ours-vtk)
  bool coarsen = false;  // --coarsen: MeshOptions::coarsen on (ours, ours-vtk)
  // --repeat N (ours, ours-vtk): mesh N times in this process; seconds is the best call,
  // first_seconds the first (a fresh process's: cold caches, page faults), as
  // a Python caller timing its best of N calls (faces_bench.py's triangle) sees.
  int repeat = 1;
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
  double firstSeconds = 0.0; // ours with --repeat: the first call's seconds
  // ours with -j N: MeshStats::phases of the call with the smallest model,
  // as JSON, and that model: the CPU seconds of the serial steps plus, for
  // each step the parts run at once, the slowest part's (-1 for no parts).
  std::string phases = "[]";
  double modelSeconds = -1.0;
};

// The two-thread model of MeshStats::phases (see Result::modelSeconds).
double phaseModelSeconds(const std::vector<ruppert::MeshStats::Phase>& phases)
{
  double serial = 0.0;
  std::map<std::string, double> slowestPart;
  for (const ruppert::MeshStats::Phase& phase : phases)
  {
    if (phase.part < 0)
    {
      serial += phase.cpuSeconds;
    }
    else
    {
      double& slowest = slowestPart[phase.step];
      slowest = std::max(slowest, phase.cpuSeconds);
    }
  }
  for (const auto& step : slowestPart)
  {
    serial += step.second;
  }
  return phases.empty() ? -1.0 : serial;
}

std::string phasesJson(const std::vector<ruppert::MeshStats::Phase>& phases)
{
  std::string json = "[";
  char entry[128];
  for (const ruppert::MeshStats::Phase& phase : phases)
  {
    std::snprintf(entry, sizeof(entry), "%s[\"%s\", %d, %.4f]", json.size() > 1 ? ", " : "", phase.step, phase.part,
      phase.cpuSeconds);
    json += entry;
  }
  return json + "]";
}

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
  options.holes = ruppert::HoleRule::Seeds;
  options.threads = c.threads;
  options.placement = c.placement;
  options.relocateSteinerPoints = c.relocate;
  options.coarsen = c.coarsen;
  Result r;
  ruppert::MeshOutput out;
  for (int call = 0; call < std::max(1, c.repeat); ++call)
  {
    const auto start = std::chrono::steady_clock::now();
    out = ruppert::generateMesh(input, options);
    const double seconds = secondsSince(start);
    r.firstSeconds = call == 0 ? seconds : r.firstSeconds;
    r.seconds = call == 0 ? seconds : std::min(r.seconds, seconds);
    const double model = phaseModelSeconds(out.stats.phases);
    if (model >= 0.0 && (r.modelSeconds < 0.0 || model < r.modelSeconds))
    {
      r.modelSeconds = model;
      r.phases = phasesJson(out.stats.phases);
    }
  }
  r.vertices = out.stats.outputVertices;
  r.triangles = out.stats.triangles;
  r.steinerPoints = out.stats.steinerPoints;
  r.minAngle = out.stats.minAngleDegrees;
  return r;
}

// ---- CGAL ------------------------------------------------------------------

// CGAL's mesher as the CgalComparison test sets it up (Testing/CGAL/CgalReferenceMesher.h).
Result runCgal(const ruppert::MeshInput& input, const Case& c)
{
  const cgalref::CgalMesh mesh = cgalref::meshWithCgal(input, c.angle, c.maxEdge);
  Result r;
  r.seconds = mesh.seconds;
  r.vertices = mesh.points.size() / 2;
  r.steinerPoints = r.vertices - mesh.inputVertices;
  r.triangles = mesh.triangles.size() / 3;
  r.minAngle = 180.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); t += 3)
  {
    const double* a = &mesh.points[2 * mesh.triangles[t]];
    const double* b = &mesh.points[2 * mesh.triangles[t + 1]];
    const double* p = &mesh.points[2 * mesh.triangles[t + 2]];
    r.minAngle = std::min(r.minAngle, smallestAngle(a[0], a[1], b[0], b[1], p[0], p[1]));
  }
  return r;
}

// The input as a .poly file, for Triangle: its holes are its hole points,
// as for CGAL and for ours (HoleRule::Seeds).
void writePolyWithSeeds(const ruppert::MeshInput& input, const std::string& path)
{
  ruppert::writePolyFile(path, input);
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
  // seeds as marked vertices (what vtkTrianglePolyReader gives).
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
  // Seeds as vertices marked by SeedKind (1 hole, 2 region), after the points.
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkIntArray> seedKind;
  seedKind->SetName("SeedKind");
  vtkNew<vtkDoubleArray> regionAttribute, regionMaxArea;
  regionAttribute->SetName("RegionAttribute");
  regionMaxArea->SetName("RegionMaxArea");
  auto addSeed = [&](double x, double y, int kind, double attribute, double maxArea) {
    const vtkIdType id = points->InsertNextPoint(x, y, 0.0);
    verts->InsertNextCell(1, &id);
    seedKind->InsertValue(id, kind);
    regionAttribute->InsertValue(id, attribute);
    regionMaxArea->InsertValue(id, maxArea);
  };
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    seedKind->InsertValue(i, 0);
    regionAttribute->InsertValue(i, 0.0);
    regionMaxArea->InsertValue(i, 0.0);
  }
  for (std::size_t i = 0; i + 1 < input.holes.size(); i += 2)
  {
    addSeed(input.holes[i], input.holes[i + 1], 1, 0.0, 0.0);
  }
  for (const ruppert::RegionSeed& r : input.regions)
  {
    addSeed(r.x, r.y, 2, r.attribute, r.maxArea);
  }
  pslg->SetVerts(verts);
  pslg->GetPointData()->AddArray(seedKind);
  pslg->GetPointData()->AddArray(regionAttribute);
  pslg->GetPointData()->AddArray(regionMaxArea);

  vtkNew<vtkRuppertMeshFilter> filter;
  filter->SetInputData(pslg);
  filter->SetHoleDetectionToSeeds();
  filter->SetNumberOfThreads(c.threads);
  filter->SetSteinerPlacement(int(c.placement));
  filter->SetRelocateSteinerPoints(c.relocate);
  filter->SetCoarsen(c.coarsen);
  filter->SetMinimumAngle(c.angle);
  filter->SetMaximumArea(c.maxArea);
  filter->SetMaximumEdgeLength(c.maxEdge);
  Result r;
  for (int call = 0; call < std::max(1, c.repeat); ++call)
  {
    filter->Modified(); // each call meshes again, as a changed property would
    const auto start = std::chrono::steady_clock::now();
    filter->Update();
    const double seconds = secondsSince(start);
    r.firstSeconds = call == 0 ? seconds : r.firstSeconds;
    r.seconds = call == 0 ? seconds : std::min(r.seconds, seconds);
  }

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
    "[--max-edge S] [-j THREADS] [--placement off-center|circumcenter|locally-optimal] [--no-relocation] "
    "[--coarsen] [--repeat N]\n"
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
    if (arg == "--no-relocation")
    {
      c.relocate = false;
      continue;
    }
    if (arg == "--coarsen")
    {
      c.coarsen = true;
      continue;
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
    else if (arg == "--repeat")
    {
      c.repeat = std::max(1, int(number(value, "--repeat")));
    }
    else if (arg == "-j")
    {
      c.threads = std::max(1, int(number(value, "-j")));
    }
    else if (arg == "--placement")
    {
      const std::string name = value;
      if (name == "off-center")
      {
        c.placement = ruppert::SteinerPlacement::OffCenter;
      }
      else if (name == "circumcenter")
      {
        c.placement = ruppert::SteinerPlacement::Circumcenter;
      }
      else if (name == "locally-optimal")
      {
        c.placement = ruppert::SteinerPlacement::LocallyOptimal;
      }
      else
      {
        usage("--placement: '" + name + "' is not one of off-center, circumcenter, locally-optimal");
      }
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
    const bool repeats = c.mesher == "ours" || c.mesher == "ours-vtk"; // the meshers --repeat repeats
    std::printf("{\"mesher\": %s, \"input\": %s, \"angle\": %.17g, \"max_area\": %.17g, \"max_edge\": %.17g, "
                "\"input_vertices\": %llu, \"input_segments\": %llu, \"vertices\": %llu, \"triangles\": %llu, "
                "\"steiner_points\": %llu, \"min_angle\": %.6f, \"seconds\": %.6f, \"first_seconds\": %.6f, "
                "\"repeat\": %d, \"peak_rss_kb\": %ld, \"model_seconds\": %.4f, \"phases\": %s, "
                "\"cgal_version\": %s}\n",
      jsonString(c.mesher).c_str(), jsonString(c.input).c_str(), c.angle, c.maxArea, c.maxEdge,
      (unsigned long long)r.inputVertices, (unsigned long long)r.inputSegments, (unsigned long long)r.vertices,
      (unsigned long long)r.triangles, (unsigned long long)r.steinerPoints, r.minAngle, r.seconds,
      repeats ? r.firstSeconds : r.seconds, repeats ? c.repeat : 1,
      long(usage.ru_maxrss), r.modelSeconds, r.phases.c_str(), jsonString(CGAL_VERSION_STR).c_str());
    return 0;
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "ruppert-bench: %s\n", e.what());
    return 1;
  }
}
