// vtkTrianglePolyReader — Triangle's .poly and .node files as vtkPolyData.
//
// The file is parsed by the engine (ruppert::readPolyFile, TrianglePolyFile.h);
// this class only lays the result out the way vtkRuppertMeshFilter reads it:
//   * points (double, z = 0): the file's vertices in file order, then its
//     hole points, then its region seeds;
//   * cells: first a VTK_VERTEX for every isolated point (one no segment
//     uses), then one for every hole point and region seed, then a VTK_LINE
//     per segment, in file order;
//   * point data `SeedKind` (int: 0 a vertex of the file, 1 a hole point,
//     2 a region seed), `RegionAttribute` and `RegionMaxArea` (double: the
//     region seed's attribute and maximum area, 0 elsewhere): seeds are
//     geometry, so a Transform moves them with the lines, and
//     vtkRuppertMeshFilter takes them as seeds, not as points to mesh;
//   * point data `VertexId` (the id written in the file, -1 at seeds),
//     `BoundaryMarker` (int, when the file has vertex markers; 0 at seeds)
//     and `Attribute0`, `Attribute1`, ... (double, one per vertex attribute;
//     0 at seeds);
//   * cell data `SegmentMarker` (int, when the file has segment markers;
//     0 on the vertex cells, Triangle's "no marker");
//   * field data `InputFormat` ("triangle-poly" or "triangle-node"): the
//     mesh filter's HoleDetection Auto then applies Triangle's meaning (only
//     hole points make holes);
//   * field data `HolePoints` (2 components: x, y) and `RegionSeeds`
//     (4 components: x, y, attribute, maximum area), possibly empty: the same
//     seeds as earlier versions wrote them, for scripts that read them there
//     (they are not transformed with the points; the mesh filter ignores them
//     when SeedKind is present).
// A .poly file with no vertices takes them from the .node file next to it.
// Piece requests (ParaView under MPI asks every rank for its piece): piece 0
// is the whole file, every other piece is empty; vtkRuppertMeshFilter
// gathers the pieces.
//
// Errors (missing or malformed file) are reported with one vtkErrorMacro line
// holding the parser's "file:line: reason" and give an empty output.
#pragma once

#include "RuppertMeshFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class RUPPERTMESHFILTERS_EXPORT vtkTrianglePolyReader : public vtkPolyDataAlgorithm
{
public:
  static vtkTrianglePolyReader* New();
  vtkTypeMacro(vtkTrianglePolyReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The .poly or .node file to read (the extension decides the format).
   */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  /**
   * 1 when the name ends in .poly or .node (any case), 0 otherwise: a cheap
   * test for reader factories, the file is not opened.
   */
  static int CanReadFile(const char* fileName);

protected:
  vtkTrianglePolyReader();
  ~vtkTrianglePolyReader() override;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* FileName = nullptr;

private:
  vtkTrianglePolyReader(const vtkTrianglePolyReader&) = delete;
  void operator=(const vtkTrianglePolyReader&) = delete;
};
