// TableDescription.cxx — see the header.
#include "TableDescription.h"

#include "MeshOptionTable.h"
#include "MeshStatisticTable.h"

#include <nlohmann/json.hpp>

namespace ruppert_mesh
{

namespace
{

using Json = nlohmann::ordered_json;

const char* kindName(ruppert::OptionKind kind)
{
  switch (kind)
  {
    case ruppert::OptionKind::Real:
      return "real";
    case ruppert::OptionKind::Integer:
      return "integer";
    case ruppert::OptionKind::Flag:
      return "flag";
    case ruppert::OptionKind::Choice:
      return "choice";
    case ruppert::OptionKind::Text:
      return "text";
  }
  return "unknown";
}

const char* kindName(ruppert::StatisticKind kind)
{
  switch (kind)
  {
    case ruppert::StatisticKind::Count:
      return "count";
    case ruppert::StatisticKind::Real:
      return "real";
    case ruppert::StatisticKind::Flag:
      return "flag";
    case ruppert::StatisticKind::Text:
      return "text";
    case ruppert::StatisticKind::Histogram:
      return "histogram";
    case ruppert::StatisticKind::Places:
      return "places";
  }
  return "unknown";
}

// JSON has no infinity: an unbounded maximum is null.
Json bound(double value)
{
  return value == ruppert::option::kUnbounded ? Json() : Json(value);
}

} // namespace

void describeTables(std::ostream& out)
{
  Json options = Json::array();
  for (const ruppert::OptionSpec* spec : ruppert::option::kAll)
  {
    Json row;
    row["key"] = spec->key;
    row["kind"] = kindName(spec->kind);
    row["default"] = spec->defaultValue;
    row["minimum"] = bound(spec->minimum);
    row["maximum"] = bound(spec->maximum);
    row["tool_flags"] = spec->toolFlags;
    row["vtk_property"] = spec->vtkProperty;
    row["triangle_switch"] = spec->triangleSwitch;
    Json choices = Json::array();
    for (const ruppert::OptionChoice& choice : *spec)
    {
      choices.push_back(
        Json{ { "name", choice.name }, { "label", choice.label }, { "value", choice.value }, { "alias", choice.alias } });
    }
    row["choices"] = choices;
    row["meaning"] = spec->meaning;
    options.push_back(row);
  }
  Json statistics = Json::array();
  for (const ruppert::StatisticSpec& spec : ruppert::statisticTable())
  {
    statistics.push_back(Json{ { "key", spec.key }, { "vtk_array", spec.vtkArray }, { "kind", kindName(spec.kind) },
      { "only_with_smoothing", spec.onlyWithSmoothing }, { "meaning", spec.meaning } });
  }
  Json kinds = Json::array();
  for (const char* name : ruppert::vertexKindNames())
  {
    kinds.push_back(name);
  }
  Json json;
  json["options"] = options;
  json["statistics"] = statistics;
  json["vertex_kinds"] = kinds;
  out << json.dump(2) << "\n";
}

} // namespace ruppert_mesh
