// TrianglePolyFile.h — reading Shewchuk's Triangle .poly and .node files.
//
// The format (as documented with Triangle): a .node file is
//   <#vertices> <dimension = 2> <#attributes> <#boundary markers (0 or 1)>
//   <vertex id> <x> <y> [attributes] [boundary marker]       (one line each)
// and a .poly file is a node section (whose vertex count may be 0, meaning the
// vertices are in the .node file of the same name), followed by
//   <#segments> <#boundary markers (0 or 1)>
//   <segment id> <endpoint> <endpoint> [boundary marker]
//   <#holes>
//   <hole id> <x> <y>
//   [<#regions>
//    <region id> <x> <y> <attribute> <maximum area>]
// Vertex ids may start at 0 or 1 (decided by the first vertex id); `#` starts
// a comment that runs to the end of the line; blank lines are ignored.
//
// Malformed files raise ruppert::InputError with "<file>:<line>: <reason>".
// Counts are never trusted for allocation: storage grows with what is read.
#pragma once

#include "MeshTypes.h"

#include <cstdint>
#include <string>
#include <vector>

namespace ruppert
{

struct PolyFile
{
  MeshInput mesh;                             // points, segments (0-based), holes, regions
  std::vector<std::int64_t> vertexIds;        // id of each vertex as written in the file
  std::uint32_t vertexAttributeCount = 0;
  std::vector<double> vertexAttributes;       // vertexAttributeCount per vertex
  bool hasVertexMarkers = false;
  std::vector<std::int32_t> vertexMarkers;    // one per vertex when hasVertexMarkers
  bool hasSegmentMarkers = false;
  std::vector<std::int32_t> segmentMarkers;   // one per segment when hasSegmentMarkers
  int firstIndex = 0;                         // 0 or 1: how the file numbered its vertices
};

// Parse from text. `name` is used in error messages (a file name).
PolyFile parsePolyText(const std::string& text, const std::string& name, bool isNodeFile = false);

// Read a .poly or .node file from disk (decided by the extension). A .poly
// file with zero vertices takes them from the .node file next to it.
PolyFile readPolyFile(const std::string& path);

// Write a .poly file (0-based) with the points, segments, holes and regions of `input`.
void writePolyFile(const std::string& path, const MeshInput& input);

} // namespace ruppert
