// MeshingRun.h — one serial meshing run of generateMesh(), stage by stage
// (private to the engine). The stages are in RuppertMesher.cxx, the output's
// assembly (numbering, segment edges, triangles and angles, points) in
// MeshOutputAssembly.cxx.
#pragma once

#include "Constraints.h"
#include "Domain.h"
#include "InputRepair.h"
#include "Refinement.h"
#include "Triangulation.h"
#include "RuppertMesher.h"

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace ruppert
{

// One meshing run, stage by stage. Coordinates inside are scaled by a power
// of two (exact) so the largest is of order 1: the predicates' error bounds
// then hold for inputs at 1e-150 or 1e150, and unscaling gives the input
// coordinates back bit for bit.
class MeshingRun
{
public:
  MeshingRun(const MeshInput& input, const MeshOptions& options, MeshOutput& out)
    : input_(input)
    , options_(options)
    , out_(out)
    , stats_(out.stats)
    , constraints_(mesh_, kinds_)
  {
  }

  void repairAndScale();
  void triangulatePoints();
  void insertSegments();
  void keepInputTriangulation();
  void carveDomain();
  void refine();
  void smooth();
  // converged, and the warnings about refused splits and triangles left below
  // the bounds, from the refinement's final state.
  void reportWhatIsLeft(const Refiner& refiner);
  void writeOutput();
  // Triangles in the mesh so far (the output's once it is being written).
  std::size_t trianglesSoFar() const
  {
    return outputTriangles_ > 0 ? outputTriangles_ : mesh_.liveTriangleCount();
  }
  // Frees the triangulation (after memory ran out).
  void releaseMemory()
  {
    mesh_ = Triangulation();
    std::vector<VertexKind>().swap(kinds_);
    repaired_ = RepairedInput();
  }

private:
  void progress(double fraction, const char* phase) const
  {
    if (options_.progress && !options_.progress(fraction, phase))
    {
      throw Aborted(std::string("meshing aborted during ") + phase);
    }
  }
  // c * 2^scaleExponent_: one multiplication by the power of two (correctly
  // rounded, as ldexp is) where that power is a normal double, else ldexp.
  double scaled(double c) const { return scale_ > 0.0 ? c * scale_ : std::ldexp(c, scaleExponent_); }
  void constrainConvexHull();
  RefinementSettings refinementSettings();
  // writeOutput()'s steps, each releasing what it was the last to read:
  // the output numbers of the live triangles' vertices (in creation order)
  // and the input points' vertices; the edges on input segments; the
  // triangles, their regions and the angle statistics; the points and kinds.
  std::vector<std::uint32_t> numberOutputVertices(std::uint32_t& outputVertices);
  void writeSegmentEdges(const std::vector<std::uint32_t>& outputId);
  void writeTrianglesAndAngles(const std::vector<std::uint32_t>& outputId);
  void writePoints(const std::vector<std::uint32_t>& outputId, std::uint32_t outputVertices);

  const MeshInput& input_;
  const MeshOptions& options_;
  MeshOutput& out_;
  MeshStats& stats_;
  RepairedInput repaired_;
  int scaleExponent_ = 0;
  double unscale_ = 1.0;
  double scale_ = 1.0; // 2^scaleExponent_, 0 when that is not a normal double
  double center_[2] = { 0.0, 0.0 };
  double span_ = 0.0;
  // Vertices: 0-2 the enclosing triangle, then the box corners (box mode),
  // then the unique input points, then everything inserted later.
  Triangulation mesh_;
  std::vector<VertexKind> kinds_;
  std::uint32_t boxFirst_ = kNone;
  std::uint32_t inputFirst_ = 0;
  ConstraintInserter constraints_;
  DomainResult domain_;
  RefinementSettings refined_; // what refine() ran with (smooth() keeps its bounds)
  // A refinement that left triangles below the bounds, kept for smooth() to
  // check again after smoothing (null otherwise).
  std::unique_ptr<Refiner> unfinished_;
  bool refinedRan_ = false;
  std::size_t outputTriangles_ = 0; // set when writeOutput starts
};

} // namespace ruppert
