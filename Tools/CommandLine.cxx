// CommandLine.cxx — see the header.
//
// CLI11 splits the command line (option values after a space or an '=',
// values glued to a short option as in -q30, "--" before file names that
// start with a dash); the values themselves are checked here, by the
// functions below, so that every message is the tool's own. Two CLI11
// settings make that work:
//   * one CLI11 option per spelling (-q and --min-angle are two options that
//     set the same value), so that a message names the option as typed;
//   * trigger_on_parse: each option's callback runs when the option is read,
//     so the last of two conflicting options wins (--circumcenters
//     --placement locally-optimal) and the first bad value is the one
//     reported.
// Unknown options are collected (allow_extras) and reported after parsing.
#include "CommandLine.h"

#include "ToolFailure.h"

#include "MeshOptionTable.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <sstream>
#include <utility>
#include <vector>

namespace ruppert_mesh
{

namespace
{

namespace option = ruppert::option;

// "20", "0.000001", "inf": a table value as the help prints it.
std::string printed(double value)
{
  if (value == option::kUnbounded)
  {
    return "inf";
  }
  std::ostringstream text;
  text << value;
  return text.str();
}

// "(default 20; 0..45)", "(default interior; interior, hull, box)", "(on by
// default)": what the table says of an option, for the help.
std::string defaultAndRange(const ruppert::OptionSpec& spec)
{
  switch (spec.kind)
  {
    case ruppert::OptionKind::Flag:
      return "(off by default)";
    case ruppert::OptionKind::Text:
      return "(default: none)";
    case ruppert::OptionKind::Choice:
    {
      std::string names;
      for (const ruppert::OptionChoice& choice : spec)
      {
        names += (names.empty() ? "" : ", ") + std::string(choice.name);
      }
      return "(default " + std::string(option::choiceName(spec, static_cast<int>(spec.defaultValue))) + "; " +
        names + ")";
    }
    default:
      break;
  }
  const std::string high = spec.maximum >= option::kLargestCount ? "inf" : printed(spec.maximum);
  return "(default " + printed(spec.defaultValue) + "; " + printed(spec.minimum) + ".." + high + ")";
}

// "  -q, --min-angle DEG" padded to the help's column, then the meaning and
// the default wrapped at 80 characters.
std::string helpLine(const std::string& flags, const std::string& text)
{
  std::string spelled = "  " + flags;
  for (std::size_t comma = spelled.find(','); comma != std::string::npos; comma = spelled.find(',', comma + 2))
  {
    spelled.insert(comma + 1, " ");
  }
  if (spelled.rfind("  --", 0) == 0)
  {
    spelled.insert(2, "    "); // long-only options line up under the short ones' long spellings
  }
  constexpr std::size_t kColumn = 26;
  std::string out = spelled;
  std::string line = spelled.size() < kColumn ? spelled + std::string(kColumn - spelled.size(), ' ') : "";
  if (line.empty())
  {
    out += "\n";
    line = std::string(kColumn, ' ');
  }
  else
  {
    out.clear();
  }
  std::istringstream words(text);
  std::string word;
  bool first = true;
  while (words >> word)
  {
    if (!first && line.size() + 1 + word.size() > 80)
    {
      out += line + "\n";
      line = std::string(kColumn, ' ');
      first = true;
    }
    line += (first ? "" : " ") + word;
    first = false;
  }
  return out + line + "\n";
}

} // namespace

std::string usage()
{
  std::string text =
    "usage: ruppert-mesh INPUT OUTPUT [options]\n"
    "\n"
    "Mesh the planar straight-line graph in INPUT with Ruppert's Delaunay refinement\n"
    "and write the quality triangle mesh to OUTPUT.\n"
    "\n"
    "  INPUT   .poly or .node (Triangle's formats), .vtp (VTK XML polydata) or\n"
    "          .vtk (legacy VTK polydata): lines, polylines and polygon edges are\n"
    "          segments, vertices are isolated points. A mesh to refine (as\n"
    "          Triangle's -r, see --mesh-input): .vtu or .vtk unstructured grid,\n"
    "          polydata of triangles, or Triangle's .ele (with its .node, and its\n"
    "          .area as per-triangle area bounds when present)\n"
    "  OUTPUT  .vtu (VTK XML unstructured grid) or .vtk (legacy VTK)\n"
    "\n"
    "options (the same as the filter's properties and ruppertmesh.mesh()'s keywords;\n"
    "ruppert-mesh --describe prints them all as JSON):\n";
  for (const ruppert::OptionSpec* spec : option::kAll)
  {
    const std::string flags = spec->toolFlags;
    if (!flags.empty())
    {
      const bool turnsOff = spec->kind == ruppert::OptionKind::Flag && spec->defaultValue != 0.0;
      text += turnsOff ? helpLine(flags, std::string("turns off (on by default): ") + spec->meaning)
                       : helpLine(flags, std::string(spec->meaning) + " " + defaultAndRange(*spec));
    }
  }
  text += helpLine("--no-boundary-steiner", "the same as --segment-splitting not-on-boundary");
  text += helpLine("--no-segment-steiner", "the same as --segment-splitting not-on-segments");
  text += helpLine("--size-field FILE",
    "read the --size-array NAME from FILE instead: a background dataset (.vtu, .vti, .vtp, .vts, .vtr or legacy "
    ".vtk) whose point array NAME is interpolated at triangle centroids; outside it, no size is asked for");
  text += helpLine("--stats FILE.json", "write the mesh statistics as JSON");
  text += helpLine("--quiet", "print neither statistics nor progress");
  text += helpLine("--describe", "print every option and statistic (names on every face, defaults, ranges) as JSON");
  text += helpLine("-h,--help", "print this help");
  text += "\n"
          "--max-memory takes bytes, or K, M, G, T (powers of 1024: 800M, 2G), 0 for the\n"
          "memory available, none for no check. --max-angle must be above 60 (0: none).\n"
          "\n"
          "On success the exit status is 0 and a statistics summary is printed on stdout.\n"
          "On bad usage or bad input the exit status is non-zero and one line on stderr\n"
          "names the problem.\n";
  return text;
}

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

// The names of the filter's enumerations on the command line and in the
// stats JSON: MeshOptionTable.h's.
const char* domainName(int domain)
{
  return option::choiceName(option::Domain, domain);
}

const char* holesName(int holes)
{
  return option::choiceName(option::HoleRule, holes);
}

const char* placementName(int placement)
{
  return option::choiceName(option::Placement, placement);
}

const char* segmentSplittingName(int splitting)
{
  return option::choiceName(option::SegmentSplitting, splitting);
}

const char* meshInputName(int meshInput)
{
  return option::choiceName(option::MeshInput, meshInput);
}

namespace
{

constexpr double kUnbounded = std::numeric_limits<double>::max(); // printed as "inf)" in a range

double parseReal(const std::string& option, const std::string& text, double low, double high)
{
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value))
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

// --max-memory: bytes, or a number with K, M, G or T (powers of 1024;
// an optional B after it), 0 (the available memory) or none (-1).
long long parseMemory(const std::string& option, const std::string& text)
{
  const ruppert::OptionSpec& spec = ruppert::option::MaxMemory;
  if (text == "none" || text == "-1")
  {
    return static_cast<long long>(spec.minimum); // the table's "no check"
  }
  if (!text.empty() && text[0] == '-')
  {
    throw Failure{ option + ": " + text + " is out of range [-1 (none), " +
        std::to_string(static_cast<long long>(spec.maximum)) + "]",
      kExitUsage };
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
    value < 0.0 || !std::isdigit(static_cast<unsigned char>(number[0])))
  {
    throw Failure{ problem, kExitUsage };
  }
  if (value * unit > spec.maximum)
  {
    throw Failure{ option + ": " + text + " is out of range [-1 (none), " +
        std::to_string(static_cast<long long>(spec.maximum)) + "]",
      kExitUsage };
  }
  const double bytes = std::round(value * unit);
  return value > 0.0 ? std::max(1LL, static_cast<long long>(bytes)) : 0;
}

// One of the choices of `spec`, by name; its value (the filter's
// enumeration value).
int parseChoice(const std::string& option, const std::string& text, const ruppert::OptionSpec& spec)
{
  if (const ruppert::OptionChoice* choice = option::choiceNamed(spec, text.c_str()))
  {
    return choice->value;
  }
  std::string list;
  for (const ruppert::OptionChoice& choice : spec)
  {
    list += (list.empty() ? "" : ", ") + std::string(choice.name);
  }
  throw Failure{ option + ": '" + text + "' is not one of " + list, kExitUsage };
}

// A number within spec's range; a Real's upper bound may be unbounded.
double parseInRange(const std::string& option, const std::string& text, const ruppert::OptionSpec& spec)
{
  return parseReal(option, text, spec.minimum, spec.maximum == option::kUnbounded ? kUnbounded : spec.maximum);
}

// A whole number within spec's range.
long long parseCountInRange(const std::string& option, const std::string& text, const ruppert::OptionSpec& spec)
{
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE)
  {
    throw Failure{ option + ": '" + text + "' is not an integer", kExitUsage };
  }
  if (!option::inRange(spec, static_cast<double>(value)))
  {
    const std::string high =
      spec.maximum >= option::kLargestCount ? "inf)" : std::to_string(static_cast<long long>(spec.maximum)) + "]";
    throw Failure{ option + ": " + text + " is out of range [" +
        std::to_string(static_cast<long long>(spec.minimum)) + ", " + high,
      kExitUsage };
  }
  return value;
}

// The options as CLI11 sees them: every spelling of every option is a CLI11
// option of its own whose callback gets the spelling and the value.
class OptionTable
{
public:
  using ValueAction = std::function<void(const std::string& spelling, const std::string& value)>;
  using FlagAction = std::function<void()>;

  explicit OptionTable(CLI::App& app)
    : App(app)
  {
  }

  // An option with one value, spelled as any of `spellings` ("-q,--min-angle").
  void value(const std::string& spellings, const ValueAction& action)
  {
    for (const std::string& spelling : split(spellings))
    {
      CLI::Option* option = this->App.add_option(spelling, [spelling, action](const CLI::results_t& values) {
        action(spelling, values.back());
        return true;
      });
      option->trigger_on_parse()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
      this->Spellings.push_back(spelling);
    }
  }

  // A flag: no value, and "--flag=value" is an error (disable_flag_override).
  void flag(const std::string& spellings, const FlagAction& action)
  {
    for (const std::string& spelling : split(spellings))
    {
      this->App.add_flag_callback(spelling, action)->trigger_on_parse()->disable_flag_override();
      this->Spellings.push_back(spelling);
    }
  }

  // CLI11 names the option first in its messages ("-q: 1 required TEXT
  // missing"; a flag without its dashes: "quiet was given a disallowed flag
  // override"): the spelling that message is about, or empty.
  std::string spellingIn(const std::string& message) const
  {
    for (const std::string& spelling : this->Spellings)
    {
      for (const std::string& name : { spelling, spelling.substr(spelling.find_first_not_of('-')) })
      {
        if (message.compare(0, name.size(), name) == 0 && message.size() > name.size() &&
          (message[name.size()] == ':' || message[name.size()] == ' '))
        {
          return spelling;
        }
      }
    }
    return std::string();
  }

private:
  static std::vector<std::string> split(const std::string& spellings)
  {
    std::vector<std::string> parts;
    std::string part;
    std::istringstream list(spellings);
    while (std::getline(list, part, ','))
    {
      parts.push_back(part);
    }
    return parts;
  }

  CLI::App& App;
  std::vector<std::string> Spellings;
};

// The spellings of spec's tool flags, without the value's placeholder:
// "-q,--min-angle" of "-q,--min-angle DEG".
std::string spellings(const ruppert::OptionSpec& spec)
{
  const std::string flags = spec.toolFlags;
  return flags.substr(0, flags.find(' '));
}

// Each option of MeshOptionTable.h the tool has, with the table's range
// and names; then the tool's own (files, output, --help).
void declareOptions(OptionTable& table, Options& options)
{
  table.flag("-h,--help", [&] { options.help = true; });
  table.flag("--describe", [&] { options.describe = true; });
  auto real = [&](const ruppert::OptionSpec& spec, double& value) {
    table.value(spellings(spec), [&value, &spec](const std::string& name, const std::string& text) {
      value = parseInRange(name, text, spec);
    });
  };
  auto count = [&](const ruppert::OptionSpec& spec, auto& value) {
    table.value(spellings(spec), [&value, &spec](const std::string& name, const std::string& text) {
      value = static_cast<std::remove_reference_t<decltype(value)>>(parseCountInRange(name, text, spec));
    });
  };
  auto choice = [&](const ruppert::OptionSpec& spec, int& value) {
    table.value(spellings(spec), [&value, &spec](const std::string& name, const std::string& text) {
      value = parseChoice(name, text, spec);
    });
  };
  auto flip = [&](const ruppert::OptionSpec& spec, bool& value) {
    table.flag(spellings(spec), [&value, &spec] { value = spec.defaultValue == 0.0; });
  };
  auto name = [&](const ruppert::OptionSpec& spec, std::string& value) {
    table.value(spellings(spec), [&value](const std::string&, const std::string& text) { value = text; });
  };
  real(option::MinAngle, options.minAngle);
  // Only the range here: whether a maximum angle can be met (above 60
  // degrees) is the engine's to say, in its own words.
  real(option::MaxAngle, options.maxAngle);
  real(option::MaxArea, options.maxArea);
  real(option::MaxEdge, options.maxEdge);
  count(option::MaxSteiner, options.maxSteiner);
  choice(option::Domain, options.domain);
  choice(option::HoleRule, options.holes);
  flip(option::Conforming, options.conforming);
  choice(option::Placement, options.placement);
  flip(option::Relocate, options.relocate);
  flip(option::Coarsen, options.coarsen);
  flip(option::Refine, options.refine);
  count(option::Smooth, options.smooth);
  choice(option::SegmentSplitting, options.segmentSplitting);
  table.flag("--no-boundary-steiner",
    [&] { options.segmentSplitting = vtkRuppertMeshFilter::NO_BOUNDARY_STEINER_POINTS; });
  table.flag("--no-segment-steiner",
    [&] { options.segmentSplitting = vtkRuppertMeshFilter::NO_SEGMENT_STEINER_POINTS; });
  count(option::Threads, options.threads);
  table.value(spellings(option::MaxMemory),
    [&](const std::string& spelling, const std::string& text) { options.maxMemory = parseMemory(spelling, text); });
  flip(option::Quadratic, options.quadratic);
  name(option::SizeArray, options.sizeArray);
  name(option::Trace, options.traceFile);
  choice(option::MeshInput, options.meshInput);
  name(option::RegionArray, options.regionArray);
  name(option::AreaArray, options.areaArray);
  // --circumcenters (the table's OffCenters off) sets the placement, as it
  // always has: the last of it and --placement wins.
  table.flag(spellings(option::OffCenters), [&] { options.placement = vtkRuppertMeshFilter::CIRCUMCENTER; });
  table.value("--size-field", [&](const std::string&, const std::string& text) { options.sizeField = text; });
  table.value("--stats", [&](const std::string&, const std::string& text) { options.statsFile = text; });
  table.flag("--quiet", [&] { options.quiet = true; });
}

// CLI11's own complaints, in the tool's words.
Failure usageFailure(const CLI::ParseError& error, const OptionTable& table)
{
  const std::string message = error.what();
  const std::string spelling = table.spellingIn(message);
  if (!spelling.empty() && dynamic_cast<const CLI::ArgumentMismatch*>(&error))
  {
    const bool flagOverride = message.find("flag override") != std::string::npos;
    return Failure{ spelling + (flagOverride ? " takes no value" : " needs a value (see ruppert-mesh --help)"),
      kExitUsage };
  }
  return Failure{ message + " (see ruppert-mesh --help)", kExitUsage };
}

} // namespace

Options parseArguments(int argc, char* argv[])
{
  Options options;
  std::vector<std::string> positional;
  CLI::App app("ruppert-mesh", "ruppert-mesh");
  app.set_help_flag(); // -h and --help print kUsage (a flag of the table)
  app.allow_extras();  // unknown options: reported below, in the tool's words
  OptionTable table(app);
  declareOptions(table, options);
  app.add_option("files", positional); // INPUT OUTPUT
  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::ParseError& error)
  {
    throw usageFailure(error, table);
  }
  for (const std::string& extra : app.remaining())
  {
    // Only options end up here (every other argument is a file name);
    // "--bogus=1" is reported as the option --bogus.
    const std::size_t equals = extra.rfind("--", 0) == 0 ? extra.find('=') : std::string::npos;
    throw Failure{ "unknown option " + extra.substr(0, equals) + " (see ruppert-mesh --help)", kExitUsage };
  }
  if (options.help || options.describe)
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
  if (in != ".poly" && in != ".node" && in != ".vtp" && in != ".vtk" && in != ".vtu" && in != ".ele")
  {
    throw Failure{
      "INPUT " + options.input + ": unsupported extension (.poly, .node, .vtp, .vtk, .vtu, .ele)", kExitUsage };
  }
  const std::string out = lowerExtension(options.output);
  if (out != ".vtu" && out != ".vtk")
  {
    throw Failure{ "OUTPUT " + options.output + ": unsupported extension (.vtu, .vtk)", kExitUsage };
  }
  return options;
}

} // namespace ruppert_mesh
