// Refinement.h — Ruppert's Delaunay refinement on a carved triangulation.
//
// Two queues drive the work:
//   * encroached subsegments: a vertex strictly inside a subsegment's
//     diametral lens (it sees the subsegment under more than 180 - 2 alpha
//     degrees; the diametral circle, 90 degrees, in conforming mode, where
//     every subsegment must end up a Delaunay edge) encroaches it; these are
//     split first, at the midpoint, or — once an endpoint is an input vertex —
//     on the concentric shell of radius 2^k around it nearest the midpoint
//     (the paper's Section 5 remedy for small input angles);
//   * bad triangles: skinny ones (circumradius / shortest edge above
//     1 / (2 sin alpha), i.e. minimum angle below alpha) before oversized
//     ones (area or longest edge above the bound), in the order of
//     BadTriangleQueue.h. A bad triangle
//     is split at its circumcenter (a skinny one at its off-center when that
//     is nearer), unless that point is hidden behind a subsegment or would
//     encroach subsegments: then those are split instead and the triangle
//     waits for its turn again.
// Skinny triangles whose small angle is made by the input are left alone:
// the angle between two segments meeting at an input vertex cannot grow, and
// a short edge joining two segments on the same shell around a small input
// angle would only send splits bouncing toward the apex.
#pragma once

#include "BadTriangleQueue.h"
#include "MeshTypes.h"
#include "QualityBounds.h"
#include "SteinerPoints.h"
#include "Triangulation.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ruppert
{

// The bounds every triangle must meet (QualityBounds.h), and how to get
// there.
struct RefinementSettings : QualityBounds
{
  std::int64_t maxSteinerPoints = -1;
  // When no budget is given: a safety stop far above any mesh the bounds can
  // ask for, reached only when the angle bound is unreachable (e.g. above
  // ~34 degrees). Reaching it is reported, never silent.
  std::uint64_t internalSteinerLimit = 0; // 0: none
  bool splitTriangles = true;  // false: only split encroached subsegments (conforming recovery)
  // Skinny triangles are first offered to relocation (Relocation.cxx): one of
  // their free corners moves where its whole star meets the bound, instead of
  // a new point being inserted.
  bool relocateFreeVertices = true;
  // After refinement, coarsening: pairs of free Steiner points merged into
  // one where every bound holds (EdgeContraction.cxx; MeshOptions::coarsen).
  bool coarsen = false;
  bool offCenters = true;      // skinny triangles split at off-centers (else circumcenters)
  bool locallyOptimal = false; // with offCenters: at the locally optimal point (SteinerPoints.h)
  bool diametralLenses = true; // encroachment by lenses (false: circles, needed for conforming Delaunay)
  // Lenses no wider than the maximum angle bound (the diametral circle at 90
  // degrees): MeshingRun::refine's second try when the first did not converge.
  bool maxAngleLenses = false;
  SegmentSplitting splitting = SegmentSplitting::Allowed; // which subsegments may be split
  // Per input segment id, 1 = never split (MeshInput::protectedSegments); null: none.
  const std::vector<std::uint8_t>* protectedSegments = nullptr;
  double resolutionLimit = 0.0; // subsegments and circumradii below this are not split
  double expectedVertices = 0.0; // from the size bounds (0: none): sizes the queue's tiles
  const ProgressCallback* progress = nullptr;
  const TraceCallback* trace = nullptr; // samples in the triangulation's units (angles do not scale)
};

class Refiner
{
public:
  Refiner(Triangulation& mesh, std::vector<VertexKind>& kinds, const RefinementSettings& settings);

  // Throws Aborted when the progress callback says stop.
  void run();
  // After the run, when the mesh has changed without refinement (smoothing
  // moved free vertices): badTrianglesLeft, the first of them and converged
  // again from the mesh as it is now. Only after a run that was not stopped
  // by the budget or the internal limit.
  void auditAgain();

  std::uint64_t segmentSplits = 0;
  std::uint64_t triangleSplits = 0;
  std::uint64_t relocations = 0; // free vertices moved instead of a point inserted (Relocation.cxx)
  std::uint64_t removedVertices = 0; // free Steiner points removed after refinement (EdgeContraction.cxx)
  // Splits refused, by cause (RefusalCause), and where the first
  // MeshStats::kRecordedRefusals were (in the triangulation's units).
  std::uint64_t refusedAtResolutionLimit = 0;
  std::uint64_t refusedThinFan = 0;
  std::uint64_t refusedBoundaryRounding = 0;
  std::vector<Refusal> firstRefusals;
  std::uint64_t refusals() const { return refusedAtResolutionLimit + refusedThinFan + refusedBoundaryRounding; }
  // After the run: bad triangles left that no small input angle explains
  // (converged is false when there is one), and the first of them.
  std::uint64_t badTrianglesLeft = 0;
  double firstBadTriangleLeft[2] = { 0.0, 0.0 };
  std::uint64_t refusedNextToProtected = 0; // points dropped because a protected subsegment hides them
  bool converged = true;
  bool stoppedAtInternalLimit = false;
  bool stoppedAtBudget = false; // maxSteinerPoints reached (converged is false then)

private:
  struct EncroachedSegment
  {
    std::uint32_t u, v;
    bool forced; // queued because a candidate circumcenter would encroach it
  };

  bool isInputLike(std::uint32_t v) const { return kinds_[v] != VertexKind::SegmentSplit; }
  void findAcuteApexes();
  // ResolutionLimit.cxx: the smallest distance between two input vertices,
  // or between a vertex and a segment it is not on, in the mesh as
  // refinement finds it; and the resolution limit lowered toward it where the
  // input has features that small (never below 8 ulps of the coordinates).
  double smallestInputFeature() const;
  void fitResolutionLimitToInput();
  void assessTriangle(std::uint32_t t);
  // The angle at corner `edge`'s origin of the wedge of the domain that holds
  // triangleOf(edge), between the subsegments (or boundary edges) on either
  // side: the input angle there when two segments meet at the vertex (2 pi
  // when none bounds it).
  double wedgeAngleAt(std::uint32_t edge) const;
  // Bad triangle t is explained by the input: a corner of it sits in a wedge
  // narrower than the angle bound (refinement cannot widen an angle between
  // segments). An input angle above the maximum angle bound explains nothing:
  // it can be cut (TriangleCriteria.cxx).
  bool isAtInputAngle(std::uint32_t t) const;
  // The final audit (Refinement.h's converged): every triangle again.
  void auditBadTriangles();
  void refuse(RefusalCause cause, const double* where);
  // A trace row when one is due; last: the final row, if the mesh changed
  // since the previous one.
  void traceSample(bool last = false);
  void tileCell(const double* point, std::uint32_t* cell) const; // its cell in the queue's tile grid
  bool isExemptSkinny(std::uint32_t shortestEdge) const;
  void checkSubsegmentsOf(std::uint32_t t);
  bool encroachedByApex(std::uint32_t e) const;
  // Subsegment e may get Steiner points (SegmentSplitting).
  bool maySplit(std::uint32_t e) const;
  // Subsegment e is protected (MeshInput::protectedSegments): never split.
  bool isProtected(std::uint32_t e) const;
  // c encroaches subsegment ab: inside its diametral circle, or, with
  // diametral lenses, inside its lens (ab seen under more than 180 - 2 alpha).
  bool encroaches(const double* a, const double* b, const double* c) const;
  bool splitPoint(std::uint32_t e, double* out) const;
  // Moves the split point p of boundary edge e back inside if it rounded
  // beyond the edge.
  void keepInsideBoundaryEdge(std::uint32_t e, double* p) const;
  // Split subsegment e at its split point (splitPoint), or at `at` when
  // given (a point strictly between its ends: the altitude foot below).
  bool splitSegment(std::uint32_t e, const double* at = nullptr);
  // A small apex (smallApexList_) strictly within sqrt(squaredRadius) of p.
  bool smallApexWithin(const double* p, double squaredRadius) const;
  // Maximum angle bound, for a t above it (isAboveMaxAngle): its longest
  // edge is a subsegment that may be split; the foot of the altitude from the
  // obtuse corner onto it (SegmentSplitting.cxx). False: split t as any other.
  bool altitudeFoot(std::uint32_t t, std::uint32_t& edge, double* foot) const;
  enum class TriangleOutcome
  {
    Split,
    Deferred, // subsegments queued instead
    Dropped,
    Hidden, // insertAt with lastChance false: behind or in the lens of a protected subsegment
  };
  // Split bad triangle t: at its circumcenter, or, if it is skinny, at its
  // locally optimal point (then, if a protected subsegment is in the way, at
  // its off-center) or at its off-center when that is nearer.
  TriangleOutcome splitTriangle(std::uint32_t t, bool skinny, bool aboveMaxAngle);
  // Insert `center` to destroy triangle t (it lies in t's circumcircle), or
  // split the subsegments it would encroach or is hidden behind instead.
  TriangleOutcome insertAt(std::uint32_t t, const double* center, bool lastChance);
  void afterInsertion();
  // Relocation.cxx: the popped skinny triangle t still fails the bound (a
  // corner of it may have moved since it was queued).
  bool isStillSkinny(std::uint32_t t) const;
  // Relocation.cxx: move a free corner of skinny triangle t to where every
  // triangle of its star meets the bounds, restore the constrained Delaunay
  // property and assess what changed. False when no corner can. The move
  // must raise the star's smallest sin^2 by more than minimumGain: 0 for a
  // skinny triangle; below -1, any admissible move, for one above the
  // maximum angle bound (whose smallest angle need not change).
  bool relocateCorner(std::uint32_t t, double minimumGain = 0.0);
  // TriangleCriteria.cxx: t's largest angle is above the maximum angle bound.
  bool isAboveMaxAngle(std::uint32_t t) const;
  // The best admissible position for free vertex v (half-edge `fromV`
  // leaving it), and how much it raises sin^2 of its star's smallest angle;
  // false when v is not free or no candidate is admissible.
  bool bestRelocation(std::uint32_t v, std::uint32_t fromV, double* to, double& gain);
  // bestRelocation()'s steps: starRing_ (and starLinkConstrained_) around
  // the vertex half-edge fromV leaves, false when the vertex is not free or
  // no position can meet the bound; the ODT and centroid directions from p
  // (false when the star has no area) and the star's smallest sin^2 now;
  // whether position q meets every bound in every star triangle (smallest:
  // the smallest sin^2 seen; witness: the triangle that failed).
  bool collectRelocatableRing(std::uint32_t fromV);
  bool relocationDirections(const double* p, double directions[2][2], double& smallestNow) const;
  bool admitsRelocation(
    const double* q, double maxArea, double maxEdge2, std::size_t& witness, double& smallest) const;
  // EdgeContraction.cxx: triangle abc in `region` meets every bound
  // refinement runs with (the minimum angle with relocation's margin).
  bool meetsAllBounds(const double* a, const double* b, const double* c, std::uint32_t region) const;
  // EdgeContraction.cxx: two free Steiner points joined by half-edge e
  // replaced by one, placed where the fan over both stars' ring meets every
  // bound; contractEdges: a sweep over the free points (true when any went).
  bool contractEdge(std::uint32_t e);
  bool admitsContraction(const double* q, std::uint32_t region, std::size_t& witness) const;
  bool contractEdges();
  // Refinement.cxx: serve the queues until they are empty (true) or the
  // budget or the internal limit stops refinement (false).
  bool serveQueues();
  bool budgetReached();
  void reportProgress();

  Triangulation& mesh_;
  std::vector<VertexKind>& kinds_;
  RefinementSettings settings_;
  double skinnyRatio_ = 0.0; // (circumradius / shortest edge)^2 above which a triangle is skinny
  double maxAngleCos_ = -2.0;  // cos of the maximum angle bound (-2: none)
  double shellWedgeCos_ = 0.5; // cos of the widest wedge whose shell clusters are exempt
  // Off-center distance from the shortest edge's midpoint, per unit of that
  // edge's length (0: circumcenters only).
  double offCenterReach_ = 0.0;
  // cos^2 of the angle above which a point seeing a subsegment encroaches it
  // (0: 90 degrees, the diametral circle).
  double encroachCos2_ = 0.0;
  // At most this many of the expected vertices per tile of the queue's fine
  // band (a quarter to all of it): a tile's triangles and vertices, well
  // under 1 MB, stay in cache while it is refined. Measured on the square
  // with a hole at 1 M triangles (q30 / q33 seconds): 2048: 0.92 / 1.02,
  // 4096 and 8192 (256 tiles): 0.81-0.83 / 0.95-1.02, 16384 (64 tiles):
  // 0.89 / 1.10, 65536: 1.08 / 1.14.
  static constexpr double kVerticesPerTile = 8192.0;
  std::optional<LocallyOptimalPlacement> optimal_; // SteinerPlacement::LocallyOptimal
  BadTriangleQueue bad_;
  double tileOrigin_[2] = { 0.0, 0.0 };
  double tilesPerUnit_ = 0.0;
  double tileLast_ = 0.0; // the last tile cell, 2^(bad_.tileGridOrder()) - 1: tileCell's clamp
  std::vector<EncroachedSegment> encroached_;
  std::vector<std::uint32_t> pieceEnds_; // per vertex: the input-like vertices ending its segment piece
  std::vector<std::uint32_t> smallApexList_; // the vertices smallApex_ marks, by x
  std::vector<double> smallApexX_;          // their x coordinates, ascending
  std::vector<char> smallApex_;          // per vertex: two subsegments meet there below the minimum angle bound
  std::vector<char> acuteApex_;          // per vertex: two subsegments meet there at less than 90 degrees
  std::uint64_t insertionsSinceProgress_ = 0;
  std::uint64_t nextTraceAt_ = 0;
  std::uint64_t tracedInsertions_ = ~std::uint64_t(0), tracedRelocations_ = 0; // at the last trace row
  double relocationGuardSin2_ = 0.0; // sin^2 of the angle bound plus a margin: what a relocated star must meet
  double relocationWedgeCos_ = 1.0;  // cos(2 alpha): a ring's interior angles must be wider (Relocation.cxx)
  std::vector<std::uint32_t> starRing_;   // bestRelocation(): the ring around the vertex
  std::vector<char> starLinkConstrained_; // and whether each ring edge is a subsegment
  std::vector<std::uint32_t> contractUnionRing_;   // contractEdge(): the ring around both stars
  std::vector<char> contractUnionLink_; // and whether each ring edge is a subsegment
  std::vector<std::uint32_t> contractFan_; // the fan that replaces them, 3 vertex ids per triangle
  std::vector<std::uint32_t> contractRingV_, contractRingW_, contractOld_, contractOldW_; // contractEdge()
  std::vector<char> contractLinkV_, contractLinkW_;
  std::vector<std::pair<double, std::uint32_t>> contractSpokes_; // contractEdges(): a point's spokes by length
    bool needsAudit_ = false; // a bad triangle was dropped after too many deferrals // Steiner points at which the next trace sample is taken
};

// Refiner(mesh, kinds, settings).run(); with a maximum angle bound, when that
// does not converge, once more from the same triangulation with
// RefinementSettings::maxAngleLenses, kept (ranTwice) only if it converges.
std::unique_ptr<Refiner> refineWithRetryForMaxAngle(
  Triangulation& mesh, std::vector<VertexKind>& kinds, const RefinementSettings& settings, bool& ranTwice);

} // namespace ruppert
