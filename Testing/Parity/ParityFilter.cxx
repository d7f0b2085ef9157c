// ParityFilter.cxx — the "C++ filter" face of the parity suite (issue 20):
// vtkRuppertMeshFilter in a plain VTK pipeline, no tool and no ParaView.
//
//   ruppert-parity-filter JOBS
//
// JOBS is a text file, one mesh per line:
//
//   INPUT OUTPUT [Property=value ...]
//
// INPUT is a .poly/.node file (read by vtkTrianglePolyReader, as a user of the
// module would) or a .vtp file (vtkXMLPolyDataReader). Each Property is one
// of the filter's setters without "Set" (MinimumAngle, MaximumArea,
// MaximumAngle, MaximumEdgeLength, Domain, HoleDetection, SteinerPlacement,
// RelocateSteinerPoints, Coarsen, SmoothingIterations, ConformingSegments,
// SegmentSplitting), with a number; a property not given keeps the filter's
// default, which is the point of the defaults case. OUTPUT gets the filter's
// output as a binary legacy .vtk file (vtkUnstructuredGridWriter, the writer
// the tool uses for .vtk): the doubles exactly as the filter made them.
//
// Exit 0 when every job ran and its output has triangles; 1 (with a line on
// stderr naming the job) otherwise.
#include "vtkRuppertMeshFilter.h"
#include "vtkTrianglePolyReader.h"

#include "vtkAlgorithm.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridWriter.h"
#include "vtkXMLPolyDataReader.h"

#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

namespace
{

bool endsWith(const std::string& text, const std::string& tail)
{
  return text.size() >= tail.size() && text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

using Setter = std::function<void(vtkRuppertMeshFilter*, double)>;

const std::map<std::string, Setter>& setters()
{
  static const std::map<std::string, Setter> table = {
    { "MinimumAngle", [](vtkRuppertMeshFilter* f, double v) { f->SetMinimumAngle(v); } },
    { "MaximumArea", [](vtkRuppertMeshFilter* f, double v) { f->SetMaximumArea(v); } },
    { "MaximumAngle", [](vtkRuppertMeshFilter* f, double v) { f->SetMaximumAngle(v); } },
    { "MaximumEdgeLength", [](vtkRuppertMeshFilter* f, double v) { f->SetMaximumEdgeLength(v); } },
    { "Domain", [](vtkRuppertMeshFilter* f, double v) { f->SetDomain(static_cast<int>(v)); } },
    { "HoleDetection", [](vtkRuppertMeshFilter* f, double v) { f->SetHoleDetection(static_cast<int>(v)); } },
    { "SteinerPlacement",
      [](vtkRuppertMeshFilter* f, double v) { f->SetSteinerPlacement(static_cast<int>(v)); } },
    { "RelocateSteinerPoints",
      [](vtkRuppertMeshFilter* f, double v) { f->SetRelocateSteinerPoints(v != 0.0); } },
    { "Coarsen", [](vtkRuppertMeshFilter* f, double v) { f->SetCoarsen(v != 0.0); } },
    { "SmoothingIterations",
      [](vtkRuppertMeshFilter* f, double v) { f->SetSmoothingIterations(static_cast<int>(v)); } },
    { "ConformingSegments", [](vtkRuppertMeshFilter* f, double v) { f->SetConformingSegments(v != 0.0); } },
    { "SegmentSplitting",
      [](vtkRuppertMeshFilter* f, double v) { f->SetSegmentSplitting(static_cast<int>(v)); } },
  };
  return table;
}

// One job; an empty string when it went well, else what went wrong.
std::string runJob(const std::string& line)
{
  std::istringstream words(line);
  std::string input, output, word;
  words >> input >> output;
  if (output.empty())
  {
    return "expected INPUT OUTPUT [Property=value ...]";
  }
  vtkSmartPointer<vtkAlgorithm> reader;
  if (endsWith(input, ".poly") || endsWith(input, ".node"))
  {
    vtkNew<vtkTrianglePolyReader> poly;
    poly->SetFileName(input.c_str());
    reader = poly;
  }
  else if (endsWith(input, ".vtp"))
  {
    vtkNew<vtkXMLPolyDataReader> xml;
    xml->SetFileName(input.c_str());
    reader = xml;
  }
  else
  {
    return "unknown input format: " + input;
  }
  vtkNew<vtkRuppertMeshFilter> mesher;
  mesher->SetInputConnection(reader->GetOutputPort());
  while (words >> word)
  {
    const std::size_t equals = word.find('=');
    const auto setter = setters().find(word.substr(0, equals));
    if (equals == std::string::npos || setter == setters().end())
    {
      return "unknown property setting: " + word;
    }
    char* end = nullptr;
    const std::string text = word.substr(equals + 1);
    const double value = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0')
    {
      return "bad number in " + word;
    }
    setter->second(mesher, value);
  }
  mesher->Update();
  vtkUnstructuredGrid* grid = mesher->GetOutput();
  if (grid->GetNumberOfCells() == 0)
  {
    return "the filter made no triangles";
  }
  vtkNew<vtkUnstructuredGridWriter> writer;
  writer->SetInputData(grid);
  writer->SetFileName(output.c_str());
  writer->SetFileTypeToBinary();
  if (writer->Write() != 1)
  {
    return "cannot write " + output;
  }
  return std::string();
}

} // namespace

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::cerr << "usage: ruppert-parity-filter JOBS\n";
    return 2;
  }
  std::ifstream jobs(argv[1]);
  if (!jobs)
  {
    std::cerr << "ruppert-parity-filter: cannot read " << argv[1] << "\n";
    return 2;
  }
  int failed = 0;
  std::string line;
  while (std::getline(jobs, line))
  {
    if (line.empty())
    {
      continue;
    }
    const std::string problem = runJob(line);
    if (!problem.empty())
    {
      std::cerr << "ruppert-parity-filter: " << line << ": " << problem << "\n";
      ++failed;
    }
  }
  return failed == 0 ? 0 : 1;
}
