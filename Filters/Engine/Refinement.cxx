// Refinement.cxx — the Delaunay refinement loop: the queues served in order,
// bad triangles split at their circumcenters or off-centers (or the
// subsegments in the way split first), progress, trace and the budget.
// The subsegments' side is SegmentSplitting.cxx, the triangle criteria
// TriangleCriteria.cxx, relocation Relocation.cxx.
#include "Refinement.h"

#include "Predicates.h"
#include "SteinerPoints.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace ruppert
{

namespace
{
// Measured on the square with a hole at 100 k triangles (30 degrees, area
// bound): 1 round 90 477 triangles for +79% instructions, 2 rounds with 2
// spokes and 9 positions 87 967 for +327%; 101 817 without.
constexpr int kCoarseningRounds = 1;
} // namespace

Refiner::Refiner(Triangulation& mesh, std::vector<VertexKind>& kinds, const RefinementSettings& settings)
  : mesh_(mesh)
  , kinds_(kinds)
  , settings_(settings)
{
  // min angle < alpha  <=>  shortest / circumradius < 2 sin(alpha).
  if (settings_.minAngleDegrees > 0.0)
  {
    const double s = std::sin(settings_.minAngleDegrees * kPi / 180.0);
    skinnyRatio_ = 1.0 / (4.0 * s * s);
    if (settings_.diametralLenses)
    {
      // Diametral lenses (Chew; Shewchuk, "Delaunay refinement algorithms
      // for triangular mesh generation", 2002): a point encroaches a
      // subsegment only when it sees it under more than 180 - 2 alpha
      // degrees, not merely more than 90. A point outside the lens but
      // inside the diametral circle cannot make a triangle on the subsegment
      // worse than the bound, so splitting the subsegment for it is wasted:
      // lenses save the segment splits near boundaries (letter-a at 20
      // degrees: 37 -> 25 triangles, Triangle 25; spokes 796 -> 485).
      // Clamped to [90, 150] degrees so that tiny bounds keep some lens.
      double theta = std::min(150.0, std::max(90.0, 180.0 - 2.0 * settings_.minAngleDegrees));
      if (settings_.maxAngleLenses && settings_.maxAngleDegrees > 0.0 && settings_.maxAngleDegrees < theta)
      {
        // A point that sees a subsegment under more than the maximum angle
        // bound makes the triangle on it bad (obtuse at a bound of 90); its
        // refinement can run along the segment as a front of near-right
        // triangles (real-chile, real-norway, real-indonesia at 90 degrees).
        theta = std::max(90.0, settings_.maxAngleDegrees);
      }
      const double c = std::cos(theta * kPi / 180.0);
      encroachCos2_ = c * c;
    }
    if (settings_.offCenters)
    {
      // The apex x of the isosceles triangle on the shortest edge pq whose
      // apex angle is alpha lies (|pq| / 2) cot(alpha / 2) from pq's
      // midpoint; the new triangle pqx then meets the bound exactly. A
      // little nearer (0.95) keeps pqx safely above it after rounding and
      // after the Delaunay cavity reshapes the neighbourhood.
      const double half = 0.5 * settings_.minAngleDegrees * kPi / 180.0;
      offCenterReach_ = 0.95 * 0.5 / std::tan(half);
      if (settings_.locallyOptimal)
      {
        optimal_.emplace(settings_.minAngleDegrees, offCenterReach_);
      }
    }
  }
  // Shell clusters (isExemptSkinny's rule 2) are left alone only where their
  // two segments meet below the bound: wider wedges are refined like any other
  // corner (they were exempt up to 60 degrees before, and Triangle refines
  // them: Testing/Quality found 30 such cases at 21-60 degrees).
  shellWedgeCos_ = std::cos(settings_.minAngleDegrees * kPi / 180.0);
  maxAngleCos_ = maxAngleBoundCos(settings_.maxAngleDegrees);
  {
    // A relocated star must clear the bound by a hair (1e-6 degrees), so that
    // an independent check at the bound cannot disagree by rounding.
    const double s = std::sin((settings_.minAngleDegrees + 1e-6) * kPi / 180.0);
    relocationGuardSin2_ = s * s;
    relocationWedgeCos_ = std::cos(2.0 * settings_.minAngleDegrees * kPi / 180.0);
  }
  // Tiles for the order of the last size levels (BadTriangleQueue.h): about
  // kVerticesPerTile of the expected vertices each, over the bounding box of
  // the vertices (0-2, the enclosing triangle's, are no longer in the mesh).
  double lo[2] = { HUGE_VAL, HUGE_VAL }, hi[2] = { -HUGE_VAL, -HUGE_VAL };
  for (std::uint32_t v = 3; v < mesh_.vertexCount(); ++v)
  {
    const double* p = mesh_.point(v);
    lo[0] = std::min(lo[0], p[0]);
    lo[1] = std::min(lo[1], p[1]);
    hi[0] = std::max(hi[0], p[0]);
    hi[1] = std::max(hi[1], p[1]);
  }
  int order = 0;
  while (order < 10 && std::ldexp(1.0, 2 * order) * kVerticesPerTile < settings_.expectedVertices)
  {
    ++order;
  }
  const double span = std::max(hi[0] - lo[0], hi[1] - lo[1]);
  if (order > 0 && span > 0.0)
  {
    bad_ = BadTriangleQueue(order);
    tileOrigin_[0] = lo[0];
    tileOrigin_[1] = lo[1];
    tilesPerUnit_ = std::ldexp(1.0, order) / span;
  }
  tileLast_ = std::ldexp(1.0, bad_.tileGridOrder()) - 1.0;
  pieceEnds_.reserve(2 * std::max<std::size_t>(kinds_.capacity(), mesh_.vertexCount()));
  pieceEnds_.assign(2 * std::size_t(mesh_.vertexCount()), kNone);
  findAcuteApexes();
  fitResolutionLimitToInput();
}

bool Refiner::budgetReached()
{
  const std::uint64_t inserted = segmentSplits + triangleSplits;
  if (settings_.maxSteinerPoints >= 0)
  {
    return inserted >= std::uint64_t(settings_.maxSteinerPoints);
  }
  if (settings_.internalSteinerLimit > 0 && inserted >= settings_.internalSteinerLimit)
  {
    stoppedAtInternalLimit = true;
    return true;
  }
  return false;
}

void Refiner::run()
{
  for (std::uint32_t t = 0; t < mesh_.triangleSlots(); ++t)
  {
    if (mesh_.isAlive(t))
    {
      checkSubsegmentsOf(t);
      if (settings_.splitTriangles)
      {
        assessTriangle(t);
      }
    }
  }

  // With coarsening, refinement is followed by a coarsening round: pairs of
  // free Steiner points become one where the bounds allow
  // (EdgeContraction.cxx), and what the contractions' flips left bad is
  // refined again.
  for (int round = 0; serveQueues(); ++round)
  {
    if (!settings_.coarsen || !settings_.splitTriangles || round >= kCoarseningRounds ||
      !contractEdges())
    {
      break;
    }
  }
  // The mesh as refinement leaves it: relocations after the last insertion
  // change the smallest angle without adding a point.
  traceSample(true);
  if (converged && settings_.splitTriangles && (needsAudit_ || refusals() > 0 || refusedNextToProtected > 0))
  {
    // Some splits were refused or dropped: the bounds are met only where no
    // bad triangle is left. "Converged" promises that, except where the
    // input's own angles make it impossible.
    auditBadTriangles();
    converged = badTrianglesLeft == 0;
  }
}

bool Refiner::serveQueues()
{
  for (;;)
  {
    if (encroached_.empty() && bad_.empty())
    {
      return true;
    }
    if (budgetReached())
    {
      converged = false;
      stoppedAtBudget = !stoppedAtInternalLimit;
      return false;
    }
    reportProgress();
    if (!encroached_.empty())
    {
      const EncroachedSegment s = encroached_.back();
      encroached_.pop_back();
      const std::uint32_t e = mesh_.findEdge(s.u, s.v);
      if (e == kNone || !mesh_.isConstrained(e))
      {
        continue; // already split
      }
      if (s.forced || encroachedByApex(e) || (mesh_.twin[e] != kNone && encroachedByApex(mesh_.twin[e])))
      {
        splitSegment(e);
      }
      continue;
    }
    int bucket = 0;
    const BadTriangle top = bad_.pop(bucket);
    const std::uint32_t* c = &mesh_.corner[3 * std::size_t(top.triangle)];
    if (c[0] != top.a || c[1] != top.b || c[2] != top.c)
    {
      continue; // the triangle is gone; its slot holds another one now
    }
    const bool skinny = bad_.isSkinnyBucket(bucket);
    const bool aboveMaxAngle = !skinny && isAboveMaxAngle(top.triangle);
    if (settings_.relocateFreeVertices && skinny)
    {
      // A corner of it may have moved since it was queued; if it still fails,
      // moving a corner is tried before a new point.
      if (!isStillSkinny(top.triangle) || relocateCorner(top.triangle))
      {
        continue;
      }
    }
    else if (settings_.relocateFreeVertices && aboveMaxAngle && relocateCorner(top.triangle, -2.0))
    {
      // Above the maximum angle bound: moving a free corner is tried before a
      // point is inserted too. An obtuse corner v sits inside the circle on
      // the opposite edge ab as diameter; a point inserted for the triangle
      // (its circumcenter, just beyond ab when the angle is near 90 degrees)
      // makes, with v and a, a triangle whose angle at the new point is
      // 180 - 2A (A the angle at a), obtuse again whenever A < 45: with a
      // bound of 90 that cascade never ends. Moving v (or a free a or b) out
      // of the circle, to where every triangle of its star meets both bounds,
      // ends it: Data/square-with-holes at -q 30 --max-angle 90 ran to the
      // budget of 200 000 points, and converges with 603 triangles.
      continue;
    }
    if (splitTriangle(top.triangle, skinny, aboveMaxAngle) == TriangleOutcome::Deferred)
    {
      // Each deferral normally comes with a subsegment split that changes the
      // neighbourhood; a triangle deferred again and again is stuck behind
      // subsegments that cannot be split (resolution limit, thin fans).
      BadTriangle again = top;
      if (++again.deferrals <= 16)
      {
        bad_.push(bucket, again);
      }
      else
      {
        needsAudit_ = true; // the refusals behind it were counted where they happened
      }
    }
  }
}

void Refiner::auditAgain()
{
  auditBadTriangles();
  converged = badTrianglesLeft == 0;
}

void Refiner::refuse(RefusalCause cause, const double* where)
{
  switch (cause)
  {
    case RefusalCause::ResolutionLimit:
      ++refusedAtResolutionLimit;
      break;
    case RefusalCause::ThinFan:
      ++refusedThinFan;
      break;
    case RefusalCause::BoundaryRounding:
      ++refusedBoundaryRounding;
      break;
  }
  if (firstRefusals.size() < MeshStats::kRecordedRefusals)
  {
    firstRefusals.push_back({ where[0], where[1], cause });
  }
}

void Refiner::traceSample(bool last)
{
  const std::uint64_t inserted = segmentSplits + triangleSplits;
  if (settings_.trace == nullptr || !*settings_.trace)
  {
    return;
  }
  if (last ? (inserted == tracedInsertions_ && relocations == tracedRelocations_) : inserted < nextTraceAt_)
  {
    return; // not due, or (the last row) nothing changed since the previous one
  }
  tracedInsertions_ = inserted;
  tracedRelocations_ = relocations;
  // Every insertion for the first 4096, then every 1/256 of growth: a pass
  // over the mesh per sample, ~256 passes per e-fold of the mesh.
  nextTraceAt_ = inserted < 4096 ? inserted + 1 : inserted + inserted / 256;
  TraceSample sample;
  sample.steinerPoints = inserted;
  double smallestSin2 = 1.0;
  for (std::uint32_t t = 0; t < mesh_.triangleSlots(); ++t)
  {
    if (!mesh_.isAlive(t))
    {
      continue;
    }
    ++sample.triangles;
    const std::uint32_t* c = &mesh_.corner[3 * std::size_t(t)];
    smallestSin2 = std::min(smallestSin2, smallestAngleSin2(mesh_.point(c[0]), mesh_.point(c[1]), mesh_.point(c[2])));
  }
  sample.minAngleDegrees = std::asin(std::sqrt(std::max(0.0, smallestSin2))) * 180.0 / kPi;
  sample.encroachedQueue = encroached_.size();
  sample.badQueue = bad_.size();
  (*settings_.trace)(sample);
}

void Refiner::reportProgress()
{
  if (++insertionsSinceProgress_ < 4096 || settings_.progress == nullptr || !*settings_.progress)
  {
    return;
  }
  insertionsSinceProgress_ = 0;
  const double done = double(segmentSplits + triangleSplits);
  double fraction = done / (done + double(bad_.size() + encroached_.size()) + 1.0);
  if (settings_.maxSteinerPoints > 0)
  {
    fraction = std::max(fraction, done / double(settings_.maxSteinerPoints));
  }
  if (!(*settings_.progress)(std::min(fraction, 1.0), "refining"))
  {
    throw Aborted("meshing aborted during refinement");
  }
}

Refiner::TriangleOutcome Refiner::splitTriangle(std::uint32_t t, bool skinny, bool aboveMaxAngle)
{
  if (aboveMaxAngle)
  {
    // Above the maximum angle bound with its obtuse corner on the boundary
    // and its longest edge a subsegment: split that at the foot of the
    // altitude from the corner, two right triangles (SegmentSplitting.cxx).
    std::uint32_t edge = kNone;
    double foot[2];
    if (altitudeFoot(t, edge, foot))
    {
      return splitSegment(edge, foot) ? TriangleOutcome::Split : TriangleOutcome::Dropped;
    }
  }
  const std::uint32_t* c = &mesh_.corner[3 * std::size_t(t)];
  const double* p0 = mesh_.point(c[0]);
  const double* p1 = mesh_.point(c[1]);
  const double* p2 = mesh_.point(c[2]);
  double center[2];
  circumcenter(p0, p1, p2, center);
  if (!std::isfinite(center[0]) || !std::isfinite(center[1]) ||
    std::sqrt(squaredDistance(center, p0)) <= settings_.resolutionLimit)
  {
    refuse(RefusalCause::ResolutionLimit, p0);
    return TriangleOutcome::Dropped;
  }
  double offCenter[2] = { center[0], center[1] };
  if (skinny && offCenterReach_ > 0.0)
  {
    // Off-center: the circumcenter lies on the bisector of the shortest edge
    // pq, (|pq| / 2) cot(theta) from its midpoint m, theta the triangle's
    // smallest angle. When that is beyond the apex of the triangle on pq that
    // just meets the bound, insert that apex instead: the triangle it makes
    // with pq is good, and the point stays near the short edge, where the
    // mesh needs it, instead of far out in a region that is already fine.
    const double* ends[3] = { p0, p1, p2 };
    const double l[3] = { squaredDistance(p0, p1), squaredDistance(p1, p2), squaredDistance(p2, p0) };
    const int i = l[0] <= l[1] ? (l[0] <= l[2] ? 0 : 2) : (l[1] <= l[2] ? 1 : 2);
    const double* p = ends[i];
    const double* q = ends[(i + 1) % 3];
    const double m[2] = { 0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]) };
    const double toCenter = std::sqrt(squaredDistance(center, m));
    const double reach = offCenterReach_ * std::sqrt(l[i]);
    if (reach < toCenter)
    {
      const double f = reach / toCenter;
      offCenter[0] = m[0] + f * (center[0] - m[0]);
      offCenter[1] = m[1] + f * (center[1] - m[1]);
    }
    if (optimal_)
    {
      // The point of the shortest edge's petal farthest from every vertex
      // (SteinerPoints.h); the circumcenter when that lies in the petal. It
      // reaches farther from pq than the off-center: where that puts it
      // behind or inside the lens of a subsegment that may not be split, the
      // off-center is tried before the triangle is given up.
      double optimal[2];
      optimal_->choose(mesh_, 3 * t + std::uint32_t(i), optimal);
      const TriangleOutcome outcome = insertAt(t, optimal, false);
      if (outcome != TriangleOutcome::Hidden)
      {
        return outcome;
      }
    }
    return insertAt(t, offCenter, true);
  }
  return insertAt(t, center, true);
}

Refiner::TriangleOutcome Refiner::insertAt(std::uint32_t t, const double* center, bool lastChance)
{
  // Subsegments to split instead of inserting the circumcenter: the one that
  // hides it from the triangle, or those it would encroach.
  auto deferTo = [this](std::uint32_t e) {
    double unused[2];
    if (!splitPoint(e, unused))
    {
      return false;
    }
    encroached_.push_back({ mesh_.origin(e), mesh_.destination(e), true });
    return true;
  };

  const Triangulation::WalkResult walk = mesh_.walkToward(center, t);
  if (walk.blockingEdge != kNone)
  {
    if (!maySplit(walk.blockingEdge))
    {
      if (!lastChance)
      {
        return TriangleOutcome::Hidden;
      }
      ++refusedNextToProtected; // hidden behind a subsegment that keeps its vertices
      return TriangleOutcome::Dropped;
    }
    if (deferTo(walk.blockingEdge))
    {
      return TriangleOutcome::Deferred;
    }
    refuse(RefusalCause::ResolutionLimit, center); // the subsegment in the way is too short to split
    return TriangleOutcome::Dropped;
  }
  if (walk.triangle == kNone)
  {
    refuse(RefusalCause::BoundaryRounding, center); // beyond the boundary without crossing a subsegment
    return TriangleOutcome::Dropped;
  }
  mesh_.findCavity(center, walk.triangle);
  bool encroachesAny = false, deferred = false;
  for (const std::uint32_t e : mesh_.cavityBoundary)
  {
    if (!mesh_.isConstrained(e))
    {
      continue;
    }
    const double* a = mesh_.point(mesh_.origin(e));
    const double* b = mesh_.point(mesh_.destination(e));
    if (!encroaches(a, b, center))
    {
      continue;
    }
    if (!maySplit(e))
    {
      // A protected subsegment cannot give way. Inside its lens the point
      // would see it under more than 180 - 2 alpha degrees, so the triangle
      // it makes with the subsegment would be below the bound anyway (and
      // inserting it anyway measured worse: letter-a at 30 degrees kept a
      // 1.9 degree sliver, against 11.5 degrees when the point is dropped).
      ++refusedNextToProtected;
      return TriangleOutcome::Dropped;
    }
    encroachesAny = true;
    deferred = deferTo(e) || deferred;
  }
  if (encroachesAny)
  {
    if (deferred)
    {
      return TriangleOutcome::Deferred;
    }
    refuse(RefusalCause::ResolutionLimit, center); // the subsegments it encroaches are too short to split
    return TriangleOutcome::Dropped;
  }
  if (!mesh_.cavityFanIsValid(center))
  {
    refuse(RefusalCause::ThinFan, center);
    return TriangleOutcome::Dropped;
  }
  const std::uint32_t v = mesh_.addVertex(center[0], center[1]);
  kinds_.push_back(VertexKind::TriangleSplit);
  pieceEnds_.push_back(kNone);
  pieceEnds_.push_back(kNone);
  mesh_.commitCavity(v);
  ++triangleSplits;
  afterInsertion();
  return TriangleOutcome::Split;
}

void Refiner::afterInsertion()
{
  traceSample();
  // The new triangles are the only ones whose quality changed, and their
  // constrained edges the only subsegments that can have become encroached.
  for (const std::uint32_t t : mesh_.newTriangles)
  {
    checkSubsegmentsOf(t);
    if (settings_.splitTriangles)
    {
      assessTriangle(t);
    }
  }
}

std::unique_ptr<Refiner> refineWithRetryForMaxAngle(
  Triangulation& mesh, std::vector<VertexKind>& kinds, const RefinementSettings& settings, bool& ranTwice)
{
  // With a maximum angle bound, a run that does not converge is tried again
  // from the same triangulation with lenses no wider than the bound
  // (RefinementSettings::maxAngleLenses); the second run's mesh is kept only
  // if it converges, so an input that converges neither way meshes as before.
  // Neither way converges on every input: at 90 degrees the narrow lenses
  // alone lose Data/fig24-1deg and lake-like (split points near small input
  // angles then encroach across the wedge) and gain real-caspian-sea,
  // real-indonesia and near-duplicate-points (docs/quality.md).
  ranTwice = false;
  const bool mayTryAgain = settings.maxAngleDegrees > 0.0 && settings.maxAngleDegrees < 180.0 &&
    settings.diametralLenses && settings.splitTriangles;
  if (!mayTryAgain)
  {
    auto refiner = std::make_unique<Refiner>(mesh, kinds, settings);
    refiner->run();
    return refiner;
  }
  Triangulation before = mesh;
  std::vector<VertexKind> kindsBefore = kinds;
  auto refiner = std::make_unique<Refiner>(mesh, kinds, settings);
  refiner->run();
  if (refiner->converged || refiner->stoppedAtInternalLimit)
  {
    return refiner;
  }
  Triangulation first = std::move(mesh);
  std::vector<VertexKind> kindsFirst = std::move(kinds);
  mesh = std::move(before);
  kinds = std::move(kindsBefore);
  RefinementSettings narrow = settings;
  narrow.maxAngleLenses = true;
  auto second = std::make_unique<Refiner>(mesh, kinds, narrow);
  second->run();
  if (second->converged)
  {
    ranTwice = true;
    return second;
  }
  second.reset();
  mesh = std::move(first);
  kinds = std::move(kindsFirst);
  return refiner;
}

} // namespace ruppert
