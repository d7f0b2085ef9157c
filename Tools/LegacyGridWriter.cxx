// LegacyGridWriter.cxx — see the header.
#include "LegacyGridWriter.h"

#include "vtkByteSwap.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataSetAttributes.h"
#include "vtkInformation.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkObjectFactory.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <string>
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

// The legacy type name of the arrays writeFieldArrays writes, or null.
const char* legacyTypeName(vtkAbstractArray* array)
{
  switch (array->GetDataType())
  {
    case VTK_DOUBLE:
      return "double";
    case VTK_FLOAT:
      return "float";
    case VTK_INT:
      return "int";
    case VTK_UNSIGNED_CHAR:
      return "unsigned_char";
    case VTK_ID_TYPE:
      return "vtkIdType"; // written as 32-bit ints, as VTK does
    default:
      return nullptr;
  }
}

// Whether VTK would write `attributes` as one FIELD of plain arrays: no
// active attribute (SCALARS, VECTORS, ...), every array of a type above,
// named without characters VTK escapes, with no component names or
// information (METADATA); and at least one array.
bool plainFieldArrays(vtkDataSetAttributes* attributes)
{
  if (!attributes || attributes->GetNumberOfArrays() == 0)
  {
    return false;
  }
  for (int a = 0; a < vtkDataSetAttributes::NUM_ATTRIBUTES; ++a)
  {
    if (attributes->GetAbstractAttribute(a))
    {
      return false;
    }
  }
  for (int i = 0; i < attributes->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* array = attributes->GetAbstractArray(i);
    const char* name = array ? array->GetName() : nullptr;
    if (!name || !*name || !legacyTypeName(array) || !vtkDataArray::SafeDownCast(array) ||
      array->HasAComponentName() || (array->HasInformation() && array->GetInformation()->GetNumberOfKeys() > 0))
    {
      return false;
    }
    for (const char* c = name; *c; ++c)
    {
      if (!std::isalnum(static_cast<unsigned char>(*c)) && *c != '_')
      {
        return false;
      }
    }
  }
  return true;
}

// `label count` and the FIELD of plain arrays as VTK writes it, each array's
// values big-endian through a small buffer (VTK writes them one at a time).
template <typename T>
bool writeValues(ostream& stream, vtkAbstractArray* array)
{
  const T* values = static_cast<const T*>(array->GetVoidPointer(0));
  const vtkIdType count = array->GetNumberOfValues();
  switch (array->GetDataType())
  {
    case VTK_ID_TYPE:
      return writeBigEndian<vtkTypeInt32>(stream, values, count);
    case VTK_UNSIGNED_CHAR:
      stream.write(static_cast<const char*>(array->GetVoidPointer(0)), static_cast<std::streamsize>(count));
      return !stream.fail();
    default:
      return writeBigEndian<T>(stream, values, count);
  }
}

bool writeFieldArrays(ostream& stream, vtkDataSetAttributes* attributes, const char* label, vtkIdType count)
{
  stream << label << " " << count << "\n";
  stream << "FIELD FieldData " << attributes->GetNumberOfArrays() << "\n";
  for (int i = 0; i < attributes->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* array = attributes->GetAbstractArray(i);
    stream << array->GetName() << " " << array->GetNumberOfComponents() << " " << array->GetNumberOfTuples() << " "
           << legacyTypeName(array) << "\n";
    bool written = false;
    switch (array->GetDataType())
    {
      case VTK_DOUBLE:
        written = writeValues<double>(stream, array);
        break;
      case VTK_FLOAT:
        written = writeValues<float>(stream, array);
        break;
      case VTK_INT:
        written = writeValues<int>(stream, array);
        break;
      case VTK_UNSIGNED_CHAR:
        written = writeValues<unsigned char>(stream, array);
        break;
      default:
        written = writeValues<vtkIdType>(stream, array);
        break;
    }
    stream << "\n";
    if (!written || stream.fail())
    {
      return false;
    }
  }
  return true;
}

// POINTS as VTK writes double or float points without metadata; false
// (nothing written) for any other.
bool plainPoints(vtkPoints* points)
{
  vtkDataArray* data = points ? points->GetData() : nullptr;
  return data && (data->GetDataType() == VTK_DOUBLE || data->GetDataType() == VTK_FLOAT) &&
    data->GetNumberOfComponents() == 3 && !data->HasAComponentName() &&
    !(data->HasInformation() && data->GetInformation()->GetNumberOfKeys() > 0);
}

bool writePoints(ostream& stream, vtkPoints* points)
{
  vtkDataArray* data = points->GetData();
  stream << "POINTS " << points->GetNumberOfPoints() << " " << legacyTypeName(data) << "\n";
  const bool written = data->GetDataType() == VTK_DOUBLE ? writeValues<double>(stream, data)
                                                         : writeValues<float>(stream, data);
  stream << "\n";
  return written && !stream.fail();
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
    written = this->WriteDataSetData(stream, input) && (plainPoints(input->GetPoints()) ? writePoints(*stream, input->GetPoints())
                                         : this->WritePoints(stream, input->GetPoints()) != 0) &&
      (ids32 ? writeCells<vtkTypeInt32Array>(*stream, cells) : writeCells<vtkTypeInt64Array>(*stream, cells)) &&
      writeCellTypes(*stream, input->GetCellTypesArray()) && this->writeAttributes(stream, input, true) &&
      this->writeAttributes(stream, input, false);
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

bool LegacyGridWriter::writeAttributes(ostream* stream, vtkUnstructuredGrid* grid, bool cells)
{
  vtkDataSetAttributes* attributes =
    cells ? static_cast<vtkDataSetAttributes*>(grid->GetCellData()) : grid->GetPointData();
  if (!plainFieldArrays(attributes))
  {
    return cells ? this->WriteCellData(stream, grid) != 0 : this->WritePointData(stream, grid) != 0;
  }
  return cells ? writeFieldArrays(*stream, attributes, "CELL_DATA", grid->GetNumberOfCells())
               : writeFieldArrays(*stream, attributes, "POINT_DATA", grid->GetNumberOfPoints());
}

} // namespace ruppert_mesh
