// InputReaders.cxx — see the header.
#include "InputReaders.h"

#include "AppendedDataReaders.h"
#include "CommandLine.h"
#include "ToolFailure.h"
#include "TriangleMeshFiles.h"
#include "VtkMessages.h"
#include "vtkTrianglePolyReader.h"

#include "vtkAlgorithm.h"
#include "vtkDataSet.h"
#include "vtkGenericDataObjectReader.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkTrivialProducer.h"
#include "vtkUnstructuredGrid.h"

#include <fstream>

namespace ruppert_mesh
{

namespace
{

vtkSmartPointer<vtkAlgorithm> makeReader(const std::string& path)
{
  const std::string extension = lowerExtension(path);
  if (extension == ".poly" || extension == ".node")
  {
    auto reader = vtkSmartPointer<vtkTrianglePolyReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  }
  if (extension == ".vtp" || extension == ".vtu")
  {
    return makeXmlReader(path);
  }
  if (extension == ".ele")
  {
    auto producer = vtkSmartPointer<vtkTrivialProducer>::New();
    producer->SetOutput(readTriangleMesh(path));
    return producer;
  }
  // Legacy .vtk: polydata or an unstructured grid.
  auto reader = vtkSmartPointer<vtkGenericDataObjectReader>::New();
  reader->SetFileName(path.c_str());
  return reader;
}

// A background dataset for --size-field: any XML VTK dataset, or a legacy
// .vtk file of any dataset type.
vtkSmartPointer<vtkAlgorithm> makeDatasetReader(const std::string& path)
{
  if (lowerExtension(path) == ".vtk")
  {
    auto reader = vtkSmartPointer<vtkGenericDataObjectReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  }
  return makeXmlReader(path);
}

} // namespace

vtkSmartPointer<vtkAlgorithm> readInput(
  const std::string& path, CollectingOutputWindow* messages, ProgressLine* progress)
{
  if (!std::ifstream(path))
  {
    throw Failure{ "cannot open INPUT " + path, kExitInput };
  }
  vtkSmartPointer<vtkAlgorithm> reader = makeReader(path);
  if (progress)
  {
    progress->watch(reader, "reading");
  }
  reader->Update();
  if (progress)
  {
    progress->clear();
  }
  messages->throwIfError(path);
  vtkDataObject* data = reader->GetOutputDataObject(0);
  if (!vtkPolyData::SafeDownCast(data) && !vtkUnstructuredGrid::SafeDownCast(data))
  {
    throw Failure{ path + (lowerExtension(path) == ".vtk" ? ": not a legacy VTK polydata or unstructured grid file"
                                                          : ": neither polydata nor an unstructured grid"),
      kExitInput };
  }
  return reader;
}

vtkSmartPointer<vtkAlgorithm> readSizeField(
  const std::string& path, const std::string& sizeArray, CollectingOutputWindow* messages)
{
  const std::string extension = lowerExtension(path);
  const bool known = extension == ".vtk" || extension == ".vtu" || extension == ".vti" || extension == ".vtp" ||
    extension == ".vts" || extension == ".vtr";
  if (!known)
  {
    throw Failure{ "--size-field " + path + ": expected a .vtu, .vti, .vtp, .vts, .vtr or .vtk file", kExitUsage };
  }
  if (!std::ifstream(path))
  {
    throw Failure{ "cannot open --size-field " + path, kExitInput };
  }
  vtkSmartPointer<vtkAlgorithm> background = makeDatasetReader(path);
  background->Update();
  messages->throwIfError(path);
  auto* dataset = vtkDataSet::SafeDownCast(background->GetOutputDataObject(0));
  if (!dataset || dataset->GetNumberOfPoints() == 0)
  {
    throw Failure{ path + ": not a dataset with points", kExitInput };
  }
  if (!dataset->GetPointData()->GetArray(sizeArray.c_str()))
  {
    throw Failure{ path + ": no point array named " + sizeArray, kExitInput };
  }
  return background;
}

} // namespace ruppert_mesh
