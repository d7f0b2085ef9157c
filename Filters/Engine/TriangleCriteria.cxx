// TriangleCriteria.cxx — the triangles' side of Delaunay refinement (Refiner,
// Refinement.h): what CGAL would call the criteria. Whether a triangle is
// bad (skinny: circumradius / shortest edge above the angle bound's ratio;
// its largest angle above the maximum angle bound; larger than the area,
// edge length or size field asks), how bad (its bucket in BadTriangleQueue.h),
// and which bad triangles the input explains (small input angles, shell
// clusters) and are left alone, during the run and in the final audit.
#include "Refinement.h"

#include "Predicates.h"

#include <algorithm>
#include <cmath>

namespace ruppert
{

double Refiner::wedgeAngleAt(std::uint32_t edge) const
{
  // The angle at v = origin(edge) of a triangle whose half-edge h leaves v:
  // between h and the reverse of prevEdge(h) (the edge entering v).
  auto angleAt = [this](std::uint32_t h) {
    const double* v = mesh_.point(mesh_.origin(h));
    const double* a = mesh_.point(mesh_.destination(h));
    const double* b = mesh_.point(mesh_.apex(h));
    const double ux = a[0] - v[0], uy = a[1] - v[1], wx = b[0] - v[0], wy = b[1] - v[1];
    return std::atan2(std::fabs(ux * wy - uy * wx), ux * wx + uy * wy);
  };
  double total = angleAt(edge);
  // Counter-clockwise around v: across the edge entering v, to the
  // neighbour's half-edge leaving v; stop at a subsegment or the boundary.
  std::uint32_t h = edge;
  for (int steps = 0; steps < 4096; ++steps)
  {
    const std::uint32_t entering = prevEdge(h);
    if (mesh_.isConstrained(entering) || mesh_.twin[entering] == kNone)
    {
      break;
    }
    h = mesh_.twin[entering];
    if (h == edge)
    {
      return 2.0 * kPi; // all the way round: no segment at v
    }
    total += angleAt(h);
  }
  // Clockwise from the start: across the edge leaving v.
  h = edge;
  for (int steps = 0; steps < 4096; ++steps)
  {
    if (mesh_.isConstrained(h) || mesh_.twin[h] == kNone)
    {
      break;
    }
    h = nextEdge(mesh_.twin[h]);
    total += angleAt(h);
  }
  return total;
}

bool Refiner::isAboveMaxAngle(std::uint32_t t) const
{
  if (maxAngleCos_ <= -2.0)
  {
    return false;
  }
  const std::uint32_t* c = &mesh_.corner[3 * std::size_t(t)];
  int corner = 0;
  return largestAngleCos(mesh_.point(c[0]), mesh_.point(c[1]), mesh_.point(c[2]), corner) < maxAngleCos_;
}

bool Refiner::isAtInputAngle(std::uint32_t t) const
{
  const double bound = settings_.minAngleDegrees * kPi / 180.0 * (1.0 + 1e-9);
  for (std::uint32_t k = 0; k < 3; ++k)
  {
    if (wedgeAngleAt(3 * t + k) < bound)
    {
      return true;
    }
  }
  return false;
}

void Refiner::auditBadTriangles()
{
  badTrianglesLeft = 0;
  for (std::uint32_t t = 0; t < mesh_.triangleSlots(); ++t)
  {
    if (!mesh_.isAlive(t))
    {
      continue;
    }
    const std::size_t before = bad_.size();
    assessTriangle(t);
    if (bad_.size() == before)
    {
      continue;
    }
    int bucket = 0;
    const BadTriangle entry = bad_.pop(bucket);
    // A shape bound missed at a small input angle is the input's; a size
    // bound missed anywhere, or a shape bound missed elsewhere, is not.
    if (bad_.isSkinnyBucket(bucket) && isAtInputAngle(entry.triangle))
    {
      continue;
    }
    if (badTrianglesLeft++ == 0)
    {
      const std::uint32_t* c = &mesh_.corner[3 * std::size_t(t)];
      for (int k = 0; k < 2; ++k)
      {
        firstBadTriangleLeft[k] =
          (mesh_.point(c[0])[k] + mesh_.point(c[1])[k] + mesh_.point(c[2])[k]) * (1.0 / 3.0);
      }
    }
  }
}

bool Refiner::isExemptSkinny(std::uint32_t shortest) const
{
  // Rule 1: the smallest angle sits at the corner opposite the shortest
  // edge. If both edges at that corner are subsegments, the angle is the
  // angle between two input segments and no Steiner point can change it.
  const std::uint32_t left = nextEdge(shortest), right = prevEdge(shortest);
  if (mesh_.isConstrained(left) && mesh_.isConstrained(right))
  {
    return true;
  }
  // Rule 2: the shortest edge joins two segment-split vertices on different
  // segments that meet at an input vertex v below the angle bound,
  // at the same distance from v (the same concentric shell). Splitting such
  // a triangle encroaches the segments and repeats the configuration one
  // shell further in, forever.
  const std::uint32_t u = mesh_.origin(shortest), w = mesh_.destination(shortest);
  if (isInputLike(u) || isInputLike(w) || isInputLike(mesh_.apex(shortest)))
  {
    // An input vertex opposite the short edge is not part of a shell cluster:
    // splitting there does not cascade toward the apex.
    return false;
  }
  const std::uint32_t* eu = &pieceEnds_[2 * std::size_t(u)];
  const std::uint32_t* ew = &pieceEnds_[2 * std::size_t(w)];
  if ((eu[0] == ew[0] && eu[1] == ew[1]) || (eu[0] == ew[1] && eu[1] == ew[0]))
  {
    return false; // same piece of segment
  }
  for (int i = 0; i < 2; ++i)
  {
    for (int j = 0; j < 2; ++j)
    {
      if (eu[i] != ew[j] || eu[i] == kNone)
      {
        continue;
      }
      const double* v = mesh_.point(eu[i]);
      const double* pu = mesh_.point(u);
      const double* pw = mesh_.point(w);
      const double du = squaredDistance(pu, v), dw = squaredDistance(pw, v);
      if (std::fabs(du - dw) > 1e-6 * std::max(du, dw))
      {
        continue;
      }
      const double dot = (pu[0] - v[0]) * (pw[0] - v[0]) + (pu[1] - v[1]) * (pw[1] - v[1]);
      if (dot > shellWedgeCos_ * std::sqrt(du * dw))
      {
        return true; // the segments meet below the bound: cos(angle) > cos(bound)
      }
    }
  }
  return false;
}

void Refiner::tileCell(const double* point, std::uint32_t* cell) const
{
  // The point's cell in the queue's fine tile grid (tileLast_: its last cell,
  // set once with the grid; an ldexp per call was 1.5% of a run).
  for (int k = 0; k < 2; ++k)
  {
    const double x = (point[k] - tileOrigin_[k]) * tilesPerUnit_;
    cell[k] = std::uint32_t(std::min(tileLast_, std::max(0.0, x)));
  }
}

void Refiner::assessTriangle(std::uint32_t t)
{
  const std::uint32_t* c = &mesh_.corner[3 * std::size_t(t)];
  const double* p0 = mesh_.point(c[0]);
  const double* p1 = mesh_.point(c[1]);
  const double* p2 = mesh_.point(c[2]);
  // Edge i runs from corner i to corner i+1.
  const double l[3] = { squaredDistance(p0, p1), squaredDistance(p1, p2), squaredDistance(p2, p0) };
  std::uint32_t shortest = 0;
  if (l[1] < l[shortest])
  {
    shortest = 1;
  }
  if (l[2] < l[shortest])
  {
    shortest = 2;
  }
  const double longest = std::max(l[0], std::max(l[1], l[2]));
  const double cross = signedArea2(p0, p1, p2);
  const double area = 0.5 * std::fabs(cross);

  int bucket = -1;
  if (skinnyRatio_ > 0.0)
  {
    const double ratio = radiusEdgeRatioSquared(l[0], l[1], l[2], cross);
    if (ratio > skinnyRatio_ && !isExemptSkinny(3 * t + shortest))
    {
      // Above every oversized one; finest first with off-centers, worst first
      // with circumcenters (see BadTriangleQueue.h).
      bucket = settings_.offCenters ? bad_.skinnyBucketByShortestEdge(l[shortest])
                                    : bad_.skinnyBucketByExcess(ratio / skinnyRatio_);
    }
  }
  if (bucket < 0 && maxAngleCos_ > -2.0)
  {
    // The largest angle is opposite the longest edge j (law of cosines on
    // the squared lengths at hand). Above the bound it is bad, wherever it
    // is: at an input corner too. When both edges at that corner are input
    // subsegments, the triangle spans the whole corner, an input angle
    // between the bound and 180 degrees (a triangle's angles are below 180).
    // Unlike a small input angle, it can always be cut: its circumcenter lies
    // beyond the longest edge, opposite the corner, and once inserted (or the
    // subsegment in the way split instead, whose split point sees the corner
    // inside the triangle) the new vertex is joined to the corner by an edge
    // into the domain, which leaves 90 - B and 90 - A of the corner's
    // A + B + corner = 180 on either side: each below 90 degrees.
    const double cosLargest = largestAngleCosOfSquaredEdges(l);
    if (cosLargest < maxAngleCos_)
    {
      // Served with the oversized triangles, split at the circumcenter (beyond
      // the longest edge: the obtuse corner's triangle goes).
      const double centroid[2] = { (p0[0] + p1[0] + p2[0]) * (1.0 / 3.0), (p0[1] + p1[1] + p2[1]) * (1.0 / 3.0) };
      std::uint32_t cell[2];
      tileCell(centroid, cell);
      bucket = bad_.sizeBucket(1.0 + (maxAngleCos_ - cosLargest), cell[0], cell[1]);
    }
  }
  if (bucket < 0)
  {
    double sizeExcess = 0.0;
    // With an area field, at the centroid as (p0 + p1 + p2) / 3: unscaled
    // exactly, it is the point a caller checking the mesh computes (numpy's
    // mean too). areaBoundAt includes areaBoundIn: one lookup, not two.
    const double maxArea = settings_.areaField
      ? settings_.areaBoundAt(mesh_.region[t], (p0[0] + p1[0] + p2[0]) / 3.0, (p0[1] + p1[1] + p2[1]) / 3.0)
      : settings_.areaBoundIn(mesh_.region[t]);
    if (maxArea > 0.0 && area > maxArea)
    {
      sizeExcess = std::max(sizeExcess, area / maxArea);
    }
    if (settings_.maxEdgeLength > 0.0 && longest > settings_.maxEdgeLength * settings_.maxEdgeLength)
    {
      sizeExcess = std::max(sizeExcess, std::sqrt(longest) / settings_.maxEdgeLength);
    }
    if (settings_.sizeField || sizeExcess > 0.0)
    {
      const double centroid[2] = { (p0[0] + p1[0] + p2[0]) * (1.0 / 3.0), (p0[1] + p1[1] + p2[1]) * (1.0 / 3.0) };
      if (settings_.sizeField)
      {
        // The size field at the centroid, kept above the resolution limit so
        // a field that asks for nothing cannot run refinement away.
        const double wanted = settings_.sizeField(centroid[0], centroid[1]);
        if (wanted > 0.0 && longest > wanted * wanted)
        {
          const double h = std::max(wanted, 64.0 * settings_.resolutionLimit);
          sizeExcess = std::max(sizeExcess, std::sqrt(longest) / h);
        }
      }
      if (sizeExcess > 0.0)
      {
        std::uint32_t cell[2];
        tileCell(centroid, cell);
        bucket = bad_.sizeBucket(sizeExcess, cell[0], cell[1]);
      }
    }
  }
  if (bucket >= 0)
  {
    bad_.push(bucket, { t, c[0], c[1], c[2], 0 });
  }
}

} // namespace ruppert
