// MeshEstimate.h — how many triangles the size bounds ask for, known before
// refinement, and the refusal of a request that cannot fit in memory.
//
// Every output triangle meets every size bound, so none is larger than the
// bound allows: a triangle of area at most maxArea, or with its longest edge
// at most L (area at most that of the equilateral triangle of side L,
// sqrt(3)/4 L^2), or at most h(x) at its centroid. So the domain needs at
// least
//     area / maxArea,   area / (sqrt(3)/4 L^2),   integral of 1 / (sqrt(3)/4 h(x)^2)
// triangles — a hard lower bound, the "size-bound count". A real mesh has
// more: refinement splits a triangle once it is over the bound, so its
// triangles end between about half the bound and the bound, and the angle
// bound grades sizes near small features. The grading factors below scale the
// size-bound count to a fair estimate that stays on the low side: a request
// is refused only when even that does not fit.
//
// The count is taken on the carved triangulation (before refinement): its
// triangles cover the domain exactly, each with its region (region area
// bounds, RegionSeed::maxArea) and the size field sampled at its centroid.
#pragma once

#include "MeshTypes.h"
#include "QualityBounds.h"
#include "Triangulation.h"

#include <cstdint>
#include <string>

namespace ruppert
{

// Output triangles per size-bound triangle, measured (2026-12, this engine,
// off-centers and circumcenters, HoleRule::Seeds; letter-a, lake-like,
// real-italy-50m, square-with-holes, map-enclaves; 10^3 to 10^6 size-bound
// triangles; the size field growing linearly 10x across the input):
//   area bound:        1.50-1.58 at 0-31 degrees (1.52 typical), 1.63 at
//                      32, 1.60-1.97 at 33; more only where the input's
//                      features are finer than the bound (lake-like at
//                      10^3: 7.1);
//   edge bound, field: 2.19-2.25 at 0-30 degrees, 2.39-2.44 at 33.
// The factors are a little below the least of those, so that the estimate
// is low by 5-10% on the usual runs and by up to about 1.4x at 33 degrees,
// never above the count: a run is never refused because of the factor.
constexpr double kAreaBoundGrading = 1.4;
constexpr double kEdgeBoundGrading = 2.0;

// Peak bytes per output triangle of an engine run (the whole process's peak
// resident memory over the triangles): 59.8 at 62 M triangles (lake-like,
// 30 degrees, area 1e-6: 3.6 GB), 65 at 3.1 M, 56 per triangle added between
// 1.5 M and 3.1 M. MeshOptions::bytesPerTriangle overrides it for callers
// that copy the mesh into bigger structures.
constexpr double kEngineBytesPerTriangle = 60.0;

// refuseIfTooLarge does not ask the system what is available for a mesh
// needing less than this (64 MiB, about a million triangles).
constexpr double kAlwaysAffordableBytes = 64.0 * 1024.0 * 1024.0;

// Triangle slots are 32-bit half-edge indices / 3: no mesh beyond this.
constexpr double kMaxTriangles = 4294967295.0 / 3.0;

struct MeshEstimate
{
  // The size-bound count (see above): a lower bound on the output triangles;
  // 0 when no size bound applies.
  double sizeBoundTriangles = 0.0;
  // Each bound alone over the domain (where it is the smaller of the two,
  // region bounds count instead of maxArea).
  double areaBoundTriangles = 0.0;   // MeshOptions::maxArea
  double regionBoundTriangles = 0.0; // RegionSeed::maxArea
  double edgeBoundTriangles = 0.0;   // MeshOptions::maxEdgeLength
  double fieldTriangles = 0.0;       // MeshOptions::sizeField
  // Where MeshOptions::areaField (sampled at the triangles' centroids) is
  // the smallest area bound, it counts here instead of the two above.
  double areaFieldTriangles = 0.0;
  // The estimate of the output triangles: the size-bound count times the
  // grading factors, at least the triangles there are already, at most what
  // a Steiner point budget (maxSteinerPoints) allows.
  double triangles = 0.0;
  // The bound asking for the most ("the area bound", "the region area
  // bounds", "the edge bound", "the size field", "the area field"); empty
  // without size bounds.
  const char* bound = "";
};

// The estimate for `mesh` (carved, before refinement) under the size bounds
// of `bounds` (the triangulation's units; bounds.regions indexed by
// mesh.region; the angle bounds are not counted: the grading factors above
// stand for them), capped by a Steiner point budget
// (MeshOptions::maxSteinerPoints; < 0: none).
MeshEstimate estimateMesh(const Triangulation& mesh, const QualityBounds& bounds, std::int64_t maxSteinerPoints);

// The memory the machine has available, in bytes: MemAvailable of
// /proc/meminfo (Linux); 0 when it cannot be read.
std::uint64_t availableMemoryBytes();

// The limit MeshOptions::maxMemoryBytes means: itself when positive, the
// available memory when 0, none (0 returned) when negative or unknown.
std::uint64_t memoryLimitBytes(const MeshOptions& options);

// The bytes per triangle the check counts (MeshOptions::bytesPerTriangle, or
// the engine's own).
double bytesPerTriangle(const MeshOptions& options);

// "1.5 GB": bytes in powers of 1024 (kB, MB, GB, TB, PB), two digits.
std::string formatBytes(double bytes);

// Throws TooLarge, one line naming the estimate, when the estimated
// triangles need more memory than the limit, or more triangles than the
// 32-bit indices hold.
void refuseIfTooLarge(const MeshEstimate& estimate, const MeshOptions& options);

} // namespace ruppert
