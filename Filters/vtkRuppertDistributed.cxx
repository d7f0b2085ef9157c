// vtkRuppertDistributed.cxx — see the header for the contract.
#include "vtkRuppertDistributed.h"

#include "HilbertCurve.h"

#include "vtkAppendFilter.h"
#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommunicator.h"
#include "vtkDataSetAttributes.h"
#include "vtkType.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <unordered_map>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <vector>

namespace vtkRuppertDistributed
{

bool isDistributed(vtkMultiProcessController* controller, int requestedPieces)
{
  return controller && controller->GetNumberOfProcesses() > 1 &&
    requestedPieces == controller->GetNumberOfProcesses();
}

namespace
{

std::vector<vtkSmartPointer<vtkDataObject>> allGather(vtkMultiProcessController* controller, vtkDataObject* piece)
{
  std::vector<vtkSmartPointer<vtkDataObject>> pieces;
  controller->AllGather(piece, pieces);
  return pieces;
}

bool hasPoints(vtkDataObject* piece)
{
  auto* data = vtkDataSet::SafeDownCast(piece);
  return data && data->GetNumberOfPoints() > 0;
}

// The points where a piece's lines end: used by exactly one segment of the
// piece's lines and polygon edges (vertex cells do not count).
std::vector<vtkIdType> danglingEnds(vtkPolyData* piece)
{
  std::vector<int> degree(static_cast<std::size_t>(piece->GetNumberOfPoints()), 0);
  auto count = [&](vtkCellArray* cells, bool closed) {
    if (!cells)
    {
      return;
    }
    vtkNew<vtkIdList> ids;
    for (cells->InitTraversal(); cells->GetNextCell(ids);)
    {
      const vtkIdType n = ids->GetNumberOfIds();
      const vtkIdType segments = closed && n > 2 ? n : n - 1;
      for (vtkIdType i = 0; i < segments; ++i)
      {
        ++degree[static_cast<std::size_t>(ids->GetId(i))];
        ++degree[static_cast<std::size_t>(ids->GetId((i + 1) % n))];
      }
    }
  };
  count(piece->GetLines(), false);
  count(piece->GetPolys(), true);
  std::vector<vtkIdType> ends;
  for (std::size_t p = 0; p < degree.size(); ++p)
  {
    if (degree[p] == 1)
    {
      ends.push_back(static_cast<vtkIdType>(p));
    }
  }
  return ends;
}

// Join the seams between pieces. A source cut into pieces computes the
// points on a piece boundary once per piece, and not always bit for bit the
// same: Sphere -> Slice under MPI gives two half circles whose ends at
// theta = 0 and theta = 2 pi differ by 1.2e-16 (sin 2 pi is not 0), which
// would leave the circle open. So an end of one piece's lines that lies
// within `tolerance` of an end of a lower piece's lines takes that end's
// coordinates; the exact merge of the engine then joins them. Interior
// points and ends that meet no other piece's end never move.
void joinSeams(std::vector<vtkPolyData*>& pieces, double tolerance)
{
  struct End
  {
    std::size_t piece;
    vtkIdType point;
    double xyz[3];
  };
  std::vector<End> ends;
  for (std::size_t k = 0; k < pieces.size(); ++k)
  {
    for (const vtkIdType p : danglingEnds(pieces[k]))
    {
      End end{ k, p, { 0, 0, 0 } };
      pieces[k]->GetPoint(p, end.xyz);
      ends.push_back(end);
    }
  }
  const double tolerance2 = tolerance * tolerance;
  std::vector<bool> copied(pieces.size(), false);
  for (std::size_t i = 0; i < ends.size(); ++i)
  {
    for (std::size_t j = 0; j < ends.size() && ends[j].piece < ends[i].piece; ++j)
    {
      const double dx = ends[i].xyz[0] - ends[j].xyz[0], dy = ends[i].xyz[1] - ends[j].xyz[1],
                   dz = ends[i].xyz[2] - ends[j].xyz[2];
      const double d2 = dx * dx + dy * dy + dz * dz;
      if (d2 == 0.0 || d2 > tolerance2)
      {
        continue;
      }
      vtkPolyData* piece = pieces[ends[i].piece];
      if (!copied[ends[i].piece])
      {
        // Our own piece may be the upstream filter's output: move a copy.
        vtkNew<vtkPoints> points;
        points->DeepCopy(piece->GetPoints());
        piece->SetPoints(points);
        copied[ends[i].piece] = true;
      }
      piece->GetPoints()->SetPoint(ends[i].point, ends[j].xyz);
      std::copy(ends[j].xyz, ends[j].xyz + 3, ends[i].xyz);
      break;
    }
  }
}

} // namespace

vtkSmartPointer<vtkPolyData> gatherPolyData(vtkMultiProcessController* controller, vtkPolyData* piece)
{
  vtkNew<vtkPolyData> empty;
  const auto gathered = allGather(controller, piece ? static_cast<vtkDataObject*>(piece) : empty.Get());
  std::vector<vtkSmartPointer<vtkPolyData>> pieces;
  std::vector<vtkPolyData*> nonEmpty;
  double bounds[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX };
  for (const auto& object : gathered)
  {
    auto* poly = vtkPolyData::SafeDownCast(object);
    if (!poly || poly->GetNumberOfPoints() == 0)
    {
      continue; // an empty piece has no arrays, and would drop everyone's
    }
    // A shallow copy: joinSeams may give it new points, never the original.
    auto own = vtkSmartPointer<vtkPolyData>::New();
    own->ShallowCopy(poly);
    pieces.push_back(own);
    nonEmpty.push_back(own);
    const double* b = own->GetBounds();
    for (int i = 0; i < 3; ++i)
    {
      bounds[2 * i] = std::min(bounds[2 * i], b[2 * i]);
      bounds[2 * i + 1] = std::max(bounds[2 * i + 1], b[2 * i + 1]);
    }
  }
  if (nonEmpty.size() > 1)
  {
    const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
      (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) + (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
    // A millionth of the input's size: above float rounding of the points a
    // source computes twice, far below any feature a mesh is made for.
    joinSeams(nonEmpty, 1e-6 * diagonal);
  }
  vtkNew<vtkAppendPolyData> append;
  vtkFieldData* fieldData = nullptr;
  for (vtkPolyData* poly : nonEmpty)
  {
    append->AddInputData(poly);
    fieldData = fieldData ? fieldData : poly->GetFieldData();
  }
  auto whole = vtkSmartPointer<vtkPolyData>::New();
  if (append->GetNumberOfInputConnections(0) > 0)
  {
    append->Update();
    whole->ShallowCopy(append->GetOutput());
  }
  if (fieldData)
  {
    whole->GetFieldData()->ShallowCopy(fieldData);
  }
  return whole;
}

vtkSmartPointer<vtkDataSet> gatherDataSet(vtkMultiProcessController* controller, vtkDataSet* piece)
{
  // Whether anyone has one at all: an optional input connected on some ranks
  // only is still gathered by all.
  int mine = piece ? 1 : 0, anyone = 0;
  controller->AllReduce(&mine, &anyone, 1, vtkCommunicator::MAX_OP);
  if (!anyone)
  {
    return nullptr;
  }
  vtkNew<vtkPolyData> empty;
  const auto pieces = allGather(controller, piece ? static_cast<vtkDataObject*>(piece) : empty.Get());
  std::vector<vtkDataSet*> nonEmpty;
  for (const auto& gathered : pieces)
  {
    if (hasPoints(gathered))
    {
      nonEmpty.push_back(vtkDataSet::SafeDownCast(gathered));
    }
  }
  if (nonEmpty.size() == 1)
  {
    return nonEmpty.front();
  }
  if (nonEmpty.empty())
  {
    return vtkDataSet::SafeDownCast(pieces.front());
  }
  vtkNew<vtkAppendFilter> append;
  for (vtkDataSet* data : nonEmpty)
  {
    append->AddInputData(data);
  }
  append->Update();
  vtkSmartPointer<vtkDataSet> whole = append->GetOutput();
  whole->GetFieldData()->ShallowCopy(nonEmpty.front()->GetFieldData());
  return whole;
}

std::string firstFailure(vtkMultiProcessController* controller, const std::string& failure)
{
  const int ranks = controller->GetNumberOfProcesses();
  int mine = failure.empty() ? ranks : controller->GetLocalProcessId(), lowest = ranks;
  controller->AllReduce(&mine, &lowest, 1, vtkCommunicator::MIN_OP);
  if (lowest == ranks)
  {
    return "";
  }
  // The failing rank's message, to everyone.
  std::vector<char> text(failure.begin(), failure.end());
  int length = static_cast<int>(text.size());
  controller->Broadcast(&length, 1, lowest);
  text.resize(static_cast<std::size_t>(length));
  if (length > 0)
  {
    controller->Broadcast(text.data(), length, lowest);
  }
  return "rank " + std::to_string(lowest) + ": " + std::string(text.begin(), text.end());
}

namespace
{

// The steps of keepPiece.

// The triangles in Hilbert-curve order of their centroids, on a 2^16 x 2^16
// grid over the mesh's bounding box (HilbertCurve.h). The mesh may lie in any
// plane, so the grid spans the two coordinates along which the bounds are
// widest.
std::vector<vtkIdType> curveOrder(vtkUnstructuredGrid* whole)
{
  const vtkIdType cells = whole->GetNumberOfCells();
  double bounds[6];
  whole->GetBounds(bounds);
  int axes[3] = { 0, 1, 2 };
  std::sort(axes, axes + 3,
    [&](int a, int b) { return bounds[2 * a + 1] - bounds[2 * a] > bounds[2 * b + 1] - bounds[2 * b]; });
  const double box[4] = { bounds[2 * axes[0]], bounds[2 * axes[1]], bounds[2 * axes[0] + 1], bounds[2 * axes[1] + 1] };
  std::vector<std::uint64_t> key(static_cast<std::size_t>(cells));
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < cells; ++c)
  {
    whole->GetCellPoints(c, ids);
    double centroid[3] = { 0, 0, 0 };
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      double p[3];
      whole->GetPoint(ids->GetId(k), p);
      for (int i = 0; i < 3; ++i)
      {
        centroid[i] += p[i] / double(ids->GetNumberOfIds());
      }
    }
    // Ties (same grid cell) keep the mesh's own order: deterministic.
    key[static_cast<std::size_t>(c)] =
      (std::uint64_t(ruppert::hilbertIndexInBox(centroid[axes[0]], centroid[axes[1]], box)) << 32) | std::uint64_t(c);
  }
  std::vector<vtkIdType> order(static_cast<std::size_t>(cells));
  std::iota(order.begin(), order.end(), vtkIdType(0));
  std::sort(order.begin(), order.end(),
    [&](vtkIdType a, vtkIdType b) { return key[static_cast<std::size_t>(a)] < key[static_cast<std::size_t>(b)]; });
  return order;
}

// Which piece owns each cell and each point: piece k owns the run
// [k * cells / pieces, (k + 1) * cells / pieces) of the curve, and a point
// belongs to the lowest piece whose own triangles use it.
struct Owners
{
  std::vector<int> ofCell;
  std::vector<int> ofPoint;
};

Owners ownersOfPieces(vtkUnstructuredGrid* whole, const std::vector<vtkIdType>& order, int pieces)
{
  const vtkIdType cells = whole->GetNumberOfCells();
  Owners owners;
  owners.ofCell.resize(static_cast<std::size_t>(cells));
  for (vtkIdType i = 0; i < cells; ++i)
  {
    const int owner = static_cast<int>((i * pieces) / std::max<vtkIdType>(cells, 1));
    owners.ofCell[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])] = std::min(owner, pieces - 1);
  }
  owners.ofPoint.assign(static_cast<std::size_t>(whole->GetNumberOfPoints()), pieces);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < cells; ++c)
  {
    whole->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      int& owner = owners.ofPoint[static_cast<std::size_t>(ids->GetId(k))];
      owner = std::min(owner, owners.ofCell[static_cast<std::size_t>(c)]);
    }
  }
  return owners;
}

// The cells `piece` keeps, by level: 0 its own, g a ghost sharing a point
// with level g - 1 (up to ghostLevels), -1 not kept.
std::vector<int> keptLevels(vtkUnstructuredGrid* whole, const std::vector<int>& ownerOfCell, int piece, int ghostLevels)
{
  const vtkIdType cells = whole->GetNumberOfCells();
  std::vector<int> level(static_cast<std::size_t>(cells), -1);
  std::vector<char> pointReached(static_cast<std::size_t>(whole->GetNumberOfPoints()), 0);
  for (vtkIdType c = 0; c < cells; ++c)
  {
    if (ownerOfCell[static_cast<std::size_t>(c)] == piece)
    {
      level[static_cast<std::size_t>(c)] = 0;
    }
  }
  vtkNew<vtkIdList> ids;
  for (int g = 1; g <= ghostLevels; ++g)
  {
    for (vtkIdType c = 0; c < cells; ++c)
    {
      if (level[static_cast<std::size_t>(c)] == g - 1)
      {
        whole->GetCellPoints(c, ids);
        for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
        {
          pointReached[static_cast<std::size_t>(ids->GetId(k))] = 1;
        }
      }
    }
    for (vtkIdType c = 0; c < cells; ++c)
    {
      if (level[static_cast<std::size_t>(c)] >= 0)
      {
        continue;
      }
      whole->GetCellPoints(c, ids);
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      {
        if (pointReached[static_cast<std::size_t>(ids->GetId(k))])
        {
          level[static_cast<std::size_t>(c)] = g;
          break;
        }
      }
    }
  }
  return level;
}

// The points of kept cells into `out`, in whole-mesh order, with their point
// data, GlobalIds (whole-mesh ids) and ghost marks (another piece owns the
// point). Returns each whole-mesh point's id in `out` (-1: not kept).
std::vector<vtkIdType> keepPoints(vtkUnstructuredGrid* whole, const std::vector<int>& level,
  const std::vector<int>& ownerOfPoint, int piece, int pieces, int ghostLevels, vtkUnstructuredGrid* out)
{
  const vtkIdType cells = whole->GetNumberOfCells();
  const vtkIdType points = whole->GetNumberOfPoints();
  std::vector<vtkIdType> newId(static_cast<std::size_t>(points), -1);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < cells; ++c)
  {
    if (level[static_cast<std::size_t>(c)] < 0)
    {
      continue;
    }
    whole->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      vtkIdType& id = newId[static_cast<std::size_t>(ids->GetId(k))];
      id = id < 0 ? 0 : id; // mark; numbered below in order
    }
  }
  vtkNew<vtkPoints> outPoints;
  outPoints->SetDataType(whole->GetPoints() ? whole->GetPoints()->GetDataType() : VTK_DOUBLE);
  vtkPointData* inPointData = whole->GetPointData();
  vtkPointData* outPointData = out->GetPointData();
  outPointData->CopyAllocate(inPointData);
  vtkNew<vtkIdTypeArray> globalIds;
  globalIds->SetName("GlobalIds");
  vtkNew<vtkUnsignedCharArray> pointGhosts;
  pointGhosts->SetName(vtkDataSetAttributes::GhostArrayName());
  vtkIdType kept = 0;
  for (vtkIdType p = 0; p < points; ++p)
  {
    if (newId[static_cast<std::size_t>(p)] < 0)
    {
      continue;
    }
    newId[static_cast<std::size_t>(p)] = kept++;
    outPoints->InsertNextPoint(whole->GetPoint(p));
    outPointData->CopyData(inPointData, p, newId[static_cast<std::size_t>(p)]);
    globalIds->InsertNextValue(p);
    pointGhosts->InsertNextValue(
      ownerOfPoint[static_cast<std::size_t>(p)] == piece ? 0 : vtkDataSetAttributes::DUPLICATEPOINT);
  }
  out->SetPoints(outPoints);
  outPointData->SetGlobalIds(globalIds);
  if (ghostLevels > 0 || pieces > 1)
  {
    outPointData->AddArray(pointGhosts);
  }
  return newId;
}

// The kept cells into `out`, in whole-mesh order, on the points `newId`
// gives, with their cell data, GlobalCellIds and ghost marks (level > 0).
void keepCells(vtkUnstructuredGrid* whole, const std::vector<int>& level, const std::vector<vtkIdType>& newId,
  int pieces, int ghostLevels, vtkUnstructuredGrid* out)
{
  const vtkIdType cells = whole->GetNumberOfCells();
  vtkCellData* inCellData = whole->GetCellData();
  vtkCellData* outCellData = out->GetCellData();
  outCellData->CopyAllocate(inCellData);
  vtkNew<vtkUnsignedCharArray> cellGhosts;
  cellGhosts->SetName(vtkDataSetAttributes::GhostArrayName());
  vtkNew<vtkIdTypeArray> cellGlobalIds;
  cellGlobalIds->SetName("GlobalCellIds");
  out->Allocate(cells / std::max(pieces, 1) + 16);
  vtkNew<vtkIdList> ids;
  std::vector<vtkIdType> corners;
  for (vtkIdType c = 0; c < cells; ++c)
  {
    const int l = level[static_cast<std::size_t>(c)];
    if (l < 0)
    {
      continue;
    }
    whole->GetCellPoints(c, ids);
    corners.resize(static_cast<std::size_t>(ids->GetNumberOfIds()));
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      corners[static_cast<std::size_t>(k)] = newId[static_cast<std::size_t>(ids->GetId(k))];
    }
    const vtkIdType id = out->InsertNextCell(whole->GetCellType(c), ids->GetNumberOfIds(), corners.data());
    outCellData->CopyData(inCellData, c, id);
    cellGhosts->InsertNextValue(l == 0 ? 0 : vtkDataSetAttributes::DUPLICATECELL);
    cellGlobalIds->InsertNextValue(c);
  }
  outCellData->SetGlobalIds(cellGlobalIds);
  if (ghostLevels > 0)
  {
    outCellData->AddArray(cellGhosts);
  }
}

} // namespace

void keepPiece(vtkUnstructuredGrid* whole, int piece, int pieces, int ghostLevels, vtkUnstructuredGrid* out)
{
  out->Initialize();
  // Who owns what: runs of the Hilbert curve through the triangles.
  const Owners owners = ownersOfPieces(whole, curveOrder(whole), pieces);
  // What this piece keeps: its own cells and ghostLevels layers around them.
  const std::vector<int> level = keptLevels(whole, owners.ofCell, piece, ghostLevels);
  const std::vector<vtkIdType> newId = keepPoints(whole, level, owners.ofPoint, piece, pieces, ghostLevels, out);
  keepCells(whole, level, newId, pieces, ghostLevels, out);
  out->GetFieldData()->ShallowCopy(whole->GetFieldData());
}

ruppert::PartExchange partExchange(vtkMultiProcessController* controller)
{
  ruppert::PartExchange exchange;
  exchange.rank = controller->GetLocalProcessId();
  exchange.ranks = controller->GetNumberOfProcesses();
  exchange.allGather = [controller](const std::vector<std::uint64_t>& mine) {
    const int ranks = controller->GetNumberOfProcesses();
    const vtkIdType count = static_cast<vtkIdType>(mine.size());
    std::vector<vtkIdType> counts(static_cast<std::size_t>(ranks));
    controller->AllGather(&count, counts.data(), 1);
    std::vector<vtkIdType> offsets(static_cast<std::size_t>(ranks), 0);
    vtkIdType total = 0;
    for (int r = 0; r < ranks; ++r)
    {
      offsets[std::size_t(r)] = total;
      total += counts[std::size_t(r)];
    }
    std::vector<vtkTypeUInt64> all(static_cast<std::size_t>(total));
    std::vector<vtkTypeUInt64> send(mine.begin(), mine.end());
    controller->AllGatherV(send.data(), all.data(), count, counts.data(), offsets.data());
    return std::vector<std::uint64_t>(all.begin(), all.end());
  };
  return exchange;
}

namespace
{

// The steps of finishRankPart.

// The part's numbering on its grid: the point arrays GlobalIds and ghost
// marks, the cell array GlobalCellIds (the ranks' triangles one after the
// other: an AllGather of the counts, so collective) and the whole mesh's
// counts in the field data. Returns the two point arrays (empty when the
// part was not laid out), which the ghost layer extends.
struct PointNumbering
{
  vtkSmartPointer<vtkIdTypeArray> globalIds;
  vtkSmartPointer<vtkUnsignedCharArray> ghosts;
};

PointNumbering numberPart(
  vtkMultiProcessController* controller, const ruppert::RankPart& part, bool laidOut, vtkUnstructuredGrid* grid)
{
  const vtkIdType points = grid->GetNumberOfPoints();
  PointNumbering numbering{ vtkSmartPointer<vtkIdTypeArray>::New(), vtkSmartPointer<vtkUnsignedCharArray>::New() };
  numbering.globalIds->SetName("GlobalIds");
  numbering.ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
  for (vtkIdType p = 0; laidOut && p < points; ++p)
  {
    numbering.globalIds->InsertNextValue(static_cast<vtkIdType>(part.globalVertexIds[std::size_t(p)]));
    numbering.ghosts->InsertNextValue(part.ownsVertex[std::size_t(p)] ? 0 : vtkDataSetAttributes::DUPLICATEPOINT);
  }
  // The ranks' triangles one after the other.
  const vtkIdType mine = laidOut ? grid->GetNumberOfCells() : 0;
  std::vector<vtkIdType> counts(static_cast<std::size_t>(controller->GetNumberOfProcesses()));
  controller->AllGather(&mine, counts.data(), 1);
  vtkIdType first = 0;
  for (int r = 0; r < controller->GetLocalProcessId(); ++r)
  {
    first += counts[std::size_t(r)];
  }
  if (!laidOut)
  {
    return numbering;
  }
  grid->GetPointData()->SetGlobalIds(numbering.globalIds);
  grid->GetPointData()->AddArray(numbering.ghosts);
  vtkNew<vtkIdTypeArray> cellIds;
  cellIds->SetName("GlobalCellIds");
  for (vtkIdType c = 0; c < mine; ++c)
  {
    cellIds->InsertNextValue(first + c);
  }
  grid->GetCellData()->SetGlobalIds(cellIds);
  // The whole mesh's counts, as without parts.
  vtkFieldData* fields = grid->GetFieldData();
  if (vtkDataArray* triangles = fields->GetArray("Triangles"))
  {
    triangles->SetComponent(0, 0, static_cast<double>(part.totalTriangles));
  }
  if (vtkDataArray* vertices = fields->GetArray("OutputVertices"))
  {
    vertices->SetComponent(0, 0, static_cast<double>(part.totalVertices));
  }
  if (vtkDataArray* converged = fields->GetArray("Converged"))
  {
    converged->SetComponent(0, 0, part.allConverged ? 1.0 : 0.0);
  }
  return numbering;
}

// What this rank sends the others for their ghost layer: its triangles at
// the parts' shared vertices (two ranks' triangles share only those), with
// their points, point data (GlobalIds included) and cell data. An empty grid
// when the part was not laid out.
vtkSmartPointer<vtkUnstructuredGrid> borderCells(
  const ruppert::RankPart& part, bool laidOut, vtkUnstructuredGrid* grid)
{
  auto border = vtkSmartPointer<vtkUnstructuredGrid>::New();
  std::vector<vtkIdType> atShared;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; laidOut && c < grid->GetNumberOfCells(); ++c)
  {
    grid->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      if (part.sharedVertex[std::size_t(ids->GetId(k))])
      {
        atShared.push_back(c);
        break;
      }
    }
  }
  std::vector<vtkIdType> newId(static_cast<std::size_t>(grid->GetNumberOfPoints()), -1);
  vtkNew<vtkPoints> borderPoints;
  borderPoints->SetDataTypeToDouble();
  border->GetPointData()->CopyGlobalIdsOn(); // the ids join the pieces
  border->GetCellData()->CopyGlobalIdsOn();
  border->GetPointData()->CopyAllocate(grid->GetPointData());
  border->GetCellData()->CopyAllocate(grid->GetCellData());
  border->Allocate(static_cast<vtkIdType>(atShared.size()) + 1);
  std::vector<vtkIdType> corners;
  for (const vtkIdType c : atShared)
  {
    grid->GetCellPoints(c, ids);
    corners.clear();
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      vtkIdType& id = newId[std::size_t(ids->GetId(k))];
      if (id < 0)
      {
        id = borderPoints->InsertNextPoint(grid->GetPoint(ids->GetId(k)));
        border->GetPointData()->CopyData(grid->GetPointData(), ids->GetId(k), id);
      }
      corners.push_back(id);
    }
    const vtkIdType nc = border->InsertNextCell(grid->GetCellType(c), static_cast<vtkIdType>(corners.size()), corners.data());
    border->GetCellData()->CopyData(grid->GetCellData(), c, nc);
  }
  border->SetPoints(borderPoints);
  return border;
}

// Tuple j of `from`'s arrays into tuple i of `to`'s, array by array name.
void copyTuple(vtkFieldData* to, vtkIdType i, vtkFieldData* from, vtkIdType j)
{
  for (int a = 0; a < to->GetNumberOfArrays(); ++a)
  {
    vtkAbstractArray* target = to->GetAbstractArray(a);
    vtkAbstractArray* source = target && target->GetName() ? from->GetAbstractArray(target->GetName()) : nullptr;
    if (source && source->GetNumberOfComponents() == target->GetNumberOfComponents())
    {
      target->InsertTuple(i, j, source);
    }
  }
}

// The ghost layer: of the other ranks' border cells (borders[rank] is ours,
// skipped), those with a point this grid has, added with their points
// (matched by GlobalIds, new ones marked as ghost points) and data; every
// added cell is marked as a ghost cell.
void addGhostCells(const std::vector<vtkSmartPointer<vtkDataObject>>& borders, int rank,
  const PointNumbering& numbering, vtkUnstructuredGrid* grid)
{
  std::unordered_map<vtkIdType, vtkIdType> localOf; // global point id -> this grid's point
  for (vtkIdType p = 0; p < grid->GetNumberOfPoints(); ++p)
  {
    localOf.emplace(numbering.globalIds->GetValue(p), p);
  }
  vtkNew<vtkUnsignedCharArray> cellGhosts;
  cellGhosts->SetName(vtkDataSetAttributes::GhostArrayName());
  cellGhosts->SetNumberOfValues(grid->GetNumberOfCells());
  cellGhosts->Fill(0);
  vtkPointData* pointData = grid->GetPointData();
  vtkCellData* cellData = grid->GetCellData();
  for (int r = 0; r < int(borders.size()); ++r)
  {
    auto* other = vtkUnstructuredGrid::SafeDownCast(borders[std::size_t(r)]);
    if (r == rank || !other || other->GetNumberOfCells() == 0)
    {
      continue;
    }
    auto* otherIds = vtkIdTypeArray::SafeDownCast(other->GetPointData()->GetArray("GlobalIds"));
    if (!otherIds)
    {
      continue;
    }
    vtkNew<vtkIdList> theirs;
    std::vector<vtkIdType> corners;
    for (vtkIdType c = 0; c < other->GetNumberOfCells(); ++c)
    {
      other->GetCellPoints(c, theirs);
      bool touches = false;
      for (vtkIdType k = 0; k < theirs->GetNumberOfIds() && !touches; ++k)
      {
        touches = localOf.count(otherIds->GetValue(theirs->GetId(k))) > 0;
      }
      if (!touches)
      {
        continue;
      }
      corners.clear();
      for (vtkIdType k = 0; k < theirs->GetNumberOfIds(); ++k)
      {
        const vtkIdType q = theirs->GetId(k);
        auto [it, inserted] = localOf.emplace(otherIds->GetValue(q), grid->GetNumberOfPoints());
        if (inserted)
        {
          const vtkIdType id = grid->GetPoints()->InsertNextPoint(other->GetPoint(q));
          copyTuple(pointData, id, other->GetPointData(), q); // GlobalIds included
          numbering.ghosts->InsertValue(id, vtkDataSetAttributes::DUPLICATEPOINT);
        }
        corners.push_back(it->second);
      }
      const vtkIdType nc = grid->InsertNextCell(other->GetCellType(c), static_cast<vtkIdType>(corners.size()), corners.data());
      copyTuple(cellData, nc, other->GetCellData(), c);
      cellGhosts->InsertValue(nc, vtkDataSetAttributes::DUPLICATECELL);
    }
  }
  cellData->AddArray(cellGhosts);
}

} // namespace

void finishRankPart(vtkMultiProcessController* controller, const ruppert::RankPart& part, int ghostLevels,
  vtkUnstructuredGrid* grid)
{
  // An empty grid (the part could not be laid out) still takes part in every
  // collective call below.
  const bool laidOut = grid->GetNumberOfPoints() == static_cast<vtkIdType>(part.globalVertexIds.size());
  const PointNumbering numbering = numberPart(controller, part, laidOut, grid);
  if (ghostLevels <= 0)
  {
    return;
  }
  // One layer of ghost cells: each rank sends the triangles at its shared
  // vertices, and keeps of the others' those with a point it has.
  vtkSmartPointer<vtkUnstructuredGrid> border = borderCells(part, laidOut, grid);
  std::vector<vtkSmartPointer<vtkDataObject>> borders;
  controller->AllGather(border, borders);
  if (laidOut)
  {
    addGhostCells(borders, controller->GetLocalProcessId(), numbering, grid);
  }
}

} // namespace vtkRuppertDistributed
