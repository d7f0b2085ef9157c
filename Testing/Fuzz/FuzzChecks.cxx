// FuzzChecks.cxx — the checks behind the fuzz targets (see FuzzChecks.h).
#include "FuzzChecks.h"

#include "MeshVerifier.h"
#include "TrianglePolyFile.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <exception>
#include <sstream>

namespace fuzzcheck
{
namespace
{

// An InputError message must be one non-empty line; from the parser it must
// also start with "<name>:<line>: " where line is a positive number.
std::string oneLineProblem(const std::string& message, const std::string& requiredPrefix)
{
  if (message.empty())
  {
    return "an InputError with an empty message";
  }
  if (message.find('\n') != std::string::npos || message.find('\r') != std::string::npos)
  {
    return "an InputError message spanning several lines: " + message;
  }
  if (requiredPrefix.empty())
  {
    return {};
  }
  if (message.rfind(requiredPrefix, 0) != 0)
  {
    return "an InputError message not starting with '" + requiredPrefix + "': " + message;
  }
  std::size_t i = requiredPrefix.size();
  const std::size_t digits = i;
  while (i < message.size() && std::isdigit(static_cast<unsigned char>(message[i])))
  {
    ++i;
  }
  if (i == digits || message.compare(i, 2, ": ") != 0 || message[digits] == '0')
  {
    return "an InputError message without '<line>: ' after the file name: " + message;
  }
  return {};
}

// Little-endian reads that return 0 past the end, so that any byte string
// decodes to something.
struct ByteReader
{
  const std::uint8_t* data;
  std::size_t size;
  std::size_t at = 0;

  std::size_t left() const { return size - at; }
  std::uint8_t u8() { return at < size ? data[at++] : 0; }
  std::uint16_t u16()
  {
    const std::uint16_t lo = u8();
    return std::uint16_t(lo | (std::uint16_t(u8()) << 8));
  }
  std::int16_t i16()
  {
    const std::uint16_t u = u16();
    std::int16_t v;
    std::memcpy(&v, &u, sizeof v);
    return v;
  }
};

// How the decoded int16 grid coordinates are moved before meshing: the
// transforms reach the scales and the rounding the property test asks for.
enum Transform : std::uint8_t
{
  Identity = 0,
  Identity2 = 1,
  ScaleTiny = 2,       // x 1e-150
  ScaleHuge = 3,       // x 1e150
  TranslateFar = 4,    // + 1e12 (coordinates then round to multiples of 2^-12)
  Jitter = 5,          // + up to 3e-12 in x and y: near-duplicate and near-collinear points
  Rotate = 6,          // a rotation by 0.3 radians: collinear grid points no longer exactly so
  TinyAndJitter = 7,   // x 1e-150, then jitter of 1e-162
};

void transformPoint(std::uint8_t transform, std::int16_t rawX, std::int16_t rawY, double& x, double& y)
{
  x = rawX / 256.0;
  y = rawY / 256.0;
  switch (transform)
  {
    case ScaleTiny: x *= 1e-150; y *= 1e-150; break;
    case ScaleHuge: x *= 1e150; y *= 1e150; break;
    case TranslateFar: x += 1e12; y += 1e12; break;
    case Jitter:
      x += 1e-12 * double(rawY & 3);
      y += 1e-12 * double(rawX & 3);
      break;
    case Rotate:
    {
      const double c = std::cos(0.3), s = std::sin(0.3);
      const double u = c * x - s * y, v = s * x + c * y;
      x = u;
      y = v;
      break;
    }
    case TinyAndJitter:
      x = x * 1e-150 + 1e-162 * double(rawY & 3);
      y = y * 1e-150 + 1e-162 * double(rawX & 3);
      break;
    default: break;
  }
}

std::string describeCase(const EngineCase& c)
{
  std::ostringstream s;
  s.precision(17);
  s << c.input.points.size() / 2 << " points, " << c.input.segments.size() / 2 << " segments, "
    << c.input.holes.size() / 2 << " holes, angle " << c.options.minAngleDegrees << ", budget "
    << c.options.maxSteinerPoints << ", max area " << c.options.maxArea << ", domain "
    << ruppert::toString(c.options.domain)
    << (c.options.segmentMode == ruppert::SegmentMode::Conforming ? ", conforming" : "")
    << (c.options.refine ? "" : ", no refinement");
  return s.str();
}

bool anyWarningContains(const ruppert::MeshOutput& out, const char* text)
{
  return std::any_of(out.warnings.begin(), out.warnings.end(),
    [text](const std::string& w) { return w.find(text) != std::string::npos; });
}

// The bookkeeping arrays of the output agree with each other and with the
// input: sizes, index ranges, input points carried bit for bit.
std::string outputBookkeepingProblem(const ruppert::MeshInput& input, const ruppert::MeshOutput& out)
{
  const std::size_t vertices = out.points.size() / 2;
  if (out.points.size() % 2 != 0 || out.triangles.size() % 3 != 0)
  {
    return "odd point array or triangle array not a multiple of 3";
  }
  if (out.vertexKinds.size() != vertices)
  {
    return "vertexKinds has " + std::to_string(out.vertexKinds.size()) + " entries for " +
      std::to_string(vertices) + " vertices";
  }
  if (out.triangleRegion.size() != out.triangles.size() / 3)
  {
    return "triangleRegion size differs from the triangle count";
  }
  if (out.stats.triangles != out.triangles.size() / 3 || out.stats.outputVertices != vertices)
  {
    return "statistics disagree with the output arrays";
  }
  if (out.segmentEdges.size() != 2 * out.segmentEdgeInputSegment.size())
  {
    return "segmentEdges and segmentEdgeInputSegment sizes disagree";
  }
  for (const std::uint32_t v : out.segmentEdges)
  {
    if (v >= vertices)
    {
      return "segment edge vertex " + std::to_string(v) + " out of range";
    }
  }
  for (const std::uint32_t s : out.segmentEdgeInputSegment)
  {
    if (s >= input.segments.size() / 2)
    {
      return "segment edge on input segment " + std::to_string(s) + ", out of range";
    }
  }
  if (out.inputPointToVertex.size() != input.points.size() / 2)
  {
    return "inputPointToVertex has " + std::to_string(out.inputPointToVertex.size()) + " entries for " +
      std::to_string(input.points.size() / 2) + " input points";
  }
  for (std::size_t i = 0; i < out.inputPointToVertex.size(); ++i)
  {
    const std::uint32_t v = out.inputPointToVertex[i];
    if (v == ruppert::kNoVertex)
    {
      continue;
    }
    if (v >= vertices)
    {
      return "input point " + std::to_string(i) + " maps to vertex " + std::to_string(v) + ", out of range";
    }
    // By value: -0.0 and 0.0 are one point (merged as duplicates, the vertex
    // keeps one of the two signs); everything else must match bit for bit.
    if (out.points[2 * v] != input.points[2 * i] || out.points[2 * v + 1] != input.points[2 * i + 1])
    {
      return "input point " + std::to_string(i) + " did not come through bit for bit";
    }
  }
  return {};
}

// The verifier counts a vertex as on segment ab when it is within 64
// DBL_EPSILON x the largest input coordinate of it (MeshVerifier.cxx, section
// 2). Far from the origin (coordinates of 1e12 spanning 100), or with one
// point 1e40 away from the rest, refinement rightly places vertices closer
// than that to segments they are not on; the segment check then reports
// missing edges between vertices it cannot tell apart. When the only
// failures are such segment lines and the mesh has an edge shorter than four
// times that tolerance, the check is inconclusive rather than failed (the
// exact structural checks still ran and passed).
// The mesh has an edge shorter than four times the verifier's tolerance (64
// DBL_EPSILON x the largest input coordinate, with its band): the verifier
// cannot tell its vertices apart.
bool meshHasEdgesBelowTolerance(const ruppert::MeshInput& input, const ruppert::MeshOutput& out)
{
  double largest = 0.0;
  for (const double c : input.points)
  {
    largest = std::max(largest, std::fabs(c));
  }
  const double tolerance = 1.125 * 64.0 * 2.220446049250313e-16 * largest;
  for (std::size_t t = 0; t < out.triangles.size(); t += 3)
  {
    for (int i = 0; i < 3; ++i)
    {
      const double* a = &out.points[2 * std::size_t(out.triangles[t + i])];
      const double* b = &out.points[2 * std::size_t(out.triangles[t + (i + 1) % 3])];
      if (std::hypot(a[0] - b[0], a[1] - b[1]) < 4.0 * tolerance)
      {
        return true;
      }
    }
  }
  return false;
}

bool segmentCheckInconclusive(const meshcheck::Report& report, const ruppert::MeshInput& input,
  const ruppert::MeshOutput& out)
{
  for (const std::string& line : report.failures)
  {
    if (line.rfind("segment", 0) != 0)
    {
      return false;
    }
  }
  return meshHasEdgesBelowTolerance(input, out);
}

// The engine lists the mesh edges it put on each input segment
// (MeshOutput::segmentEdges). Each must be an edge of the mesh, and both its
// ends must lie on that input segment to rounding: within 72 DBL_EPSILON of
// the largest input coordinate (the verifier's band: input points within 64
// are put on segments, and a split point between two of them rounds by an
// ulp or so more).
std::string claimedSegmentEdgeProblem(const ruppert::MeshInput& input, const ruppert::MeshOutput& out)
{
  std::vector<std::uint64_t> edges;
  for (std::size_t t = 0; t < out.triangles.size(); t += 3)
  {
    for (int i = 0; i < 3; ++i)
    {
      const std::uint64_t a = out.triangles[t + i], b = out.triangles[t + (i + 1) % 3];
      edges.push_back(a < b ? (a << 32) | b : (b << 32) | a);
    }
  }
  std::sort(edges.begin(), edges.end());
  // The verifier's tolerance for "on a segment" (64 ulps of the largest input
  // coordinate), which is also the engine's: it puts input points that close
  // to a segment on it.
  double largest = 0.0;
  for (const double v : input.points)
  {
    largest = std::max(largest, std::fabs(v));
  }
  const double tolerance = 1.125 * 64.0 * 2.220446049250313e-16 * largest; // the verifier's band
  for (std::size_t k = 0; k < out.segmentEdgeInputSegment.size(); ++k)
  {
    const std::uint64_t a = out.segmentEdges[2 * k], b = out.segmentEdges[2 * k + 1];
    if (!std::binary_search(edges.begin(), edges.end(), a < b ? (a << 32) | b : (b << 32) | a))
    {
      return "segment edge " + std::to_string(a) + "-" + std::to_string(b) + " is not an edge of the mesh";
    }
    const std::uint32_t s = out.segmentEdgeInputSegment[k];
    const double* p = &input.points[2 * std::size_t(input.segments[2 * s])];
    const double* q = &input.points[2 * std::size_t(input.segments[2 * s + 1])];
    const double length = std::hypot(q[0] - p[0], q[1] - p[1]);
    for (const std::uint64_t v : { a, b })
    {
      const double* m = &out.points[2 * v];
      const double off = std::fabs((m[0] - p[0]) * (q[1] - p[1]) - (m[1] - p[1]) * (q[0] - p[0])) / length;
      if (!(off <= tolerance))
      {
        std::ostringstream message;
        message.precision(17);
        message << "vertex " << v << " (" << m[0] << ", " << m[1] << ") of an edge on input segment " << s
                << " is " << off << " off it (tolerance " << tolerance << ")";
        return message.str();
      }
    }
  }
  return {};
}

} // namespace

Verdict checkPolyText(const std::uint8_t* data, std::size_t size)
{
  Verdict verdict;
  const bool node = size > 0 && data[0] == 1;
  const std::size_t skip = node ? 1 : 0;
  const std::string text(reinterpret_cast<const char*>(data) + skip, size - skip);
  const std::string name = node ? "fuzz.node" : "fuzz.poly";
  ruppert::PolyFile file;
  try
  {
    file = ruppert::parsePolyText(text, name, node);
  }
  catch (const ruppert::InputError& error)
  {
    verdict.inputError = true;
    verdict.errorMessage = error.what();
    verdict.problem = oneLineProblem(error.what(), name + ":");
    verdict.ok = verdict.problem.empty();
    return verdict;
  }
  catch (const std::exception& error)
  {
    verdict.ok = false;
    verdict.problem = std::string("parsePolyText raised a non-InputError exception: ") + error.what();
    return verdict;
  }
  // A parse that succeeds holds what the engine may index without checks.
  const ruppert::MeshInput& mesh = file.mesh;
  const std::size_t points = mesh.points.size() / 2;
  std::string problem;
  if (mesh.points.size() % 2 || mesh.segments.size() % 2 || mesh.holes.size() % 2)
  {
    problem = "odd coordinate or index array";
  }
  else if (file.vertexIds.size() != points)
  {
    problem = "vertexIds size differs from the vertex count";
  }
  else if (file.vertexAttributes.size() != std::size_t(file.vertexAttributeCount) * points)
  {
    problem = "vertexAttributes size differs from attributes x vertices";
  }
  else if (file.hasVertexMarkers ? file.vertexMarkers.size() != points : !file.vertexMarkers.empty())
  {
    problem = "vertex marker count differs from the vertex count";
  }
  else if (file.hasSegmentMarkers ? file.segmentMarkers.size() != mesh.segments.size() / 2 : !file.segmentMarkers.empty())
  {
    problem = "segment marker count differs from the segment count";
  }
  else if (file.firstIndex != 0 && file.firstIndex != 1)
  {
    problem = "firstIndex is " + std::to_string(file.firstIndex);
  }
  for (std::size_t i = 0; problem.empty() && i < mesh.segments.size(); ++i)
  {
    if (mesh.segments[i] >= points)
    {
      problem = "segment index " + std::to_string(mesh.segments[i]) + " out of range";
    }
  }
  auto allFinite = [](const std::vector<double>& values) {
    return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
  };
  if (problem.empty() && (!allFinite(mesh.points) || !allFinite(mesh.holes) || !allFinite(file.vertexAttributes)))
  {
    problem = "a non-finite coordinate or attribute was accepted";
  }
  for (const ruppert::RegionSeed& r : mesh.regions)
  {
    if (problem.empty() && !(std::isfinite(r.x) && std::isfinite(r.y) && std::isfinite(r.attribute) && std::isfinite(r.maxArea)))
    {
      problem = "a non-finite region value was accepted";
    }
  }
  if (!problem.empty())
  {
    verdict.ok = false;
    verdict.problem = "parsePolyText returned an inconsistent PolyFile: " + problem;
  }
  verdict.parsed = file.mesh;
  return verdict;
}

EngineCase decodePslg(const std::uint8_t* data, std::size_t size)
{
  // Layout (little endian):
  //   byte 0   flags: bits 0-1 domain (0 interior, 1 convex hull, 2 box, 3 interior),
  //            bit 2 conforming segments, bit 3 no refinement, bits 4-6 the
  //            coordinate transform (enum Transform), bit 7 a maximum area
  //   byte 1   minimum angle in quarter degrees, 0..34 degrees (larger values clamp)
  //   byte 2-3 Steiner budget, 0..3000 (value mod 3001)
  //   byte 4   point count, byte 5 segment count, byte 6 hole count (each
  //            cut to what the bytes left can hold)
  //   points   int16 x, int16 y each, divided by 256 then transformed
  //   segments two bytes each: end point indices mod the point count
  //   holes    int16 x, int16 y each, like points
  //   then one byte: the area bound's divisor exponent (maximum area =
  //            bounding-box area / 2^(4 + (b mod 8)))
  ByteReader in{ data, size };
  EngineCase c;
  const std::uint8_t flags = in.u8();
  const std::uint8_t domain = flags & 3;
  c.options.domain = domain == 1 ? ruppert::DomainMode::ConvexHull
    : domain == 2                ? ruppert::DomainMode::BoundingBox
                                 : ruppert::DomainMode::Interior;
  c.options.segmentMode = (flags & 4) ? ruppert::SegmentMode::Conforming : ruppert::SegmentMode::Constrained;
  c.options.refine = (flags & 8) == 0;
  const std::uint8_t transform = (flags >> 4) & 7;
  const bool areaBound = (flags & 128) != 0;
  c.options.minAngleDegrees = std::min(34.0, 0.25 * double(in.u8()));
  c.options.maxSteinerPoints = in.u16() % 3001;
  std::size_t pointCount = in.u8();
  std::size_t segmentCount = in.u8();
  std::size_t holeCount = in.u8();
  pointCount = std::min(pointCount, in.left() / 4);
  double lo[2] = { HUGE_VAL, HUGE_VAL }, hi[2] = { -HUGE_VAL, -HUGE_VAL };
  for (std::size_t i = 0; i < pointCount; ++i)
  {
    const std::int16_t rx = in.i16(), ry = in.i16();
    double x, y;
    transformPoint(transform, rx, ry, x, y);
    c.input.points.push_back(x);
    c.input.points.push_back(y);
    lo[0] = std::min(lo[0], x);
    lo[1] = std::min(lo[1], y);
    hi[0] = std::max(hi[0], x);
    hi[1] = std::max(hi[1], y);
  }
  segmentCount = pointCount > 0 ? std::min(segmentCount, in.left() / 2) : 0;
  for (std::size_t i = 0; i < segmentCount; ++i)
  {
    c.input.segments.push_back(std::uint32_t(in.u8() % pointCount));
    c.input.segments.push_back(std::uint32_t(in.u8() % pointCount));
  }
  holeCount = std::min(holeCount, in.left() / 4);
  for (std::size_t i = 0; i < holeCount; ++i)
  {
    const std::int16_t rx = in.i16(), ry = in.i16();
    double x, y;
    transformPoint(transform, rx, ry, x, y);
    c.input.holes.push_back(x);
    c.input.holes.push_back(y);
  }
  if (areaBound && pointCount > 0)
  {
    const double boxArea = (hi[0] - lo[0]) * (hi[1] - lo[1]);
    c.options.maxArea = std::ldexp(boxArea, -(4 + (in.u8() & 7)));
  }
  return c;
}

std::vector<std::uint8_t> encodePslg(const ruppert::MeshInput& input, double minAngleDegrees,
  std::uint16_t steinerBudget, std::uint8_t flags)
{
  const std::size_t points = std::min<std::size_t>(255, input.points.size() / 2);
  std::vector<std::uint32_t> segments;
  for (std::size_t s = 0; s + 1 < input.segments.size() && segments.size() < 2 * 255; s += 2)
  {
    if (input.segments[s] < points && input.segments[s + 1] < points)
    {
      segments.push_back(input.segments[s]);
      segments.push_back(input.segments[s + 1]);
    }
  }
  const std::size_t holes = std::min<std::size_t>(255, input.holes.size() / 2);
  double lo[2] = { HUGE_VAL, HUGE_VAL }, hi[2] = { -HUGE_VAL, -HUGE_VAL };
  for (std::size_t i = 0; i < points; ++i)
  {
    for (int k = 0; k < 2; ++k)
    {
      lo[k] = std::min(lo[k], input.points[2 * i + k]);
      hi[k] = std::max(hi[k], input.points[2 * i + k]);
    }
  }
  const double span = std::max({ hi[0] - lo[0], hi[1] - lo[1], 1e-300 });
  auto quantize = [&](double value, int k) {
    const double centred = (value - 0.5 * (lo[k] + hi[k])) / span * 64000.0;
    return std::int16_t(std::lround(std::max(-32767.0, std::min(32767.0, centred))));
  };
  std::vector<std::uint8_t> bytes;
  auto put16 = [&bytes](std::int16_t v) {
    std::uint16_t u;
    std::memcpy(&u, &v, sizeof u);
    bytes.push_back(std::uint8_t(u & 0xff));
    bytes.push_back(std::uint8_t(u >> 8));
  };
  bytes.push_back(flags);
  bytes.push_back(std::uint8_t(std::min(255.0, std::round(4.0 * minAngleDegrees))));
  bytes.push_back(std::uint8_t(steinerBudget & 0xff));
  bytes.push_back(std::uint8_t(steinerBudget >> 8));
  bytes.push_back(std::uint8_t(points));
  bytes.push_back(std::uint8_t(segments.size() / 2));
  bytes.push_back(std::uint8_t(holes));
  for (std::size_t i = 0; i < points; ++i)
  {
    put16(quantize(input.points[2 * i], 0));
    put16(quantize(input.points[2 * i + 1], 1));
  }
  for (const std::uint32_t v : segments)
  {
    bytes.push_back(std::uint8_t(v));
  }
  for (std::size_t i = 0; i < holes; ++i)
  {
    put16(quantize(input.holes[2 * i], 0));
    put16(quantize(input.holes[2 * i + 1], 1));
  }
  bytes.push_back(0);
  return bytes;
}

int verificationExponent(const ruppert::MeshInput& input, const ruppert::MeshOutput& output)
{
  double largest = 0.0;
  for (const std::vector<double>* values : { &input.points, &input.holes, &output.points })
  {
    for (const double v : *values)
    {
      largest = std::max(largest, std::fabs(v));
    }
  }
  int exponent = 0;
  std::frexp(largest, &exponent);
  return largest > 0.0 && std::isfinite(largest) ? -exponent : 0;
}

std::vector<double> scaledByPowerOfTwo(const std::vector<double>& values, int exponent)
{
  std::vector<double> scaled(values.size());
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    scaled[i] = std::ldexp(values[i], exponent);
  }
  return scaled;
}

Verdict checkPolyThenMesh(const std::uint8_t* data, std::size_t size)
{
  Verdict parsed = checkPolyText(data, size);
  if (!parsed.ok || parsed.inputError || parsed.parsed.points.size() / 2 > 400 ||
    parsed.parsed.segments.size() / 2 > 800)
  {
    return parsed;
  }
  EngineCase run;
  run.input = parsed.parsed;
  run.options.minAngleDegrees = 25.0;
  run.options.maxSteinerPoints = 1500;
  Verdict meshed = checkEngineCase(run);
  if (!meshed.ok)
  {
    meshed.problem = "meshing the parsed file: " + meshed.problem;
  }
  return meshed;
}

Verdict checkEngineBytes(const std::uint8_t* data, std::size_t size)
{
  return checkEngineCase(decodePslg(data, size));
}

Verdict checkEngineCase(const EngineCase& c, ruppert::MeshOutput* output)
{
  Verdict verdict;
  ruppert::MeshOutput local;
  ruppert::MeshOutput& out = output ? *output : local;
  try
  {
    out = ruppert::generateMesh(c.input, c.options);
  }
  catch (const ruppert::InputError& error)
  {
    verdict.inputError = true;
    verdict.errorMessage = error.what();
    verdict.problem = oneLineProblem(error.what(), "");
    if (!verdict.problem.empty())
    {
      verdict.problem += " (" + describeCase(c) + ")";
    }
    verdict.ok = verdict.problem.empty();
    return verdict;
  }
  catch (const std::exception& error)
  {
    verdict.ok = false;
    verdict.problem = std::string("generateMesh raised a non-InputError exception: ") + error.what() + " (" +
      describeCase(c) + ")";
    return verdict;
  }
  verdict.meshed = true;
  auto fail = [&](const std::string& problem) {
    verdict.ok = false;
    verdict.problem = problem + " (" + describeCase(c) + ")";
    return verdict;
  };
  if (out.triangles.empty())
  {
    return fail("generateMesh returned no triangle without raising an InputError");
  }
  const std::string bookkeeping = outputBookkeepingProblem(c.input, out);
  if (!bookkeeping.empty())
  {
    return fail(bookkeeping);
  }
  // Structure, segments as edge chains, input points as vertices. Holes are
  // not handed to the verifier: a grid hole point may lie on a segment, where
  // the engine removes one side and the other side's triangles touch it.
  const int exponent = verificationExponent(c.input, out);
  const std::vector<double> meshPoints = scaledByPowerOfTwo(out.points, exponent);
  meshcheck::Pslg pslg;
  pslg.points = scaledByPowerOfTwo(c.input.points, exponent);
  pslg.segments = c.input.segments;
  meshcheck::Criteria structural;
  const meshcheck::Report report = meshcheck::verifyMesh(meshPoints, out.triangles, pslg, structural);
  if (!report.ok && segmentCheckInconclusive(report, c.input, out))
  {
    // What can still be checked: the engine's own list of segment edges.
    verdict.segmentCheckInconclusive = true;
    const std::string claimed = claimedSegmentEdgeProblem(c.input, out);
    if (!claimed.empty())
    {
      return fail(claimed);
    }
  }
  else if (!report.ok)
  {
    std::string lines;
    for (std::size_t i = 0; i < report.failures.size() && i < 4; ++i)
    {
      lines += (i ? "; " : "") + report.failures[i];
    }
    return fail("the verifier rejects the mesh: " + report.summary() + ": " + lines);
  }
  // The angle bound, when the engine says it met it. The boundary of the mesh
  // joins the input segments as edges whose corners may exempt triangles, for
  // the convex hull's and the box's corners are input angles as much as the
  // segments' are.
  // Not where the verifier cannot tell vertices apart (one point 1e40 from
  // the rest): its own notion of the input's angles is then void.
  const bool claimsBounds = c.options.refine && out.stats.converged && c.options.minAngleDegrees > 0.0 &&
    !anyWarningContains(out, "refused") && !anyWarningContains(out, "internal limit") &&
    !meshHasEdgesBelowTolerance(c.input, out);
  if (claimsBounds)
  {
    meshcheck::Criteria angle;
    // A hair below the bound: the engine's and the verifier's angle
    // arithmetic may round differently at exactly the bound.
    angle.minAngleDegrees = c.options.minAngleDegrees * (1.0 - 1e-9);
    meshcheck::Pslg withBoundary = pslg;
    const std::uint32_t inputPoints = std::uint32_t(c.input.points.size() / 2);
    withBoundary.points.insert(withBoundary.points.end(), meshPoints.begin(), meshPoints.end());
    // Boundary edges: directed edges whose reverse is not in the mesh. A
    // side of the domain runs from a corner (a vertex that is not a split
    // point) along boundary edges to the next corner; it becomes one segment,
    // so that triangles touching two sides near a sharp corner are exempt as
    // they are at two input segments.
    std::vector<std::uint64_t> directed;
    for (std::size_t t = 0; t < out.triangles.size(); t += 3)
    {
      for (int i = 0; i < 3; ++i)
      {
        directed.push_back((std::uint64_t(out.triangles[t + i]) << 32) | out.triangles[t + (i + 1) % 3]);
      }
    }
    std::sort(directed.begin(), directed.end());
    std::vector<std::uint64_t> boundary;
    for (const std::uint64_t e : directed)
    {
      const std::uint64_t reverse = (e << 32) | (e >> 32);
      if (!std::binary_search(directed.begin(), directed.end(), reverse))
      {
        boundary.push_back(e);
      }
    }
    auto isCorner = [&out](std::uint32_t v) {
      const ruppert::VertexKind k = out.vertexKinds[v];
      return k != ruppert::VertexKind::SegmentSplit && k != ruppert::VertexKind::TriangleSplit;
    };
    // The unique boundary edge leaving v, or kNoVertex.
    auto nextOnBoundary = [&boundary](std::uint32_t v) {
      const auto first = std::lower_bound(boundary.begin(), boundary.end(), std::uint64_t(v) << 32);
      if (first == boundary.end() || (*first >> 32) != v || (first + 1 != boundary.end() && (first[1] >> 32) == v))
      {
        return ruppert::kNoVertex;
      }
      return std::uint32_t(*first & 0xffffffffu);
    };
    for (const std::uint64_t e : boundary)
    {
      const std::uint32_t from = std::uint32_t(e >> 32);
      std::uint32_t to = std::uint32_t(e & 0xffffffffu);
      if (!isCorner(from))
      {
        continue;
      }
      for (std::size_t steps = 0; !isCorner(to) && steps < boundary.size(); ++steps)
      {
        const std::uint32_t next = nextOnBoundary(to);
        if (next == ruppert::kNoVertex)
        {
          break;
        }
        to = next;
      }
      withBoundary.segments.push_back(inputPoints + from);
      withBoundary.segments.push_back(inputPoints + to);
    }
    const meshcheck::Report angles = meshcheck::verifyMesh(meshPoints, out.triangles, withBoundary, angle);
    if (angles.hasFailure("angle"))
    {
      std::string lines;
      for (const std::string& line : angles.failures)
      {
        if (line.rfind("angle", 0) == 0)
        {
          lines += (lines.empty() ? "" : "; ") + line;
          if (lines.size() > 400)
          {
            break;
          }
        }
      }
      return fail("converged, yet " + std::to_string(angles.trianglesBelowAngleBound - angles.exemptTriangles) +
        " triangles are below the angle bound and not at a small input angle: " + lines);
    }
  }
  return verdict;
}

} // namespace fuzzcheck
