// ruppert-mesh — mesh a PSLG from the command line with vtkRuppertMeshFilter.
//
// A plain VTK pipeline: reader (by input extension) -> vtkRuppertMeshFilter ->
// writer (by output extension). Everything VTK would print (errors, warnings)
// goes through a vtkOutputWindow of our own, so a failure ends with exactly
// one line on stderr and a non-zero exit status.
#include "vtkRuppertMeshFilter.h"
#include "vtkTrianglePolyReader.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkGenericDataObjectReader.h"
#include "vtkFieldData.h"
#include "vtkLogger.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridWriter.h"
#include "vtkXMLGenericDataObjectReader.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace
{

const char* const kUsage =
  "usage: ruppert-mesh INPUT OUTPUT [options]\n"
  "\n"
  "Mesh the planar straight-line graph in INPUT with Ruppert's Delaunay refinement\n"
  "and write the quality triangle mesh to OUTPUT.\n"
  "\n"
  "  INPUT   .poly or .node (Triangle's formats), .vtp (VTK XML polydata) or\n"
  "          .vtk (legacy VTK polydata): lines, polylines and polygon edges are\n"
  "          segments, vertices are isolated points\n"
  "  OUTPUT  .vtu (VTK XML unstructured grid) or .vtk (legacy VTK)\n"
  "\n"
  "options:\n"
  "  -q, --min-angle DEG     smallest angle allowed, 0..34 degrees (default 20; 0: off)\n"
  "  -a, --max-area AREA     largest triangle area allowed (default 0: off)\n"
  "      --max-edge L        longest triangle edge allowed (default 0: off)\n"
  "  -S, --max-steiner N     at most N Steiner points (default: no limit)\n"
  "  -j, --threads N         refine in N parts on N threads when the size bounds ask\n"
  "                          for a large mesh (default 1: the serial engine)\n"
  "      --domain MODE       interior (default: inside closed loops, minus holes),\n"
  "                          hull (convex hull) or box (bounding square, 3x the span)\n"
  "      --holes RULE        which enclosed faces are holes: auto (default: seeds for\n"
  "                          .poly/.node, nesting otherwise), nesting (loops inside\n"
  "                          a face are one deeper, even depths are holes; regions\n"
  "                          sharing borders are one depth) or seeds (Triangle's -p:\n"
  "                          only hole points make holes)\n"
  "      --conforming        recover segments by splitting them (conforming Delaunay)\n"
  "                          instead of inserting them as constraints\n"
  "      --no-boundary-steiner  no Steiner points on the domain's boundary (outer\n"
  "                          boundary and holes keep the input's vertices)\n"
  "      --no-segment-steiner   no Steiner points on any segment\n"
  "      --circumcenters     split skinny triangles at circumcenters only (Ruppert's\n"
  "                          paper) instead of at off-centers (default; fewer triangles)\n"
  "      --no-refine         output the (constrained) Delaunay triangulation only\n"
  "      --size-array NAME   a size field: the input's point array NAME gives the\n"
  "                          longest edge wanted near each input point, interpolated\n"
  "                          along and between the input lines (e.g. Attribute0 of a\n"
  "                          .poly file's vertex attributes)\n"
  "      --size-field FILE   read the --size-array NAME from FILE instead: a background\n"
  "                          dataset (.vtu, .vti, .vtp, .vts, .vtr or legacy .vtk: a\n"
  "                          mesh, an image) whose point array NAME is interpolated at\n"
  "                          triangle centroids; outside it, no size is asked for\n"
  "      --smooth N          N sweeps (0..100, default 0: off) of smoothing after\n"
  "                          refinement: free Steiner points move toward their\n"
  "                          optimal-Delaunay position, never lowering the smallest\n"
  "                          angle nor breaking a bound; input points and points on\n"
  "                          segments stay put\n"
  "      --quadratic         write quadratic triangles (VTK_QUADRATIC_TRIANGLE): the\n"
  "                          same mesh with a shared node at every edge's midpoint\n"
  "      --max-memory SIZE   refuse at once, before refining, a request whose mesh\n"
  "                          would need more memory than SIZE (bytes, or with K, M,\n"
  "                          G, T: powers of 1024, e.g. 800M, 2G, 1.5T); 0 (default):\n"
  "                          the memory available; none: no check\n"
  "      --stats FILE.json   write the mesh statistics as JSON\n"
  "      --quiet             print neither statistics nor progress\n"
  "  -h, --help              print this help\n"
  "\n"
  "On success the exit status is 0 and a statistics summary is printed on stdout.\n"
  "On bad usage or bad input the exit status is non-zero and one line on stderr\n"
  "names the problem.\n";

// A failure the user must fix; the message becomes the one stderr line.
struct Failure
{
  std::string message;
  int exitCode;
};
constexpr int kExitUsage = 2;
constexpr int kExitInput = 1;

struct Options
{
  std::string input;
  std::string output;
  double minAngle = 20.0;
  double maxArea = 0.0;
  double maxEdge = 0.0;
  long long maxSteiner = -1;
  int domain = vtkRuppertMeshFilter::INTERIOR;
  int holes = vtkRuppertMeshFilter::AUTO_HOLES;
  bool conforming = false;
  bool offCenters = true;
  int segmentSplitting = vtkRuppertMeshFilter::SPLIT_SEGMENTS;
  bool refine = true;
  int smooth = 0;
  int threads = 1;
  bool quadratic = false;
  std::string statsFile;
  std::string sizeArray;
  std::string sizeField; // a background dataset holding sizeArray
  long long maxMemory = 0; // bytes; 0: the available memory; -1: no check
  bool quiet = false;
  bool help = false;
};

std::string lowerExtension(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return std::string();
  }
  std::string extension = path.substr(dot);
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

double parseReal(const std::string& option, const std::string& text, double low, double high)
{
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE ||
    !std::isfinite(value))
  {
    throw Failure{ option + ": '" + text + "' is not a number", kExitUsage };
  }
  if (value < low || value > high)
  {
    std::ostringstream message;
    message << option << ": " << text << " is out of range [" << low << ", ";
    if (high == std::numeric_limits<double>::max())
    {
      message << "inf)";
    }
    else
    {
      message << high << "]";
    }
    throw Failure{ message.str(), kExitUsage };
  }
  return value;
}

long long parseCount(const std::string& option, const std::string& text)
{
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE)
  {
    throw Failure{ option + ": '" + text + "' is not an integer", kExitUsage };
  }
  if (value < 0)
  {
    throw Failure{ option + ": " + text + " is negative", kExitUsage };
  }
  return value;
}

// --max-memory: bytes, or a number with K, M, G or T (powers of 1024;
// an optional B after it), 0 (the available memory) or none (-1).
long long parseMemory(const std::string& option, const std::string& text)
{
  if (text == "none")
  {
    return -1;
  }
  const std::string problem = option + ": '" + text +
    "' is not a size (bytes, or with K, M, G, T as in 800M; 0: the available memory; none: no check)";
  std::size_t end = text.size();
  if (end > 1 && (text[end - 1] == 'B' || text[end - 1] == 'b'))
  {
    --end; // 2GB, 800MB, 4096B
  }
  double unit = 1.0;
  if (end > 0)
  {
    switch (std::toupper(static_cast<unsigned char>(text[end - 1])))
    {
      case 'K':
        unit = 1024.0;
        break;
      case 'M':
        unit = 1024.0 * 1024.0;
        break;
      case 'G':
        unit = 1024.0 * 1024.0 * 1024.0;
        break;
      case 'T':
        unit = 1024.0 * 1024.0 * 1024.0 * 1024.0;
        break;
      default:
        break;
    }
  }
  const std::string number = text.substr(0, unit > 1.0 ? end - 1 : end);
  char* stop = nullptr;
  errno = 0;
  const double value = std::strtod(number.c_str(), &stop);
  if (number.empty() || stop != number.c_str() + number.size() || errno == ERANGE || !std::isfinite(value) ||
    value < 0.0 || !std::isdigit(static_cast<unsigned char>(number[0])) || value * unit > 9.0e18)
  {
    throw Failure{ problem, kExitUsage };
  }
  const double bytes = std::round(value * unit);
  return value > 0.0 ? std::max(1LL, static_cast<long long>(bytes)) : 0;
}

Options parseArguments(int argc, char* argv[])
{
  Options options;
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i)
  {
    std::string argument = argv[i];
    std::string attachedValue;
    bool hasAttachedValue = false;
    if (argument.rfind("--", 0) == 0)
    {
      const std::size_t equals = argument.find('=');
      if (equals != std::string::npos)
      {
        attachedValue = argument.substr(equals + 1);
        argument = argument.substr(0, equals);
        hasAttachedValue = true;
      }
    }
    auto value = [&]() -> std::string {
      if (hasAttachedValue)
      {
        return attachedValue;
      }
      if (i + 1 >= argc)
      {
        throw Failure{ argument + " needs a value (see ruppert-mesh --help)", kExitUsage };
      }
      return argv[++i];
    };
    auto flag = [&]() {
      if (hasAttachedValue)
      {
        throw Failure{ argument + " takes no value", kExitUsage };
      }
    };

    if (argument == "-h" || argument == "--help")
    {
      flag();
      options.help = true;
    }
    else if (argument == "-q" || argument == "--min-angle")
    {
      options.minAngle = parseReal(argument, value(), 0.0, 34.0);
    }
    else if (argument == "-a" || argument == "--max-area")
    {
      options.maxArea = parseReal(argument, value(), 0.0, std::numeric_limits<double>::max());
    }
    else if (argument == "--max-edge")
    {
      options.maxEdge = parseReal(argument, value(), 0.0, std::numeric_limits<double>::max());
    }
    else if (argument == "-S" || argument == "--max-steiner")
    {
      options.maxSteiner = parseCount(argument, value());
    }
    else if (argument == "--domain")
    {
      const std::string mode = value();
      if (mode == "interior")
      {
        options.domain = vtkRuppertMeshFilter::INTERIOR;
      }
      else if (mode == "hull")
      {
        options.domain = vtkRuppertMeshFilter::CONVEX_HULL;
      }
      else if (mode == "box")
      {
        options.domain = vtkRuppertMeshFilter::BOUNDING_BOX;
      }
      else
      {
        throw Failure{ "--domain: '" + mode + "' is not one of interior, hull, box", kExitUsage };
      }
    }
    else if (argument == "--holes")
    {
      const std::string rule = value();
      if (rule == "auto")
      {
        options.holes = vtkRuppertMeshFilter::AUTO_HOLES;
      }
      else if (rule == "nesting")
      {
        options.holes = vtkRuppertMeshFilter::NESTING_HOLES;
      }
      else if (rule == "seeds")
      {
        options.holes = vtkRuppertMeshFilter::SEEDS_HOLES;
      }
      else
      {
        throw Failure{ "--holes: '" + rule + "' is not one of auto, nesting, seeds", kExitUsage };
      }
    }
    else if (argument == "--conforming")
    {
      flag();
      options.conforming = true;
    }
    else if (argument == "--no-boundary-steiner")
    {
      flag();
      options.segmentSplitting = vtkRuppertMeshFilter::NO_BOUNDARY_STEINER_POINTS;
    }
    else if (argument == "--no-segment-steiner")
    {
      flag();
      options.segmentSplitting = vtkRuppertMeshFilter::NO_SEGMENT_STEINER_POINTS;
    }
    else if (argument == "--circumcenters")
    {
      flag();
      options.offCenters = false;
    }
    else if (argument == "--no-refine")
    {
      flag();
      options.refine = false;
    }
    else if (argument == "--smooth")
    {
      const long long sweeps = parseCount(argument, value());
      if (sweeps > 100)
      {
        throw Failure{ argument + ": " + std::to_string(sweeps) + " is out of range [0, 100]", kExitUsage };
      }
      options.smooth = static_cast<int>(sweeps);
    }
    else if (argument == "-j" || argument == "--threads")
    {
      const long long count = parseCount(argument, value());
      if (count < 1 || count > 256)
      {
        throw Failure{ argument + ": " + std::to_string(count) + " is out of range [1, 256]", kExitUsage };
      }
      options.threads = static_cast<int>(count);
    }
    else if (argument == "--size-array")
    {
      options.sizeArray = value();
    }
    else if (argument == "--size-field")
    {
      options.sizeField = value();
    }
    else if (argument == "--quadratic")
    {
      flag();
      options.quadratic = true;
    }
    else if (argument == "--max-memory")
    {
      options.maxMemory = parseMemory(argument, value());
    }
    else if (argument == "--stats")
    {
      options.statsFile = value();
    }
    else if (argument == "--quiet")
    {
      flag();
      options.quiet = true;
    }
    else if (argument.size() > 1 && argument[0] == '-')
    {
      throw Failure{ "unknown option " + argument + " (see ruppert-mesh --help)", kExitUsage };
    }
    else
    {
      positional.push_back(argument);
    }
  }
  if (options.help)
  {
    return options;
  }
  if (positional.size() != 2)
  {
    throw Failure{ "expected INPUT and OUTPUT, got " + std::to_string(positional.size()) +
        " file name(s) (see ruppert-mesh --help)",
      kExitUsage };
  }
  options.input = positional[0];
  options.output = positional[1];
  const std::string in = lowerExtension(options.input);
  if (in != ".poly" && in != ".node" && in != ".vtp" && in != ".vtk")
  {
    throw Failure{ "INPUT " + options.input + ": unsupported extension (.poly, .node, .vtp, .vtk)",
      kExitUsage };
  }
  const std::string out = lowerExtension(options.output);
  if (out != ".vtu" && out != ".vtk")
  {
    throw Failure{ "OUTPUT " + options.output + ": unsupported extension (.vtu, .vtk)",
      kExitUsage };
  }
  return options;
}

// VTK's messages look like "ERROR: In file.cxx, line 12\nvtkClass (0x...): text\n\n";
// keep "text" on one line.
std::string oneLine(const char* vtkText)
{
  std::string text = vtkText ? vtkText : "";
  if (text.rfind("ERROR: In ", 0) == 0 || text.rfind("Warning: In ", 0) == 0 ||
    text.rfind("Generic Warning: In ", 0) == 0)
  {
    const std::size_t newline = text.find('\n');
    text = newline == std::string::npos ? std::string() : text.substr(newline + 1);
  }
  if (text.rfind("vtk", 0) == 0)
  {
    const std::size_t objectEnd = text.find("): ");
    if (objectEnd != std::string::npos && objectEnd < text.find('\n'))
    {
      text = text.substr(objectEnd + 3);
    }
  }
  std::string line;
  bool space = false;
  for (char c : text)
  {
    if (std::isspace(static_cast<unsigned char>(c)))
    {
      space = !line.empty();
      continue;
    }
    if (space)
    {
      line += ' ';
      space = false;
    }
    line += c;
  }
  return line;
}

// Collects what VTK reports: the first error decides the failure message,
// warnings are shown after a successful run.
class CollectingOutputWindow : public vtkOutputWindow
{
public:
  static CollectingOutputWindow* New();
  vtkTypeMacro(CollectingOutputWindow, vtkOutputWindow);

  void DisplayErrorText(const char* text) override
  {
    if (this->FirstError.empty())
    {
      this->FirstError = oneLine(text);
    }
  }
  void DisplayWarningText(const char* text) override { this->Warnings.push_back(oneLine(text)); }
  void DisplayGenericWarningText(const char* text) override
  {
    this->Warnings.push_back(oneLine(text));
  }
  void DisplayText(const char*) override {}
  void DisplayDebugText(const char*) override {}

  // Throws the first error reported since the last call, if any, prefixed
  // with the file it is about unless the message names it already.
  void throwIfError(const std::string& file)
  {
    if (!this->FirstError.empty())
    {
      std::string message = this->FirstError;
      this->FirstError.clear();
      if (message.find(file) == std::string::npos)
      {
        message = file + ": " + message;
      }
      throw Failure{ message, kExitInput };
    }
  }

  std::vector<std::string> Warnings;

private:
  std::string FirstError;
};
vtkStandardNewMacro(CollectingOutputWindow);

// A progress line on stderr, updated in place, shown only for runs longer
// than half a second so that quick runs stay silent.
struct ProgressLine
{
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  bool shown = false;
  int lastPercent = -1;
  std::size_t width = 0;
  const char* stage = "meshing"; // shown when the algorithm gives no progress text

  void watch(vtkAlgorithm* algorithm, const char* stageName)
  {
    this->stage = stageName;
    this->lastPercent = -1;
    vtkNew<vtkCallbackCommand> onProgress;
    onProgress->SetCallback(&ProgressLine::onProgress);
    onProgress->SetClientData(this);
    algorithm->AddObserver(vtkCommand::ProgressEvent, onProgress);
  }

  static void onProgress(vtkObject* caller, unsigned long, void* clientData, void* callData)
  {
    auto* self = static_cast<ProgressLine*>(clientData);
    auto* algorithm = vtkAlgorithm::SafeDownCast(caller);
    const double fraction = callData ? *static_cast<double*>(callData) : 0.0;
    const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - self->start).count();
    const int percent = static_cast<int>(100.0 * fraction);
    if (elapsed < 0.5 || percent == self->lastPercent)
    {
      return;
    }
    self->lastPercent = percent;
    const char* phase = algorithm && algorithm->GetProgressText() ? algorithm->GetProgressText()
                                                                  : self->stage;
    std::string line = "ruppert-mesh: " + std::string(phase) + " " + std::to_string(percent) + "%";
    const std::size_t padding = self->width > line.size() ? self->width - line.size() : 0;
    self->width = std::max(self->width, line.size());
    std::cerr << '\r' << line << std::string(padding, ' ') << std::flush;
    self->shown = true;
  }

  void clear()
  {
    if (this->shown)
    {
      std::cerr << '\r' << std::string(this->width, ' ') << '\r' << std::flush;
      this->shown = false;
    }
  }
};

// The statistics the filter leaves in its output's field data, with the
// JSON key each is written under.
struct StatisticField
{
  const char* json;
  const char* array;
};
const StatisticField kStatistics[] = {
  { "input_vertices", "InputVertices" },
  { "input_segments", "InputSegments" },
  { "merged_duplicate_points", "MergedDuplicatePoints" },
  { "dropped_zero_length_segments", "DroppedZeroLengthSegments" },
  { "dropped_repeated_segments", "DroppedRepeatedSegments" },
  { "segment_intersections", "SegmentIntersections" },
  { "points_splitting_segments", "PointsSplittingSegments" },
  { "closed_loop_faces", "ClosedLoopFaces" },
  { "holes_from_nesting", "HolesFromNesting" },
  { "holes_from_seeds", "HolesFromSeeds" },
  { "output_vertices", "OutputVertices" },
  { "triangles", "Triangles" },
  { "segment_split_vertices", "SegmentSplitVertices" },
  { "triangle_split_vertices", "TriangleSplitVertices" },
  { "intersection_vertices", "IntersectionVertices" },
  { "steiner_points", "SteinerPoints" },
  { "min_angle", "MinAngleReached" },
  { "max_angle", "MaxAngleReached" },
  { "triangles_below_bound_at_small_input_angles", "TrianglesBelowBoundAtSmallInputAngles" },
  { "points_refused_at_protected_segments", "PointsRefusedAtProtectedSegments" },
  { "converged", "Converged" },
  { "seconds", "Seconds" },
};

double statistic(vtkFieldData* fieldData, const char* name)
{
  vtkDataArray* array = fieldData ? fieldData->GetArray(name) : nullptr;
  if (!array || array->GetNumberOfTuples() < 1)
  {
    throw Failure{ std::string("internal error: the filter output has no ") + name + " array",
      kExitInput };
  }
  return array->GetComponent(0, 0);
}

// The hole rule the filter applied (field data HoleRule: "nesting", "seeds").
std::string holeRule(vtkFieldData* fieldData)
{
  auto* rule = vtkStringArray::SafeDownCast(fieldData ? fieldData->GetAbstractArray("HoleRule") : nullptr);
  if (!rule || rule->GetNumberOfValues() < 1)
  {
    throw Failure{ "internal error: the filter output has no HoleRule array", kExitInput };
  }
  return rule->GetValue(0);
}

std::string jsonString(const std::string& text)
{
  std::string quoted = "\"";
  for (char c : text)
  {
    switch (c)
    {
      case '"':
        quoted += "\\\"";
        break;
      case '\\':
        quoted += "\\\\";
        break;
      case '\n':
        quoted += "\\n";
        break;
      case '\t':
        quoted += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
        {
          char escaped[8];
          std::snprintf(escaped, sizeof(escaped), "\\u%04x", c);
          quoted += escaped;
        }
        else
        {
          quoted += c;
        }
    }
  }
  return quoted + "\"";
}

// Integers as integers; reals in the shortest form that reads back exactly.
std::string jsonReal(double value)
{
  char text[32];
  const std::to_chars_result end = std::to_chars(text, text + sizeof(text), value);
  return std::string(text, end.ptr);
}

std::string jsonNumber(vtkDataArray* array)
{
  const double value = array->GetComponent(0, 0);
  if (array->GetDataType() != VTK_DOUBLE && array->GetDataType() != VTK_FLOAT)
  {
    return std::to_string(static_cast<long long>(value));
  }
  return jsonReal(value);
}

void writeStatsJson(const Options& options, vtkFieldData* fieldData,
  const std::vector<std::string>& warnings)
{
  std::ostringstream json;
  json << "{\n";
  json << "  \"input\": " << jsonString(options.input) << ",\n";
  json << "  \"output\": " << jsonString(options.output) << ",\n";
  for (const StatisticField& field : kStatistics)
  {
    statistic(fieldData, field.array); // fails loudly when missing
    vtkDataArray* array = fieldData->GetArray(field.array);
    json << "  \"" << field.json << "\": ";
    if (std::strcmp(field.json, "converged") == 0)
    {
      json << (array->GetComponent(0, 0) != 0.0 ? "true" : "false");
    }
    else
    {
      json << jsonNumber(array);
    }
    json << ",\n";
  }
  json << "  \"hole_rule\": " << jsonString(holeRule(fieldData)) << ",\n";
  json << "  \"options\": {\"min_angle\": " << jsonReal(options.minAngle)
       << ", \"max_area\": " << jsonReal(options.maxArea)
       << ", \"max_edge\": " << jsonReal(options.maxEdge)
       << ", \"max_steiner_points\": " << options.maxSteiner << ", \"domain\": "
       << jsonString(options.domain == vtkRuppertMeshFilter::INTERIOR
              ? "interior"
              : (options.domain == vtkRuppertMeshFilter::CONVEX_HULL ? "hull" : "box"))
       << ", \"holes\": "
       << jsonString(options.holes == vtkRuppertMeshFilter::AUTO_HOLES
              ? "auto"
              : (options.holes == vtkRuppertMeshFilter::NESTING_HOLES ? "nesting" : "seeds"))
       << ", \"conforming\": " << (options.conforming ? "true" : "false")
       << ", \"off_centers\": " << (options.offCenters ? "true" : "false")
       << ", \"segment_steiner_points\": "
       << jsonString(options.segmentSplitting == vtkRuppertMeshFilter::SPLIT_SEGMENTS
              ? "allowed"
              : (options.segmentSplitting == vtkRuppertMeshFilter::NO_BOUNDARY_STEINER_POINTS ? "not-on-boundary"
                                                                                            : "not-on-segments"))
       << ", \"refine\": " << (options.refine ? "true" : "false")
       << ", \"quadratic\": " << (options.quadratic ? "true" : "false")
       << ", \"smooth\": " << options.smooth << ", \"threads\": " << options.threads << ", \"size_array\": " << jsonString(options.sizeArray)
       << ", \"size_field\": " << jsonString(options.sizeField) << ", \"max_memory\": " << options.maxMemory
       << "},\n";
  if (fieldData->GetArray("SmoothingSweeps"))
  {
    // The angle distribution before and after smoothing: per-triangle
    // minimum angles, histograms in 5-degree bins [0, 5), ..., [55, 60].
    auto histogram = [&](const char* name) {
      std::ostringstream list;
      vtkDataArray* array = fieldData->GetArray(name);
      for (vtkIdType i = 0; array && i < array->GetNumberOfTuples(); ++i)
      {
        list << (i ? ", " : "") << static_cast<long long>(array->GetComponent(i, 0));
      }
      return "[" + list.str() + "]";
    };
    json << "  \"smoothing\": {\"free_vertices\": " << jsonNumber(fieldData->GetArray("SmoothingFreeVertices"))
         << ", \"moved_vertices\": " << jsonNumber(fieldData->GetArray("SmoothedVertices"))
         << ", \"moves\": " << jsonNumber(fieldData->GetArray("SmoothingMoves"))
         << ", \"sweeps\": " << jsonNumber(fieldData->GetArray("SmoothingSweeps"))
         << ", \"seconds\": " << jsonNumber(fieldData->GetArray("SmoothingSeconds"))
         << ",\n    \"before\": {\"min_angle\": " << jsonNumber(fieldData->GetArray("MinAngleBeforeSmoothing"))
         << ", \"mean_min_angle\": " << jsonNumber(fieldData->GetArray("MeanMinAngleBeforeSmoothing"))
         << ", \"min_angle_histogram_5deg\": " << histogram("MinAngleHistogramBeforeSmoothing") << "}"
         << ",\n    \"after\": {\"min_angle\": " << jsonNumber(fieldData->GetArray("MinAngleAfterSmoothing"))
         << ", \"mean_min_angle\": " << jsonNumber(fieldData->GetArray("MeanMinAngleAfterSmoothing"))
         << ", \"min_angle_histogram_5deg\": " << histogram("MinAngleHistogramAfterSmoothing") << "}},\n";
  }
  json << "  \"warnings\": [";
  for (std::size_t i = 0; i < warnings.size(); ++i)
  {
    json << (i ? ", " : "") << jsonString(warnings[i]);
  }
  json << "]\n}\n";

  std::ofstream file(options.statsFile);
  file << json.str();
  file.close();
  if (!file)
  {
    throw Failure{ "--stats: cannot write " + options.statsFile, kExitInput };
  }
}

void printSummary(const Options& options, vtkUnstructuredGrid* mesh)
{
  vtkFieldData* fieldData = mesh->GetFieldData();
  auto count = [&](const char* name) {
    return static_cast<long long>(statistic(fieldData, name));
  };
  std::ostringstream text;
  text << options.input << ": " << count("InputVertices") << " vertices and "
       << count("InputSegments") << " segments meshed into " << count("Triangles")
       << " triangles on " << count("OutputVertices") << " vertices ("
       << count("SteinerPoints") << " Steiner points: " << count("SegmentSplitVertices")
       << " on segments, " << count("TriangleSplitVertices")
       << (options.offCenters ? " in triangles (off-centers or circumcenters), " : " at circumcenters, ")
       << count("IntersectionVertices") << " at segment crossings). ";
  text.setf(std::ios::fixed);
  text.precision(2);
  text << "Angles from " << statistic(fieldData, "MinAngleReached") << " to "
       << statistic(fieldData, "MaxAngleReached") << " degrees (bound " << options.minAngle
       << ")";
  if (count("TrianglesBelowBoundAtSmallInputAngles") > 0)
  {
    text << ", " << count("TrianglesBelowBoundAtSmallInputAngles")
         << " triangles below it at small input angles";
  }
  text << "; " << (count("Converged") ? "converged" : "stopped at the Steiner point budget");
  text.precision(3);
  text << " in " << statistic(fieldData, "Seconds") << " s. ";
  if (fieldData->GetArray("SmoothingSweeps"))
  {
    text.precision(2);
    text << "Smoothing (" << count("SmoothingSweeps") << " sweeps) moved " << count("SmoothedVertices")
         << " of " << count("SmoothingFreeVertices") << " free vertices: min angle "
         << statistic(fieldData, "MinAngleBeforeSmoothing") << " -> " << statistic(fieldData, "MinAngleAfterSmoothing")
         << ", mean min angle " << statistic(fieldData, "MeanMinAngleBeforeSmoothing") << " -> "
         << statistic(fieldData, "MeanMinAngleAfterSmoothing") << ". ";
  }
  text << "Input repair: " << count("MergedDuplicatePoints") << " duplicate points merged, "
       << count("DroppedZeroLengthSegments") << " zero-length and "
       << count("DroppedRepeatedSegments") << " repeated segments dropped, "
       << count("SegmentIntersections") << " crossings and " << count("PointsSplittingSegments")
       << " points on segments split. Domain: " << count("ClosedLoopFaces")
       << " closed-loop faces, " << count("HolesFromNesting") << " holes from nesting, "
       << count("HolesFromSeeds") << " from hole points (hole rule: " << holeRule(fieldData)
       << "). Written to " << options.output;
  if (options.quadratic)
  {
    text << " as quadratic triangles on " << mesh->GetNumberOfPoints() << " nodes ("
         << mesh->GetNumberOfPoints() - count("OutputVertices") << " at edge midpoints)";
  }
  text << ".";
  std::cout << text.str() << std::endl;
}

vtkSmartPointer<vtkAlgorithm> makeReader(const std::string& path)
{
  const std::string extension = lowerExtension(path);
  if (extension == ".poly" || extension == ".node")
  {
    auto reader = vtkSmartPointer<vtkTrianglePolyReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  }
  if (extension == ".vtp")
  {
    auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  }
  auto reader = vtkSmartPointer<vtkPolyDataReader>::New();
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
  auto reader = vtkSmartPointer<vtkXMLGenericDataObjectReader>::New();
  reader->SetFileName(path.c_str());
  return reader;
}

int run(int argc, char* argv[], CollectingOutputWindow* messages)
{
  const Options options = parseArguments(argc, argv);
  if (options.help)
  {
    std::cout << kUsage;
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
  vtkSmartPointer<vtkAlgorithm> reader = makeReader(options.input);
  if (!options.quiet)
  {
    progress.watch(reader, "reading");
  }
  reader->Update();
  progress.clear();
  messages->throwIfError(options.input);
  auto* polyData = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!polyData)
  {
    throw Failure{ options.input + ": not polygonal data", kExitInput };
  }
  if (lowerExtension(options.input) == ".vtk")
  {
    auto* legacy = vtkPolyDataReader::SafeDownCast(reader);
    if (legacy && !legacy->IsFilePolyData())
    {
      throw Failure{ options.input + ": not a legacy VTK polydata file", kExitInput };
    }
  }

  vtkNew<vtkRuppertMeshFilter> mesher;
  mesher->SetInputConnection(reader->GetOutputPort());
  mesher->SetMinimumAngle(options.minAngle);
  mesher->SetMaximumArea(options.maxArea);
  mesher->SetMaximumEdgeLength(options.maxEdge);
  mesher->SetMaximumSteinerPoints(static_cast<vtkIdType>(options.maxSteiner));
  mesher->SetDomain(options.domain);
  mesher->SetHoleDetection(options.holes);
  mesher->SetConformingSegments(options.conforming);
  mesher->SetOffCenters(options.offCenters);
  mesher->SetSegmentSplitting(options.segmentSplitting);
  mesher->SetRefine(options.refine);
  mesher->SetSmoothingIterations(options.smooth);
  mesher->SetNumberOfThreads(options.threads);
  if (!options.sizeArray.empty())
  {
    mesher->SetSizeArrayName(options.sizeArray.c_str());
  }
  vtkSmartPointer<vtkAlgorithm> background;
  if (!options.sizeField.empty())
  {
    const std::string extension = lowerExtension(options.sizeField);
    const bool known = extension == ".vtk" || extension == ".vtu" || extension == ".vti" || extension == ".vtp" ||
      extension == ".vts" || extension == ".vtr";
    if (!known)
    {
      throw Failure{ "--size-field " + options.sizeField + ": expected a .vtu, .vti, .vtp, .vts, .vtr or .vtk file",
        kExitUsage };
    }
    if (!std::ifstream(options.sizeField))
    {
      throw Failure{ "cannot open --size-field " + options.sizeField, kExitInput };
    }
    background = makeDatasetReader(options.sizeField);
    background->Update();
    messages->throwIfError(options.sizeField);
    auto* dataset = vtkDataSet::SafeDownCast(background->GetOutputDataObject(0));
    if (!dataset || dataset->GetNumberOfPoints() == 0)
    {
      throw Failure{ options.sizeField + ": not a dataset with points", kExitInput };
    }
    if (!dataset->GetPointData()->GetArray(options.sizeArray.c_str()))
    {
      throw Failure{ options.sizeField + ": no point array named " + options.sizeArray, kExitInput };
    }
    mesher->SetInputConnection(2, background->GetOutputPort());
  }
  mesher->SetQuadraticTriangles(options.quadratic);
  // The filter takes MB; 0 (the available memory) and -1 (no check) mean the same there.
  mesher->SetMaximumMemory(options.maxMemory > 0 ? static_cast<double>(options.maxMemory) / 1048576.0
                                                 : static_cast<double>(options.maxMemory));

  if (!options.quiet)
  {
    progress.watch(mesher, "meshing");
  }
  mesher->Update();
  progress.clear();
  messages->throwIfError(options.input);
  vtkUnstructuredGrid* mesh = mesher->GetOutput();
  if (!mesh || mesh->GetNumberOfCells() == 0)
  {
    throw Failure{ options.input + ": the mesh has no triangles (no points, or no region to mesh)",
      kExitInput };
  }

  int written = 0;
  if (lowerExtension(options.output) == ".vtu")
  {
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    writer->SetInputData(mesh);
    writer->SetFileName(options.output.c_str());
    // Inline base64 ("binary"), not raw appended data: Debian 12's expat
    // (2.5.0-1+deb12u5, with reparse deferral) makes ParaView 5.11's XML reader
    // fail on raw appended data ("junk after document element"), so files in
    // that mode could not be opened in ParaView on the very machine we target.
    writer->SetDataModeToBinary();
    writer->SetCompressorTypeToLZ4(); // several times faster than zlib on big meshes
    if (!options.quiet)
    {
      progress.watch(writer, "writing");
    }
    written = writer->Write();
  }
  else
  {
    vtkNew<vtkUnstructuredGridWriter> writer;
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
  messages->throwIfError(options.output);
  if (!written)
  {
    throw Failure{ options.output + ": cannot write the mesh", kExitInput };
  }

  if (!options.statsFile.empty())
  {
    writeStatsJson(options, mesh->GetFieldData(), messages->Warnings);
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
