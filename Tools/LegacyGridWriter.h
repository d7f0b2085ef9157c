// LegacyGridWriter — ruppert-mesh's legacy .vtk writer: VTK's
// vtkUnstructuredGridWriter, with the cells of a binary file written from
// the grid's own arrays.
//
// VTK 9.2's writer first copies the cells, one at a time, into a new 64-bit
// vtkCellArray (to expand polyhedron faces) and the cell types into an int
// array: 36 bytes per triangle on top of the mesh, and a second at 7 M
// triangles. This writer writes the same bytes — OFFSETS and CONNECTIVITY
// as big-endian vtktypeint64, CELL_TYPES as big-endian int32 — straight
// from the grid's offsets, connectivity and types through a small buffer.
// The header, points, field, cell and point data are VTK's own code; ASCII
// files, polyhedra and cell arrays of other types than 32- or 64-bit
// integers go to VTK's writer whole.
#pragma once

#include "vtkUnstructuredGridWriter.h"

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
  LegacyGridWriter(const LegacyGridWriter&) = delete;
  void operator=(const LegacyGridWriter&) = delete;
};

} // namespace ruppert_mesh
