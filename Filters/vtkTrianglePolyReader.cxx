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

// The steps of fillPolyData. Point ids: the file's vertices (0 ..
// pointCount - 1), then its hole points, then its region seeds.
struct PointLayout
{
  explicit PointLayout(const ruppert::MeshInput& mesh)
    : vertices(static_cast<vtkIdType>(mesh.points.size() / 2))
    , holes(static_cast<vtkIdType>(mesh.holes.size() / 2))
    , regions(static_cast<vtkIdType>(mesh.regions.size()))
    , all(vertices + holes + regions)
  {
  }
  vtkIdType vertices, holes, regions, all;
};

// The points: vertices, hole points and region seeds, in the plane z = 0.
void addPoints(const ruppert::MeshInput& mesh, const PointLayout& layout, vtkPolyData* output)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(layout.all);
  for (vtkIdType i = 0; i < layout.vertices; ++i)
  {
    points->SetPoint(i, mesh.points[2 * i], mesh.points[2 * i + 1], 0.0);
  }
  for (vtkIdType h = 0; h < layout.holes; ++h)
  {
    points->SetPoint(layout.vertices + h, mesh.holes[2 * h], mesh.holes[2 * h + 1], 0.0);
  }
  for (vtkIdType r = 0; r < layout.regions; ++r)
  {
    points->SetPoint(layout.vertices + layout.holes + r, mesh.regions[r].x, mesh.regions[r].y, 0.0);
  }
  output->SetPoints(points);
}

// The cells: one line per segment; a vertex cell per isolated point (one no
// segment uses: the mesher ignores points no cell refers to) and per seed,
// so that a Transform moves the seeds with the lines.
void addCells(const ruppert::MeshInput& mesh, const PointLayout& layout, vtkPolyData* output)
{
  const vtkIdType segmentCount = static_cast<vtkIdType>(mesh.segments.size() / 2);
  std::vector<bool> usedBySegment(static_cast<std::size_t>(layout.vertices), false);
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  lines->AllocateExact(segmentCount, 2 * segmentCount);
  for (vtkIdType s = 0; s < segmentCount; ++s)
  {
    const vtkIdType ends[2] = { static_cast<vtkIdType>(mesh.segments[2 * s]),
      static_cast<vtkIdType>(mesh.segments[2 * s + 1]) };
    for (vtkIdType end : ends)
    {
      if (end >= 0 && end < layout.vertices)
      {
        usedBySegment[static_cast<std::size_t>(end)] = true;
      }
    }
    lines->InsertNextCell(2, ends);
  }
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  for (vtkIdType i = 0; i < layout.vertices; ++i)
  {
    if (!usedBySegment[static_cast<std::size_t>(i)])
    {
      verts->InsertNextCell(1, &i);
    }
  }
  for (vtkIdType i = layout.vertices; i < layout.all; ++i)
  {
    verts->InsertNextCell(1, &i);
  }
  output->SetVerts(verts);
  output->SetLines(lines);
}

// The file's own vertex data, when it has it for every vertex: VertexId,
// BoundaryMarker and Attribute0, 1, ...; seeds get -1, 0 and 0.
void addVertexArrays(const ruppert::PolyFile& file, const PointLayout& layout, vtkPointData* pointData)
{
  const vtkIdType pointCount = layout.vertices;
  if (file.vertexIds.size() == static_cast<std::size_t>(pointCount))
  {
    auto ids = vtkSmartPointer<vtkIdTypeArray>::New();
    ids->SetName("VertexId");
    ids->SetNumberOfValues(layout.all);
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
    markers->SetNumberOfValues(layout.all);
    markers->Fill(0); // seeds: Triangle's "no marker"
    for (vtkIdType i = 0; i < pointCount; ++i)
    {
      markers->SetValue(i, file.vertexMarkers[i]);
    }
    pointData->AddArray(markers);
  }
  const std::size_t attributeCount = file.vertexAttributeCount;
  if (attributeCount > 0 && file.vertexAttributes.size() == attributeCount * static_cast<std::size_t>(pointCount))
  {
    for (std::size_t a = 0; a < attributeCount; ++a)
    {
      auto attribute = vtkSmartPointer<vtkDoubleArray>::New();
      attribute->SetName(("Attribute" + std::to_string(a)).c_str());
      attribute->SetNumberOfValues(layout.all);
      attribute->Fill(0.0); // seeds carry no vertex attribute
      for (vtkIdType i = 0; i < pointCount; ++i)
      {
        attribute->SetValue(i, file.vertexAttributes[attributeCount * i + a]);
      }
      pointData->AddArray(attribute);
    }
  }
}

// What marks the seeds (vtkRuppertMeshFilter reads them): SeedKind (0 a
// vertex, 1 a hole, 2 a region seed), RegionAttribute and RegionMaxArea.
void addSeedArrays(const ruppert::MeshInput& mesh, const PointLayout& layout, vtkPointData* pointData)
{
  auto seedKind = vtkSmartPointer<vtkIntArray>::New();
  seedKind->SetName("SeedKind");
  seedKind->SetNumberOfValues(layout.all);
  auto regionAttribute = namedDoubleArray("RegionAttribute", layout.all);
  auto regionMaxArea = namedDoubleArray("RegionMaxArea", layout.all);
  for (vtkIdType i = 0; i < layout.all; ++i)
  {
    const bool region = i >= layout.vertices + layout.holes;
    seedKind->SetValue(i, i < layout.vertices ? 0 : (region ? 2 : 1));
    const ruppert::RegionSeed* seed = region ? &mesh.regions[i - layout.vertices - layout.holes] : nullptr;
    regionAttribute->SetValue(i, seed ? seed->attribute : 0.0);
    regionMaxArea->SetValue(i, seed ? seed->maxArea : 0.0);
  }
  pointData->AddArray(seedKind);
  pointData->AddArray(regionAttribute);
  pointData->AddArray(regionMaxArea);
}

// The cell array SegmentMarker, when the file has a marker per segment.
// Cell order in a vtkPolyData is verts, then lines: vertex cells (0) first.
void addSegmentMarkers(const ruppert::PolyFile& file, vtkPolyData* output)
{
  const vtkIdType segmentCount = static_cast<vtkIdType>(file.mesh.segments.size() / 2);
  if (!file.hasSegmentMarkers || file.segmentMarkers.size() != static_cast<std::size_t>(segmentCount))
  {
    return;
  }
  auto markers = vtkSmartPointer<vtkIntArray>::New();
  markers->SetName("SegmentMarker");
  const vtkIdType vertexCells = output->GetVerts()->GetNumberOfCells();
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

// The field data: the seeds again, as earlier versions wrote them, for code
// that reads them there (the mesh filter ignores them when SeedKind is
// present: they do not follow transforms), and what the file means.
void addFieldData(const ruppert::MeshInput& mesh, const char* formatName, vtkFieldData* fieldData)
{
  auto holes = vtkSmartPointer<vtkDoubleArray>::New();
  holes->SetName("HolePoints");
  holes->SetNumberOfComponents(2);
  holes->SetNumberOfTuples(static_cast<vtkIdType>(mesh.holes.size() / 2));
  for (std::size_t h = 0; h + 1 < mesh.holes.size(); h += 2)
  {
    holes->SetTypedComponent(static_cast<vtkIdType>(h / 2), 0, mesh.holes[h]);
    holes->SetTypedComponent(static_cast<vtkIdType>(h / 2), 1, mesh.holes[h + 1]);
  }
  fieldData->AddArray(holes);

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
  fieldData->AddArray(regions);

  // Triangle's -p domain (vtkRuppertMeshFilter's HoleDetection Auto reads this).
  auto format = vtkSmartPointer<vtkStringArray>::New();
  format->SetName("InputFormat");
  format->InsertNextValue(formatName);
  fieldData->AddArray(format);
}

// Lays the parsed file out as documented in the header.
void fillPolyData(const ruppert::PolyFile& file, const char* formatName, vtkPolyData* output)
{
  const PointLayout layout(file.mesh);
  addPoints(file.mesh, layout, output);
  addCells(file.mesh, layout, output);
  addVertexArrays(file, layout, output->GetPointData());
  addSeedArrays(file.mesh, layout, output->GetPointData());
  addSegmentMarkers(file, output);
  addFieldData(file.mesh, formatName, output->GetFieldData());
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
