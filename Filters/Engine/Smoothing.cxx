// Smoothing.cxx — see Smoothing.h for what moves, where to, and why a kept
// move never lowers the minimum angle nor breaks a bound.
#include "Smoothing.h"

#include "StarDirections.h"

#include "Predicates.h"

#include <algorithm>
#include <cmath>

namespace ruppert
{

namespace
{
// A triangle within this much of the angle bound may not decrease at all.
constexpr double kAngleMarginDegrees = 1e-6;
// Size bounds are enforced this much tighter, relatively.
constexpr double kSizeMargin = 1e-9;
// Fractions of the ODT move tried in turn.
constexpr double kSteps[] = { 1.0, 0.5, 0.25 };
// A vertex with more triangles around it than this stays where it is: the
// scan of a star stays bounded (every angle at the vertex is at least the
// angle bound, so 360 / bound triangles at most fit around it: 12 at 30
// degrees, 64 below 5.6).
constexpr std::size_t kLongestStar = 64;

// The free vertices and their stars in compressed rows: star i of vertex
// vertices[i] is the counter-clockwise ring ring[start[i] .. start[i+1]),
// triangle j of it being (v, ring[j], ring[j+1 mod k]), mesh triangle tris[j].
struct Stars
{
  std::vector<std::uint32_t> vertices;
  std::vector<std::uint32_t> start{ 0 };
  std::vector<std::uint32_t> ring;
  std::vector<std::uint32_t> tris;
};

Stars findFreeStars(const Triangulation& mesh, const std::vector<VertexKind>& kinds)
{
  // A half-edge leaving each vertex, from the live triangles (vertexEdge may
  // name a slot that carving deleted).
  std::vector<std::uint32_t> outgoing(mesh.vertexCount(), kNone);
  for (std::uint32_t t = 0; t < mesh.triangleSlots(); ++t)
  {
    if (mesh.isAlive(t))
    {
      for (std::uint32_t i = 0; i < 3; ++i)
      {
        outgoing[mesh.corner[3 * t + i]] = 3 * t + i;
      }
    }
  }
  Stars stars;
  for (std::uint32_t v = 0; v < mesh.vertexCount(); ++v)
  {
    if (v >= kinds.size() || kinds[v] != VertexKind::TriangleSplit || outgoing[v] == kNone)
    {
      continue;
    }
    // Rotate counter-clockwise around v (as Triangulation::findEdge does):
    // the edge after e is the twin of the edge of e's triangle entering v.
    const std::size_t mark = stars.ring.size();
    const std::uint32_t first = outgoing[v];
    std::uint32_t e = first;
    bool free = true;
    do
    {
      if (mesh.segment[e] != kNone || mesh.twin[e] == kNone || mesh.corner[e] != v)
      {
        free = false; // a constrained edge at v, or v on the boundary
        break;
      }
      stars.ring.push_back(mesh.destination(e));
      stars.tris.push_back(triangleOf(e));
      e = mesh.twin[prevEdge(e)];
    } while (e != kNone && e != first && stars.ring.size() - mark <= kLongestStar);
    if (!free || e != first || stars.ring.size() - mark < 3)
    {
      stars.ring.resize(mark);
      stars.tris.resize(mark);
      continue;
    }
    stars.vertices.push_back(v);
    stars.start.push_back(std::uint32_t(stars.ring.size()));
  }
  return stars;
}

// Moving the free vertex from p to q keeps triangle (q, a, b) within the size
// field: its longest edge at most the field at its centroid, unless the
// triangle (p, a, b) already was longer than the field at its own centroid
// and the move does not make its longest edge longer.
bool keepsSizeField(const std::function<double(double, double)>& field, const double* p, const double* q,
  const double* a, const double* b)
{
  const auto longest2 = [&](const double* v) {
    return std::max({ squaredDistance(v, a), squaredDistance(v, b), squaredDistance(a, b) });
  };
  const auto limit2 = [&](const double* v) {
    const double wanted = field((v[0] + a[0] + b[0]) * (1.0 / 3.0), (v[1] + a[1] + b[1]) * (1.0 / 3.0));
    return wanted > 0.0 ? wanted * wanted * (1.0 - 2.0 * kSizeMargin) : HUGE_VAL;
  };
  const double now2 = longest2(q);
  if (now2 <= limit2(q))
  {
    return true;
  }
  const double before2 = longest2(p);
  return before2 > limit2(p) && now2 <= before2;
}

// The same for the area field: the triangle q a b (area newArea) keeps to
// the field at its centroid, with the margin, or the triangle p a b was
// above it already and the move does not enlarge it.
bool keepsAreaField(const std::function<double(double, double)>& field, const double* p, const double* q,
  const double* a, const double* b, double oldArea, double newArea)
{
  const auto limit = [&](const double* v) {
    const double wanted = field((v[0] + a[0] + b[0]) / 3.0, (v[1] + a[1] + b[1]) / 3.0);
    return wanted > 0.0 ? wanted * (1.0 - kSizeMargin) : HUGE_VAL;
  };
  if (newArea <= limit(q))
  {
    return true;
  }
  return oldArea > limit(p) && newArea <= oldArea;
}

} // namespace

double triangleMinAngleDegrees(const double* a, const double* b, const double* c)
{
  // The angle at the corner opposite the shortest edge, one atan2.
  const double* p[3] = { a, b, c };
  int opposite = 0; // corner i is opposite the edge p[i+1] p[i+2]
  double shortest = HUGE_VAL;
  for (int i = 0; i < 3; ++i)
  {
    const double* u = p[(i + 1) % 3];
    const double* w = p[(i + 2) % 3];
    const double l = squaredDistance(u, w);
    if (l < shortest)
    {
      shortest = l;
      opposite = i;
    }
  }
  const double* o = p[opposite];
  const double* u = p[(opposite + 1) % 3];
  const double* w = p[(opposite + 2) % 3];
  const double ux = u[0] - o[0], uy = u[1] - o[1], wx = w[0] - o[0], wy = w[1] - o[1];
  return std::atan2(std::fabs(ux * wy - uy * wx), ux * wx + uy * wy) * 180.0 / kPi;
}

AngleDistribution measureAngles(const Triangulation& mesh)
{
  AngleDistribution d;
  double sum = 0.0;
  std::uint64_t count = 0;
  d.minAngleDegrees = 180.0;
  for (std::uint32_t t = 0; t < mesh.triangleSlots(); ++t)
  {
    if (!mesh.isAlive(t))
    {
      continue;
    }
    const std::uint32_t* c = &mesh.corner[3 * std::size_t(t)];
    const double angle = triangleMinAngleDegrees(mesh.point(c[0]), mesh.point(c[1]), mesh.point(c[2]));
    const int bin = std::min(AngleDistribution::kBins - 1, std::max(0, int(angle / AngleDistribution::kBinDegrees)));
    ++d.histogram[bin];
    d.minAngleDegrees = std::min(d.minAngleDegrees, angle);
    sum += angle;
    ++count;
  }
  d.meanMinAngleDegrees = count > 0 ? sum / double(count) : 0.0;
  if (count == 0)
  {
    d.minAngleDegrees = 0.0;
  }
  return d;
}

namespace
{
// sin^2 of the smallest angle of abc: cross^2 / (product of the two longer
// squared edges). Increases with the angle on [0, 90], so it orders
// triangles by their minimum angle like the angle itself, without
// trigonometry.
double minAngleSin2(const double* a, const double* b, const double* c)
{
  const double l0 = squaredDistance(a, b);
  const double l1 = squaredDistance(b, c);
  const double l2 = squaredDistance(c, a);
  const double lmin = std::min(l0, std::min(l1, l2));
  const double cross = signedArea2(a, b, c);
  return cross * cross / ((l0 + l1 + l2 - lmin - std::max(l0, std::max(l1, l2))) * std::max(l0, std::max(l1, l2)));
}

// Where one free vertex moves: the candidates (steps along the ODT and the
// Laplacian directions), what each must keep (the bounds, the star's
// smallest angle and its sum of minimum angles), and the decisive check in
// degrees. Per star triangle j, (p, ring[j], ring[j+1 mod k]).
class StarMove
{
public:
  StarMove(const Triangulation& mesh, const SmoothingSettings& settings);
  // The position free vertex v with this star moves to; false when it stays.
  bool find(std::uint32_t v, const std::uint32_t* ring, const std::uint32_t* tris, std::uint32_t k, double* best);

private:
  // The star as it is: each triangle's quality, area and area bound, and
  // the two directions to try. False when the star has no area.
  bool measure(const double* p, const std::uint32_t* ring, const std::uint32_t* tris, std::uint32_t k,
    double directions[2][2]);
  // Moving p to q keeps every bound in every triangle of the star and makes
  // its smallest angle (newMin, as sin^2) larger than bestMin.
  bool admits(const double* p, const double* q, const std::uint32_t* ring, std::uint32_t k, double bestMin,
    double& newMin);
  // The star's sum of minimum angles does not fall at the candidate admits()
  // just measured.
  bool keepsMinimumAngleSum(std::uint32_t k);
  // The move from p to best does not lower the star's smallest angle in
  // atan2 degrees either.
  bool agreesInDegrees(const double* p, const double* best, const std::uint32_t* ring, std::uint32_t k,
    double bestMin) const;

  const Triangulation& mesh_;
  const SmoothingSettings& settings_;
  double guardSin2_ = 0.0;   // sin^2 of the angle bound plus its margin
  bool maxAngleBound_ = false;
  double guardMaxCos_ = -2.0; // cos of the maximum angle bound less its margin
  double edgeLimit2_ = 0.0;   // the edge length bound squared, with its margin (0: none)
  // Per star triangle: its area bound (0: none), its quality and area now,
  // and its quality at the candidate.
  std::vector<double> areaLimit_, oldSin2_, oldArea_, newSin2_, oldMaxCos_;
  double oldMinSin2_ = HUGE_VAL;
  double oldSum_ = -1.0; // the star's sum of minimum angles: computed when first needed
};

StarMove::StarMove(const Triangulation& mesh, const SmoothingSettings& settings)
  : mesh_(mesh)
  , settings_(settings)
{
  const double guardSin = settings.minAngleDegrees > 0.0
    ? std::sin((settings.minAngleDegrees + kAngleMarginDegrees) * kPi / 180.0)
    : 0.0;
  guardSin2_ = guardSin * guardSin;
  maxAngleBound_ = maxAngleBoundCos(settings.maxAngleDegrees) > -2.0;
  guardMaxCos_ = maxAngleBound_ ? std::cos((settings.maxAngleDegrees - kAngleMarginDegrees) * kPi / 180.0) : -2.0;
  edgeLimit2_ =
    settings.maxEdgeLength > 0.0 ? settings.maxEdgeLength * settings.maxEdgeLength * (1.0 - 2.0 * kSizeMargin) : 0.0;
}

bool StarMove::find(
  std::uint32_t v, const std::uint32_t* ring, const std::uint32_t* tris, std::uint32_t k, double* best)
{
  const double p[2] = { mesh_.xy[2 * std::size_t(v)], mesh_.xy[2 * std::size_t(v) + 1] };
  double directions[2][2];
  if (!measure(p, ring, tris, k, directions))
  {
    return false;
  }
  // The candidate whose star has the largest smallest angle wins; it
  // must beat the star as it is.
  double bestMin = oldMinSin2_;
  best[0] = p[0];
  best[1] = p[1];
  bool found = false;
  for (const auto& d : directions)
  {
    if (!std::isfinite(d[0]) || !std::isfinite(d[1]))
    {
      continue;
    }
    for (const double step : kSteps)
    {
      const double q[2] = { p[0] + step * d[0], p[1] + step * d[1] };
      if (q[0] == p[0] && q[1] == p[1])
      {
        break;
      }
      double newMin = HUGE_VAL;
      if (admits(p, q, ring, k, bestMin, newMin) && keepsMinimumAngleSum(k))
      {
        bestMin = newMin;
        best[0] = q[0];
        best[1] = q[1];
        found = true;
      }
    }
  }
  return found && agreesInDegrees(p, best, ring, k, bestMin);
}

bool StarMove::measure(const double* p, const std::uint32_t* ring, const std::uint32_t* tris, std::uint32_t k,
  double directions[2][2])
{
  // Where p may move: toward its star's ODT point or its ring's centroid
  // (StarDirections.h).
  StarDirections toward;
  oldMinSin2_ = HUGE_VAL;
  oldSum_ = -1.0;
  areaLimit_.assign(k, 0.0);
  oldSin2_.assign(k, 0.0);
  oldArea_.assign(k, 0.0);
  newSin2_.assign(k, 0.0);
  oldMaxCos_.assign(k, 1.0);
  for (std::uint32_t j = 0; j < k; ++j)
  {
    const double* a = mesh_.point(ring[j]);
    const double* b = mesh_.point(ring[(j + 1) % k]);
    toward.add(a[0] - p[0], a[1] - p[1], b[0] - p[0], b[1] - p[1], double(k));
    oldArea_[j] = 0.5 * signedArea2(p, a, b);
    oldSin2_[j] = minAngleSin2(p, a, b);
    oldMinSin2_ = std::min(oldMinSin2_, oldSin2_[j]);
    if (maxAngleBound_)
    {
      int corner = 0;
      oldMaxCos_[j] = largestAngleCos(p, a, b, corner);
    }
    const double limit = settings_.areaBoundIn(mesh_.region[tris[j]]);
    areaLimit_[j] = limit > 0.0 ? limit * (1.0 - kSizeMargin) : 0.0;
  }
  return toward.write(directions);
}

bool StarMove::admits(const double* p, const double* q, const std::uint32_t* ring, std::uint32_t k, double bestMin,
  double& newMin)
{
  for (std::uint32_t j = 0; j < k; ++j)
  {
    const double* a = mesh_.point(ring[j]);
    const double* b = mesh_.point(ring[(j + 1) % k]);
    if (orientation(q, a, b) <= 0)
    {
      return false;
    }
    const double sin2 = minAngleSin2(q, a, b);
    if (sin2 <= bestMin)
    {
      return false; // cannot beat the best so far (nor the star as it is)
    }
    // No triangle at or above the bound (with its margin) may end
    // below it, and none below it may get worse.
    if (sin2 < oldSin2_[j] && sin2 < guardSin2_)
    {
      return false;
    }
    if (maxAngleBound_)
    {
      int corner = 0;
      const double maxCos = largestAngleCos(q, a, b, corner);
      if (maxCos < oldMaxCos_[j] && maxCos < guardMaxCos_)
      {
        return false;
      }
    }
    newMin = std::min(newMin, sin2);
    newSin2_[j] = sin2;
    const double newArea = 0.5 * signedArea2(q, a, b);
    if (areaLimit_[j] > 0.0 && newArea > areaLimit_[j] && newArea > oldArea_[j])
    {
      return false;
    }
    if (edgeLimit2_ > 0.0)
    {
      // Only the edges at the vertex change length.
      const double now2 = squaredDistance(a, q);
      const double before2 = squaredDistance(a, p);
      if (now2 > edgeLimit2_ && now2 > before2)
      {
        return false;
      }
    }
    if (settings_.sizeField && !keepsSizeField(settings_.sizeField, p, q, a, b))
    {
      return false;
    }
    if (settings_.areaField && !keepsAreaField(settings_.areaField, p, q, a, b, oldArea_[j], newArea))
    {
      return false;
    }
  }
  return true;
}

bool StarMove::keepsMinimumAngleSum(std::uint32_t k)
{
  // Nor may the star's sum of minimum angles fall, so the mean
  // minimum angle of the mesh never goes down either.
  if (oldSum_ < 0.0)
  {
    oldSum_ = 0.0;
    for (std::uint32_t j = 0; j < k; ++j)
    {
      oldSum_ += std::asin(std::sqrt(std::min(1.0, oldSin2_[j])));
    }
  }
  double newSum = 0.0;
  for (std::uint32_t j = 0; j < k; ++j)
  {
    newSum += std::asin(std::sqrt(std::min(1.0, newSin2_[j]))); // filled: every j passed
  }
  return newSum >= oldSum_;
}

bool StarMove::agreesInDegrees(const double* p, const double* best, const std::uint32_t* ring, std::uint32_t k,
  double bestMin) const
{
  // The decisive check in the measure the statistics use (atan2 angles):
  // the star's smallest angle must not decrease in it either, so a
  // rounding disagreement between the two measures cannot lower the
  // reported minimum. Needed only near a tie: with sin^2 up by more than
  // 1e-9 relatively, far beyond the few ulps either measure is off by,
  // the angles cannot disagree.
  double oldDegrees = 180.0, newDegrees = 180.0;
  for (std::uint32_t j = 0; j < k && !(bestMin > oldMinSin2_ * (1.0 + 1e-9)); ++j)
  {
    const double* a = mesh_.point(ring[j]);
    const double* b = mesh_.point(ring[(j + 1) % k]);
    oldDegrees = std::min(oldDegrees, triangleMinAngleDegrees(p, a, b));
    newDegrees = std::min(newDegrees, triangleMinAngleDegrees(best, a, b));
  }
  return !(newDegrees < oldDegrees);
}
} // namespace

SmoothingResult smoothFreeVertices(Triangulation& mesh, const std::vector<VertexKind>& kinds,
  const SmoothingSettings& settings)
{
  SmoothingResult result;
  if (settings.iterations <= 0)
  {
    return result;
  }
  const Stars stars = findFreeStars(mesh, kinds);
  result.freeVertices = std::uint32_t(stars.vertices.size());
  std::vector<char> moved(stars.vertices.size(), 0);
  // A vertex whose star has not changed since it last failed to move would
  // fail again: only vertices next to a move (or that moved) are retried.
  std::vector<char> dirty(stars.vertices.size(), 1);
  std::vector<std::uint32_t> freeIndex(mesh.vertexCount(), kNone);
  for (std::size_t i = 0; i < stars.vertices.size(); ++i)
  {
    freeIndex[stars.vertices[i]] = std::uint32_t(i);
  }
  StarMove starMove(mesh, settings);

  for (int sweep = 0; sweep < settings.iterations; ++sweep)
  {
    std::uint64_t movesThisSweep = 0;
    for (std::size_t i = 0; i < stars.vertices.size(); ++i)
    {
      if (!dirty[i])
      {
        continue;
      }
      dirty[i] = 0;
      const std::uint32_t v = stars.vertices[i];
      const std::uint32_t* ring = &stars.ring[stars.start[i]];
      const std::uint32_t* tris = &stars.tris[stars.start[i]];
      const std::uint32_t k = stars.start[i + 1] - stars.start[i];
      double best[2];
      if (!starMove.find(v, ring, tris, k, best))
      {
        continue;
      }
      mesh.xy[2 * std::size_t(v)] = best[0];
      mesh.xy[2 * std::size_t(v) + 1] = best[1];
      moved[i] = 1;
      dirty[i] = 1;
      for (std::uint32_t j = 0; j < k; ++j)
      {
        if (freeIndex[ring[j]] != kNone)
        {
          dirty[freeIndex[ring[j]]] = 1;
        }
      }
      ++movesThisSweep;
    }
    ++result.sweeps;
    result.moves += movesThisSweep;
    if (settings.progress != nullptr && *settings.progress && !(*settings.progress)(1.0, "smoothing"))
    {
      throw Aborted("meshing aborted during smoothing");
    }
    if (movesThisSweep == 0)
    {
      break;
    }
  }
  result.movedVertices = std::uint32_t(std::count(moved.begin(), moved.end(), 1));
  return result;
}

} // namespace ruppert
