// MeshStatisticTable.h — the one table of what a mesh run reports, for every
// face.
//
// MeshStats is what the engine counts. Each face reports it under its own
// names: the tool's --stats JSON key, the filter's field data array, the
// Python stats dict key (the JSON key, nested the same way). The rows below
// say, once, what each statistic is called everywhere and how to read it from
// a run; the tool, the filter, the binding and the Python adapters iterate
// them, and Testing/Contract checks that every face reports every row.
//
// Keys are paths: "smoothing.before.min_angle" is json["smoothing"]["before"]
// ["min_angle"] in the tool's file and stats["smoothing"]["before"]
// ["min_angle"] in Python.
#pragma once

#include <cstddef>
#include <cstdint>

namespace ruppert
{

struct MeshStats;
struct MeshOptions;

enum class StatisticKind : std::uint8_t
{
  Count,     // a whole number (field data: vtkIdTypeArray)
  Real,      // a double (vtkDoubleArray)
  Flag,      // true or false (vtkIntArray, 0 or 1)
  Text,      // a name (vtkStringArray)
  Histogram, // triangles per 5-degree bin of their smallest angle (vtkIdTypeArray, one tuple a bin)
  Places,    // the first refusals: x, y (z in 3D) and a cause each (FirstRefusals + FirstRefusalCauses)
};

// "count", "real", "flag", "text", "histogram", "places": the kind as
// --describe and ruppertmesh.STATISTICS name it.
const char* toString(StatisticKind kind);

// One statistic's value (of the member its kind says).
struct StatisticValue
{
  double number = 0.0;                   // Count, Real, Flag
  const char* text = "";                 // Text
  const std::uint32_t* bins = nullptr;   // Histogram
  std::size_t binCount = 0;              // Histogram
};

struct StatisticSpec
{
  const char* key;      // the --stats JSON / Python path
  const char* vtkArray; // the filter's field data array
  StatisticKind kind;
  // Reported only when smoothing ran (MeshStats::smoothingSweeps > 0).
  bool onlyWithSmoothing;
  const char* meaning;
  // The value from a run's statistics and the options it was given (the
  // placement and maximum angle bound applied are options, reported as
  // statistics because OffCenters and the bound's "off" values change them).
  StatisticValue (*read)(const MeshStats& stats, const MeshOptions& options);
};

struct StatisticTable
{
  const StatisticSpec* rows;
  std::size_t count;
  const StatisticSpec* begin() const { return rows; }
  const StatisticSpec* end() const { return rows + count; }
};

// Every statistic, in the order the tool's summary and file read.
StatisticTable statisticTable();

// The names of VertexKind values, by value ("input", "segment-split", ...):
// the Python VERTEX_KINDS and the documentation of the filter's VertexKind.
struct NameList
{
  const char* const* names;
  std::size_t count;
  const char* const* begin() const { return names; }
  const char* const* end() const { return names + count; }
};
NameList vertexKindNames();

} // namespace ruppert
