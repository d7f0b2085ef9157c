// EngineTestSupport.h — helpers shared by the engine tests: run the engine,
// hand its output to the independent verifier, read the Data/ corpus.
#pragma once

#include "MeshVerifier.h"
#include "RuppertMesher.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace testsupport
{

// A Data/ input with the facts its header comments state.
struct DataInput
{
  std::string name;
  ruppert::MeshInput mesh;
  // The domain's exact area under the engine's default HoleRule::Nesting:
  // "# area-nesting: " where the file has one (the one file whose meaning
  // differs between the rules), else "# area: ".
  double area = 0.0;
  double triangleArea = 0.0; // "# area: " — under Triangle's meaning (HoleRule::Seeds)
  bool closed = true;  // "# closed: " — no means the convex hull is meshed
};

std::vector<std::string> dataFileNames();          // every Data/*.poly, sorted
DataInput loadDataInput(const std::string& name);  // name without directory

// The verifier's view of an input: its points and segments, plus the convex
// hull edges when the input has no closed loop (the hull is then the
// boundary of the domain, and its corners with segments are input angles).
meshcheck::Pslg verifierInput(const ruppert::MeshInput& input, bool addConvexHull);

// Verify `out` against `input` and the options' bounds; expectedArea NaN skips
// the area check. Triangles touching a vertex where segments meet below
// smallInputAngleDegrees are exempt from the angle bound (the verifier's rule).
meshcheck::Report verify(const ruppert::MeshOutput& out, const ruppert::MeshInput& input,
  const ruppert::MeshOptions& options, double expectedArea, bool addConvexHull = false,
  double smallInputAngleDegrees = 60.0);

// Triangles of `out` whose longest edge exceeds the size field at their
// centroid by more than the relative `tolerance` (MeshOptions::sizeField; the
// verifier does not know fields).
std::uint32_t trianglesLongerThanField(const ruppert::MeshOutput& out,
  const std::function<double(double x, double y)>& field, double tolerance);

// Triangles of `out` whose area exceeds the area field at their centroid by
// more than the relative `tolerance` (MeshOptions::areaField; a field <= 0
// or NaN there bounds nothing).
std::uint32_t trianglesLargerThanAreaField(const ruppert::MeshOutput& out,
  const std::function<double(double x, double y)>& field, double tolerance);

// A square [x0, x0 + side]^2 as four points and four segments appended to `input`.
void addSquare(ruppert::MeshInput& input, double x0, double y0, double side);

} // namespace testsupport
