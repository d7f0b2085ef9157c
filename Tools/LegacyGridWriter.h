// LegacyGridWriter — ruppert-mesh's legacy .vtk writer: VTK's
// vtkUnstructuredGridWriter, with the cells of a binary file written from
// the grid's own arrays.
//
// VTK 9.2's writer first copies the cells, one at a time, into a new 64-bit
// vtkCellArray (to expand polyhedron faces) and the cell types into an int
// array: 36 bytes per triangle on top of the mesh, and a second at 7 M
// triangles. This writer writes the same bytes — OFFSETS and CONNECTIVITY
// as big-endian vtktypeint64, CELL_TYPES as big-endian int32 — straight
// from the grid's offsets, connectivity and types through a small buffer;
// and cell and point data made of plain arrays (double, float, int,
// unsigned char, vtkIdType; no active attribute, no metadata), which VTK
// writes one value per ostream call, in blocks, and so the points. The
// header and field data are VTK's own code, as are cell and point data of any other
// kind; ASCII files, polyhedra and cell arrays of other types than 32- or
// 64-bit integers go to VTK's writer whole.
#pragma once

#include "vtkUnstructuredGridWriter.h"

class vtkUnstructuredGrid;

namespace ruppert_mesh
{

class LegacyGridWriter : public vtkUnstructuredGridWriter
{
public:
  static LegacyGridWriter* New();
  vtkTypeMacro(LegacyGridWriter, vtkUnstructuredGridWriter);

protected:
  LegacyGridWriter() = default;
  ~LegacyGridWriter() override = default;
  void WriteData() override;

private:
  // The cell or point data: as one FIELD of plain arrays (see the .cxx), or
  // by VTK's writer when they are anything else.
  bool writeAttributes(ostream* stream, vtkUnstructuredGrid* grid, bool cells);

  LegacyGridWriter(const LegacyGridWriter&) = delete;
  void operator=(const LegacyGridWriter&) = delete;
};

} // namespace ruppert_mesh
