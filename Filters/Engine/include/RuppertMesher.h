// RuppertMesher.h — the RuppertMesh engine's pipeline: generateMesh.
//
// The engine turns a planar straight-line graph (PSLG: points, segments, hole
// and region seeds) into a quality triangle mesh with Ruppert's Delaunay
// refinement algorithm (J. Ruppert, J. Algorithms 18:548-585, 1995):
//
//   1. validate and repair the input (merge coincident points, drop degenerate
//      and repeated segments, split segments at crossings and at points lying
//      on them);
//   2. build the Delaunay triangulation of the points, then insert the segments
//      as constraints (constrained Delaunay triangulation, CDT) or recover them
//      by splitting (the paper's conforming variant);
//   3. choose the domain (the interior of closed loops minus holes, the convex
//      hull, or the paper's bounding square) and delete everything else;
//   4. refine: split encroached subsegments, then split the worst skinny or
//      oversized triangle at its circumcenter unless that point would encroach
//      a subsegment, in which case split the subsegment instead.
//
// The library has no VTK dependency. Everything lives in flat arrays indexed
// by 32-bit integers. Errors in the input are reported by throwing
// ruppert::InputError with a one-line message naming the point or segment.
//
// This header is the pipeline; the types it takes and returns (MeshInput,
// MeshOptions, MeshOutput, the errors) are in MeshTypes.h, which it includes.
#pragma once

#include "MeshTypes.h"

namespace ruppert
{

// Mesh the PSLG. Deterministic: the same input and options give the same mesh
// bit for bit. Throws InputError (TooLarge among them) or Aborted.
MeshOutput generateMesh(const MeshInput& input, const MeshOptions& options);

} // namespace ruppert
