// CommandLine.h — ruppert-mesh's options: what the user asked for, parsed
// from argv with CLI11 into Options, with the tool's own messages.
//
// Every value is checked here (numbers, ranges, names, file extensions)
// except what only the engine knows how to judge (a maximum angle in
// (0, 60]: the engine's one-line error, exit status 1). A problem is a
// Failure with kExitUsage and one line naming the option as the user typed
// it ("-q: 50 is out of range [0, 45]", "-q needs a value (see
// ruppert-mesh --help)"); --help returns Options with help set.
#pragma once

#include "MeshOptionTable.h"
#include "vtkRuppertMeshFilter.h"

#include <string>

namespace ruppert_mesh
{

// What the user asked for; the defaults are MeshOptionTable.h's.
struct Options
{
  std::string input;
  std::string output;
  double minAngle = ruppert::option::MinAngle.defaultValue;
  double maxArea = ruppert::option::MaxArea.defaultValue;
  double maxEdge = ruppert::option::MaxEdge.defaultValue;
  double maxAngle = ruppert::option::MaxAngle.defaultValue; // 0: no maximum angle bound
  long long maxSteiner = static_cast<long long>(ruppert::option::MaxSteiner.defaultValue);
  int domain = static_cast<int>(ruppert::option::Domain.defaultValue);    // vtkRuppertMeshFilter::DomainModes
  int holes = static_cast<int>(ruppert::option::HoleRule.defaultValue);   // vtkRuppertMeshFilter::HoleDetectionModes
  bool conforming = ruppert::option::Conforming.defaultValue != 0.0;
  int placement = static_cast<int>(ruppert::option::Placement.defaultValue); // vtkRuppertMeshFilter::SteinerPlacements
  bool relocate = ruppert::option::Relocate.defaultValue != 0.0;
  bool coarsen = ruppert::option::Coarsen.defaultValue != 0.0;
  int segmentSplitting = static_cast<int>(ruppert::option::SegmentSplitting.defaultValue);
  bool refine = ruppert::option::Refine.defaultValue != 0.0;
  int smooth = static_cast<int>(ruppert::option::Smooth.defaultValue);
  int threads = static_cast<int>(ruppert::option::Threads.defaultValue);
  bool quadratic = ruppert::option::Quadratic.defaultValue != 0.0;
  std::string statsFile;
  std::string traceFile;
  std::string sizeArray;
  std::string sizeField; // a background dataset holding sizeArray
  int meshInput = static_cast<int>(ruppert::option::MeshInput.defaultValue); // vtkRuppertMeshFilter::MeshInputModes
  std::string regionArray;
  std::string areaArray;
  long long maxMemory = static_cast<long long>(ruppert::option::MaxMemory.defaultValue); // bytes; 0: available; -1: none
  bool quiet = false;
  bool help = false;
  bool describe = false; // --describe: print the option and statistic tables as JSON
};

// The --help text: the options of MeshOptionTable.h the tool has, then its own.
std::string usage();

// Throws Failure (kExitUsage) on bad usage.
Options parseArguments(int argc, char* argv[]);

// ".poly" of "dir/Shape.POLY"; empty without an extension.
std::string lowerExtension(const std::string& path);

// The names the options and the stats JSON use for the filter's enumerations.
const char* domainName(int domain);           // "interior", "hull", "box"
const char* holesName(int holes);             // "auto", "nesting", "seeds"
const char* placementName(int placement);     // "off-center", "circumcenter", "locally-optimal"
const char* segmentSplittingName(int splitting); // "allowed", "not-on-boundary", "not-on-segments"
const char* meshInputName(int meshInput);      // "auto", "refine", "remesh", "constrain-edges"

} // namespace ruppert_mesh
