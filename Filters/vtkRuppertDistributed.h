// vtkRuppertDistributed — vtkRuppertMeshFilter under MPI (pvbatch, pvserver).
//
// ParaView runs a pipeline on every rank, and a source or filter upstream
// gives each rank a piece of the input: Sphere -> Slice hands every rank an
// open arc of the circle. A mesh of the domain needs all of its boundary, so
// the filter works in three steps when the controller has more than one
// process and the output is asked for in one piece per process (ParaView's
// piece = rank convention):
//   1. gather: every rank's input piece goes to every rank (AllGather), and
//      the pieces are appended in rank order. The PSLG is the small part
//      (lines, not the mesh); points shared by pieces are merged by exact
//      coordinates later, as always. Seeds and size-field inputs likewise;
//   2. every rank meshes the same input with the same options. The engine is
//      deterministic, so every rank computes the same mesh bit for bit:
//      interface points are identical on both sides by construction;
//   3. keepPiece: each rank keeps a contiguous part of the triangles (a run
//      of the Hilbert curve through the triangle centroids, balanced by count)
//      with the point array GlobalIds (the point's index in the whole mesh,
//      set as the GlobalIds attribute) and, when the pipeline asks for ghost
//      levels, layers of ghost cells (vtkGhostType).
// A large size-bounded mesh is instead refined in parts, one per rank
// (ruppert::generateMeshOfRank, Filters/Engine/ParallelMesher.h): every rank
// computes the same coarse mesh and interfaces and refines only its part;
// finishRankPart numbers and joins the parts.
// After meshing, one AllReduce of a success flag makes an error on one rank
// an error on all (every rank then gives an empty output), never a deadlock:
// every rank takes part in each collective call exactly once per execution.
// A private header of the RuppertMesh::RuppertMeshFilters module.
#pragma once

#include "ParallelMesher.h"
#include "vtkSmartPointer.h"

#include <string>

class vtkDataObject;
class vtkDataSet;
class vtkMultiProcessController;
class vtkPolyData;
class vtkUnstructuredGrid;

namespace vtkRuppertDistributed
{

// True when the input is spread over the controller's processes: more than
// one process and the output asked for in as many pieces.
bool isDistributed(vtkMultiProcessController* controller, int requestedPieces);

// Every rank's piece, appended in rank order (empty pieces skipped). Point
// and cell arrays that every non-empty piece has are kept; field data is the
// first non-empty piece's. Collective: every rank must call it.
vtkSmartPointer<vtkPolyData> gatherPolyData(vtkMultiProcessController* controller, vtkPolyData* piece);

// The same for any dataset (seeds, a size-field background): pieces appended
// into one vtkUnstructuredGrid, or the one non-empty piece itself. Null in,
// null out on every rank when no rank has one. Collective.
vtkSmartPointer<vtkDataSet> gatherDataSet(vtkMultiProcessController* controller, vtkDataSet* piece);

// Did every rank succeed? `failure` is this rank's error message (empty when
// it succeeded). Returns the message of the lowest failing rank, prefixed by
// its rank, or "" when all succeeded. Collective.
std::string firstFailure(vtkMultiProcessController* controller, const std::string& failure);

// Keep piece `piece` of `pieces` of the whole mesh `whole`: the triangles
// whose centroids fall in that run of the Hilbert curve (equal counts, to one
// triangle), plus `ghostLevels` layers of neighbouring triangles (sharing a
// point) marked as duplicate cells, and the points they use with their point
// arrays, GlobalIds (whole-mesh point ids) and point ghost marks (a point is
// owned by the lowest piece whose own triangles use it). Cell arrays and
// field data are kept. `whole` is left unchanged.
void keepPiece(vtkUnstructuredGrid* whole, int piece, int pieces, int ghostLevels, vtkUnstructuredGrid* out);

// Refinement in parts across the ranks (ruppert::generateMeshOfRank): the
// engine's exchanges on the controller (an all-gather of 64-bit values).
ruppert::PartExchange partExchange(vtkMultiProcessController* controller);

// After a rank's part was laid out as a grid (one point per part vertex, in
// order): the point array GlobalIds (the engine's numbering over all parts),
// point ghost marks where another rank owns the point, GlobalCellIds (the
// ranks' triangles one after the other), the whole mesh's Triangles,
// OutputVertices and Converged in the field data, and, when the pipeline
// asks for ghost levels, one layer of ghost cells: the other ranks'
// triangles that share a point with this rank's, with their point and cell
// data. Collective (call it on every rank, with an empty grid where the
// part could not be laid out).
void finishRankPart(vtkMultiProcessController* controller, const ruppert::RankPart& part, int ghostLevels,
  vtkUnstructuredGrid* grid);

} // namespace vtkRuppertDistributed
