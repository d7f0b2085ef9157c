// ParallelMesher.cxx — see the header for the method.
#include "ParallelMesher.h"

#include "HilbertCurve.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <exception>
#include <map>
#include <numeric>
#include <thread>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace ruppert
{

namespace
{

constexpr double kSqrt3Over4 = 0.4330127018922193;
constexpr double kTrianglesPerPartWorthIt = 20000.0; // below this a part is not worth a thread
constexpr double kCoarseTrianglesPerPart = 2000.0;
constexpr double kInterfacePiece = 0.75; // of the side of the bound's equilateral triangle

// Exact coordinates as a hash key: the parts' shared vertices are equal bit
// for bit, never merely close.
struct PointKey
{
  std::uint64_t x, y;
  bool operator==(const PointKey& o) const { return x == o.x && y == o.y; }
};
struct PointKeyHash
{
  std::size_t operator()(const PointKey& k) const { return std::size_t(k.x * 0x9e3779b97f4a7c15ull ^ (k.y + (k.x >> 7))); }
};
PointKey keyOf(const double* p)
{
  PointKey k;
  const double x = p[0] == 0.0 ? 0.0 : p[0], y = p[1] == 0.0 ? 0.0 : p[1]; // -0 is 0
  std::memcpy(&k.x, &x, sizeof x);
  std::memcpy(&k.y, &y, sizeof y);
  return k;
}

// The smallest area bound among the region seeds with this attribute (an
// output triangle knows its region's attribute only); 0 when none.
double regionAreaBound(const MeshInput& input, double attribute)
{
  double bound = 0.0;
  for (const RegionSeed& r : input.regions)
  {
    if (r.attribute == attribute && r.maxArea > 0.0)
    {
      bound = bound > 0.0 ? std::min(bound, r.maxArea) : r.maxArea;
    }
  }
  return bound;
}

// The area a fine triangle will have near (x, y) in a region with area
// bound `regionBound`: the smallest of the bounds, as areas (an edge bound L
// as the equilateral triangle of side L). 0: no size bound there.
double fineTriangleArea(const MeshOptions& o, double regionBound, double x, double y)
{
  double area = 0.0;
  auto take = [&area](double a) {
    if (a > 0.0 && std::isfinite(a))
    {
      area = area > 0.0 ? std::min(area, a) : a;
    }
  };
  take(o.maxArea);
  take(regionBound);
  if (o.maxEdgeLength > 0.0)
  {
    take(kSqrt3Over4 * o.maxEdgeLength * o.maxEdgeLength);
  }
  if (o.sizeField)
  {
    const double h = o.sizeField(x, y);
    if (h > 0.0)
    {
      take(kSqrt3Over4 * h * h);
    }
  }
  return area;
}

double triangleArea(const double* a, const double* b, const double* c)
{
  return 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
}

// Expected fine triangles in each triangle of `mesh` (1.4 fine triangles per
// bound area, as MeshEstimate measured); 0 where no size bound applies.
std::vector<double> expectedWork(const MeshOutput& mesh, const MeshInput& input, const MeshOptions& o)
{
  std::vector<double> work(mesh.triangles.size() / 3, 0.0);
  for (std::size_t t = 0; t < work.size(); ++t)
  {
    const double* a = &mesh.points[2 * mesh.triangles[3 * t]];
    const double* b = &mesh.points[2 * mesh.triangles[3 * t + 1]];
    const double* c = &mesh.points[2 * mesh.triangles[3 * t + 2]];
    const double fine = fineTriangleArea(o, regionAreaBound(input, mesh.triangleRegion[t]),
      (a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0);
    work[t] = fine > 0.0 ? 1.4 * triangleArea(a, b, c) / fine : 1.0;
  }
  return work;
}

// The options with the size bounds scaled by `factor` (areas by factor,
// lengths by its square root).
MeshOptions scaledBounds(const MeshOptions& o, double factor)
{
  MeshOptions coarse = o;
  coarse.threads = 1;
  coarse.smoothingIterations = 0;
  coarse.progress = nullptr;
  coarse.maxArea = o.maxArea > 0.0 ? o.maxArea * factor : 0.0;
  coarse.maxEdgeLength = o.maxEdgeLength > 0.0 ? o.maxEdgeLength * std::sqrt(factor) : 0.0;
  if (o.sizeField)
  {
    const double scale = std::sqrt(factor);
    const std::function<double(double, double)> field = o.sizeField;
    coarse.sizeField = [field, scale](double x, double y) { return scale * field(x, y); };
  }
  return coarse;
}

// One part's PSLG and what maps its mesh back.
struct Part
{
  MeshInput input;
  std::vector<std::uint32_t> segmentInputId; // per part segment: the input segment, or kNoVertex
  MeshOutput output;
  std::exception_ptr failure;
  std::atomic<double> progress{ 0.0 };
};

} // namespace

MeshOutput generateMeshInParts(const MeshInput& input, const MeshOptions& options)
{
  const auto start = std::chrono::steady_clock::now();
  const int partCount = options.threads;
  MeshOptions serial = options;
  serial.threads = 1;
  const bool anySizeBound = options.maxArea > 0.0 || options.maxEdgeLength > 0.0 || options.sizeField ||
    std::any_of(input.regions.begin(), input.regions.end(), [](const RegionSeed& r) { return r.maxArea > 0.0; });
  if (!options.refine || !anySizeBound || options.maxSteinerPoints >= 0 ||
    options.segmentMode == SegmentMode::Conforming || options.domain != DomainMode::Interior)
  {
    return generateMeshSerially(input, serial);
  }

  // How large: the domain's triangulation, and the fine triangles it asks for.
  MeshOptions plain = serial;
  plain.refine = false;
  plain.progress = nullptr;
  const MeshOutput domain = generateMeshSerially(input, plain);
  const std::vector<double> domainWork = expectedWork(domain, input, options);
  const double expected = std::accumulate(domainWork.begin(), domainWork.end(), 0.0);
  if (expected < kTrianglesPerPartWorthIt * partCount)
  {
    return generateMeshSerially(input, serial);
  }

  // 1. The coarse mesh, about kCoarseTrianglesPerPart triangles per part.
  const double factor = expected / (kCoarseTrianglesPerPart * partCount);
  MeshInput coarseInput = input;
  for (RegionSeed& r : coarseInput.regions)
  {
    r.maxArea = r.maxArea > 0.0 ? r.maxArea * factor : r.maxArea;
  }
  const MeshOutput coarse = generateMeshSerially(coarseInput, scaledBounds(options, factor));
  if (options.progress && !options.progress(0.1, "coarse mesh"))
  {
    throw Aborted("meshing aborted");
  }
  const std::size_t triangles = coarse.triangles.size() / 3;
  const std::vector<double> work = expectedWork(coarse, input, options);

  // 2. The partition: runs of the Hilbert curve of equal work.
  double box[4] = { HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL };
  for (std::size_t i = 0; i < coarse.points.size(); i += 2)
  {
    box[0] = std::min(box[0], coarse.points[i]);
    box[1] = std::min(box[1], coarse.points[i + 1]);
    box[2] = std::max(box[2], coarse.points[i]);
    box[3] = std::max(box[3], coarse.points[i + 1]);
  }
  const int order = 16;
  const double cells = double(1u << order);
  std::vector<std::uint64_t> curveKey(triangles);
  for (std::size_t t = 0; t < triangles; ++t)
  {
    double c[2] = { 0.0, 0.0 };
    for (int k = 0; k < 3; ++k)
    {
      c[0] += coarse.points[2 * coarse.triangles[3 * t + k]] / 3.0;
      c[1] += coarse.points[2 * coarse.triangles[3 * t + k] + 1] / 3.0;
    }
    std::uint32_t g[2];
    for (int j = 0; j < 2; ++j)
    {
      const double span = box[2 + j] - box[j];
      g[j] = std::uint32_t(std::min(cells - 1.0, std::max(0.0, std::floor((c[j] - box[j]) / span * cells))));
    }
    curveKey[t] = (std::uint64_t(hilbertIndex(g[0], g[1], order)) << 32) | std::uint64_t(t);
  }
  std::vector<std::uint32_t> alongCurve(triangles);
  std::iota(alongCurve.begin(), alongCurve.end(), 0u);
  std::sort(alongCurve.begin(), alongCurve.end(),
    [&](std::uint32_t a, std::uint32_t b) { return curveKey[a] < curveKey[b]; });
  const double totalWork = std::accumulate(work.begin(), work.end(), 0.0);
  std::vector<int> partOf(triangles);
  double done = 0.0;
  for (const std::uint32_t t : alongCurve)
  {
    partOf[t] = std::min(partCount - 1, int(partCount * (done + 0.5 * work[t]) / totalWork));
    done += work[t];
  }

  // Coarse edges: the triangles on each side, and the input segment on it.
  auto edgeKey = [](std::uint32_t u, std::uint32_t v) {
    return u < v ? (std::uint64_t(u) << 32) | v : (std::uint64_t(v) << 32) | u;
  };
  std::unordered_map<std::uint64_t, std::uint32_t> inputSegmentOfEdge;
  for (std::size_t i = 0; i < coarse.segmentEdgeInputSegment.size(); ++i)
  {
    inputSegmentOfEdge[edgeKey(coarse.segmentEdges[2 * i], coarse.segmentEdges[2 * i + 1])] =
      coarse.segmentEdgeInputSegment[i];
  }
  std::unordered_map<std::uint64_t, std::uint32_t> otherSide; // directed edge u->v -> the triangle left of v->u
  otherSide.reserve(3 * triangles);
  for (std::size_t t = 0; t < triangles; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t u = coarse.triangles[3 * t + k], v = coarse.triangles[3 * t + (k + 1) % 3];
      otherSide[(std::uint64_t(u) << 32) | v] = std::uint32_t(t);
    }
  }
  auto neighbour = [&](std::uint32_t u, std::uint32_t v) -> std::int64_t {
    const auto it = otherSide.find((std::uint64_t(v) << 32) | u);
    return it == otherSide.end() ? -1 : std::int64_t(it->second);
  };

  // No interface near a small input angle: there the mesh grades down to
  // the input's own features, and a protected interface through that
  // grading would keep points from where they are needed (spokes meeting at
  // 2 degrees). The triangles within 8 fine edge lengths of a vertex where
  // input segments meet below 60 degrees all go to the part of one of them.
  {
    std::vector<std::vector<double>> directions(coarse.points.size() / 2);
    for (std::size_t i = 0; i < coarse.segmentEdgeInputSegment.size(); ++i)
    {
      const std::uint32_t a = coarse.segmentEdges[2 * i], b = coarse.segmentEdges[2 * i + 1];
      const double* pa = &coarse.points[2 * a];
      const double* pb = &coarse.points[2 * b];
      directions[a].push_back(std::atan2(pb[1] - pa[1], pb[0] - pa[0]));
      directions[b].push_back(std::atan2(pa[1] - pb[1], pa[0] - pb[0]));
    }
    std::vector<std::vector<std::uint32_t>> trianglesAt(coarse.points.size() / 2);
    for (std::size_t t = 0; t < triangles; ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        trianglesAt[coarse.triangles[3 * t + k]].push_back(std::uint32_t(t));
      }
    }
    const double pi = 3.14159265358979323846;
    for (std::uint32_t v = 0; v < directions.size(); ++v)
    {
      std::vector<double>& d = directions[v];
      if (d.size() < 2 || trianglesAt[v].empty())
      {
        continue;
      }
      std::sort(d.begin(), d.end());
      bool acute = d.front() + 2.0 * pi - d.back() < pi / 3.0;
      for (std::size_t i = 1; i < d.size() && !acute; ++i)
      {
        acute = d[i] - d[i - 1] < pi / 3.0;
      }
      if (!acute)
      {
        continue;
      }
      // Out to 8 fine edge lengths: the grading toward the input's feature
      // ends about there.
      const double* pv = &coarse.points[2 * v];
      const double fine = fineTriangleArea(options, regionAreaBound(input, coarse.triangleRegion[trianglesAt[v].front()]),
        pv[0], pv[1]);
      const double reach = fine > 0.0 ? 8.0 * std::sqrt(fine / kSqrt3Over4) : 0.0;
      const int part = partOf[trianglesAt[v].front()];
      std::vector<std::uint32_t> stack(trianglesAt[v].begin(), trianglesAt[v].end());
      std::unordered_set<std::uint32_t> taken(stack.begin(), stack.end());
      while (!stack.empty())
      {
        const std::uint32_t t = stack.back();
        stack.pop_back();
        partOf[t] = part;
        for (int k = 0; k < 3; ++k)
        {
          const std::uint32_t a = coarse.triangles[3 * t + k], b = coarse.triangles[3 * t + (k + 1) % 3];
          const std::int64_t n = neighbour(a, b);
          if (n < 0 || taken.count(std::uint32_t(n)))
          {
            continue;
          }
          const std::uint32_t* c = &coarse.triangles[3 * std::size_t(n)];
          const double cx = (coarse.points[2 * c[0]] + coarse.points[2 * c[1]] + coarse.points[2 * c[2]]) / 3.0;
          const double cy = (coarse.points[2 * c[0] + 1] + coarse.points[2 * c[1] + 1] + coarse.points[2 * c[2] + 1]) / 3.0;
          if (std::hypot(cx - pv[0], cy - pv[1]) <= reach)
          {
            taken.insert(std::uint32_t(n));
            stack.push_back(std::uint32_t(n));
          }
        }
      }
    }
  }

  // No acute corners on the interfaces. Where the triangles of one part
  // around a coarse vertex make a wedge narrower than 75 degrees between
  // two interfaces, or between an interface and the domain's boundary, the
  // two sides of that corner are protected segments (or a boundary) close
  // together, and points the part needs there would split them: that wedge's
  // triangles go to the part next to them. A few sweeps settle it.
  {
    std::vector<std::vector<std::uint32_t>> around(coarse.points.size() / 2);
    for (std::size_t t = 0; t < triangles; ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        around[coarse.triangles[3 * t + k]].push_back(std::uint32_t(t));
      }
    }
    auto angleAt = [&](std::uint32_t t, std::uint32_t v, std::uint32_t& next, std::uint32_t& previous) {
      // The corner of triangle t at v (counter-clockwise), and its edges' far ends.
      int k = 0;
      while (coarse.triangles[3 * t + k] != v)
      {
        ++k;
      }
      next = coarse.triangles[3 * t + (k + 1) % 3];
      previous = coarse.triangles[3 * t + (k + 2) % 3];
      const double* o = &coarse.points[2 * v];
      const double* p1 = &coarse.points[2 * next];
      const double* p2 = &coarse.points[2 * previous];
      return std::atan2((p1[0] - o[0]) * (p2[1] - o[1]) - (p1[1] - o[1]) * (p2[0] - o[0]),
        (p1[0] - o[0]) * (p2[0] - o[0]) + (p1[1] - o[1]) * (p2[1] - o[1]));
    };
    const double narrow = 75.0 * 3.14159265358979323846 / 180.0;
    for (int sweep = 0; sweep < 8; ++sweep)
    {
      bool changed = false;
      for (std::uint32_t v = 0; v < around.size(); ++v)
      {
        // Walk each triangle's wedge counter-clockwise across edges of the
        // same part; a wedge ends at an interface or at the boundary.
        for (const std::uint32_t t0 : around[v])
        {
          const int part = partOf[t0];
          std::uint32_t next, previous;
          double wedge = angleAt(t0, v, next, previous);
          // Extend both ways while the neighbour is of the same part.
          std::vector<std::uint32_t> run{ t0 };
          std::int64_t beyondNext = -1, beyondPrevious = -1;
          bool closed = false;
          for (std::uint32_t t = t0, far = previous;;)
          {
            const std::int64_t n = neighbour(far, v); // the triangle with edge v -> far: counter-clockwise
            if (n < 0 || partOf[std::size_t(n)] != part)
            {
              beyondPrevious = n;
              break;
            }
            if (std::uint32_t(n) == t0)
            {
              closed = true;
              break;
            }
            std::uint32_t a, b;
            wedge += angleAt(std::uint32_t(n), v, a, b);
            run.push_back(std::uint32_t(n));
            t = std::uint32_t(n);
            far = b;
          }
          for (std::uint32_t t = t0, far = next; !closed;)
          {
            const std::int64_t n = neighbour(v, far); // the triangle with edge far -> v: clockwise
            if (n < 0 || partOf[std::size_t(n)] != part)
            {
              beyondNext = n;
              break;
            }
            std::uint32_t a, b;
            wedge += angleAt(std::uint32_t(n), v, a, b);
            run.push_back(std::uint32_t(n));
            t = std::uint32_t(n);
            far = a;
          }
          if (closed || wedge >= narrow || (beyondNext < 0 && beyondPrevious < 0))
          {
            continue;
          }
          // Give the wedge to the part on one of its interface sides.
          const std::int64_t other = beyondPrevious >= 0 ? beyondPrevious : beyondNext;
          for (const std::uint32_t t : run)
          {
            partOf[t] = partOf[std::size_t(other)];
          }
          changed = true;
        }
      }
      if (!changed)
      {
        break;
      }
    }
  }

  // 3 and 4. Each part's PSLG, built again for the parts whose interfaces
  // a repair round below cuts finer.
  std::unordered_map<PointKey, VertexKind, PointKeyHash> splitKind; // of the interface split points
  std::unordered_map<PointKey, std::uint64_t, PointKeyHash> splitEdge; // the coarse edge each is on
  std::unordered_map<std::uint64_t, int> piecesOf; // interface coarse edge -> pieces
  std::vector<Part> parts(static_cast<std::size_t>(partCount));
  std::vector<std::unordered_map<std::uint32_t, std::uint32_t>> pointOf(parts.size()); // coarse vertex -> part point
  auto usePoint = [&](int p, std::uint32_t v) {
    auto [it, inserted] = pointOf[p].emplace(v, std::uint32_t(parts[p].input.points.size() / 2));
    if (inserted)
    {
      parts[p].input.points.push_back(coarse.points[2 * v]);
      parts[p].input.points.push_back(coarse.points[2 * v + 1]);
    }
    return it->second;
  };
  auto addSegment = [&](int p, std::uint32_t a, std::uint32_t b, std::uint32_t inputSegment, bool isProtected) {
    parts[p].input.segments.push_back(a);
    parts[p].input.segments.push_back(b);
    parts[p].input.protectedSegments.push_back(isProtected ? 1 : 0);
    parts[p].segmentInputId.push_back(inputSegment);
  };
  std::vector<std::vector<RegionSeed>> seedsOf(parts.size());
  // A region seed in each face of each part: faces are the coarse triangles
  // joined across edges that are neither input segments nor interfaces.
  std::vector<char> seeded(triangles, 0);
  std::vector<std::uint32_t> stack;
  for (std::size_t t0 = 0; t0 < triangles; ++t0)
  {
    if (seeded[t0])
    {
      continue;
    }
    const int p = partOf[t0];
    const double* a = &coarse.points[2 * coarse.triangles[3 * t0]];
    const double* b = &coarse.points[2 * coarse.triangles[3 * t0 + 1]];
    const double* c = &coarse.points[2 * coarse.triangles[3 * t0 + 2]];
    RegionSeed seed;
    seed.x = (a[0] + b[0] + c[0]) / 3.0;
    seed.y = (a[1] + b[1] + c[1]) / 3.0;
    seed.attribute = coarse.triangleRegion[t0];
    seed.maxArea = regionAreaBound(input, seed.attribute);
    seedsOf[p].push_back(seed);
    seeded[t0] = 1;
    stack.assign(1, std::uint32_t(t0));
    while (!stack.empty())
    {
      const std::uint32_t t = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k)
      {
        const std::uint32_t u = coarse.triangles[3 * t + k], v = coarse.triangles[3 * t + (k + 1) % 3];
        const std::int64_t n = neighbour(u, v);
        if (n < 0 || seeded[std::size_t(n)] || partOf[std::size_t(n)] != p ||
          inputSegmentOfEdge.count(edgeKey(u, v)))
        {
          continue;
        }
        seeded[std::size_t(n)] = 1;
        stack.push_back(std::uint32_t(n));
      }
    }
  }

  // The interface pieces. Each interface is cut into pieces no longer than
  // `piece` (from the bounds at its midpoint). Around each coarse vertex the
  // first piece of every interface has the same length, the vertex's shell
  // radius (the smallest of their pieces, at most 0.3 of any of them): the
  // triangle in a corner between two interfaces is then isosceles, its apex
  // the coarse mesh's angle there (never below the bound), so no point needs
  // to split a piece there. The rest is cut evenly.
  std::unordered_map<std::uint64_t, double> pieceOf; // interface -> piece length
  std::unordered_map<std::uint32_t, double> shell;    // coarse vertex -> first-piece length
  std::unordered_map<PointKey, std::vector<std::uint64_t>, PointKeyHash> interfacesAt; // coarse vertex -> its interfaces
  for (std::size_t t = 0; t < triangles; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t u = coarse.triangles[3 * t + k], v = coarse.triangles[3 * t + (k + 1) % 3];
      const std::int64_t n = neighbour(u, v);
      if (n < 0 || partOf[std::size_t(n)] == partOf[t] || u > v)
      {
        continue;
      }
      const double* pu = &coarse.points[2 * u];
      const double* pv = &coarse.points[2 * v];
      const double mid[2] = { 0.5 * (pu[0] + pv[0]), 0.5 * (pu[1] + pv[1]) };
      const double fine = std::min(
        fineTriangleArea(options, regionAreaBound(input, coarse.triangleRegion[t]), mid[0], mid[1]),
        fineTriangleArea(options, regionAreaBound(input, coarse.triangleRegion[std::size_t(n)]), mid[0], mid[1]));
      const double length = std::hypot(pv[0] - pu[0], pv[1] - pu[1]);
      const double piece = fine > 0.0 ? kInterfacePiece * std::sqrt(fine / kSqrt3Over4) : length;
      pieceOf[edgeKey(u, v)] = piece;
      for (const std::uint32_t w : { u, v })
      {
        interfacesAt[keyOf(&coarse.points[2 * w])].push_back(edgeKey(u, v));
        // (A power of two, to match the engine's own shells around input
        // vertices, was tried: measured worse, more repair rounds.)
        const double r = std::min(piece, 0.3 * length);
        auto [it, inserted] = shell.emplace(w, r);
        it->second = inserted ? r : std::min(it->second, r);
      }
    }
  }
  // The parameters along a -> b (a the lexicographically smaller end) of
  // the interface's split points, computed once and kept: both parts take
  // the same numbers. piecesOf holds the even pieces between the shells (a
  // repair round doubles them).
  std::unordered_map<std::uint64_t, std::vector<double>> parametersOf;
  auto splitParameters = [&](std::uint64_t edge, std::uint32_t a, std::uint32_t b) -> const std::vector<double>& {
    auto found = parametersOf.find(edge);
    if (found != parametersOf.end())
    {
      return found->second;
    }
    const double* pa = &coarse.points[2 * a];
    const double* pb = &coarse.points[2 * b];
    const double length = std::hypot(pb[0] - pa[0], pb[1] - pa[1]);
    const double piece = pieceOf[edge];
    const double ra = shell[a], rb = shell[b];
    std::vector<double> at;
    if (length >= 1.5 * (ra + rb))
    {
      const double t0 = ra / length, t1 = 1.0 - rb / length;
      auto [pieces, inserted] = piecesOf.emplace(edge, std::max(1, int(std::ceil((t1 - t0) * length / piece))));
      for (int i = 0; i <= pieces->second; ++i)
      {
        at.push_back(i == pieces->second ? t1 : t0 + (t1 - t0) * double(i) / double(pieces->second));
      }
    }
    else
    {
      auto [pieces, inserted] = piecesOf.emplace(edge, std::max(1, int(std::ceil(length / piece))));
      for (int i = 1; i < pieces->second; ++i)
      {
        at.push_back(double(i) / double(pieces->second));
      }
    }
    return parametersOf.emplace(edge, std::move(at)).first->second;
  };

  auto buildPart = [&](int p) {
  parts[p].input = MeshInput();
  parts[p].segmentInputId.clear();
  pointOf[p].clear();
  for (std::size_t t = 0; t < triangles; ++t)
  {
    if (partOf[t] != p)
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t u = coarse.triangles[3 * t + k], v = coarse.triangles[3 * t + (k + 1) % 3];
      const std::int64_t n = neighbour(u, v);
      const auto onInput = inputSegmentOfEdge.find(edgeKey(u, v));
      const std::uint32_t inputSegment = onInput == inputSegmentOfEdge.end() ? kNoVertex : onInput->second;
      if (n >= 0 && partOf[std::size_t(n)] != p)
      {
        // An interface: split once, from its lexicographically smaller end,
        // into pieces that a fine mesh there would have; protected on both
        // sides. Each side adds its own copy of the same points.
        const bool forward = coarse.points[2 * u] != coarse.points[2 * v]
          ? coarse.points[2 * u] < coarse.points[2 * v]
          : coarse.points[2 * u + 1] < coarse.points[2 * v + 1];
        const std::uint32_t a = forward ? u : v, b = forward ? v : u;
        const double* pa = &coarse.points[2 * a];
        const double* pb = &coarse.points[2 * b];
        const std::uint64_t edge = edgeKey(u, v);
        const std::vector<double>& at = splitParameters(edge, a, b);
        std::uint32_t previous = usePoint(p, a);
        for (std::size_t i = 0; i <= at.size(); ++i)
        {
          std::uint32_t next;
          if (i == at.size())
          {
            next = usePoint(p, b);
          }
          else
          {
            const double s = at[i];
            next = std::uint32_t(parts[p].input.points.size() / 2);
            const double q[2] = { pa[0] + s * (pb[0] - pa[0]), pa[1] + s * (pb[1] - pa[1]) };
            parts[p].input.points.push_back(q[0]);
            parts[p].input.points.push_back(q[1]);
            splitKind[keyOf(q)] = inputSegment != kNoVertex ? VertexKind::SegmentSplit : VertexKind::TriangleSplit;
            splitEdge[keyOf(q)] = edge;
          }
          addSegment(p, previous, next, inputSegment, true);
          previous = next;
        }
      }
      else if (inputSegment != kNoVertex && (n < 0 || u < v))
      {
        // An input segment inside the part or on the domain's boundary:
        // the part may split it (once, if both sides are in the part).
        addSegment(p, usePoint(p, u), usePoint(p, v), inputSegment, false);
      }
      else if (n < 0)
      {
        // The domain's boundary that is no input segment (cannot happen in
        // the interior domain, where every boundary edge is on a segment).
        addSegment(p, usePoint(p, u), usePoint(p, v), kNoVertex, false);
      }
    }
  }
  // Input points inside the part (isolated points, points on segments):
  // coarse vertices of kind Input or SegmentIntersection.
  for (std::size_t t = 0; t < triangles; ++t)
  {
    for (int k = 0; k < 3 && partOf[t] == p; ++k)
    {
      const std::uint32_t v = coarse.triangles[3 * t + k];
      if (coarse.vertexKinds[v] == VertexKind::Input || coarse.vertexKinds[v] == VertexKind::SegmentIntersection)
      {
        usePoint(p, v);
      }
    }
  }
  parts[p].input.regions = seedsOf[p];
  };
  // 4. The parts, one thread each; the caller's progress and abort from here.
  std::atomic<bool> abort{ false };
  MeshOptions partOptions = serial;
  partOptions.holes = HoleRule::RegionSeedsOnly;
  std::vector<std::thread> threads;
  auto meshParts = [&](const std::vector<int>& which) {
    threads.clear();
    for (const int p : which)
    {
      Part& part = parts[std::size_t(p)];
      buildPart(p);
      part.output = MeshOutput();
      part.failure = nullptr;
      part.progress = 0.0;
      if (part.input.segments.empty())
      {
        part.progress = 1.0; // no triangle of the coarse mesh fell to it
        continue;
      }
      threads.emplace_back([&part, &partOptions, &abort] {
        MeshOptions mine = partOptions;
        mine.progress = [&part, &abort](double fraction, const char*) {
          part.progress = fraction;
          return !abort.load();
        };
        try
        {
          part.output = generateMeshSerially(part.input, mine);
        }
        catch (...)
        {
          part.failure = std::current_exception();
        }
        part.progress = 1.0;
      });
    }
    for (;;)
    {
      double sum = 0.0;
      for (const int p : which)
      {
        sum += parts[std::size_t(p)].progress.load();
      }
      if (sum >= double(which.size()))
      {
        break;
      }
      if (options.progress && !abort.load() &&
        !options.progress(0.1 + 0.9 * sum / double(which.size()), "refining in parts"))
      {
        abort = true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    for (std::thread& thread : threads)
    {
      thread.join();
    }
    for (const int p : which)
    {
      if (parts[std::size_t(p)].failure)
      {
        std::rethrow_exception(parts[std::size_t(p)].failure);
      }
    }
  };
  std::vector<int> all(parts.size());
  std::iota(all.begin(), all.end(), 0);
  meshParts(all);

  // Repair: a point a part could not insert because it would have split an
  // interface piece leaves a triangle below the bound next to it. Cut the
  // interfaces at such triangles twice as fine (at a split point: that
  // interface's even pieces; at a coarse vertex: its shell) and mesh the
  // parts on both sides again. Triangles below the bound away from every
  // interface are the input's own (small input angles) and stay.
  const double sin2Bound = std::pow(std::sin(options.minAngleDegrees * 3.14159265358979323846 / 180.0), 2);
  for (int round = 0; round < 4; ++round)
  {
    std::vector<std::uint64_t> finer;
    std::unordered_set<std::uint32_t> shrunk;
    for (const Part& part : parts)
    {
      const MeshOutput& m = part.output;
      if (m.stats.converged && m.stats.pointsRefusedAtProtectedSegments == 0)
      {
        continue;
      }
      for (std::size_t t = 0; t < m.triangles.size() / 3; ++t)
      {
        const double* q[3] = { &m.points[2 * m.triangles[3 * t]], &m.points[2 * m.triangles[3 * t + 1]],
          &m.points[2 * m.triangles[3 * t + 2]] };
        const double l[3] = { std::pow(q[0][0] - q[1][0], 2) + std::pow(q[0][1] - q[1][1], 2),
          std::pow(q[1][0] - q[2][0], 2) + std::pow(q[1][1] - q[2][1], 2),
          std::pow(q[2][0] - q[0][0], 2) + std::pow(q[2][1] - q[0][1], 2) };
        const double cross = 2.0 * triangleArea(q[0], q[1], q[2]);
        const double lmin = std::min({ l[0], l[1], l[2] }), lmax = std::max({ l[0], l[1], l[2] });
        const double sin2 = cross * cross / ((l[0] + l[1] + l[2] - lmin - lmax) * lmax);
        if (!(sin2 < sin2Bound))
        {
          continue;
        }
        for (const double* corner : q)
        {
          const auto e = splitEdge.find(keyOf(corner));
          if (e != splitEdge.end())
          {
            finer.push_back(e->second);
          }
          const auto at = interfacesAt.find(keyOf(corner));
          if (at != interfacesAt.end())
          {
            // A coarse vertex: its shell, for all its interfaces.
            const std::uint64_t edge = at->second.front();
            const std::uint32_t u = std::uint32_t(edge >> 32), v = std::uint32_t(edge & 0xffffffffu);
            const std::uint32_t w = keyOf(&coarse.points[2 * u]) == keyOf(corner) ? u : v;
            if (!shrunk.count(w))
            {
              shell[w] *= 0.5;
              shrunk.insert(w);
            }
            finer.insert(finer.end(), at->second.begin(), at->second.end());
          }
        }
      }
    }
    if (finer.empty())
    {
      break;
    }
    std::sort(finer.begin(), finer.end());
    finer.erase(std::unique(finer.begin(), finer.end()), finer.end());
    std::vector<int> again;
    for (const std::uint64_t edge : finer)
    {
      piecesOf[edge] *= 2;
      parametersOf.erase(edge);
      const std::uint32_t u = std::uint32_t(edge >> 32), v = std::uint32_t(edge & 0xffffffffu);
      for (const std::int64_t t : { neighbour(u, v), neighbour(v, u) })
      {
        if (t >= 0)
        {
          again.push_back(partOf[std::size_t(t)]);
        }
      }
    }
    std::sort(again.begin(), again.end());
    again.erase(std::unique(again.begin(), again.end()), again.end());
    meshParts(again);
  }

  // 5. The union.
  MeshOutput out;
  out.stats = coarse.stats; // input repair and domain are the coarse run's
  out.warnings = coarse.warnings;
  std::unordered_map<PointKey, std::uint32_t, PointKeyHash> vertexAt;
  std::unordered_map<PointKey, VertexKind, PointKeyHash> coarseKind;
  for (std::size_t v = 0; v < coarse.vertexKinds.size(); ++v)
  {
    coarseKind.emplace(keyOf(&coarse.points[2 * v]), coarse.vertexKinds[v]);
  }
  out.stats.converged = true;
  out.stats.trianglesBelowBoundAtSmallInputAngles = 0;
  out.stats.pointsRefusedAtProtectedSegments = 0;
  // Vertices: first those a part has as input points (coarse vertices,
  // interface split points), the only ones another part can have too — a
  // part's Steiner points lie inside it or on segments only it has, since
  // interfaces are never split — looked up by their coordinates; then each
  // part's own vertices, in a block of its own, copied by its own thread.
  std::vector<std::vector<std::uint32_t>> globalOf(parts.size());
  for (std::size_t p = 0; p < parts.size(); ++p)
  {
    const MeshOutput& m = parts[p].output;
    std::vector<std::uint32_t>& global = globalOf[p];
    global.assign(m.points.size() / 2, kNoVertex);
    for (const std::uint32_t v : m.inputPointToVertex)
    {
      if (v == kNoVertex || global[v] != kNoVertex)
      {
        continue;
      }
      const PointKey key = keyOf(&m.points[2 * v]);
      auto [it, inserted] = vertexAt.emplace(key, std::uint32_t(out.points.size() / 2));
      if (inserted)
      {
        out.points.push_back(m.points[2 * v]);
        out.points.push_back(m.points[2 * v + 1]);
        // A coarse vertex keeps its kind there; an interface split point is
        // in a triangle of the coarse mesh (a triangle split) or on an input
        // segment (a segment split).
        const auto c = coarseKind.find(key);
        const auto split = splitKind.find(key);
        out.vertexKinds.push_back(c != coarseKind.end()
            ? c->second
            : (split != splitKind.end() ? split->second : VertexKind::TriangleSplit));
      }
      global[v] = it->second;
    }
  }
  std::vector<std::size_t> firstVertex(parts.size() + 1), firstTriangle(parts.size() + 1);
  firstVertex[0] = out.points.size() / 2;
  firstTriangle[0] = 0;
  for (std::size_t p = 0; p < parts.size(); ++p)
  {
    const std::size_t own = std::size_t(std::count(globalOf[p].begin(), globalOf[p].end(), kNoVertex));
    firstVertex[p + 1] = firstVertex[p] + own;
    firstTriangle[p + 1] = firstTriangle[p] + parts[p].output.triangles.size() / 3;
  }
  out.points.resize(2 * firstVertex.back());
  out.vertexKinds.resize(firstVertex.back());
  out.triangles.resize(3 * firstTriangle.back());
  out.triangleRegion.resize(firstTriangle.back());
  threads.clear();
  for (std::size_t p = 0; p < parts.size(); ++p)
  {
    threads.emplace_back([&, p] {
      const MeshOutput& m = parts[p].output;
      std::vector<std::uint32_t>& global = globalOf[p];
      std::uint32_t next = std::uint32_t(firstVertex[p]);
      for (std::size_t v = 0; v < global.size(); ++v)
      {
        if (global[v] == kNoVertex)
        {
          global[v] = next;
          out.points[2 * std::size_t(next)] = m.points[2 * v];
          out.points[2 * std::size_t(next) + 1] = m.points[2 * v + 1];
          out.vertexKinds[next] = m.vertexKinds[v];
          ++next;
        }
      }
      std::uint32_t* triangle = &out.triangles[3 * firstTriangle[p]];
      for (std::size_t i = 0; i < m.triangles.size(); ++i)
      {
        triangle[i] = global[m.triangles[i]];
      }
      std::copy(m.triangleRegion.begin(), m.triangleRegion.end(), out.triangleRegion.begin() + std::ptrdiff_t(firstTriangle[p]));
    });
  }
  for (std::thread& thread : threads)
  {
    thread.join();
  }
  for (std::size_t p = 0; p < parts.size(); ++p)
  {
    const Part& part = parts[p];
    const MeshOutput& m = part.output;
    const std::vector<std::uint32_t>& global = globalOf[p];
    for (std::size_t i = 0; i < m.segmentEdgeInputSegment.size(); ++i)
    {
      const std::uint32_t s = part.segmentInputId[m.segmentEdgeInputSegment[i]];
      if (s == kNoVertex)
      {
        continue; // an interface that is no input segment
      }
      // Interface pieces on an input segment come from both sides: once.
      const std::uint32_t a = global[m.segmentEdges[2 * i]], b = global[m.segmentEdges[2 * i + 1]];
      out.segmentEdges.push_back(a);
      out.segmentEdges.push_back(b);
      out.segmentEdgeInputSegment.push_back(s);
    }
    out.warnings.insert(out.warnings.end(), m.warnings.begin(), m.warnings.end());
    out.stats.converged = out.stats.converged && m.stats.converged;
    out.stats.trianglesBelowBoundAtSmallInputAngles += m.stats.trianglesBelowBoundAtSmallInputAngles;
    out.stats.pointsRefusedAtProtectedSegments += m.stats.pointsRefusedAtProtectedSegments;
    out.stats.smoothingMoves += m.stats.smoothingMoves;
    out.stats.smoothedVertices += m.stats.smoothedVertices;
    out.stats.smoothingFreeVertices += m.stats.smoothingFreeVertices;
    out.stats.smoothingSweeps = std::max(out.stats.smoothingSweeps, m.stats.smoothingSweeps);
  }
  // Segment edges on interfaces were listed by both parts: keep each once.
  {
    std::vector<std::size_t> order(out.segmentEdgeInputSegment.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    auto key = [&](std::size_t i) { return edgeKey(out.segmentEdges[2 * i], out.segmentEdges[2 * i + 1]); };
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key(a) < key(b); });
    std::vector<std::uint32_t> edges, ids;
    for (std::size_t j = 0; j < order.size(); ++j)
    {
      if (j > 0 && key(order[j]) == key(order[j - 1]))
      {
        continue;
      }
      edges.push_back(out.segmentEdges[2 * order[j]]);
      edges.push_back(out.segmentEdges[2 * order[j] + 1]);
      ids.push_back(out.segmentEdgeInputSegment[order[j]]);
    }
    out.segmentEdges.swap(edges);
    out.segmentEdgeInputSegment.swap(ids);
  }
  std::sort(out.warnings.begin(), out.warnings.end());
  out.warnings.erase(std::unique(out.warnings.begin(), out.warnings.end()), out.warnings.end());
  out.inputPointToVertex.assign(input.points.size() / 2, kNoVertex);
  for (std::size_t i = 0; i < out.inputPointToVertex.size(); ++i)
  {
    const auto it = vertexAt.find(keyOf(&input.points[2 * i]));
    out.inputPointToVertex[i] = it == vertexAt.end() ? kNoVertex : it->second;
  }

  // The statistics of the union.
  MeshStats& s = out.stats;
  s.outputVertices = std::uint32_t(out.points.size() / 2);
  s.triangles = std::uint32_t(out.triangles.size() / 3);
  s.segmentSplitVertices = s.triangleSplitVertices = s.intersectionVertices = 0;
  for (const VertexKind k : out.vertexKinds)
  {
    s.segmentSplitVertices += k == VertexKind::SegmentSplit;
    s.triangleSplitVertices += k == VertexKind::TriangleSplit;
    s.intersectionVertices += k == VertexKind::SegmentIntersection;
  }
  s.steinerPoints = s.segmentSplitVertices + s.triangleSplitVertices;
  s.minAngleDegrees = 180.0;
  s.maxAngleDegrees = 0.0;
  for (const Part& part : parts)
  {
    if (!part.output.triangles.empty())
    {
      s.minAngleDegrees = std::min(s.minAngleDegrees, part.output.stats.minAngleDegrees);
      s.maxAngleDegrees = std::max(s.maxAngleDegrees, part.output.stats.maxAngleDegrees);
    }
  }
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (options.progress && !options.progress(1.0, "done"))
  {
    throw Aborted("meshing aborted at the end");
  }
  return out;
}

} // namespace ruppert
