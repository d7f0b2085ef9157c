// Smoothing.h — moving free Steiner points after refinement, never at the
// cost of the minimum angle or the size bounds.
//
// Which vertices move: only VertexKind::TriangleSplit vertices (the Steiner
// points refinement put inside triangles) whose star is a closed ring of
// triangles with no constrained edge at the vertex. Input points, segment
// splits, segment crossings and box corners never move, and a triangle split
// that landed on a constrained edge (the edge-splitting fallback) or on the
// boundary is not free either, so every vertex on a segment keeps its
// coordinates bit for bit.
//
// Where to: six candidates, the full, half and quarter moves toward
//   * the optimal-Delaunay-triangulation (ODT) position of Chen & Xu
//     ("Optimal Delaunay triangulations", J. Comput. Math. 22, 2004) for
//     uniform density, the area-weighted mean of the circumcenters of the
//     star's triangles, x* = sum |T| c_T / sum |T| (it minimises the
//     interpolation error of |x|^2 over the star; the product |T| c_T is
//     evaluated relative to the vertex, where the 1/area of the circumcenter
//     cancels against |T|, so a thin triangle costs no accuracy);
//   * the centroid of the star's ring (Laplacian smoothing).
// Of the admissible candidates (below) the one whose star has the largest
// smallest angle is taken, if that beats the star as it is: a max-min angle
// move, which is what lifts the low tail of the distribution. Candidates are
// ranked by sin^2 of the smallest angle (no trigonometry; it orders angles
// like the angles themselves). Measured on the corpus (README "Smoothing"):
// ODT alone with only the minimum-angle test lowered the mean minimum angle
// at 20 degrees; the max-min choice with the sum test below raises it
// everywhere. A vertex is retried in a later sweep only if it or a
// neighbour moved (an unchanged star would fail again).
//
// When a move is kept (the guarantee): the topology never changes, so a move
// is tested on the vertex's star alone:
//   * every star triangle stays strictly counter-clockwise (the exact
//     orientation predicate): the vertex stays in the kernel of its link
//     polygon, so the mesh stays a valid triangulation of the same domain;
//   * the smallest angle over the star increases (ranked by sin^2; then
//     checked not to decrease in the atan2 degrees the statistics use), and
//     the sum over the star of its triangles' minimum angles does not
//     decrease, so neither does the mesh's mean minimum angle; no star
//     triangle at or above the angle bound (plus a 1e-6 degree margin, so an
//     independent check at the bound cannot disagree by rounding) drops below
//     it; angles are measured by one function before and after, so the
//     global minimum angle as measured cannot decrease and no triangle newly
//     fails the angle bound; likewise no star triangle at or below the
//     maximum angle bound (less the margin) rises above it, and none above
//     it gets worse;
//   * no star triangle grows beyond the area bound (global or its region's)
//     and no edge at the vertex grows beyond the edge-length bound (with a
//     1e-9 relative margin), unless it was already beyond it and shrinks.
// Moves are greedy and in vertex order (deterministic). Lawson flips could
// make the smoothed mesh Delaunay again but would change the topology (and
// the angle guarantee with it), so they are not done: the output is a valid
// quality triangulation that may not be exactly Delaunay (in conforming
// mode: the segments are still chains of mesh edges, but those edges may no
// longer be Delaunay edges).
#pragma once

#include "MeshTypes.h"
#include "QualityBounds.h"
#include "Triangulation.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace ruppert
{

// The bounds are the refinement's (QualityBounds.h); a move keeps them as the
// guarantee above says.
struct SmoothingSettings : QualityBounds
{
  int iterations = 0;
  // Asked after every sweep (fraction 1: refinement is done); false throws Aborted.
  const ProgressCallback* progress = nullptr;
};

struct SmoothingResult
{
  std::uint32_t freeVertices = 0;
  std::uint32_t movedVertices = 0; // distinct vertices moved at least once
  std::uint64_t moves = 0;
  std::uint32_t sweeps = 0;
};

// Smallest angle of triangle abc in degrees: atan2 of cross and dot at the
// corner opposite the shortest edge (accurate for tiny angles).
double triangleMinAngleDegrees(const double* a, const double* b, const double* c);

// The distribution of the live triangles' minimum angles.
AngleDistribution measureAngles(const Triangulation& mesh);

SmoothingResult smoothFreeVertices(Triangulation& mesh, const std::vector<VertexKind>& kinds,
  const SmoothingSettings& settings);

} // namespace ruppert
