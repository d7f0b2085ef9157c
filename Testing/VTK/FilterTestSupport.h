// FilterTestSupport.h — what the VTK filter tests share: catching VTK's
// error and warning events, building a vtkPolyData beside the PSLG the
// independent verifier should see, and reading the mesh back out of the
// filter's vtkUnstructuredGrid; a filter run on a dataset and a 3D cell for
// the mesh input tests.
#pragma once

#include "MeshVerifier.h"

#include "vtkRuppertMeshFilter.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace filtertest
{

// Counts the ErrorEvent / WarningEvent a VTK object fires (observing them
// also keeps the messages off the terminal) and keeps the last text.
class MessageCounter
{
public:
  explicit MessageCounter(vtkObject* object)
  {
    this->Command->SetCallback(&MessageCounter::onMessage);
    this->Command->SetClientData(this);
    object->AddObserver(vtkCommand::ErrorEvent, this->Command);
    object->AddObserver(vtkCommand::WarningEvent, this->Command);
  }
  int errors = 0;
  int warnings = 0;
  std::string lastError;
  std::string lastWarning;

private:
  static void onMessage(vtkObject*, unsigned long event, void* clientData, void* callData)
  {
    auto* self = static_cast<MessageCounter*>(clientData);
    const std::string text = callData ? static_cast<const char*>(callData) : "";
    if (event == vtkCommand::ErrorEvent)
    {
      ++self->errors;
      self->lastError = text;
    }
    else
    {
      ++self->warnings;
      self->lastWarning = text;
    }
  }
  vtkNew<vtkCallbackCommand> Command;
};

// The filter (one process) on `input` at `minAngle` and `maxArea`: a copy
// of its output and the errors it reported.
struct FilterRun
{
  vtkSmartPointer<vtkUnstructuredGrid> mesh;
  int errors = 0;
  std::string lastError;
};

inline FilterRun runFilter(vtkDataObject* input, double minAngle, double maxArea)
{
  vtkNew<vtkRuppertMeshFilter> filter;
  MessageCounter messages(filter);
  filter->SetController(nullptr);
  filter->SetInputData(input);
  filter->SetMinimumAngle(minAngle);
  filter->SetMaximumArea(maxArea);
  filter->Update();
  FilterRun run;
  run.errors = messages.errors;
  run.lastError = messages.lastError;
  run.mesh = vtkSmartPointer<vtkUnstructuredGrid>::New();
  run.mesh->ShallowCopy(filter->GetOutput());
  return run;
}

// One tetrahedron, the unit corner: a grid of a 3D cell.
inline vtkSmartPointer<vtkUnstructuredGrid> unitTetra()
{
  vtkNew<vtkPoints> corners;
  corners->InsertNextPoint(0, 0, 0);
  corners->InsertNextPoint(1, 0, 0);
  corners->InsertNextPoint(0, 1, 0);
  corners->InsertNextPoint(0, 0, 1);
  auto tetra = vtkSmartPointer<vtkUnstructuredGrid>::New();
  tetra->SetPoints(corners);
  const vtkIdType t[4] = { 0, 1, 2, 3 };
  tetra->InsertNextCell(VTK_TETRA, 4, t);
  return tetra;
}

// Builds a vtkPolyData and, alongside, the PSLG the verifier should see.
struct PolyBuilder
{
  vtkNew<vtkPolyData> polyData;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> verts, lines, polys;
  meshcheck::Pslg pslg;
  double z = 0.0;

  PolyBuilder()
  {
    points->SetDataTypeToDouble();
    polyData->SetPoints(points);
    polyData->SetVerts(verts);
    polyData->SetLines(lines);
    polyData->SetPolys(polys);
  }

  vtkIdType point(double x, double y)
  {
    pslg.points.push_back(x);
    pslg.points.push_back(y);
    return points->InsertNextPoint(x, y, z);
  }

  void segmentsOf(const std::vector<vtkIdType>& ids, bool closed)
  {
    for (std::size_t i = 0; i + 1 < ids.size(); ++i)
    {
      pslg.segments.push_back(static_cast<std::uint32_t>(ids[i]));
      pslg.segments.push_back(static_cast<std::uint32_t>(ids[i + 1]));
    }
    if (closed)
    {
      pslg.segments.push_back(static_cast<std::uint32_t>(ids.back()));
      pslg.segments.push_back(static_cast<std::uint32_t>(ids.front()));
    }
  }

  void polyline(const std::vector<vtkIdType>& ids)
  {
    lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    segmentsOf(ids, false);
  }

  void polygon(const std::vector<vtkIdType>& ids)
  {
    polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    segmentsOf(ids, true);
  }

  void vertex(vtkIdType id) { verts->InsertNextCell(1, &id); }

  void hole(double x, double y)
  {
    auto holes = vtkDoubleArray::SafeDownCast(polyData->GetFieldData()->GetArray("HolePoints"));
    if (!holes)
    {
      auto array = vtkSmartPointer<vtkDoubleArray>::New();
      array->SetName("HolePoints");
      array->SetNumberOfComponents(2);
      polyData->GetFieldData()->AddArray(array);
      holes = array;
    }
    const double xy[2] = { x, y };
    holes->InsertNextTuple(xy);
    pslg.holes.push_back(x);
    pslg.holes.push_back(y);
  }

  vtkIdType square(double x0, double y0, double x1, double y1, std::vector<vtkIdType>& ids)
  {
    ids = { point(x0, y0), point(x1, y0), point(x1, y1), point(x0, y1) };
    return ids.front();
  }

  // The unit square [0,1]^2 as one polygon cell.
  void unitSquarePolygon()
  {
    std::vector<vtkIdType> outer;
    square(0, 0, 1, 1, outer);
    polygon(outer);
  }
};

struct ExtractedMesh
{
  std::vector<double> points;
  std::vector<std::uint32_t> triangles;
};

inline ExtractedMesh extract(vtkUnstructuredGrid* grid)
{
  ExtractedMesh mesh;
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i)
  {
    double p[3];
    grid->GetPoint(i, p);
    mesh.points.push_back(p[0]);
    mesh.points.push_back(p[1]);
  }
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
  {
    grid->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      mesh.triangles.push_back(static_cast<std::uint32_t>(ids->GetId(k)));
    }
  }
  return mesh;
}

inline std::string failuresOf(const meshcheck::Report& report)
{
  std::ostringstream text;
  text << report.summary() << "\n";
  for (const std::string& line : report.failures)
  {
    text << "  " << line << "\n";
  }
  return text.str();
}

// The unit square with the hole [0.4, 0.6]^2 meshed at 30 degrees and area
// 0.001, as the output-array and writer tests make it: through the verifier.
inline void expectSquareWithHoleMeshVerified(const ExtractedMesh& mesh, const meshcheck::Pslg& pslg)
{
  meshcheck::Criteria criteria;
  criteria.minAngleDegrees = 30.0;
  criteria.maxArea = 0.001;
  criteria.expectedArea = 0.96;
  criteria.checkDomainByParity = true;
  const meshcheck::Report report = meshcheck::verifyMesh(mesh.points, mesh.triangles, pslg, criteria);
  EXPECT_TRUE(report.ok) << failuresOf(report);
}

inline double fieldValue(vtkUnstructuredGrid* grid, const char* name)
{
  vtkDataArray* array = grid->GetFieldData()->GetArray(name);
  if (!array || array->GetNumberOfTuples() != 1)
  {
    ADD_FAILURE() << "field data array " << name << " missing or not a single value";
    return std::numeric_limits<double>::quiet_NaN();
  }
  return array->GetComponent(0, 0);
}

} // namespace filtertest
