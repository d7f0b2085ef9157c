// PartMesher.h — the steps of ParallelMesher.h's method, as one class:
// ParallelMesher.cxx runs them (the coarse mesh, the partition, the parts on
// their threads, the repair rounds, the numbering and the union), and
// PartInputs.cxx builds each part's PSLG (its faces' seeds, the interface
// pieces, its boundary and input points). Engine-internal.
#pragma once

#include "ParallelMesher.h"
#include "PartPartition.h"
#include "PartUnion.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <exception>
#include <optional>
#include <thread>
#include <time.h>
#include <unordered_map>
#include <vector>

namespace ruppert
{

constexpr double kSqrt3Over4 = 0.4330127018922193;
constexpr double kInterfacePiece = 0.75; // of the side of the bound's equilateral triangle

// The smallest area bound among the region seeds with this attribute (an
// output triangle knows its region's attribute only); 0 when none.
inline double regionAreaBound(const MeshInput& input, double attribute)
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
inline double fineTriangleArea(const MeshOptions& o, double regionBound, double x, double y)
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
  if (o.areaField)
  {
    take(o.areaField(x, y));
  }
  return area;
}

// The CPU seconds the calling thread has used (MeshStats::phases): unlike
// wall time, not lengthened by other processes on a loaded machine.
inline double threadCpuSeconds()
{
#if defined(CLOCK_THREAD_CPUTIME_ID)
  timespec now;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return double(now.tv_sec) + 1e-9 * double(now.tv_nsec);
#else
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
#endif
}

// One part's PSLG and what maps its mesh back.
struct Part
{
  MeshInput input;
  std::vector<std::uint32_t> segmentInputId; // per part segment: the input segment, or kNoVertex
  MeshOutput output;
  std::exception_ptr failure;
  std::atomic<double> progress{ 0.0 };
  double cpuSeconds = 0.0; // of its last meshing, on its thread
};

// The method of ParallelMesher.h, one step per method, on the state the steps
// share: the coarse mesh and its partition, the interfaces' pieces and the
// parts. run() takes them in order.
class PartMesher
{
public:
  // The parts: all of them on this process's threads (exchange null), or
  // the one of this rank (exchange given).
  PartMesher(const MeshInput& input, const MeshOptions& options, const PartExchange* exchange);

  // The union (exchange null), or `rankPart` filled (exchange given: nothing
  // returned). `split` false when the mesh is not worth splitting: the
  // serial engine's mesh is returned then (nothing with an exchange).
  MeshOutput run(RankPart* rankPart, bool& split);

private:
  // Requests of a repair round: an interface (its edge key) to cut finer,
  // or a coarse vertex (kShellRequest | vertex) whose shell to halve.
  static constexpr std::uint64_t kShellRequest = std::uint64_t(1) << 63;

  // Size bounds, enough expected triangles per part, nothing the parts
  // cannot do alone. Sets expected_.
  bool isWorthSplitting();
  // 1.
  void meshCoarse();
  // 2.
  void partition();
  // 3 and 4's PSLGs: what every part's input is built from.
  void findInputSegmentsOnCoarseEdges();
  void seedFaces();
  void sizeInterfacePieces();
  const std::vector<double>& splitParameters(std::uint64_t edge, std::uint32_t a, std::uint32_t b);
  std::uint32_t usePoint(int p, std::uint32_t v);
  void addSegment(int p, std::uint32_t a, std::uint32_t b, std::uint32_t inputSegment, bool isProtected);
  void buildPart(int p);
  void addInterfacePieces(int p, std::uint32_t u, std::uint32_t v, std::uint32_t inputSegment);
  // The calling thread's CPU seconds since the last step ended, as the
  // step `step` (MeshStats::phases).
  void endSerialStep(const char* step);
  // 4. (`step`: "parts", or "repair" for a repair round's.)
  void meshParts(const std::vector<int>& which, const char* step);
  void waitForParts(const std::vector<int>& which);
  void rethrowAnyFailure(const std::vector<int>& which);
  // The repair rounds after 4.
  void repairInterfaces();
  std::vector<std::uint64_t> interfacesNextToBadTriangles(double sin2Bound, double cosMaxBound) const;
  std::vector<int> cutFiner(std::vector<std::uint64_t> finer);
  // After the repair, with an exchange: this rank's part, numbered.
  void numberRankPart(RankPart& result);
  // 5.
  MeshOutput unite();

  std::int64_t neighbour(std::uint32_t u, std::uint32_t v) const { return adjacency_->neighbour(u, v); }

  const MeshInput& input_;
  const MeshOptions& options_;
  const PartExchange* exchange_;
  const std::chrono::steady_clock::time_point start_;
  const int partCount_;
  MeshOptions serial_; // the options with one thread

  double expected_ = 0.0; // fine triangles over the whole domain
  MeshOutput coarse_;
  std::size_t triangles_ = 0; // of the coarse mesh
  std::optional<CoarseAdjacency> adjacency_;
  std::vector<int> partOf_; // per coarse triangle
  std::unordered_map<std::uint64_t, std::uint32_t> inputSegmentOfEdge_; // the input segment on each coarse edge

  std::unordered_map<PointKey, VertexKind, PointKeyHash> splitKind_; // of the interface split points
  std::unordered_map<PointKey, std::uint64_t, PointKeyHash> splitEdge_; // the coarse edge each is on
  std::unordered_map<std::uint64_t, int> piecesOf_; // interface coarse edge -> pieces
  std::vector<Part> parts_;
  std::vector<std::unordered_map<std::uint32_t, std::uint32_t>> pointOf_; // coarse vertex -> part point
  std::vector<std::vector<RegionSeed>> seedsOf_;
  std::unordered_map<std::uint64_t, double> pieceOf_; // interface -> piece length
  std::unordered_map<std::uint32_t, double> shell_;    // coarse vertex -> first-piece length
  std::unordered_map<PointKey, std::vector<std::uint64_t>, PointKeyHash> interfacesAt_; // coarse vertex -> its interfaces
  std::unordered_map<std::uint64_t, std::vector<double>> parametersOf_;

  std::vector<MeshStats::Phase> phases_;
  double stepStart_ = threadCpuSeconds();
  std::atomic<bool> abort_{ false };
  MeshOptions partOptions_;
  std::vector<std::thread> threads_;
};

} // namespace ruppert
