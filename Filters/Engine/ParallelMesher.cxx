// ParallelMesher.cxx — see the header for the method.
#include "ParallelMesher.h"

#include "HilbertCurve.h"
#include "PartMesher.h"
#include "PartPartition.h"
#include "Predicates.h"
#include "PartUnion.h"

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

constexpr double kTrianglesPerPartWorthIt = 20000.0; // below this a part is not worth a thread
constexpr double kCoarseTrianglesPerPart = 2000.0;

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
    work[t] = fine > 0.0 ? 1.4 * 0.5 * signedArea2(a, b, c) / fine : 1.0;
  }
  return work;
}

// Room in the first part's output arrays for the whole union's (PartUnion.h
// grows them in place): `triangles`, the expected count, with a margin (the
// estimate runs about 10% low on the square with a hole), and half as many
// vertices. Address space only: the pages take memory when written. If the
// union turns out larger, or the room cannot be had, the union copies.
void reserveForUnion(MeshOutput& out, double triangles)
{
  if (!(triangles > 0.0))
  {
    return;
  }
  const double margin = 1.5;
  const std::size_t t = std::size_t(margin * triangles), v = t / 2 + 1;
  try
  {
    out.triangles.reserve(3 * t);
    out.triangleRegion.reserve(t);
    out.points.reserve(2 * v);
    out.vertexKinds.reserve(v);
  }
  catch (const std::bad_alloc&)
  {
    out = MeshOutput();
  }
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
  if (o.areaField)
  {
    const std::function<double(double, double)> field = o.areaField;
    coarse.areaField = [field, factor](double x, double y) { return factor * field(x, y); };
  }
  return coarse;
}

} // namespace


PartMesher::PartMesher(const MeshInput& input, const MeshOptions& options, const PartExchange* exchange)
  : input_(input)
  , options_(options)
  , exchange_(exchange)
  , start_(std::chrono::steady_clock::now())
  , partCount_(exchange ? exchange->ranks : options.threads)
  , serial_(options)
{
  serial_.threads = 1;
}

MeshOutput PartMesher::run(RankPart* rankPart, bool& split)
{
  split = true;
  if (!isWorthSplitting())
  {
    split = false;
    return exchange_ ? MeshOutput() : generateMeshSerially(input_, serial_);
  }
  endSerialStep("split check");
  meshCoarse();
  endSerialStep("coarse mesh");
  partition();
  findInputSegmentsOnCoarseEdges();
  parts_ = std::vector<Part>(static_cast<std::size_t>(partCount_));
  pointOf_.resize(parts_.size());
  seedsOf_.resize(parts_.size());
  seedFaces();
  sizeInterfacePieces();
  endSerialStep("partition");
  partOptions_ = serial_;
  partOptions_.holes = HoleRule::RegionSeedsOnly;
  std::vector<int> mine(parts_.size());
  std::iota(mine.begin(), mine.end(), 0);
  if (exchange_)
  {
    mine.assign(1, exchange_->rank);
  }
  meshParts(mine, "parts");
  repairInterfaces();
  if (exchange_)
  {
    numberRankPart(*rankPart);
    return MeshOutput();
  }
  return unite();
}

bool PartMesher::isWorthSplitting()
{
  const MeshOptions& options = options_;
  const bool anySizeBound = options.maxArea > 0.0 || options.maxEdgeLength > 0.0 || options.sizeField ||
    options.areaField ||
    std::any_of(input_.regions.begin(), input_.regions.end(), [](const RegionSeed& r) { return r.maxArea > 0.0; });
  if (!options.refine || !anySizeBound || options.maxSteinerPoints >= 0 ||
    options.segmentMode == SegmentMode::Conforming || options.domain != DomainMode::Interior)
  {
    return false;
  }
  // How large: the domain's triangulation, and the fine triangles it asks for.
  MeshOptions plain = serial_;
  plain.refine = false;
  plain.progress = nullptr;
  const MeshOutput domain = generateMeshSerially(input_, plain);
  const std::vector<double> domainWork = expectedWork(domain, input_, options);
  expected_ = std::accumulate(domainWork.begin(), domainWork.end(), 0.0);
  return !(expected_ < kTrianglesPerPartWorthIt * partCount_);
}

// 1. The coarse mesh, about kCoarseTrianglesPerPart triangles per part: the
// whole input with its size bounds scaled up by the factor that leaves that
// many of the expected fine triangles in each coarse one.
void PartMesher::meshCoarse()
{
  const double factor = expected_ / (kCoarseTrianglesPerPart * partCount_);
  MeshInput coarseInput = input_;
  for (RegionSeed& r : coarseInput.regions)
  {
    r.maxArea = r.maxArea > 0.0 ? r.maxArea * factor : r.maxArea;
  }
  coarse_ = generateMeshSerially(coarseInput, scaledBounds(options_, factor));
  if (options_.progress && !options_.progress(0.1, "coarse mesh"))
  {
    throw Aborted("meshing aborted");
  }
  triangles_ = coarse_.triangles.size() / 3;
}

// 2. The partition (PartPartition.h): runs of equal expected work along the
// Hilbert curve, then no interface near a small input angle and no acute
// corner on an interface.
void PartMesher::partition()
{
  const std::vector<double> work = expectedWork(coarse_, input_, options_);
  adjacency_.emplace(coarse_);
  partOf_ = partitionAlongCurve(coarse_, work, partCount_);
  keepSmallInputAnglesInOnePart(coarse_, *adjacency_, partOf_, [&](std::uint32_t t, const double* p) {
    // 8 fine edge lengths: the grading toward the input's feature ends about there.
    const double fine =
      fineTriangleArea(options_, regionAreaBound(input_, coarse_.triangleRegion[t]), p[0], p[1]);
    return fine > 0.0 ? 8.0 * std::sqrt(fine / kSqrt3Over4) : 0.0;
  });
  widenAcuteInterfaceCorners(coarse_, *adjacency_, partOf_);
}
void PartMesher::endSerialStep(const char* step)
{
  const double now = threadCpuSeconds();
  phases_.push_back({ step, -1, now - stepStart_ });
  stepStart_ = now;
}

// 4. The parts `which`, one thread each; the caller's progress and abort
// from here.
void PartMesher::meshParts(const std::vector<int>& which, const char* step)
{
  threads_.clear();
  for (const int p : which)
  {
    Part& part = parts_[std::size_t(p)];
    buildPart(p);
    part.output = MeshOutput();
    part.failure = nullptr;
    part.progress = 0.0;
    if (part.input.segments.empty())
    {
      part.progress = 1.0; // no triangle of the coarse mesh fell to it
      continue;
    }
    const double unionTriangles = p == 0 && !exchange_ ? expected_ : 0.0;
    threads_.emplace_back([&part, &partOptions = partOptions_, &abort = abort_, unionTriangles] {
      MeshOptions mine = partOptions;
      mine.progress = [&part, &abort](double fraction, const char*) {
        part.progress = fraction;
        return !abort.load();
      };
      const double start = threadCpuSeconds();
      try
      {
        reserveForUnion(part.output, unionTriangles);
        generateMeshSeriallyInto(part.input, mine, part.output);
      }
      catch (...)
      {
        part.failure = std::current_exception();
      }
      part.cpuSeconds = threadCpuSeconds() - start;
      part.progress = 1.0;
    });
  }
  endSerialStep("part inputs");
  waitForParts(which);
  for (const int p : which)
  {
    phases_.push_back({ step, p, parts_[std::size_t(p)].cpuSeconds });
  }
  stepStart_ = threadCpuSeconds(); // (the wait is no step)
  rethrowAnyFailure(which);
}

// Polls the parts' progress for the caller's callback (an abort there stops
// every part at its next report), then joins the threads.
void PartMesher::waitForParts(const std::vector<int>& which)
{
  for (;;)
  {
    double sum = 0.0;
    for (const int p : which)
    {
      sum += parts_[std::size_t(p)].progress.load();
    }
    if (sum >= double(which.size()))
    {
      break;
    }
    if (options_.progress && !abort_.load() &&
      !options_.progress(0.1 + 0.9 * sum / double(which.size()), "refining in parts"))
    {
      abort_ = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  for (std::thread& thread : threads_)
  {
    thread.join();
  }
}

// A failure on one process is a failure on all (the others would wait in
// the next exchange otherwise).
void PartMesher::rethrowAnyFailure(const std::vector<int>& which)
{
  std::exception_ptr failure;
  for (const int p : which)
  {
    failure = failure ? failure : parts_[std::size_t(p)].failure;
  }
  if (exchange_)
  {
    const std::vector<std::uint64_t> failed = exchange_->allGather({ failure ? 1u : 0u });
    const auto firstFailed = std::find(failed.begin(), failed.end(), 1u);
    if (!failure && firstFailed != failed.end())
    {
      throw InputError("meshing failed on rank " + std::to_string(firstFailed - failed.begin()));
    }
  }
  if (failure)
  {
    std::rethrow_exception(failure);
  }
}

// Repair: a point a part could not insert because it would have split an
// interface piece leaves a triangle below the bound next to it. Cut the
// interfaces at such triangles twice as fine (at a split point: that
// interface's even pieces; at a coarse vertex: its shell) and mesh the
// parts on both sides again. Triangles below the bound away from every
// interface are the input's own (small input angles) and stay. So for
// triangles above the maximum angle: a part refuses their circumcenters
// next to an interface too; those whose largest angle lies between two
// input segments are the input's. At most four rounds.
void PartMesher::repairInterfaces()
{
  const double sin2Bound = std::pow(std::sin(options_.minAngleDegrees * kPi / 180.0), 2);
  const double cosMaxBound = maxAngleBoundCos(options_.maxAngleDegrees);
  for (int round = 0; round < 4; ++round)
  {
    // Gathered before any is applied, so that every process applies the
    // same ones.
    std::vector<std::uint64_t> finer = interfacesNextToBadTriangles(sin2Bound, cosMaxBound);
    if (exchange_)
    {
      finer = exchange_->allGather(finer); // every process cuts the same interfaces
    }
    endSerialStep("repair check");
    if (finer.empty())
    {
      break;
    }
    meshParts(cutFiner(std::move(finer)), "repair");
  }
}

// The repair requests of this process's parts: at each corner of a triangle
// below the bound that is an interface split point, its interface; at each
// that is a coarse vertex, its shell.
std::vector<std::uint64_t> PartMesher::interfacesNextToBadTriangles(double sin2Bound, double cosMaxBound) const
{
  const bool maxAngleBound = cosMaxBound > -2.0;
  std::vector<std::uint64_t> finer;
  for (const Part& part : parts_)
  {
    const MeshOutput& m = part.output;
    if (m.stats.converged && m.stats.pointsRefusedAtProtectedSegments == 0)
    {
      continue;
    }
    std::unordered_set<std::uint64_t> inputEdges; // the part's edges on input segments
    if (maxAngleBound)
    {
      for (std::size_t i = 0; i < m.segmentEdgeInputSegment.size(); ++i)
      {
        if (part.segmentInputId[m.segmentEdgeInputSegment[i]] != kNoVertex)
        {
          inputEdges.insert(edgeKey(m.segmentEdges[2 * i], m.segmentEdges[2 * i + 1]));
        }
      }
    }
    for (std::size_t t = 0; t < m.triangles.size() / 3; ++t)
    {
      const std::uint32_t* c = &m.triangles[3 * t];
      const double* q[3] = { &m.points[2 * c[0]], &m.points[2 * c[1]], &m.points[2 * c[2]] };
      bool bad = smallestAngleSin2(q[0], q[1], q[2]) < sin2Bound;
      int k = 0;
      if (!bad && maxAngleBound && largestAngleCos(q[0], q[1], q[2], k) < cosMaxBound)
      {
        bad = !(inputEdges.count(edgeKey(c[k], c[(k + 1) % 3])) && inputEdges.count(edgeKey(c[k], c[(k + 2) % 3])));
      }
      if (!bad)
      {
        continue;
      }
      for (const double* corner : q)
      {
        const PointKey key = keyOf(corner);
        const auto e = splitEdge_.find(key);
        if (e != splitEdge_.end())
        {
          finer.push_back(e->second);
        }
        const auto at = interfacesAt_.find(key);
        if (at != interfacesAt_.end())
        {
          // A coarse vertex (the end of its first interface that lies
          // here): its shell, for all its interfaces.
          const auto [u, v] = edgeEnds(at->second.front());
          finer.push_back(kShellRequest | (keyOf(&coarse_.points[2 * u]) == key ? u : v));
        }
      }
    }
  }
  return finer;
}

// Applies the requests (every process the same, in the same order): halves
// the shells asked for, doubles the even pieces of every interface asked for
// or at such a shell. Returns the parts to mesh again: those on either side
// of those interfaces (with an exchange, this rank's part or none).
std::vector<int> PartMesher::cutFiner(std::vector<std::uint64_t> finer)
{
  std::sort(finer.begin(), finer.end());
  finer.erase(std::unique(finer.begin(), finer.end()), finer.end());
  std::vector<std::uint64_t> edges;
  for (const std::uint64_t request : finer)
  {
    if (request & kShellRequest)
    {
      const std::uint32_t w = std::uint32_t(request & ~kShellRequest);
      shell_[w] *= 0.5;
      const auto& at = interfacesAt_[keyOf(&coarse_.points[2 * w])];
      edges.insert(edges.end(), at.begin(), at.end());
    }
    else
    {
      edges.push_back(request);
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<int> again;
  for (const std::uint64_t edge : edges)
  {
    piecesOf_[edge] *= 2;
    parametersOf_.erase(edge);
    const auto [u, v] = edgeEnds(edge);
    for (const std::int64_t t : { neighbour(u, v), neighbour(v, u) })
    {
      if (t >= 0)
      {
        again.push_back(partOf_[std::size_t(t)]);
      }
    }
  }
  std::sort(again.begin(), again.end());
  again.erase(std::unique(again.begin(), again.end()), again.end());
  if (exchange_)
  {
    const bool mineAgain = std::binary_search(again.begin(), again.end(), exchange_->rank);
    again.assign(mineAgain ? 1 : 0, exchange_->rank);
  }
  return again;
}

// This rank's part with one numbering of the vertices over all parts: the
// parts' input points first (coarse vertices and interface split points, the
// only vertices two parts share), numbered in part order from every part's
// input, which every process builds alike; then each part's own vertices in
// a block, after those of the parts before it (one exchange of the counts).
void PartMesher::numberRankPart(RankPart& result)
{
  const int rank = exchange_->rank;
  std::unordered_map<PointKey, std::pair<std::uint64_t, int>, PointKeyHash> shared; // id, lowest part
  for (int p = 0; p < int(parts_.size()); ++p)
  {
    if (p != rank)
    {
      buildPart(p);
    }
    const std::vector<double>& points = parts_[std::size_t(p)].input.points;
    for (std::size_t i = 0; i < points.size(); i += 2)
    {
      shared.emplace(keyOf(&points[i]), std::make_pair(std::uint64_t(shared.size()), p));
    }
  }
  const SharedPointKinds kindOfSharedPoint(coarse_, splitKind_);
  Part& part = parts_[std::size_t(rank)];
  MeshOutput& m = part.output;
  const std::size_t vertices = m.points.size() / 2;
  result.globalVertexIds.assign(vertices, ~std::uint64_t(0));
  result.ownsVertex.assign(vertices, 1);
  result.sharedVertex.assign(vertices, 0);
  // Only the part's input points can be shared (its Steiner points lie
  // inside it or on segments only it has): look those up, count the rest.
  std::unordered_map<PointKey, std::uint32_t, PointKeyHash> vertexAtInputPoint;
  for (const std::uint32_t v : m.inputPointToVertex)
  {
    if (v == kNoVertex || result.globalVertexIds[v] != ~std::uint64_t(0))
    {
      continue;
    }
    const PointKey key = keyOf(&m.points[2 * v]);
    vertexAtInputPoint.emplace(key, v);
    const auto s = shared.find(key);
    if (s != shared.end())
    {
      result.globalVertexIds[v] = s->second.first;
      result.ownsVertex[v] = s->second.second == rank ? 1 : 0;
      result.sharedVertex[v] = 1;
      m.vertexKinds[v] = kindOfSharedPoint(key);
    }
  }
  const std::uint64_t own = std::uint64_t(
    std::count(result.globalVertexIds.begin(), result.globalVertexIds.end(), ~std::uint64_t(0)));
  const std::vector<std::uint64_t> counts =
    exchange_->allGather({ own, m.triangles.size() / 3, m.stats.converged ? 1u : 0u });
  std::uint64_t next = shared.size();
  result.totalVertices = shared.size();
  for (int q = 0; q < int(parts_.size()); ++q)
  {
    if (q < rank)
    {
      next += counts[3 * std::size_t(q)];
    }
    result.totalVertices += counts[3 * std::size_t(q)];
    result.totalTriangles += counts[3 * std::size_t(q) + 1];
    result.allConverged = result.allConverged && counts[3 * std::size_t(q) + 2] == 1;
  }
  for (std::uint64_t& id : result.globalVertexIds)
  {
    id = id == ~std::uint64_t(0) ? next++ : id;
  }
  // The whole input's points (those in this part are among its input
  // points), and the segment edges on input segments.
  m.inputPointToVertex.assign(input_.points.size() / 2, kNoVertex);
  for (std::size_t i = 0; i < m.inputPointToVertex.size(); ++i)
  {
    const auto it = vertexAtInputPoint.find(keyOf(&input_.points[2 * i]));
    m.inputPointToVertex[i] = it == vertexAtInputPoint.end() ? kNoVertex : it->second;
  }
  std::vector<std::uint32_t> edges, ids;
  for (std::size_t i = 0; i < m.segmentEdgeInputSegment.size(); ++i)
  {
    const std::uint32_t s = part.segmentInputId[m.segmentEdgeInputSegment[i]];
    if (s != kNoVertex)
    {
      edges.insert(edges.end(), { m.segmentEdges[2 * i], m.segmentEdges[2 * i + 1] });
      ids.push_back(s);
    }
  }
  m.segmentEdges.swap(edges);
  m.segmentEdgeInputSegment.swap(ids);
  m.stats.inputVertices = coarse_.stats.inputVertices;
  m.stats.inputSegments = coarse_.stats.inputSegments;
  result.mesh = std::move(m);
}

// 5. The union (PartUnion.h), with the whole run's time.
MeshOutput PartMesher::unite()
{
  std::vector<PartMesh> meshes;
  for (Part& part : parts_)
  {
    meshes.push_back({ &part.output, &part.segmentInputId });
  }
  MeshOutput out = joinParts(meshes, coarse_, splitKind_, input_);
  endSerialStep("union");
  MeshStats& s = out.stats;
  s.phases.insert(s.phases.begin(), phases_.begin(), phases_.end()); // after the union's copy threads'
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (options_.progress && !options_.progress(1.0, "done"))
  {
    throw Aborted("meshing aborted at the end");
  }
  return out;
}

MeshOutput generateMeshInParts(const MeshInput& input, const MeshOptions& options)
{
  bool split = false;
  return PartMesher(input, options, nullptr).run(nullptr, split);
}

bool generateMeshOfRank(const MeshInput& input, const MeshOptions& options, const PartExchange& exchange,
  RankPart& result)
{
  bool split = false;
  result = RankPart();
  PartMesher(input, options, &exchange).run(&result, split);
  return split;
}

} // namespace ruppert
