// Binding.cxx — the module ruppertmesh._core: the engine (RuppertMesher.h)
// for numpy.
//
// Deliberately thin (triangulate's dictionary is TriangleBinding.cxx's;
// NumpyArrays.h has the array types). The Python side (ruppertmesh/_engine.py) checks the
// arrays (shapes, finite coordinates, index ranges) and hands them over as
// C-contiguous float64 and uint32 arrays, which nanobind passes here without
// a copy. The mesh comes back as numpy arrays that own the engine's vectors
// (moved to the heap, freed by a capsule when numpy lets go of them), so
// nothing is copied on the way out either.
//
// The GIL is released while the engine runs, so other Python threads go on
// (and several meshes can be made at once from a thread pool). The engine's
// progress callback takes the GIL back briefly to look for a pending signal:
// Ctrl-C aborts the run and raises KeyboardInterrupt.
#include "NumpyArrays.h"

#include "MeshOptionTable.h"
#include "MeshStatisticTable.h"
#include "RuppertMesher.h"
#include "TrianglePolyFile.h"
#include "TriangleValueLookup.h"

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/vector.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace nb = nanobind;

namespace
{

using ruppert::python::PairArray;
using ruppert::python::PointArray;
using ruppert::python::RegionArray;
using ruppert::python::TripleArray;
using ruppert::python::ValueArray;
using ruppert::python::toNumpy;

template <typename Array>
auto flatten(const Array& array, std::size_t width)
{
  using Value = std::remove_const_t<typename Array::Scalar>;
  const Value* data = array.data();
  return std::vector<Value>(data, data + array.shape(0) * width);
}

// The value of the choice of `spec` named `name` (MeshOptionTable.h; old
// spellings accepted), or a ValueError in the table's words.
int choiceValue(const ruppert::OptionSpec& spec, const std::string& name)
{
  if (const ruppert::OptionChoice* choice = ruppert::option::choiceNamed(spec, name.c_str()))
  {
    return choice->value;
  }
  std::string names;
  for (const ruppert::OptionChoice& choice : spec)
  {
    names += (names.empty() ? "'" : ", '") + std::string(choice.name) + "'";
  }
  throw nb::value_error((std::string(spec.key) + " must be one of " + names + ", got '" + name + "'").c_str());
}

// The table's choice values are the filter's enumerations; the engine's
// differ only for the hole rule (auto is nesting here: arrays carry no
// file format).
//
// 'region-seeds-only' (HoleRule::RegionSeedsOnly: only the faces holding a
// region seed are meshed) is deliberately NOT an option of the table and no
// face offers it: it is private to ruppertmesh's refinement of a given mesh
// (triangulate 'r', ruppertmesh.refine), which hands the engine the mesh's
// constraint edges as segments and one region seed per connected set of its
// triangles (ruppertmesh/_refine.py). Its name is the engine's
// toString(HoleRule::RegionSeedsOnly), which the module exports as
// REGION_SEEDS_ONLY_HOLE_RULE for _engine.py.
ruppert::HoleRule holeRuleNamed(const std::string& name)
{
  if (name == ruppert::toString(ruppert::HoleRule::RegionSeedsOnly))
  {
    return ruppert::HoleRule::RegionSeedsOnly;
  }
  const int seeds = ruppert::option::choiceNamed(ruppert::option::HoleRule, "seeds")->value;
  return choiceValue(ruppert::option::HoleRule, name) == seeds ? ruppert::HoleRule::Seeds : ruppert::HoleRule::Nesting;
}

// One statistic's value as Python has it.
nb::object statisticObject(const ruppert::StatisticSpec& spec, const ruppert::MeshStats& stats,
  const ruppert::MeshOptions& options)
{
  const ruppert::StatisticValue value = spec.read(stats, options);
  switch (spec.kind)
  {
    case ruppert::StatisticKind::Count:
      return nb::int_(static_cast<long long>(value.number));
    case ruppert::StatisticKind::Real:
      return nb::float_(value.number);
    case ruppert::StatisticKind::Flag:
      return nb::bool_(value.number != 0.0);
    case ruppert::StatisticKind::Text:
      return nb::str(value.text);
    case ruppert::StatisticKind::Histogram:
      return nb::cast(std::vector<std::uint32_t>(value.bins, value.bins + value.binCount));
    case ruppert::StatisticKind::Places:
    {
      nb::list places;
      for (const ruppert::Refusal& r : stats.firstRefusals)
      {
        places.append(nb::make_tuple(r.x, r.y, std::string(ruppert::toString(r.cause))));
      }
      return places;
    }
  }
  return nb::none();
}

// MeshStats as a dict: every row of MeshStatisticTable.h under its key, a
// path like "smoothing.before.min_angle" as nested dicts (the keys and
// nesting of ruppert-mesh's --stats JSON).
nb::dict statsDict(const ruppert::MeshStats& stats, const ruppert::MeshOptions& options)
{
  nb::dict out;
  for (const ruppert::StatisticSpec& spec : ruppert::statisticTable())
  {
    if (spec.onlyWithSmoothing && stats.smoothingSweeps == 0)
    {
      continue;
    }
    nb::dict node = out;
    std::string path = spec.key;
    for (std::size_t dot = path.find('.'); dot != std::string::npos; dot = path.find('.'))
    {
      const nb::str part(path.substr(0, dot).c_str());
      if (!node.contains(part))
      {
        node[part] = nb::dict();
      }
      node = nb::borrow<nb::dict>(node[part]);
      path = path.substr(dot + 1);
    }
    node[path.c_str()] = statisticObject(spec, stats, options);
  }
  return out;
}

// MeshOptionTable.h as a list of dicts (the keys of ruppert-mesh --describe).
nb::list optionTable()
{
  nb::list rows;
  for (const ruppert::OptionSpec* spec : ruppert::option::kAll)
  {
    nb::dict row;
    row["key"] = spec->key;
    row["kind"] = ruppert::toString(spec->kind);
    row["default"] = spec->defaultValue;
    row["minimum"] = spec->minimum;
    row["maximum"] = spec->maximum;
    row["tool_flags"] = spec->toolFlags;
    row["vtk_property"] = spec->vtkProperty;
    row["triangle_switch"] = spec->triangleSwitch;
    nb::list choices;
    for (const ruppert::OptionChoice& choice : *spec)
    {
      nb::dict c;
      c["name"] = choice.name;
      c["label"] = choice.label;
      c["value"] = choice.value;
      c["alias"] = choice.alias;
      choices.append(c);
    }
    row["choices"] = choices;
    row["meaning"] = spec->meaning;
    rows.append(row);
  }
  return rows;
}

// MeshStatisticTable.h as a list of dicts.
nb::list statisticTable()
{
  nb::list rows;
  for (const ruppert::StatisticSpec& spec : ruppert::statisticTable())
  {
    nb::dict row;
    row["key"] = spec.key;
    row["vtk_array"] = spec.vtkArray;
    row["kind"] = ruppert::toString(spec.kind);
    row["only_with_smoothing"] = spec.onlyWithSmoothing;
    row["meaning"] = spec.meaning;
    rows.append(row);
  }
  return rows;
}

std::vector<std::string> vertexKinds()
{
  std::vector<std::string> names;
  for (const char* name : ruppert::vertexKindNames())
  {
    names.emplace_back(name);
  }
  return names;
}

// generate_mesh's dict: the engine's vectors handed to numpy without copies.
nb::dict meshDict(ruppert::MeshOutput& mesh, const ruppert::MeshOptions& options, bool withStats)
{
  const std::size_t vertexCount = mesh.points.size() / 2;
  const std::size_t triangleCount = mesh.triangles.size() / 3;
  const std::size_t edgeCount = mesh.segmentEdges.size() / 2;
  const std::size_t inputCount = mesh.inputPointToVertex.size();
  std::vector<std::uint8_t> kinds(mesh.vertexKinds.size());
  for (std::size_t v = 0; v < kinds.size(); ++v)
  {
    kinds[v] = static_cast<std::uint8_t>(mesh.vertexKinds[v]);
  }
  mesh.triangleRegion.resize(triangleCount, 0.0);

  nb::dict out;
  out["points"] = toNumpy(std::move(mesh.points), { vertexCount, 2 });
  out["triangles"] = toNumpy(std::move(mesh.triangles), { triangleCount, 3 });
  out["vertex_kinds"] = toNumpy(std::move(kinds), { vertexCount });
  out["region"] = toNumpy(std::move(mesh.triangleRegion), { triangleCount });
  out["segment_edges"] = toNumpy(std::move(mesh.segmentEdges), { edgeCount, 2 });
  out["segment_edge_input"] = toNumpy(std::move(mesh.segmentEdgeInputSegment), { edgeCount });
  out["input_point_to_vertex"] = toNumpy(std::move(mesh.inputPointToVertex), { inputCount });
  out["warnings"] = mesh.warnings;
  out["stats"] = withStats ? nb::object(statsDict(mesh.stats, options)) : nb::none();
  out["input_triangulation"] = nb::none();
  if (!mesh.inputTriangulation.inputPoint.empty()) // asked for, and a serial run made it
  {
    ruppert::MeshOutput::InputTriangulation& kept = mesh.inputTriangulation;
    const std::size_t keptVertices = kept.inputPoint.size(), keptTriangles = kept.triangles.size() / 3;
    out["input_triangulation"] = nb::make_tuple(toNumpy(std::move(kept.points), { keptVertices, 2 }),
      toNumpy(std::move(kept.triangles), { keptTriangles, 3 }), toNumpy(std::move(kept.inputPoint), { keptVertices }));
  }
  return out;
}

nb::dict generateMesh(const PointArray& points, const PairArray& segments, const PointArray& holes,
  const RegionArray& regions, double minAngle, double maxArea, double maxEdge, std::int64_t maxSteiner,
  const std::string& domain, const std::string& holeRule, bool conforming, const std::string& placement,
  bool refine, int smooth, const std::string& segmentSplitting, int threads, std::int64_t maxMemory,
  double maxAngle, bool relocate, bool coarsen, const PointArray& areaPoints, const TripleArray& areaTriangles,
  const ValueArray& areaBounds, bool withStats, bool inputTriangulation)
{
  ruppert::MeshInput input;
  input.points = flatten(points, 2);
  input.segments = flatten(segments, 2);
  input.holes = flatten(holes, 2);
  const double* region = regions.data();
  for (std::size_t i = 0; i < regions.shape(0); ++i, region += 4)
  {
    input.regions.push_back({ region[0], region[1], region[2], region[3] });
  }

  ruppert::MeshOptions options;
  options.minAngleDegrees = minAngle;
  options.maxArea = maxArea;
  options.maxEdgeLength = maxEdge;
  options.maxSteinerPoints = maxSteiner;
  options.domain = static_cast<ruppert::DomainMode>(choiceValue(ruppert::option::Domain, domain));
  options.holes = holeRuleNamed(holeRule);
  options.segmentMode = conforming ? ruppert::SegmentMode::Conforming : ruppert::SegmentMode::Constrained;
  options.placement = static_cast<ruppert::SteinerPlacement>(choiceValue(ruppert::option::Placement, placement));
  options.relocateSteinerPoints = relocate;
  options.coarsen = coarsen;
  options.refine = refine;
  options.smoothingIterations = smooth;
  options.splitting =
    static_cast<ruppert::SegmentSplitting>(choiceValue(ruppert::option::SegmentSplitting, segmentSplitting));
  options.threads = threads;
  options.maxMemoryBytes = maxMemory;
  options.maxAngleDegrees = maxAngle;
  options.keepInputTriangulation = inputTriangulation;
  // Per-triangle area bounds of a mesh (Triangle's -ra): the area field is
  // the bound of the triangle of (areaPoints, areaTriangles) holding the
  // point (TriangleValueLookup.h). Built here, queried by the engine's threads without the GIL.
  std::unique_ptr<ruppert::TriangleValueLookup> areaLookup;
  if (areaTriangles.shape(0) > 0)
  {
    if (areaBounds.shape(0) != areaTriangles.shape(0))
    {
      throw nb::value_error("area_bounds: expected one bound per area triangle");
    }
    const std::uint32_t* corner = areaTriangles.data();
    for (std::size_t i = 0; i < 3 * areaTriangles.shape(0); ++i)
    {
      if (corner[i] >= areaPoints.shape(0))
      {
        throw nb::value_error("area_triangles: a vertex index is out of range");
      }
    }
    areaLookup = std::make_unique<ruppert::TriangleValueLookup>(areaPoints.data(), areaPoints.shape(0),
      areaTriangles.data(), areaTriangles.shape(0), areaBounds.data());
    const ruppert::TriangleValueLookup* lookup = areaLookup.get();
    options.areaField = [lookup](double x, double y) { return (*lookup)(x, y); };
  }
  // Called from this thread while the GIL is released: take it back just
  // long enough to run the signal handlers (Ctrl-C sets KeyboardInterrupt).
  options.progress = [](double, const char*) {
    nb::gil_scoped_acquire acquire;
    return PyErr_CheckSignals() == 0;
  };

  ruppert::MeshOutput mesh;
  std::string inputError;
  bool aborted = false;
  {
    nb::gil_scoped_release release;
    try
    {
      mesh = ruppert::generateMesh(input, options);
    }
    catch (const ruppert::InputError& error) // TooLarge among them
    {
      inputError = error.what();
    }
    catch (const ruppert::Aborted&)
    {
      aborted = true;
    }
  }
  if (aborted)
  {
    if (PyErr_Occurred())
      throw nb::python_error(); // the KeyboardInterrupt the handler raised
    throw std::runtime_error("meshing was aborted");
  }
  if (!inputError.empty())
  {
    throw nb::value_error(inputError.c_str());
  }

  return meshDict(mesh, options, withStats);
}

// For each query point, the triangle of (points, triangles) holding it and
// its barycentric coordinates there (TriangleValueLookup::locate: the first
// of its grid cell's triangles holding it, else the one it is least outside of).
std::tuple<nb::ndarray<nb::numpy, std::int64_t>, nb::ndarray<nb::numpy, double>> locate(
  const PointArray& points, const TripleArray& triangles, const PointArray& queries)
{
  for (std::size_t i = 0; i < 3 * triangles.shape(0); ++i)
  {
    if (triangles.data()[i] >= points.shape(0))
    {
      throw nb::value_error("locate: a vertex index is out of range");
    }
  }
  const std::size_t queryCount = queries.shape(0);
  std::vector<std::int64_t> triangle(queryCount, -1);
  std::vector<double> barycentric(3 * queryCount, 0.0);
  {
    nb::gil_scoped_release release;
    const ruppert::TriangleValueLookup lookup(points.data(), points.shape(0), triangles.data(),
      triangles.shape(0), nullptr);
    for (std::size_t q = 0; q < queryCount; ++q)
    {
      const ruppert::TriangleValueLookup::Location at = lookup.locate(queries.data()[2 * q], queries.data()[2 * q + 1]);
      triangle[q] = at.triangle;
      if (at.triangle >= 0)
      {
        std::copy(at.weights, at.weights + 3, &barycentric[3 * q]);
      }
    }
  }
  return { toNumpy(std::move(triangle), { queryCount }), toNumpy(std::move(barycentric), { queryCount, 3 }) };
}

// A Triangle .poly or .node file (TrianglePolyFile.h) as a dict of arrays in
// the `triangle` package's keys, vertices numbered from 0.
nb::dict readPoly(const std::string& path)
{
  ruppert::PolyFile file;
  std::string inputError;
  {
    nb::gil_scoped_release release;
    try
    {
      file = ruppert::readPolyFile(path);
    }
    catch (const ruppert::InputError& error)
    {
      inputError = error.what();
    }
  }
  if (!inputError.empty())
  {
    throw nb::value_error(inputError.c_str());
  }
  const std::size_t vertexCount = file.mesh.points.size() / 2;
  const std::size_t segmentCount = file.mesh.segments.size() / 2;
  nb::dict out;
  out["vertices"] = toNumpy(std::move(file.mesh.points), { vertexCount, 2 });
  if (file.vertexAttributeCount > 0)
  {
    out["vertex_attributes"] = toNumpy(std::move(file.vertexAttributes), { vertexCount, file.vertexAttributeCount });
  }
  if (file.hasVertexMarkers)
  {
    out["vertex_markers"] = toNumpy(std::move(file.vertexMarkers), { vertexCount, 1 });
  }
  if (segmentCount > 0)
  {
    out["segments"] = toNumpy(std::move(file.mesh.segments), { segmentCount, 2 });
    if (file.hasSegmentMarkers)
    {
      out["segment_markers"] = toNumpy(std::move(file.segmentMarkers), { segmentCount, 1 });
    }
  }
  if (!file.mesh.holes.empty())
  {
    const std::size_t holeCount = file.mesh.holes.size() / 2;
    out["holes"] = toNumpy(std::move(file.mesh.holes), { holeCount, 2 });
  }
  if (!file.mesh.regions.empty())
  {
    std::vector<double> rows;
    for (const ruppert::RegionSeed& seed : file.mesh.regions)
    {
      rows.insert(rows.end(), { seed.x, seed.y, seed.attribute, seed.maxArea });
    }
    out["regions"] = toNumpy(std::move(rows), { file.mesh.regions.size(), 4 });
  }
  return out;
}

} // namespace

NB_MODULE(_core, m)
{
  m.doc() = "RuppertMesh's engine (Filters/Engine/RuppertMesher.h) for numpy; use ruppertmesh, not this module";
  m.def("generate_mesh", &generateMesh, nb::arg("points"), nb::arg("segments"), nb::arg("holes"),
    nb::arg("regions"), nb::arg("min_angle"), nb::arg("max_area"), nb::arg("max_edge"),
    nb::arg("max_steiner"), nb::arg("domain"), nb::arg("hole_rule"), nb::arg("conforming"),
    nb::arg("placement"), nb::arg("refine"), nb::arg("smooth"), nb::arg("segment_splitting"),
    nb::arg("threads"), nb::arg("max_memory"), nb::arg("max_angle"), nb::arg("relocate"),
    nb::arg("coarsen"), nb::arg("area_points"), nb::arg("area_triangles"), nb::arg("area_bounds"),
    nb::arg("stats") = true,
    nb::arg("input_triangulation") = false,
    "Mesh a PSLG; a dict of arrays (points, triangles, vertex_kinds, region, segment_edges, "
    "segment_edge_input, input_point_to_vertex), warnings, stats (None when stats is False) and "
    "input_triangulation (with input_triangulation and one thread: the input's constrained Delaunay "
    "triangulation before carving, as (points, triangles, input_point): MeshOutput::inputTriangulation; "
    "else None). ValueError on bad input.");
  m.def("option_table", &optionTable,
    "MeshOptionTable.h: every option's key, kind, default, range, choices and spelling on every face.");
  m.def("statistic_table", &statisticTable,
    "MeshStatisticTable.h: every statistic's key (the stats dict's), field data array name and kind.");
  m.attr("REGION_SEEDS_ONLY_HOLE_RULE") = ruppert::toString(ruppert::HoleRule::RegionSeedsOnly);
  m.def("vertex_kinds", &vertexKinds, "The names of the engine's VertexKind values, by value.");
  m.def("locate", &locate, nb::arg("points"), nb::arg("triangles"), nb::arg("queries"),
    "For each query, the index of the triangle holding it (-1 if none) and its barycentric coordinates.");
  ruppert::python::defineTriangleFunctions(m);
  m.def("read_poly", &readPoly, nb::arg("path"),
    "A Triangle .poly or .node file as a dict of arrays (triangle's keys, 0-based). ValueError when malformed.");
}
