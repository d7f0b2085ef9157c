// PartInputs.cxx — each part's PSLG in a parallel refinement (PartMesher.h,
// steps 3 and 4 of ParallelMesher.h): a region seed in each of its faces,
// the interfaces cut into pieces both parts share bit for bit, its input
// segments and boundary, and its input points.
#include "PartMesher.h"

namespace ruppert
{

void PartMesher::findInputSegmentsOnCoarseEdges()
{
  for (std::size_t i = 0; i < coarse_.segmentEdgeInputSegment.size(); ++i)
  {
    inputSegmentOfEdge_[edgeKey(coarse_.segmentEdges[2 * i], coarse_.segmentEdges[2 * i + 1])] =
      coarse_.segmentEdgeInputSegment[i];
  }
}
// A region seed in each face of each part: faces are the coarse triangles
// joined across edges that are neither input segments nor interfaces. The
// seed is the centroid of the face's first triangle, with its region's
// attribute and area bound.
void PartMesher::seedFaces()
{
  std::vector<char> seeded(triangles_, 0);
  std::vector<std::uint32_t> stack;
  for (std::size_t t0 = 0; t0 < triangles_; ++t0)
  {
    if (seeded[t0])
    {
      continue;
    }
    const int p = partOf_[t0];
    const double* a = &coarse_.points[2 * coarse_.triangles[3 * t0]];
    const double* b = &coarse_.points[2 * coarse_.triangles[3 * t0 + 1]];
    const double* c = &coarse_.points[2 * coarse_.triangles[3 * t0 + 2]];
    RegionSeed seed;
    seed.x = (a[0] + b[0] + c[0]) / 3.0;
    seed.y = (a[1] + b[1] + c[1]) / 3.0;
    seed.attribute = coarse_.triangleRegion[t0];
    seed.maxArea = regionAreaBound(input_, seed.attribute);
    seedsOf_[p].push_back(seed);
    seeded[t0] = 1;
    stack.assign(1, std::uint32_t(t0));
    while (!stack.empty())
    {
      const std::uint32_t t = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k)
      {
        const std::uint32_t u = coarse_.triangles[3 * t + k], v = coarse_.triangles[3 * t + (k + 1) % 3];
        const std::int64_t n = neighbour(u, v);
        if (n < 0 || seeded[std::size_t(n)] || partOf_[std::size_t(n)] != p ||
          inputSegmentOfEdge_.count(edgeKey(u, v)))
        {
          continue;
        }
        seeded[std::size_t(n)] = 1;
        stack.push_back(std::uint32_t(n));
      }
    }
  }
}

// 3. The interface pieces. Each interface is cut into pieces no longer than
// `piece` (from the bounds at its midpoint). Around each coarse vertex the
// first piece of every interface has the same length, the vertex's shell
// radius (the smallest of their pieces, at most 0.3 of any of them): the
// triangle in a corner between two interfaces is then isosceles, its apex
// the coarse mesh's angle there (never below the bound), so no point needs
// to split a piece there. The rest is cut evenly (splitParameters).
void PartMesher::sizeInterfacePieces()
{
  for (std::size_t t = 0; t < triangles_; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t u = coarse_.triangles[3 * t + k], v = coarse_.triangles[3 * t + (k + 1) % 3];
      const std::int64_t n = neighbour(u, v);
      if (n < 0 || partOf_[std::size_t(n)] == partOf_[t] || u > v)
      {
        continue;
      }
      const double* pu = &coarse_.points[2 * u];
      const double* pv = &coarse_.points[2 * v];
      const double mid[2] = { 0.5 * (pu[0] + pv[0]), 0.5 * (pu[1] + pv[1]) };
      const double fine = std::min(
        fineTriangleArea(options_, regionAreaBound(input_, coarse_.triangleRegion[t]), mid[0], mid[1]),
        fineTriangleArea(options_, regionAreaBound(input_, coarse_.triangleRegion[std::size_t(n)]), mid[0], mid[1]));
      const double length = std::hypot(pv[0] - pu[0], pv[1] - pu[1]);
      const double piece = fine > 0.0 ? kInterfacePiece * std::sqrt(fine / kSqrt3Over4) : length;
      pieceOf_[edgeKey(u, v)] = piece;
      for (const std::uint32_t w : { u, v })
      {
        interfacesAt_[keyOf(&coarse_.points[2 * w])].push_back(edgeKey(u, v));
        // (A power of two, to match the engine's own shells around input
        // vertices, was tried: measured worse, more repair rounds.)
        const double r = std::min(piece, 0.3 * length);
        auto [it, inserted] = shell_.emplace(w, r);
        it->second = inserted ? r : std::min(it->second, r);
      }
    }
  }
}

// The parameters along a -> b (a the lexicographically smaller end) of the
// interface's split points, computed once and kept: both parts take the same
// numbers. The first and last pieces are the ends' shell radii when the
// interface is long enough for both (1.5 times their sum), the rest cut
// evenly; a shorter one is cut evenly. piecesOf_ holds the even pieces (a
// repair round doubles them).
const std::vector<double>& PartMesher::splitParameters(std::uint64_t edge, std::uint32_t a, std::uint32_t b)
{
  auto found = parametersOf_.find(edge);
  if (found != parametersOf_.end())
  {
    return found->second;
  }
  const double* pa = &coarse_.points[2 * a];
  const double* pb = &coarse_.points[2 * b];
  const double length = std::hypot(pb[0] - pa[0], pb[1] - pa[1]);
  const double piece = pieceOf_[edge];
  const double ra = shell_[a], rb = shell_[b];
  std::vector<double> at;
  if (length >= 1.5 * (ra + rb))
  {
    const double t0 = ra / length, t1 = 1.0 - rb / length;
    auto [pieces, inserted] = piecesOf_.emplace(edge, std::max(1, int(std::ceil((t1 - t0) * length / piece))));
    for (int i = 0; i <= pieces->second; ++i)
    {
      at.push_back(i == pieces->second ? t1 : t0 + (t1 - t0) * double(i) / double(pieces->second));
    }
  }
  else
  {
    auto [pieces, inserted] = piecesOf_.emplace(edge, std::max(1, int(std::ceil(length / piece))));
    for (int i = 1; i < pieces->second; ++i)
    {
      at.push_back(double(i) / double(pieces->second));
    }
  }
  return parametersOf_.emplace(edge, std::move(at)).first->second;
}

// Part p's point at coarse vertex v, added on first use.
std::uint32_t PartMesher::usePoint(int p, std::uint32_t v)
{
  auto [it, inserted] = pointOf_[p].emplace(v, std::uint32_t(parts_[p].input.points.size() / 2));
  if (inserted)
  {
    parts_[p].input.points.push_back(coarse_.points[2 * v]);
    parts_[p].input.points.push_back(coarse_.points[2 * v + 1]);
  }
  return it->second;
}

void PartMesher::addSegment(int p, std::uint32_t a, std::uint32_t b, std::uint32_t inputSegment, bool isProtected)
{
  parts_[p].input.segments.push_back(a);
  parts_[p].input.segments.push_back(b);
  parts_[p].input.protectedSegments.push_back(isProtected ? 1 : 0);
  parts_[p].segmentInputId.push_back(inputSegment);
}

// 4's PSLG of part p, built again for the parts whose interfaces a repair
// round cuts finer: the edges of its coarse triangles that are interfaces,
// input segments or the domain's boundary, its input points, its seeds.
void PartMesher::buildPart(int p)
{
  parts_[p].input = MeshInput();
  parts_[p].segmentInputId.clear();
  pointOf_[p].clear();
  for (std::size_t t = 0; t < triangles_; ++t)
  {
    if (partOf_[t] != p)
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t u = coarse_.triangles[3 * t + k], v = coarse_.triangles[3 * t + (k + 1) % 3];
      const std::int64_t n = neighbour(u, v);
      const auto onInput = inputSegmentOfEdge_.find(edgeKey(u, v));
      const std::uint32_t inputSegment = onInput == inputSegmentOfEdge_.end() ? kNoVertex : onInput->second;
      if (n >= 0 && partOf_[std::size_t(n)] != p)
      {
        addInterfacePieces(p, u, v, inputSegment);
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
  for (std::size_t t = 0; t < triangles_; ++t)
  {
    for (int k = 0; k < 3 && partOf_[t] == p; ++k)
    {
      const std::uint32_t v = coarse_.triangles[3 * t + k];
      if (coarse_.vertexKinds[v] == VertexKind::Input || coarse_.vertexKinds[v] == VertexKind::SegmentIntersection)
      {
        usePoint(p, v);
      }
    }
  }
  parts_[p].input.regions = seedsOf_[p];
}

// An interface u-v of part p: split once, from its lexicographically smaller
// end, into pieces that a fine mesh there would have; protected on both
// sides. Each side adds its own copy of the same points.
void PartMesher::addInterfacePieces(int p, std::uint32_t u, std::uint32_t v, std::uint32_t inputSegment)
{
  const bool forward = coarse_.points[2 * u] != coarse_.points[2 * v]
    ? coarse_.points[2 * u] < coarse_.points[2 * v]
    : coarse_.points[2 * u + 1] < coarse_.points[2 * v + 1];
  const std::uint32_t a = forward ? u : v, b = forward ? v : u;
  const double* pa = &coarse_.points[2 * a];
  const double* pb = &coarse_.points[2 * b];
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
      next = std::uint32_t(parts_[p].input.points.size() / 2);
      const double q[2] = { pa[0] + s * (pb[0] - pa[0]), pa[1] + s * (pb[1] - pa[1]) };
      parts_[p].input.points.push_back(q[0]);
      parts_[p].input.points.push_back(q[1]);
      splitKind_[keyOf(q)] = inputSegment != kNoVertex ? VertexKind::SegmentSplit : VertexKind::TriangleSplit;
      splitEdge_[keyOf(q)] = edge;
    }
    addSegment(p, previous, next, inputSegment, true);
    previous = next;
  }
}

} // namespace ruppert
