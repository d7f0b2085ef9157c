// vtkRuppertSizeField.cxx
#include "vtkRuppertSizeField.h"

#include "vtkCell.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkGenericCell.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkStaticCellLocator.h"

#include <algorithm>
#include <cmath>

std::string vtkRuppertSizeField::Build(vtkDataSet* background, const std::string& arrayName)
{
  if (!background || background->GetNumberOfCells() == 0)
  {
    return "the size field dataset has no cells";
  }
  vtkDataArray* sizes = background->GetPointData()->GetArray(arrayName.c_str());
  if (!sizes)
  {
    return "the size field dataset has no point array '" + arrayName + "'";
  }
  if (sizes->GetNumberOfComponents() != 1)
  {
    return "the size array '" + arrayName + "' has " + std::to_string(sizes->GetNumberOfComponents()) +
      " components; one (the edge length wanted) is needed";
  }
  this->Background = background;
  this->Sizes = sizes;
  this->Cell = vtkSmartPointer<vtkGenericCell>::New();
  this->Weights.assign(std::max(8, background->GetMaxCellSize()), 0.0);
  // A little tolerance: points on the background's edges (the input's own
  // triangulation shares the domain's boundary) must be found.
  const double* bounds = background->GetBounds();
  const double extent = std::max({ bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4] });
  this->Tolerance2 = 1e-20 * extent * extent;
  if (!vtkImageData::SafeDownCast(background))
  {
    this->Locator = vtkSmartPointer<vtkStaticCellLocator>::New();
    this->Locator->SetDataSet(background);
    this->Locator->BuildLocator();
  }
  return {};
}

double vtkRuppertSizeField::Evaluate(const double p[3])
{
  double x[3] = { p[0], p[1], p[2] };
  double pcoords[3];
  int subId = 0;
  vtkIdType cellId;
  if (this->Locator)
  {
    // FindCell leaves the cell found in this->Cell.
    cellId = this->Locator->FindCell(x, this->Tolerance2, this->Cell, subId, pcoords, this->Weights.data());
  }
  else
  {
    cellId =
      this->Background->FindCell(x, nullptr, this->Cell, -1, this->Tolerance2, subId, pcoords, this->Weights.data());
    if (cellId >= 0)
    {
      this->Background->GetCell(cellId, this->Cell);
    }
  }
  if (cellId < 0)
  {
    return 0.0;
  }
  double size = 0.0;
  const vtkIdType n = this->Cell->GetNumberOfPoints();
  for (vtkIdType i = 0; i < n; ++i)
  {
    size += this->Weights[i] * this->Sizes->GetComponent(this->Cell->GetPointId(i), 0);
  }
  return std::isfinite(size) && size > 0.0 ? size : 0.0;
}
