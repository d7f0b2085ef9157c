// LegacyGridWriter.cxx — see the header.
#include "LegacyGridWriter.h"

#include "vtkByteSwap.h"
#include "vtkCellArray.h"
#include "vtkObjectFactory.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cstdio>
#include <vector>

namespace ruppert_mesh
{

vtkStandardNewMacro(LegacyGridWriter);

namespace
{

// `count` values of `values` as big-endian Out, through a buffer of 64 K.
template <typename Out, typename In>
bool writeBigEndian(ostream& stream, const In* values, vtkIdType count)
{
  constexpr vtkIdType kBuffer = 65536;
  std::vector<Out> buffer(static_cast<std::size_t>(std::min(count, kBuffer)));
  for (vtkIdType first = 0; first < count; first += kBuffer)
  {
    const vtkIdType n = std::min(kBuffer, count - first);
    for (vtkIdType i = 0; i < n; ++i)
    {
      buffer[static_cast<std::size_t>(i)] = static_cast<Out>(values[first + i]);
    }
    if (sizeof(Out) == 8)
    {
      vtkByteSwap::Swap8BERange(buffer.data(), static_cast<std::size_t>(n));
    }
    else
    {
      vtkByteSwap::Swap4BERange(buffer.data(), static_cast<std::size_t>(n));
    }
    stream.write(reinterpret_cast<const char*>(buffer.data()), static_cast<std::streamsize>(n * sizeof(Out)));
  }
  return !stream.fail();
}

// CELLS as VTK 9.2's legacy writer lays them out for a binary file.
template <typename IdArray>
bool writeCells(ostream& stream, vtkCellArray* cells)
{
  auto* offsets = IdArray::FastDownCast(cells->GetOffsetsArray());
  auto* connectivity = IdArray::FastDownCast(cells->GetConnectivityArray());
  stream << "CELLS " << offsets->GetNumberOfValues() << " " << connectivity->GetNumberOfValues() << "\n";
  stream << "OFFSETS vtktypeint64\n";
  writeBigEndian<vtkTypeInt64>(stream, offsets->GetPointer(0), offsets->GetNumberOfValues());
  stream << "\nCONNECTIVITY vtktypeint64\n";
  writeBigEndian<vtkTypeInt64>(stream, connectivity->GetPointer(0), connectivity->GetNumberOfValues());
  stream << "\n";
  return !stream.fail();
}

bool writeCellTypes(ostream& stream, vtkUnsignedCharArray* types)
{
  stream << "CELL_TYPES " << types->GetNumberOfValues() << "\n";
  writeBigEndian<vtkTypeInt32>(stream, types->GetPointer(0), types->GetNumberOfValues());
  stream << "\n";
  return !stream.fail();
}

} // namespace

void LegacyGridWriter::WriteData()
{
  vtkUnstructuredGrid* input = vtkUnstructuredGrid::SafeDownCast(this->GetInput());
  vtkCellArray* cells = input ? input->GetCells() : nullptr;
  const bool ids64 = cells && cells->IsStorage64Bit();
  const bool ids32 = cells && !ids64 && vtkTypeInt32Array::FastDownCast(cells->GetConnectivityArray());
  if (!input || this->FileType != VTK_BINARY || input->GetFaces() || !input->GetCellTypesArray() || !(ids32 || ids64))
  {
    this->Superclass::WriteData();
    return;
  }
  ostream* stream = this->OpenVTKFile(); // reports its own failure
  if (!stream)
  {
    return;
  }
  bool written = this->WriteHeader(stream);
  if (written)
  {
    *stream << "DATASET UNSTRUCTURED_GRID\n";
    written = this->WriteDataSetData(stream, input) && this->WritePoints(stream, input->GetPoints()) &&
      (ids32 ? writeCells<vtkTypeInt32Array>(*stream, cells) : writeCells<vtkTypeInt64Array>(*stream, cells)) &&
      writeCellTypes(*stream, input->GetCellTypesArray()) && this->WriteCellData(stream, input) &&
      this->WritePointData(stream, input);
  }
  if (!written)
  {
    vtkErrorMacro("Ran out of disk space; deleting file: " << this->FileName);
    this->CloseVTKFile(stream);
    std::remove(this->FileName);
    return;
  }
  this->CloseVTKFile(stream);
}

} // namespace ruppert_mesh
