// vtkTrianglePolyReader.cxx — ruppert::PolyFile -> vtkPolyData.
#include "vtkTrianglePolyReader.h"

#include "TrianglePolyFile.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkTrianglePolyReader);

namespace
{

bool endsWithIgnoringCase(const std::string& text, const std::string& suffix)
{
  if (text.size() < suffix.size())
  {
    return false;
  }
  return std::equal(suffix.rbegin(), suffix.rend(), text.rbegin(), [](char a, char b) {
    return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b));
  });
}

vtkSmartPointer<vtkDoubleArray> namedDoubleArray(const char* name, vtkIdType values)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfValues(values);
  return array;
}

// Lays the parsed file out as documented in the header.
void fillPolyData(const ruppert::PolyFile& file, const char* formatName, vtkPolyData* output)
{
  const ruppert::MeshInput& mesh = file.mesh;
  const vtkIdType pointCount = static_cast<vtkIdType>(mesh.points.size() / 2);
  const vtkIdType segmentCount = static_cast<vtkIdType>(mesh.segments.size() / 2);
  const vtkIdType holeCount = static_cast<vtkIdType>(mesh.holes.size() / 2);
  const vtkIdType regionCount = static_cast<vtkIdType>(mesh.regions.size());
  // The file's vertices, then its hole points, then its region seeds.
  const vtkIdType allPoints = pointCount + holeCount + regionCount;

  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(allPoints);
  for (vtkIdType i = 0; i < pointCount; ++i)
  {
    points->SetPoint(i, mesh.points[2 * i], mesh.points[2 * i + 1], 0.0);
  }
  for (vtkIdType h = 0; h < holeCount; ++h)
  {
    points->SetPoint(pointCount + h, mesh.holes[2 * h], mesh.holes[2 * h + 1], 0.0);
  }
  for (vtkIdType r = 0; r < regionCount; ++r)
  {
    points->SetPoint(pointCount + holeCount + r, mesh.regions[r].x, mesh.regions[r].y, 0.0);
  }
  output->SetPoints(points);

  // Isolated points are those no segment uses: they become vertex cells so
  // that the mesher keeps them (it ignores points no cell refers to).
  std::vector<bool> usedBySegment(static_cast<std::size_t>(pointCount), false);
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  lines->AllocateExact(segmentCount, 2 * segmentCount);
  for (vtkIdType s = 0; s < segmentCount; ++s)
  {
    const vtkIdType ends[2] = { static_cast<vtkIdType>(mesh.segments[2 * s]),
      static_cast<vtkIdType>(mesh.segments[2 * s + 1]) };
    for (vtkIdType end : ends)
    {
      if (end >= 0 && end < pointCount)
      {
        usedBySegment[static_cast<std::size_t>(end)] = true;
      }
    }
    lines->InsertNextCell(2, ends);
  }
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  for (vtkIdType i = 0; i < pointCount; ++i)
  {
    if (!usedBySegment[static_cast<std::size_t>(i)])
    {
      verts->InsertNextCell(1, &i);
    }
  }
  // Seeds are vertices too, so that a Transform moves them with the lines.
  for (vtkIdType i = pointCount; i < allPoints; ++i)
  {
    verts->InsertNextCell(1, &i);
  }
  output->SetVerts(verts);
  output->SetLines(lines);

  vtkPointData* pointData = output->GetPointData();
  if (file.vertexIds.size() == static_cast<std::size_t>(pointCount))
  {
    auto ids = vtkSmartPointer<vtkIdTypeArray>::New();
    ids->SetName("VertexId");
    ids->SetNumberOfValues(allPoints);
    ids->Fill(-1); // seeds
    for (vtkIdType i = 0; i < pointCount; ++i)
    {
      ids->SetValue(i, static_cast<vtkIdType>(file.vertexIds[i]));
    }
    pointData->AddArray(ids);
  }
  if (file.hasVertexMarkers && file.vertexMarkers.size() == static_cast<std::size_t>(pointCount))
  {
    auto markers = vtkSmartPointer<vtkIntArray>::New();
    markers->SetName("BoundaryMarker");
    markers->SetNumberOfValues(allPoints);
    markers->Fill(0); // seeds: Triangle's "no marker"
    for (vtkIdType i = 0; i < pointCount; ++i)
    {
      markers->SetValue(i, file.vertexMarkers[i]);
    }
    pointData->AddArray(markers);
  }
  const std::size_t attributeCount = file.vertexAttributeCount;
  if (attributeCount > 0 &&
    file.vertexAttributes.size() == attributeCount * static_cast<std::size_t>(pointCount))
  {
    for (std::size_t a = 0; a < attributeCount; ++a)
    {
      auto attribute = vtkSmartPointer<vtkDoubleArray>::New();
      attribute->SetName(("Attribute" + std::to_string(a)).c_str());
      attribute->SetNumberOfValues(allPoints);
      attribute->Fill(0.0); // seeds carry no vertex attribute
      for (vtkIdType i = 0; i < pointCount; ++i)
      {
        attribute->SetValue(i, file.vertexAttributes[attributeCount * i + a]);
      }
      pointData->AddArray(attribute);
    }
  }

  auto seedKind = vtkSmartPointer<vtkIntArray>::New();
  seedKind->SetName("SeedKind");
  seedKind->SetNumberOfValues(allPoints);
  auto regionAttribute = namedDoubleArray("RegionAttribute", allPoints);
  auto regionMaxArea = namedDoubleArray("RegionMaxArea", allPoints);
  for (vtkIdType i = 0; i < allPoints; ++i)
  {
    const bool region = i >= pointCount + holeCount;
    seedKind->SetValue(i, i < pointCount ? 0 : (region ? 2 : 1));
    const ruppert::RegionSeed* seed = region ? &mesh.regions[i - pointCount - holeCount] : nullptr;
    regionAttribute->SetValue(i, seed ? seed->attribute : 0.0);
    regionMaxArea->SetValue(i, seed ? seed->maxArea : 0.0);
  }
  pointData->AddArray(seedKind);
  pointData->AddArray(regionAttribute);
  pointData->AddArray(regionMaxArea);

  // Cell order in a vtkPolyData is verts, then lines: vertex cells first.
  if (file.hasSegmentMarkers && file.segmentMarkers.size() == static_cast<std::size_t>(segmentCount))
  {
    auto markers = vtkSmartPointer<vtkIntArray>::New();
    markers->SetName("SegmentMarker");
    const vtkIdType vertexCells = verts->GetNumberOfCells();
    markers->SetNumberOfValues(vertexCells + segmentCount);
    for (vtkIdType c = 0; c < vertexCells; ++c)
    {
      markers->SetValue(c, 0);
    }
    for (vtkIdType s = 0; s < segmentCount; ++s)
    {
      markers->SetValue(vertexCells + s, file.segmentMarkers[s]);
    }
    output->GetCellData()->AddArray(markers);
  }

  // The same seeds as field data, as earlier versions wrote them, for code
  // that reads them there; the mesh filter ignores them when SeedKind is
  // present (they do not follow transforms).
  auto holes = vtkSmartPointer<vtkDoubleArray>::New();
  holes->SetName("HolePoints");
  holes->SetNumberOfComponents(2);
  holes->SetNumberOfTuples(static_cast<vtkIdType>(mesh.holes.size() / 2));
  for (std::size_t h = 0; h + 1 < mesh.holes.size(); h += 2)
  {
    holes->SetTypedComponent(static_cast<vtkIdType>(h / 2), 0, mesh.holes[h]);
    holes->SetTypedComponent(static_cast<vtkIdType>(h / 2), 1, mesh.holes[h + 1]);
  }
  output->GetFieldData()->AddArray(holes);

  auto regions = vtkSmartPointer<vtkDoubleArray>::New();
  regions->SetName("RegionSeeds");
  regions->SetNumberOfComponents(4);
  regions->SetNumberOfTuples(static_cast<vtkIdType>(mesh.regions.size()));
  for (std::size_t r = 0; r < mesh.regions.size(); ++r)
  {
    const ruppert::RegionSeed& seed = mesh.regions[r];
    const double tuple[4] = { seed.x, seed.y, seed.attribute, seed.maxArea };
    regions->SetTypedTuple(static_cast<vtkIdType>(r), tuple);
  }
  output->GetFieldData()->AddArray(regions);

  // What the file means: Triangle's -p domain (vtkRuppertMeshFilter's
  // HoleDetection Auto reads this).
  auto format = vtkSmartPointer<vtkStringArray>::New();
  format->SetName("InputFormat");
  format->InsertNextValue(formatName);
  output->GetFieldData()->AddArray(format);
}

} // namespace

vtkTrianglePolyReader::vtkTrianglePolyReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkTrianglePolyReader::~vtkTrianglePolyReader()
{
  this->SetFileName(nullptr);
}

int vtkTrianglePolyReader::CanReadFile(const char* fileName)
{
  if (!fileName)
  {
    return 0;
  }
  const std::string name(fileName);
  return (endsWithIgnoringCase(name, ".poly") || endsWithIgnoringCase(name, ".node")) ? 1 : 0;
}

int vtkTrianglePolyReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  outputVector->GetInformationObject(0)->Set(CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
}

int vtkTrianglePolyReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  if (!output)
  {
    return 0;
  }
  output->Initialize();
  // The whole file is piece 0; the other pieces are empty (and the file is
  // read, and a bad file reported, once).
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) &&
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) > 0)
  {
    return 1;
  }
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("no FileName set");
    return 1;
  }

  ruppert::PolyFile file;
  try
  {
    file = ruppert::readPolyFile(this->FileName);
  }
  catch (const std::exception& error)
  {
    // ruppert::InputError: "<file>:<line>: <reason>", or a file that cannot be opened.
    vtkErrorMacro(<< error.what());
    return 1;
  }
  fillPolyData(file,
    endsWithIgnoringCase(this->FileName, ".node") ? "triangle-node" : "triangle-poly", output);
  return 1;
}

void vtkTrianglePolyReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
