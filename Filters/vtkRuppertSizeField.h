// vtkRuppertSizeField.h — the size field of vtkRuppertMeshFilter: the longest
// edge wanted at a point, read from a point array of a background dataset.
//
// The background is either a second input of the filter (any vtkDataSet: a
// mesh, an image, with a point array of sizes) or, when only the input has
// the array, the input's own constrained Delaunay triangulation (the filter
// run without refinement over the convex hull), whose point data carries the
// array interpolated linearly along the input lines and barycentrically
// between them: sizes given at input points spread to the whole domain.
// A point is located with a static cell locator (images locate themselves)
// and the array interpolated with the cell's weights; outside the background
// the field asks for nothing (0). Not thread-safe: one per filter run.
#pragma once

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkAbstractCellLocator;
class vtkDataArray;
class vtkDataSet;
class vtkGenericCell;

class vtkRuppertSizeField
{
public:
  // `background` with a one-component point array `arrayName`. Returns an
  // empty message on success, else why the field cannot be used.
  std::string Build(vtkDataSet* background, const std::string& arrayName);

  // The size at p (3D, in the background's space); 0 outside the background
  // or where the array is not positive.
  double Evaluate(const double p[3]);

private:
  vtkSmartPointer<vtkDataSet> Background;
  vtkDataArray* Sizes = nullptr;
  vtkSmartPointer<vtkAbstractCellLocator> Locator;
  vtkSmartPointer<vtkGenericCell> Cell;
  std::vector<double> Weights;
  double Tolerance2 = 0.0; // squared search tolerance, from the background's extent
};
