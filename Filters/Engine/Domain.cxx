// Domain.cxx — faces of the PSLG, their nesting by components, seeds, carving.
#include "Domain.h"

#include "Predicates.h"

#include <algorithm>
#include <numeric>
#include <sstream>

namespace ruppert
{

namespace
{

constexpr std::uint32_t kUnvisited = 0xffffffffu;

struct Faces
{
  std::vector<std::uint32_t> faceOfTriangle; // kUnvisited for dead slots
  std::vector<std::uint32_t> depth;          // per face
  std::uint32_t outside = kUnvisited;
};

// Union-find over vertices: the connected components of the segment graph.
class Components
{
public:
  explicit Components(std::uint32_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0u); }
  std::uint32_t find(std::uint32_t v)
  {
    while (parent_[v] != v)
    {
      parent_[v] = parent_[parent_[v]]; // path halving
      v = parent_[v];
    }
    return v;
  }
  void unite(std::uint32_t a, std::uint32_t b)
  {
    a = find(a);
    b = find(b);
    if (a != b)
    {
      parent_[std::max(a, b)] = std::min(a, b);
    }
  }

private:
  std::vector<std::uint32_t> parent_;
};

bool lexicographicallyBefore(const double* p, const double* q)
{
  return p[0] != q[0] ? p[0] < q[0] : p[1] < q[1];
}

// The triangle around v whose corner at v contains the direction (-1, 0):
// with d1 = destination - v and d2 = apex - v (counter-clockwise, less than
// 180 degrees apart), the wedge [d1, d2) holds (-1, 0) exactly when d1 is not
// below v and d2 is strictly below it. Only coordinate comparisons: exact.
std::uint32_t triangleLeftOf(const Triangulation& mesh, std::uint32_t v)
{
  const double vy = mesh.point(v)[1];
  const std::uint32_t e = mesh.firstEdgeAround(v, [&](std::uint32_t h) {
    return mesh.point(mesh.destination(h))[1] >= vy && mesh.point(mesh.apex(h))[1] < vy;
  });
  return e == kNone ? kNone : triangleOf(e);
}

// Nesting depths by connected components (the rule is in Domain.h). The
// triangulation still has its enclosing triangle, so every input vertex has
// a full ring of triangles around it.
void assignNestingDepths(const Triangulation& mesh, Faces& faces, std::uint32_t faceCount)
{
  const std::uint32_t slots = mesh.triangleSlots();
  const std::uint32_t vertices = mesh.vertexCount();
  Components components(vertices);
  for (std::uint32_t e = 0; e < 3 * slots; ++e)
  {
    if (mesh.isAlive(triangleOf(e)) && mesh.isConstrained(e))
    {
      components.unite(mesh.origin(e), mesh.destination(e));
    }
  }
  // The lowest-leftmost vertex of each component, indexed by its root.
  std::vector<std::uint32_t> lowestLeftmost(vertices, kNone);
  for (std::uint32_t e = 0; e < 3 * slots; ++e)
  {
    if (mesh.isAlive(triangleOf(e)) && mesh.isConstrained(e))
    {
      const std::uint32_t v = mesh.origin(e);
      std::uint32_t& best = lowestLeftmost[components.find(v)];
      if (best == kNone || lexicographicallyBefore(mesh.point(v), mesh.point(best)))
      {
        best = v;
      }
    }
  }
  std::vector<std::uint32_t> container(vertices, kNone); // by root
  for (std::uint32_t root = 0; root < vertices; ++root)
  {
    if (lowestLeftmost[root] != kNone)
    {
      const std::uint32_t t = triangleLeftOf(mesh, lowestLeftmost[root]);
      container[root] = t == kNone ? kNone : faces.faceOfTriangle[t];
    }
  }
  // The owner of a bounded face: a component on its boundary that it does
  // not contain.
  std::vector<std::uint32_t> owner(faceCount, kNone);
  for (std::uint32_t e = 0; e < 3 * slots; ++e)
  {
    if (!mesh.isAlive(triangleOf(e)) || !mesh.isConstrained(e))
    {
      continue;
    }
    const std::uint32_t face = faces.faceOfTriangle[triangleOf(e)];
    const std::uint32_t root = components.find(mesh.origin(e));
    if (owner[face] == kNone && container[root] != face && container[root] != kNone)
    {
      owner[face] = root;
    }
  }
  // depth(G) = 1 + depth(container(owner(G))): follow the chain of
  // containers up to a face whose depth is known, then set it on the way back.
  faces.depth[faces.outside] = 0;
  std::vector<std::uint32_t> chain;
  for (std::uint32_t f = 0; f < faceCount; ++f)
  {
    std::uint32_t g = f;
    while (faces.depth[g] == kUnvisited && owner[g] != kNone && chain.size() <= faceCount)
    {
      chain.push_back(g);
      g = container[owner[g]];
    }
    std::uint32_t d = faces.depth[g];
    while (!chain.empty())
    {
      d = d == kUnvisited ? kUnvisited : d + 1;
      faces.depth[chain.back()] = d;
      chain.pop_back();
    }
  }
}

// With `nesting` false only the faces (hasClosedLoop needs no depths).
Faces labelFaces(const Triangulation& mesh, std::uint32_t outsideVertex, bool nesting = true)
{
  Faces faces;
  const std::uint32_t slots = mesh.triangleSlots();
  faces.faceOfTriangle.assign(slots, kUnvisited);
  std::vector<std::uint32_t> stack;
  std::uint32_t faceCount = 0;
  for (std::uint32_t seed = 0; seed < slots; ++seed)
  {
    if (!mesh.isAlive(seed) || faces.faceOfTriangle[seed] != kUnvisited)
    {
      continue;
    }
    const std::uint32_t face = faceCount++;
    faces.faceOfTriangle[seed] = face;
    stack.push_back(seed);
    while (!stack.empty())
    {
      const std::uint32_t t = stack.back();
      stack.pop_back();
      for (std::uint32_t i = 0; i < 3; ++i)
      {
        const std::uint32_t e = 3 * t + i;
        if (mesh.corner[e] == outsideVertex)
        {
          faces.outside = face;
        }
        const std::uint32_t f = mesh.twin[e];
        if (f == kNone || mesh.isConstrained(e))
        {
          continue;
        }
        const std::uint32_t n = triangleOf(f);
        if (faces.faceOfTriangle[n] == kUnvisited)
        {
          faces.faceOfTriangle[n] = face;
          stack.push_back(n);
        }
      }
    }
  }

  faces.depth.assign(faceCount, kUnvisited);
  if (faces.outside == kUnvisited || !nesting)
  {
    return faces;
  }
  assignNestingDepths(mesh, faces, faceCount);
  return faces;
}

std::uint32_t locateFrom(const Triangulation& mesh, const double* p)
{
  for (std::uint32_t t = 0; t < mesh.triangleSlots(); ++t)
  {
    if (mesh.isAlive(t))
    {
      return mesh.locate(p, t);
    }
  }
  return kNone;
}

} // namespace

bool hasClosedLoop(const Triangulation& mesh, std::uint32_t outsideVertex)
{
  // Every face but the outside is bounded by a loop (nesting gives each a
  // depth of 1 or more): the segments close a loop exactly when they cut the
  // plane into more than one face, that is when the outside face (the one at
  // the outside vertex) is not every live triangle. Only that face is
  // flooded, not every face labelled (carveDomain labels them all next).
  const std::uint32_t slots = mesh.triangleSlots();
  std::uint32_t start = kNone;
  for (std::uint32_t e = 0; e < 3 * slots && start == kNone; ++e)
  {
    if (mesh.corner[e] == outsideVertex && mesh.isAlive(triangleOf(e)))
    {
      start = triangleOf(e);
    }
  }
  if (start == kNone)
  {
    return false;
  }
  std::vector<char> reached(slots, 0);
  std::vector<std::uint32_t> stack(1, start);
  reached[start] = 1;
  std::uint32_t count = 1;
  while (!stack.empty())
  {
    const std::uint32_t t = stack.back();
    stack.pop_back();
    for (std::uint32_t e = 3 * t; e < 3 * t + 3; ++e)
    {
      const std::uint32_t f = mesh.twin[e];
      if (f != kNone && !mesh.isConstrained(e) && !reached[triangleOf(f)])
      {
        reached[triangleOf(f)] = 1;
        ++count;
        stack.push_back(triangleOf(f));
      }
    }
  }
  return count < mesh.liveTriangleCount();
}

DomainResult carveDomain(Triangulation& mesh, DomainMode mode, HoleRule rule, std::uint32_t outsideVertex,
  const std::vector<double>& holes, const std::vector<RegionSeed>& regions)
{
  DomainResult result;
  const Faces faces = labelFaces(mesh, outsideVertex);
  const std::size_t faceCount = faces.depth.size();
  std::vector<char> kept(faceCount, 0);
  std::vector<std::uint32_t> regionOfFace(faceCount, 0);
  result.regions.push_back(RegionInfo{});

  for (std::size_t f = 0; f < faceCount; ++f)
  {
    const std::uint32_t d = faces.depth[f];
    if (d == 0 || d == kUnvisited)
    {
      continue;
    }
    if (mode == DomainMode::Interior && rule == HoleRule::RegionSeedsOnly)
    {
      kept[f] = 0; // the region seeds below keep theirs
      result.hasClosedLoop = true;
    }
    else if (mode == DomainMode::Interior && rule == HoleRule::Nesting)
    {
      kept[f] = d % 2 == 1;
      result.hasClosedLoop = result.hasClosedLoop || kept[f];
    }
    else
    {
      kept[f] = 1;
      result.hasClosedLoop = true;
    }
  }
  std::vector<char> nestingHole(faceCount, 0);
  for (std::size_t f = 0; f < faceCount; ++f)
  {
    nestingHole[f] = !kept[f] && faces.depth[f] != 0 && faces.depth[f] != kUnvisited && rule == HoleRule::Nesting;
  }

  for (std::size_t i = 0; i < regions.size(); ++i)
  {
    const double p[2] = { regions[i].x, regions[i].y };
    const std::uint32_t t = locateFrom(mesh, p);
    if (t == kNone || faces.faceOfTriangle[t] == faces.outside)
    {
      std::ostringstream msg;
      msg << "region seed " << i << " lies outside every closed boundary; ignored";
      result.warnings.push_back(msg.str());
      continue;
    }
    const std::uint32_t f = faces.faceOfTriangle[t];
    kept[f] = 1;
    nestingHole[f] = 0;
    regionOfFace[f] = std::uint32_t(result.regions.size());
    result.regions.push_back(RegionInfo{ regions[i].attribute, regions[i].maxArea });
  }
  for (std::size_t i = 0; i < holes.size() / 2; ++i)
  {
    const std::uint32_t t = locateFrom(mesh, &holes[2 * i]);
    if (t == kNone || faces.faceOfTriangle[t] == faces.outside)
    {
      std::ostringstream msg;
      msg << "hole point " << i << " lies outside the domain; ignored";
      result.warnings.push_back(msg.str());
      continue;
    }
    const std::uint32_t f = faces.faceOfTriangle[t];
    if (kept[f])
    {
      kept[f] = 0;
      ++result.holesFromSeeds;
    }
  }
  for (std::size_t f = 0; f < faceCount; ++f)
  {
    result.keptFaces += kept[f] ? 1 : 0;
    result.holesFromNesting += nestingHole[f] ? 1 : 0;
  }

  // Carve: delete the triangles of faces not kept, then point every vertex
  // at a surviving half-edge (or none).
  for (std::uint32_t t = 0; t < mesh.triangleSlots(); ++t)
  {
    if (!mesh.isAlive(t))
    {
      continue;
    }
    const std::uint32_t f = faces.faceOfTriangle[t];
    if (kept[f])
    {
      mesh.region[t] = regionOfFace[f];
    }
    else
    {
      mesh.deleteTriangle(t);
    }
  }
  std::fill(mesh.vertexEdge.begin(), mesh.vertexEdge.end(), kNone);
  for (std::uint32_t t = 0; t < mesh.triangleSlots(); ++t)
  {
    if (mesh.isAlive(t))
    {
      for (std::uint32_t i = 0; i < 3; ++i)
      {
        // Prefer a half-edge whose clockwise neighbour is missing, so that a
        // rotation from vertexEdge starts at the boundary; any will do.
        const std::uint32_t e = 3 * t + i;
        const std::uint32_t v = mesh.corner[e];
        if (mesh.vertexEdge[v] == kNone || mesh.twin[e] == kNone)
        {
          mesh.vertexEdge[v] = e;
        }
      }
    }
  }
  return result;
}

std::vector<std::uint32_t> convexHull(const Triangulation& mesh, std::uint32_t first, std::uint32_t last)
{
  std::vector<std::uint32_t> ids(last - first);
  std::iota(ids.begin(), ids.end(), first);
  std::sort(ids.begin(), ids.end(), [&mesh](std::uint32_t a, std::uint32_t b) {
    const double* pa = mesh.point(a);
    const double* pb = mesh.point(b);
    return pa[0] != pb[0] ? pa[0] < pb[0] : pa[1] < pb[1];
  });
  if (ids.size() < 3)
  {
    return ids;
  }
  std::vector<std::uint32_t> hull(2 * ids.size());
  std::size_t k = 0;
  // Lower chain left to right, then upper chain right to left; pop while the
  // last turn is not strictly counter-clockwise.
  for (std::size_t i = 0; i < ids.size(); ++i)
  {
    while (k >= 2 && orientation(mesh.point(hull[k - 2]), mesh.point(hull[k - 1]), mesh.point(ids[i])) <= 0)
    {
      --k;
    }
    hull[k++] = ids[i];
  }
  for (std::size_t i = ids.size() - 1, lower = k + 1; i-- > 0;)
  {
    while (k >= lower && orientation(mesh.point(hull[k - 2]), mesh.point(hull[k - 1]), mesh.point(ids[i])) <= 0)
    {
      --k;
    }
    hull[k++] = ids[i];
  }
  hull.resize(k - 1);
  return hull;
}

} // namespace ruppert
