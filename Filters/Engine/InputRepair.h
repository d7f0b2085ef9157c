// InputRepair.h — checking and cleaning a PSLG before it is triangulated.
//
// Checks: array shapes, finite coordinates, segment indices in range. Repairs:
// exactly coincident points are merged into one vertex; segments whose two
// ends became one vertex are dropped; a segment given twice (either
// direction) is kept once. Crossings and points lying inside segments are
// repaired later, during constraint insertion, where exact orientation tests
// find them without an all-pairs search.
#pragma once

#include "MeshTypes.h"

#include <cstdint>
#include <vector>

namespace ruppert
{

struct RepairedInput
{
  std::vector<double> points;                 // unique points, in order of first appearance
  std::vector<std::uint32_t> inputToUnique;   // input point -> unique point
  std::vector<std::uint32_t> segments;        // unique segments as point pairs
  std::vector<std::uint32_t> segmentInputId;  // the input segment each came from
  std::uint32_t mergedPoints = 0;
  std::uint32_t zeroLengthSegments = 0;
  std::uint32_t repeatedSegments = 0;
};

// Throws InputError with a one-line message naming the point or segment.
RepairedInput repairInput(const MeshInput& input);

} // namespace ruppert
