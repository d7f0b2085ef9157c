// vtkRuppertBlockInput.cxx — see the header.
#include "vtkRuppertBlockInput.h"

#include "vtkRuppertMeshInput.h"
#include "vtkRuppertPlanarInput.h"

#include "vtkAppendFilter.h"
#include "vtkCellData.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDataObjectTreeIterator.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkUnstructuredGrid.h"

#include <string>

namespace vtkRuppertBlockInput
{

namespace
{

using vtkRuppertPlanarInput::GraphError;

// A shallow copy of `leaf` (a point set checked to be polydata or a grid)
// with the cell array `name`: the leaf's own one-component values, else
// `index` on every cell.
vtkSmartPointer<vtkDataSet> withRegion(vtkPointSet* leaf, const std::string& name, int index)
{
  vtkSmartPointer<vtkDataSet> copy;
  copy.TakeReference(leaf->NewInstance());
  copy->ShallowCopy(leaf);
  vtkDataArray* own = leaf->GetCellData()->GetArray(name.c_str());
  vtkNew<vtkDoubleArray> region;
  region->SetName(name.c_str());
  region->SetNumberOfValues(leaf->GetNumberOfCells());
  const bool useOwn = own && own->GetNumberOfComponents() == 1;
  for (vtkIdType c = 0; c < leaf->GetNumberOfCells(); ++c)
  {
    region->SetValue(c, useOwn ? own->GetComponent(c, 0) : static_cast<double>(index));
  }
  copy->GetCellData()->RemoveArray(name.c_str());
  copy->GetCellData()->AddArray(region);
  return copy;
}

} // namespace

vtkSmartPointer<vtkUnstructuredGrid> combineBlocks(vtkCompositeDataSet* input, const char* regionArray)
{
  const std::string name = regionArray && *regionArray ? regionArray : "Region";
  vtkSmartPointer<vtkCompositeDataIterator> leaves;
  leaves.TakeReference(input->NewIterator());
  leaves->SkipEmptyNodesOff();
  if (auto* tree = vtkDataObjectTreeIterator::SafeDownCast(leaves))
  {
    tree->VisitOnlyLeavesOn();
    tree->TraverseSubTreeOn();
  }
  vtkNew<vtkAppendFilter> append;
  append->MergePointsOn();
  int index = 0;
  for (leaves->InitTraversal(); !leaves->IsDoneWithTraversal(); leaves->GoToNextItem(), ++index)
  {
    vtkDataObject* leaf = leaves->GetCurrentDataObject();
    if (!leaf)
    {
      continue;
    }
    auto* points = vtkPointSet::SafeDownCast(leaf);
    if (!vtkPolyData::SafeDownCast(leaf) && !vtkUnstructuredGrid::SafeDownCast(leaf))
    {
      throw GraphError{ "block " + std::to_string(index) + " is a " + leaf->GetClassName() +
        ": only vtkPolyData and vtkUnstructuredGrid blocks can be meshed" };
    }
    try
    {
      vtkRuppertMeshInput::readCells(points); // the 3D cell check, naming the leaf
    }
    catch (const GraphError& error)
    {
      throw GraphError{ "block " + std::to_string(index) + ": " + error.message };
    }
    if (points->GetNumberOfPoints() > 0)
    {
      append->AddInputData(withRegion(points, name, index));
    }
  }
  auto combined = vtkSmartPointer<vtkUnstructuredGrid>::New();
  if (append->GetNumberOfInputConnections(0) > 0)
  {
    append->Update();
    combined->ShallowCopy(append->GetOutput());
  }
  return combined;
}

} // namespace vtkRuppertBlockInput
