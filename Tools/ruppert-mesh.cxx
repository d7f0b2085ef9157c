// ruppert-mesh — mesh a PSLG from the command line with vtkRuppertMeshFilter.
//
// A plain VTK pipeline: reader (by input extension) -> vtkRuppertMeshFilter ->
// writer (by output extension). The parts, each in its own file:
//   CommandLine.h   the options (CLI11), their checks and the --help text;
//   InputReaders.h  reading INPUT and the --size-field background;
//   VtkMessages.h   VTK's errors and warnings collected, the progress line;
//   StatsReport.h   the --stats JSON (nlohmann/json) and the summary;
//   ToolFailure.h   the one-line failure and its exit status;
//   LegacyGridWriter.h, XmlGridWriter.h  the .vtk and .vtu writers.
// A failure ends with exactly one line on stderr and a non-zero exit status.
#include "CommandLine.h"
#include "InputReaders.h"
#include "LegacyGridWriter.h"
#include "StatsReport.h"
#include "TableDescription.h"
#include "ToolFailure.h"
#include "TriangleMeshFiles.h"
#include "VtkMessages.h"
#include "XmlGridWriter.h"

#include "vtkRuppertMeshFilter.h"

#include "vtkAlgorithm.h"
#include "vtkCellData.h"
#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <exception>
#include <fstream>
#include <iostream>
#include <string>

namespace
{

using namespace ruppert_mesh;

// The filter, set up as the options say.
void configure(vtkRuppertMeshFilter* mesher, const Options& options)
{
  mesher->SetMinimumAngle(options.minAngle);
  mesher->SetMaximumAngle(options.maxAngle);
  mesher->SetMaximumArea(options.maxArea);
  mesher->SetMaximumEdgeLength(options.maxEdge);
  mesher->SetMaximumSteinerPoints(static_cast<vtkIdType>(options.maxSteiner));
  mesher->SetDomain(options.domain);
  mesher->SetHoleDetection(options.holes);
  mesher->SetConformingSegments(options.conforming);
  mesher->SetSteinerPlacement(options.placement); // OffCenters stays on: the placement alone decides
  mesher->SetRelocateSteinerPoints(options.relocate);
  mesher->SetCoarsen(options.coarsen);
  mesher->SetSegmentSplitting(options.segmentSplitting);
  mesher->SetRefine(options.refine);
  mesher->SetSmoothingIterations(options.smooth);
  mesher->SetNumberOfThreads(options.threads);
  if (!options.sizeArray.empty())
  {
    mesher->SetSizeArrayName(options.sizeArray.c_str());
  }
  if (!options.traceFile.empty())
  {
    mesher->SetTraceFile(options.traceFile.c_str());
  }
  mesher->SetQuadraticTriangles(options.quadratic);
  mesher->SetMeshInput(options.meshInput);
  if (!options.regionArray.empty())
  {
    mesher->SetRegionArrayName(options.regionArray.c_str());
  }
  if (!options.areaArray.empty())
  {
    mesher->SetAreaArrayName(options.areaArray.c_str());
  }
  // The filter takes MB; 0 (the available memory) and -1 (no check) mean the same there.
  mesher->SetMaximumMemory(options.maxMemory > 0 ? static_cast<double>(options.maxMemory) / 1048576.0
                                                 : static_cast<double>(options.maxMemory));
}

// Writes the mesh as options.output says (.vtu or legacy .vtk); false when
// the writer failed without saying why.
bool writeMesh(vtkUnstructuredGrid* mesh, const Options& options, ProgressLine& progress)
{
  int written = 0;
  if (lowerExtension(options.output) == ".vtu")
  {
    vtkNew<XmlGridWriter> writer; // VTK's, with a faster base64 encoder
    writer->SetInputData(mesh);
    writer->SetFileName(options.output.c_str());
    // Inline base64 ("binary"), not raw appended data: Debian 12's expat
    // (2.5.0-1+deb12u5, with reparse deferral) makes ParaView 5.11's XML reader
    // fail on raw appended data ("junk after document element"), so files in
    // that mode could not be opened in ParaView on the very machine we target.
    writer->SetDataModeToBinary();
    writer->SetCompressorTypeToLZ4(); // several times faster than zlib on big meshes
    cacheRanges(mesh);                // the RangeMin/RangeMax the writer writes, in one pass
    if (!options.quiet)
    {
      progress.watch(writer, "writing");
    }
    written = writer->Write();
  }
  else
  {
    vtkNew<LegacyGridWriter> writer; // VTK's bytes, without its copy of the cells
    writer->SetInputData(mesh);
    writer->SetFileName(options.output.c_str());
    writer->SetFileTypeToBinary();
    if (!options.quiet)
    {
      progress.watch(writer, "writing");
    }
    written = writer->Write();
  }
  progress.clear();
  return written != 0;
}

int run(int argc, char* argv[], CollectingOutputWindow* messages)
{
  const Options options = parseArguments(argc, argv);
  if (options.help)
  {
    std::cout << usage();
    return 0;
  }
  if (options.describe)
  {
    describeTables(std::cout);
    return 0;
  }
  if (!std::ifstream(options.input))
  {
    throw Failure{ "cannot open INPUT " + options.input, kExitInput };
  }
  if (!options.sizeField.empty() && options.sizeArray.empty())
  {
    throw Failure{ "--size-field " + options.sizeField + " needs --size-array NAME (the point array to read from it)",
      kExitUsage };
  }

  ProgressLine progress;
  vtkSmartPointer<vtkAlgorithm> reader = readInput(options.input, messages, options.quiet ? nullptr : &progress);
  vtkNew<vtkRuppertMeshFilter> mesher;
  mesher->SetInputConnection(reader->GetOutputPort());
  configure(mesher, options);
  if (options.areaArray.empty() && lowerExtension(options.input) == ".ele")
  {
    // A .area file beside the .ele: its bounds, as Triangle's -ra reads them.
    auto* grid = vtkUnstructuredGrid::SafeDownCast(reader->GetOutputDataObject(0));
    if (grid && grid->GetCellData()->GetArray(kTriangleMaxArea))
    {
      mesher->SetAreaArrayName(kTriangleMaxArea);
    }
  }
  vtkSmartPointer<vtkAlgorithm> background;
  if (!options.sizeField.empty())
  {
    background = readSizeField(options.sizeField, options.sizeArray, messages);
    mesher->SetInputConnection(2, background->GetOutputPort());
  }

  if (!options.quiet)
  {
    progress.watch(mesher, "meshing");
  }
  mesher->Update();
  progress.clear();
  messages->throwIfError(options.input, options.traceFile);
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  if (!mesh || mesh->GetNumberOfCells() == 0)
  {
    throw Failure{ options.input + ": the mesh has no triangles (no points, or no region to mesh)", kExitInput };
  }

  const bool written = writeMesh(mesh, options, progress);
  messages->throwIfError(options.output);
  if (!written)
  {
    throw Failure{ options.output + ": cannot write the mesh", kExitInput };
  }

  if (!options.statsFile.empty())
  {
    writeStatsJson(options, mesh, messages->Warnings);
  }
  if (!options.quiet)
  {
    for (const std::string& warning : messages->Warnings)
    {
      std::cerr << "ruppert-mesh: warning: " << warning << "\n";
    }
    printSummary(options, mesh);
  }
  return 0;
}

} // namespace

int main(int argc, char* argv[])
{
  // VTK's logger would print errors on stderr a second time.
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  vtkNew<CollectingOutputWindow> messages;
  vtkOutputWindow::SetInstance(messages);
  try
  {
    return run(argc, argv, messages);
  }
  catch (const Failure& failure)
  {
    std::cerr << "ruppert-mesh: " << failure.message << std::endl;
    return failure.exitCode;
  }
  catch (const std::exception& error)
  {
    std::cerr << "ruppert-mesh: " << oneLine(error.what()) << std::endl;
    return kExitInput;
  }
}
