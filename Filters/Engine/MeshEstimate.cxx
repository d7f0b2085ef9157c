// MeshEstimate.cxx — the size-bound count on the carved triangulation, the
// machine's available memory, and the one-line refusal.
#include "MeshEstimate.h"

#include "Predicates.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace ruppert
{

MeshEstimate estimateMesh(const Triangulation& mesh, const QualityBounds& bounds, std::int64_t maxSteinerPoints)
{
  // Per triangle of the carved mesh, the area each bound allows one output
  // triangle there; the smallest decides how many the triangle's area holds.
  const double equilateral = std::sqrt(3.0) / 4.0;
  const double edgeArea = bounds.maxEdgeLength > 0.0
    ? equilateral * bounds.maxEdgeLength * bounds.maxEdgeLength
    : 0.0;
  MeshEstimate estimate;
  double graded = 0.0;
  std::uint32_t live = 0;
  for (std::uint32_t t = 0; t < mesh.triangleSlots(); ++t)
  {
    if (!mesh.isAlive(t))
    {
      continue;
    }
    ++live;
    const std::uint32_t* c = &mesh.corner[3 * std::size_t(t)];
    const double* p0 = mesh.point(c[0]);
    const double* p1 = mesh.point(c[1]);
    const double* p2 = mesh.point(c[2]);
    const double area = 0.5 * signedArea2(p0, p1, p2);
    double maxArea = t < mesh.region.size() ? bounds.areaBoundIn(mesh.region[t]) : bounds.maxArea;
    const bool fromRegion = maxArea != bounds.maxArea; // the region's own bound is the tighter
    bool fromField = false;
    if (bounds.areaField)
    {
      // Sampled at the centroid, like the size field.
      const double wanted = bounds.areaField((p0[0] + p1[0] + p2[0]) / 3.0, (p0[1] + p1[1] + p2[1]) / 3.0);
      if (wanted > 0.0 && (maxArea <= 0.0 || wanted < maxArea))
      {
        maxArea = wanted;
        fromField = true;
      }
    }
    double fieldArea = 0.0;
    if (bounds.sizeField)
    {
      const double h = bounds.sizeField((p0[0] + p1[0] + p2[0]) / 3.0, (p0[1] + p1[1] + p2[1]) / 3.0);
      fieldArea = h > 0.0 ? equilateral * h * h : 0.0;
    }
    // The bound with the most triangles here: count over the bound's area,
    // times that bound's grading factor for the estimate.
    const double byArea = maxArea > 0.0 ? area / maxArea : 0.0;
    const double byEdge = edgeArea > 0.0 ? area / edgeArea : 0.0;
    const double byField = fieldArea > 0.0 ? area / fieldArea : 0.0;
    const double count = std::max(byArea, std::max(byEdge, byField));
    if (!(count > 0.0))
    {
      continue;
    }
    estimate.sizeBoundTriangles += count;
    graded += std::max(kAreaBoundGrading * byArea, kEdgeBoundGrading * std::max(byEdge, byField));
    (fromField ? estimate.areaFieldTriangles
               : fromRegion ? estimate.regionBoundTriangles : estimate.areaBoundTriangles) += byArea;
    estimate.edgeBoundTriangles += byEdge;
    estimate.fieldTriangles += byField;
  }
  estimate.triangles = std::max(graded, double(live));
  if (maxSteinerPoints >= 0)
  {
    // A Steiner point adds two triangles (one where it splits a boundary
    // edge): the budget caps the mesh whatever the bounds ask for.
    estimate.triangles = std::min(estimate.triangles, double(live) + 2.0 * double(maxSteinerPoints));
  }
  const double area = kAreaBoundGrading * estimate.areaBoundTriangles;
  const double region = kAreaBoundGrading * estimate.regionBoundTriangles;
  const double edge = kEdgeBoundGrading * estimate.edgeBoundTriangles;
  const double field = kEdgeBoundGrading * estimate.fieldTriangles;
  const double areaField = kAreaBoundGrading * estimate.areaFieldTriangles;
  const double most = std::max({ area, region, edge, field, areaField });
  if (most > 0.0)
  {
    estimate.bound = most == area ? "the area bound"
      : most == region            ? "the region area bounds"
      : most == edge              ? "the edge bound"
      : most == field             ? "the size field"
                                  : "the area field";
  }
  return estimate;
}

std::uint64_t availableMemoryBytes()
{
  // "MemAvailable:   24262288 kB": what can be allocated without swapping,
  // page cache that can be dropped included (Linux 3.14 and later).
  std::ifstream meminfo("/proc/meminfo");
  std::string line;
  while (std::getline(meminfo, line))
  {
    if (line.rfind("MemAvailable:", 0) == 0)
    {
      std::istringstream fields(line.substr(13));
      unsigned long long kilobytes = 0;
      std::string unit;
      if (fields >> kilobytes >> unit && unit == "kB")
      {
        return std::uint64_t(kilobytes) * 1024u;
      }
      return 0;
    }
  }
  return 0;
}

std::uint64_t memoryLimitBytes(const MeshOptions& options)
{
  if (options.maxMemoryBytes > 0)
  {
    return std::uint64_t(options.maxMemoryBytes);
  }
  return options.maxMemoryBytes == 0 ? availableMemoryBytes() : 0;
}

double bytesPerTriangle(const MeshOptions& options)
{
  return options.bytesPerTriangle > 0.0 ? options.bytesPerTriangle : kEngineBytesPerTriangle;
}

std::string formatBytes(double bytes)
{
  const char* units[] = { "bytes", "kB", "MB", "GB", "TB", "PB", "EB" };
  int unit = 0;
  while (bytes >= 1024.0 && unit < 6)
  {
    bytes /= 1024.0;
    ++unit;
  }
  char text[48];
  std::snprintf(text, sizeof(text), bytes < 9.95 && unit > 0 ? "%.1f %s" : "%.0f %s", bytes, units[unit]);
  return text;
}

namespace
{

// "460000", "1.0e12": whole below a million, else two digits and the exponent.
std::string formatCount(double count)
{
  char text[32];
  if (count < 1e6)
  {
    std::snprintf(text, sizeof(text), "%.0f", count);
    return text;
  }
  int exponent = int(std::floor(std::log10(count)));
  double mantissa = count / std::pow(10.0, exponent);
  if (mantissa >= 9.95)
  {
    mantissa /= 10.0;
    ++exponent;
  }
  std::snprintf(text, sizeof(text), "%.1fe%d", mantissa, exponent);
  return text;
}

} // namespace

void refuseIfTooLarge(const MeshEstimate& estimate, const MeshOptions& options)
{
  if (!(estimate.sizeBoundTriangles > 0.0))
  {
    return;
  }
  const double needed = estimate.triangles * bytesPerTriangle(options);
  // Reading /proc/meminfo (the kernel formats the whole file) costs ~80 us, more
  // than meshing a few hundred triangles; a mesh needing less than
  // kAlwaysAffordableBytes is not checked against what is available (an explicit
  // maxMemoryBytes still is: it costs nothing).
  const bool askAvailable = options.maxMemoryBytes != 0 || needed > kAlwaysAffordableBytes;
  const std::uint64_t limit = askAvailable ? memoryLimitBytes(options) : 0;
  const auto asks = [&] {
    return std::string(estimate.bound) + " asks for about " + formatCount(estimate.triangles) + " triangles";
  };
  if (limit > 0 && needed > double(limit))
  {
    const std::string allowed = options.maxMemoryBytes > 0
      ? "the memory limit is " + formatBytes(double(limit))
      : formatBytes(double(limit)) + " are available";
    throw TooLarge(asks() + " (about " + formatBytes(needed) + "); " + allowed +
      " (MeshOptions::maxMemoryBytes, the filter's MaximumMemory, ruppert-mesh --max-memory)");
  }
  if (estimate.triangles > kMaxTriangles)
  {
    throw TooLarge(asks() + "; the engine's 32-bit indices hold at most about " + formatCount(kMaxTriangles));
  }
}

} // namespace ruppert
