// TestToolWriters.cxx — ruppert-mesh's writers write the very bytes VTK's
// do: the legacy .vtk writer (Tools/LegacyGridWriter.h) those of
// vtkUnstructuredGridWriter, for linear and quadratic meshes and for 32- and
// 64-bit cell arrays; the .vtu writer with its own base64 encoder
// (Tools/XmlGridWriter.h) those of vtkXMLUnstructuredGridWriter, compressed
// or not, with the ranges cacheRanges computed. The file read back is the mesh, which the independent verifier
// checks.
#include "LegacyGridWriter.h"
#include "XmlGridWriter.h"

#include "FilterTestSupport.h"
#include "MeshVerifier.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkPointData.h"
#include "vtkNew.h"
#include "vtkRuppertMeshFilter.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridReader.h"
#include "vtkUnstructuredGridWriter.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

using namespace filtertest;

namespace
{

std::string fileBytes(const std::string& path)
{
  std::ifstream stream(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>());
}

std::string outputPath(const char* name)
{
  return std::string(RUPPERT_TEST_OUTPUT_DIR) + "/" + name;
}

// VTK's writer and ours on the same grid: the same bytes.
void expectSameFile(vtkUnstructuredGrid* grid, const char* name)
{
  const std::string theirs = outputPath((std::string(name) + "-vtk.vtk").c_str());
  const std::string ours = outputPath((std::string(name) + "-ours.vtk").c_str());
  vtkNew<vtkUnstructuredGridWriter> reference;
  reference->SetInputData(grid);
  reference->SetFileName(theirs.c_str());
  reference->SetFileTypeToBinary();
  ASSERT_EQ(reference->Write(), 1);
  vtkNew<ruppert_mesh::LegacyGridWriter> writer;
  writer->SetInputData(grid);
  writer->SetFileName(ours.c_str());
  writer->SetFileTypeToBinary();
  ASSERT_EQ(writer->Write(), 1);
  const std::string expected = fileBytes(theirs);
  ASSERT_GT(expected.size(), 1000u);
  EXPECT_TRUE(fileBytes(ours) == expected) << name << ": " << ours << " differs from " << theirs;
}

// VTK's XML writer and ours, inline base64 as the tool writes: the same bytes.
void expectSameXmlFile(vtkUnstructuredGrid* grid, const char* name, bool lz4)
{
  const std::string theirs = outputPath((std::string(name) + "-vtk.vtu").c_str());
  const std::string ours = outputPath((std::string(name) + "-ours.vtu").c_str());
  // Ours first, on a copy whose ranges only cacheRanges computed.
  vtkNew<vtkUnstructuredGrid> copy;
  copy->DeepCopy(grid);
  ruppert_mesh::cacheRanges(copy);
  vtkNew<vtkXMLUnstructuredGridWriter> reference;
  vtkNew<ruppert_mesh::XmlGridWriter> writer;
  for (vtkXMLUnstructuredGridWriter* w : { static_cast<vtkXMLUnstructuredGridWriter*>(writer), reference.Get() })
  {
    w->SetInputData(w == reference.Get() ? grid : copy.Get());
    w->SetFileName((w == reference.Get() ? theirs : ours).c_str());
    w->SetDataModeToBinary();
    if (lz4)
    {
      w->SetCompressorTypeToLZ4();
    }
    else
    {
      w->SetCompressorTypeToNone();
    }
    ASSERT_EQ(w->Write(), 1);
  }
  const std::string expected = fileBytes(theirs);
  ASSERT_GT(expected.size(), 1000u);
  EXPECT_TRUE(fileBytes(ours) == expected) << name << ": " << ours << " differs from " << theirs;
}

TEST(LegacyGridWriter, WritesVtksBytesAndTheMeshReadsBack)
{
  PolyBuilder input;
  std::vector<vtkIdType> outer, hole;
  input.square(0, 0, 1, 1, outer);
  input.polygon(outer);
  input.square(0.4, 0.4, 0.6, 0.6, hole);
  input.polygon(hole);
  // A point array the mesh carries: as a plain array (written in blocks)
  // and as the active scalars (VTK's writer writes the point data).
  vtkNew<vtkDoubleArray> f;
  f->SetName("f");
  for (vtkIdType i = 0; i < input.polyData->GetNumberOfPoints(); ++i)
  {
    f->InsertNextValue(0.25 * static_cast<double>(i));
  }
  input.polyData->GetPointData()->AddArray(f);
  for (int run = 0; run < 3; ++run)
  {
    const bool quadratic = run == 1;
    if (run == 2)
    {
      input.polyData->GetPointData()->SetScalars(f);
    }
    vtkNew<vtkRuppertMeshFilter> filter;
    filter->SetInputData(input.polyData);
    filter->SetMinimumAngle(30.0);
    filter->SetMaximumArea(0.001);
    filter->SetQuadraticTriangles(quadratic);
    filter->Update();
    vtkUnstructuredGrid* grid = filter->GetOutput();
    ASSERT_GT(grid->GetNumberOfCells(), 500);
    ASSERT_NE(grid->GetPointData()->GetArray("f"), nullptr);
    const char* names[3] = { "linear", "quadratic", "scalars" };
    expectSameFile(grid, (std::string("writer-") + names[run]).c_str());
    expectSameXmlFile(grid, (std::string("xml-lz4-") + names[run]).c_str(), true);
    expectSameXmlFile(grid, (std::string("xml-") + names[run]).c_str(), false);
    if (run != 0)
    {
      continue;
    }
    // The same cells in 64-bit storage.
    vtkNew<vtkUnstructuredGrid> wide;
    wide->DeepCopy(grid);
    vtkNew<vtkCellArray> cells64;
    cells64->DeepCopy(grid->GetCells());
    cells64->ConvertTo64BitStorage();
    wide->SetCells(grid->GetCellTypesArray(), cells64);
    ASSERT_TRUE(wide->GetCells()->IsStorage64Bit());
    expectSameFile(wide, "writer-64");

    vtkNew<vtkUnstructuredGridReader> reader;
    reader->SetFileName(outputPath("writer-linear-ours.vtk").c_str());
    reader->Update();
    const ExtractedMesh mesh = extract(reader->GetOutput());
    ASSERT_EQ(mesh.triangles.size(), static_cast<std::size_t>(3 * grid->GetNumberOfCells()));
    expectSquareWithHoleMeshVerified(mesh, input.pslg);
  }
}

} // namespace
