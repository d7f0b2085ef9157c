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
    row["kind"] = ruppert::toString(spec->kind);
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
    statistics.push_back(Json{ { "key", spec.key }, { "vtk_array", spec.vtkArray }, { "kind", ruppert::toString(spec.kind) },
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
