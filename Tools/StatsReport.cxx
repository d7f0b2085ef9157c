// StatsReport.cxx — see the header.
#include "StatsReport.h"

#include "ToolFailure.h"

#include "MeshOptionTable.h"
#include "MeshStatisticTable.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"

#include <nlohmann/json.hpp>

#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>

namespace ruppert_mesh
{

namespace
{

// Keys in the order they are added, so the file reads like the summary.
using Json = nlohmann::ordered_json;

vtkDataArray* statisticArray(vtkFieldData* fieldData, const char* name)
{
  vtkDataArray* array = fieldData ? fieldData->GetArray(name) : nullptr;
  if (!array || array->GetNumberOfTuples() < 1)
  {
    throw Failure{ std::string("internal error: the filter output has no ") + name + " array", kExitInput };
  }
  return array;
}

double statistic(vtkFieldData* fieldData, const char* name)
{
  return statisticArray(fieldData, name)->GetComponent(0, 0);
}

long long count(vtkFieldData* fieldData, const char* name)
{
  return static_cast<long long>(statistic(fieldData, name));
}

// A one-value string array of the filter (HoleRule: "nesting", "seeds";
// SteinerPlacement: "off-center", ...).
std::string fieldString(vtkFieldData* fieldData, const char* name)
{
  auto* array = vtkStringArray::SafeDownCast(fieldData ? fieldData->GetAbstractArray(name) : nullptr);
  if (!array || array->GetNumberOfValues() < 1)
  {
    throw Failure{ std::string("internal error: the filter output has no ") + name + " array", kExitInput };
  }
  return array->GetValue(0);
}

// Integer arrays as JSON integers, real ones as reals (the shortest form
// that reads back; NaN and infinities, which JSON lacks, as null).
Json number(vtkDataArray* array, vtkIdType tuple = 0)
{
  const double value = array->GetComponent(tuple, 0);
  if (array->GetDataType() != VTK_DOUBLE && array->GetDataType() != VTK_FLOAT)
  {
    return static_cast<long long>(value);
  }
  return value;
}

// Where the first refusals happened, in the input's coordinates (the
// filter lifts them onto the mesh plane in 3D), and why.
struct RefusalPlace
{
  double x, y, z;
  std::string cause;
};

std::vector<RefusalPlace> refusalPlaces(vtkFieldData* fieldData)
{
  vtkDataArray* places = fieldData->GetArray("FirstRefusals");
  auto* causes = vtkStringArray::SafeDownCast(fieldData->GetAbstractArray("FirstRefusalCauses"));
  if (!places || !causes || places->GetNumberOfComponents() != 3 ||
    places->GetNumberOfTuples() != causes->GetNumberOfValues())
  {
    throw Failure{ "internal error: the filter output has no FirstRefusals and FirstRefusalCauses arrays",
      kExitInput };
  }
  std::vector<RefusalPlace> list;
  for (vtkIdType i = 0; i < places->GetNumberOfTuples(); ++i)
  {
    double p[3];
    places->GetTuple(i, p);
    list.push_back({ p[0], p[1], p[2], causes->GetValue(i) });
  }
  return list;
}

// What was asked for, under MeshOptionTable.h's keys (the table's options
// the tool has), then the tool's own size_field.
Json optionsJson(const Options& options)
{
  namespace option = ruppert::option;
  Json json;
  json[option::MinAngle.key] = options.minAngle;
  json[option::MaxAngle.key] = options.maxAngle;
  json[option::MaxArea.key] = options.maxArea;
  json[option::MaxEdge.key] = options.maxEdge;
  json[option::MaxSteiner.key] = options.maxSteiner;
  json[option::Domain.key] = domainName(options.domain);
  json[option::HoleRule.key] = holesName(options.holes);
  json[option::Conforming.key] = options.conforming;
  json[option::Placement.key] = placementName(options.placement);
  json[option::Relocate.key] = options.relocate;
  json[option::Coarsen.key] = options.coarsen;
  json[option::Refine.key] = options.refine;
  json[option::Smooth.key] = options.smooth;
  json[option::SegmentSplitting.key] = segmentSplittingName(options.segmentSplitting);
  json[option::Threads.key] = options.threads;
  json[option::MaxMemory.key] = options.maxMemory;
  json[option::Quadratic.key] = options.quadratic;
  json[option::SizeArray.key] = options.sizeArray;
  json[option::Trace.key] = options.traceFile;
  json[option::MeshInput.key] = meshInputName(options.meshInput);
  json[option::RegionArray.key] = options.regionArray;
  json[option::AreaArray.key] = options.areaArray;
  // --circumcenters is OffCenters off: true unless Ruppert's plain
  // circumcenters were asked for.
  json[option::OffCenters.key] = options.placement != vtkRuppertMeshFilter::CIRCUMCENTER;
  json["size_field"] = options.sizeField;
  return json;
}

// The place in `json` a statistic's path names ("smoothing.before.min_angle"),
// made as needed.
Json& at(Json& json, const std::string& path)
{
  Json* node = &json;
  std::size_t start = 0;
  for (std::size_t dot = path.find('.'); dot != std::string::npos; dot = path.find('.', start))
  {
    node = &(*node)[path.substr(start, dot - start)];
    start = dot + 1;
  }
  return (*node)[path.substr(start)];
}

// One statistic of the table, read back from the filter's field data.
Json statisticJson(vtkFieldData* fieldData, const ruppert::StatisticSpec& spec)
{
  switch (spec.kind)
  {
    case ruppert::StatisticKind::Text:
      return fieldString(fieldData, spec.vtkArray);
    case ruppert::StatisticKind::Flag:
      return statisticArray(fieldData, spec.vtkArray)->GetComponent(0, 0) != 0.0;
    case ruppert::StatisticKind::Histogram:
    {
      Json bins = Json::array();
      vtkDataArray* array = statisticArray(fieldData, spec.vtkArray);
      for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
      {
        bins.push_back(number(array, i));
      }
      return bins;
    }
    case ruppert::StatisticKind::Places:
    {
      Json places = Json::array();
      for (const RefusalPlace& place : refusalPlaces(fieldData))
      {
        places.push_back(Json{ { "x", place.x }, { "y", place.y }, { "z", place.z }, { "cause", place.cause } });
      }
      return places;
    }
    default:
      return number(statisticArray(fieldData, spec.vtkArray));
  }
}

// "(x, y)", or "(x, y, z)" for an input off the plane z = 0.
std::string placeText(const RefusalPlace& place)
{
  std::ostringstream text;
  text << "(" << place.x << ", " << place.y;
  if (place.z != 0.0)
  {
    text << ", " << place.z;
  }
  text << ")";
  return text.str();
}

// The statistics the summary sentence names, by their MeshStatisticTable.h
// keys: each key's field data array is the table's, not spelled here.
struct SummaryStatistics
{
  vtkFieldData* fieldData;

  static const char* arrayOf(const char* key)
  {
    for (const ruppert::StatisticSpec& spec : ruppert::statisticTable())
    {
      if (std::strcmp(spec.key, key) == 0)
      {
        return spec.vtkArray;
      }
    }
    throw Failure{ std::string("internal error: no statistic ") + key + " in MeshStatisticTable.h", kExitInput };
  }
  double real(const char* key) const { return statistic(this->fieldData, arrayOf(key)); }
  long long count(const char* key) const { return ruppert_mesh::count(this->fieldData, arrayOf(key)); }
  std::string text(const char* key) const { return fieldString(this->fieldData, arrayOf(key)); }
  bool has(const char* key) const { return this->fieldData->GetArray(arrayOf(key)) != nullptr; }
};

// "; 3 splits refused (2 resolution limit, 1 thin fan; first at (x, y))",
// empty when refinement refused nothing.
std::string refusalsText(const SummaryStatistics& stats)
{
  const long long resolution = stats.count("refused_at_resolution_limit");
  const long long thinFan = stats.count("refused_thin_fan");
  const long long rounding = stats.count("refused_boundary_rounding");
  const long long total = resolution + thinFan + rounding;
  if (total == 0)
  {
    return std::string();
  }
  std::string causes;
  for (const auto& [n, cause] : { std::pair<long long, const char*>{ resolution, "resolution limit" },
         { thinFan, "thin fan" }, { rounding, "boundary rounding" } })
  {
    if (n > 0)
    {
      causes += (causes.empty() ? "" : ", ") + std::to_string(n) + " " + cause;
    }
  }
  const std::vector<RefusalPlace> places = refusalPlaces(stats.fieldData);
  if (!places.empty())
  {
    causes += "; first at " + placeText(places.front());
  }
  return "; " + std::to_string(total) + (total == 1 ? " split" : " splits") + " refused (" + causes + ")";
}

} // namespace

void writeStatsJson(const Options& options, vtkUnstructuredGrid* mesh, const std::vector<std::string>& warnings)
{
  vtkFieldData* fieldData = mesh->GetFieldData();
  Json json;
  json["input"] = options.input;
  json["output"] = options.output;
  // Every statistic of MeshStatisticTable.h, under its key; the smoothing
  // ones when smoothing ran.
  const bool smoothed = fieldData->GetArray("SmoothingSweeps") != nullptr;
  for (const ruppert::StatisticSpec& spec : ruppert::statisticTable())
  {
    if (!spec.onlyWithSmoothing || smoothed)
    {
      at(json, spec.key) = statisticJson(fieldData, spec);
    }
  }
  json["options"] = optionsJson(options);
  json["warnings"] = warnings;

  std::ofstream file(options.statsFile);
  // Bytes that are not UTF-8 (a file name in Latin-1) become U+FFFD rather
  // than an exception.
  file << json.dump(2, ' ', false, Json::error_handler_t::replace) << "\n";
  file.close();
  if (!file)
  {
    throw Failure{ "--stats: cannot write " + options.statsFile, kExitInput };
  }
}

void printSummary(const Options& options, vtkUnstructuredGrid* mesh)
{
  const SummaryStatistics stats{ mesh->GetFieldData() };
  const char* triangleSplits = options.placement == vtkRuppertMeshFilter::CIRCUMCENTER
    ? " at circumcenters, "
    : (options.placement == vtkRuppertMeshFilter::LOCALLY_OPTIMAL ? " in triangles (locally optimal points), "
                                                                   : " in triangles (off-centers or circumcenters), ");
  std::ostringstream text;
  text << options.input << ": " << stats.count("input_vertices") << " vertices and "
       << stats.count("input_segments") << " segments meshed into " << stats.count("triangles") << " triangles on "
       << stats.count("output_vertices") << " vertices (" << stats.count("steiner_points")
       << " Steiner points: " << stats.count("segment_split_vertices") << " on segments, "
       << stats.count("triangle_split_vertices") << triangleSplits << stats.count("intersection_vertices")
       << " at segment crossings";
  if (stats.count("removed_steiner_points") > 0)
  {
    text << "; " << stats.count("removed_steiner_points") << " more merged away by coarsening";
  }
  text << "). ";
  text.setf(std::ios::fixed);
  text.precision(2);
  const double maxAngleBound = stats.real("max_angle_bound");
  text << "Angles from " << stats.real("min_angle") << " to " << stats.real("max_angle") << " degrees (bound "
       << options.minAngle;
  if (maxAngleBound > 0.0)
  {
    text << ", at most " << maxAngleBound;
  }
  text << ")";
  if (stats.count("triangles_below_bound_at_small_input_angles") > 0)
  {
    text << ", " << stats.count("triangles_below_bound_at_small_input_angles")
         << " triangles below it at small input angles";
  }
  if (stats.count("triangles_above_max_angle_at_input_angles") > 0)
  {
    // Input corners above the bound are split: what a converged run leaves
    // above it is skinny at a small input angle; an unconverged run's, anywhere.
    text << ", " << stats.count("triangles_above_max_angle_at_input_angles") << " above " << maxAngleBound
         << (stats.count("converged") ? " at small input angles" : "");
  }
  {
    std::ostringstream places; // default stream format for the coordinates
    places << refusalsText(stats);
    text << places.str();
  }
  const bool budgetReached = options.maxSteiner >= 0 && stats.count("steiner_points") >= options.maxSteiner;
  text << "; "
       << (stats.count("converged")
              ? "converged"
              : (budgetReached ? "stopped at the Steiner point budget" : "did not converge (see the warnings)"));
  text.precision(3);
  text << " in " << stats.real("seconds") << " s. ";
  if (stats.has("smoothing.sweeps"))
  {
    text.precision(2);
    text << "Smoothing (" << stats.count("smoothing.sweeps") << " sweeps) moved "
         << stats.count("smoothing.moved_vertices") << " of " << stats.count("smoothing.free_vertices")
         << " free vertices: min angle "
         << stats.real("smoothing.before.min_angle") << " -> " << stats.real("smoothing.after.min_angle")
         << ", mean min angle " << stats.real("smoothing.before.mean_min_angle") << " -> "
         << stats.real("smoothing.after.mean_min_angle") << ". ";
  }
  text << "Input repair: " << stats.count("merged_duplicate_points") << " duplicate points merged, "
       << stats.count("dropped_zero_length_segments") << " zero-length and "
       << stats.count("dropped_repeated_segments") << " repeated segments dropped, "
       << stats.count("segment_intersections") << " crossings and " << stats.count("points_splitting_segments")
       << " points on segments split. Domain: " << stats.count("closed_loop_faces") << " closed-loop faces, "
       << stats.count("holes_from_nesting") << " holes from nesting, " << stats.count("holes_from_seeds")
       << " from hole points (hole rule: " << stats.text("hole_rule") << "). Written to " << options.output;
  if (options.quadratic)
  {
    text << " as quadratic triangles on " << mesh->GetNumberOfPoints() << " nodes ("
         << mesh->GetNumberOfPoints() - stats.count("output_vertices") << " at edge midpoints)";
  }
  text << ".";
  std::cout << text.str() << std::endl;
}

} // namespace ruppert_mesh
