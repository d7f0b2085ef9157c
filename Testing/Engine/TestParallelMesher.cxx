// TestParallelMesher.cxx — MeshOptions::threads: refinement in parts
// (ParallelMesher.h) against the serial engine on the same inputs. Every
// mesh goes through the independent verifier: valid, every input segment a
// chain of edges, the angle and size bounds, the domain's area; and the
// parts' union must have the serial mesh's triangle count to 3%, the same
// area in every region, and be the same mesh on every run.
#include "EngineTestSupport.h"
#include "ParallelMesher.h"

#include <gtest/gtest.h>

#include <cmath>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <map>
#include <ostream>
#include <set>
#include <string>

using namespace ruppert;

namespace
{

struct ParallelCase
{
  std::string file;
  double angle;
  int threads;
  // The bar: triangles in parts / serially within [lowest, highest]; cases
  // outside [0.97, 1.03] say why.
  double lowest = 0.97, highest = 1.03;
  const char* why = "";
};

// For gtest's messages (instead of the struct's bytes).
void PrintTo(const ParallelCase& c, std::ostream* os)
{
  *os << c.file << " at " << c.angle << " degrees with " << c.threads << " threads";
}

std::string caseName(const testing::TestParamInfo<ParallelCase>& info)
{
  std::string name = info.param.file.substr(0, info.param.file.size() - 5) + "_q" +
    std::to_string(int(info.param.angle)) + "_j" + std::to_string(info.param.threads);
  for (char& c : name)
  {
    c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  }
  return name;
}

// Area per region attribute.
std::map<double, double> regionAreas(const MeshOutput& out)
{
  std::map<double, double> areas;
  for (std::size_t t = 0; t < out.triangles.size() / 3; ++t)
  {
    const double* a = &out.points[2 * out.triangles[3 * t]];
    const double* b = &out.points[2 * out.triangles[3 * t + 1]];
    const double* c = &out.points[2 * out.triangles[3 * t + 2]];
    areas[out.triangleRegion[t]] += 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
  }
  return areas;
}

class InParts : public testing::TestWithParam<ParallelCase>
{
};

} // namespace

TEST_P(InParts, MatchesTheSerialMeshAndPassesTheVerifier)
{
  const ParallelCase& c = GetParam();
  const testsupport::DataInput d = testsupport::loadDataInput(c.file);
  MeshOptions o;
  o.minAngleDegrees = c.angle;
  // About 30 000 triangles per thread: large enough to be split.
  o.maxArea = d.area / (22000.0 * c.threads);
  const MeshOutput serial = generateMesh(d.mesh, o);
  o.threads = c.threads;
  const MeshOutput parts = generateMesh(d.mesh, o);

  const meshcheck::Report report = testsupport::verify(parts, d.mesh, o, d.area);
  EXPECT_TRUE(report.ok) << report.summary();
  EXPECT_EQ(report.trianglesBelowAngleBound, report.exemptTriangles) << "below the bound away from small input angles";
  if (*c.why == 0)
  {
    EXPECT_EQ(parts.stats.converged, serial.stats.converged);
  }
  const double ratio = double(parts.stats.triangles) / double(serial.stats.triangles);
  EXPECT_GE(ratio, c.lowest) << parts.stats.triangles << " in parts, " << serial.stats.triangles << " serially";
  EXPECT_LE(ratio, c.highest) << parts.stats.triangles << " in parts, " << serial.stats.triangles << " serially";
  EXPECT_GT(parts.stats.triangles, 20000u * std::uint32_t(c.threads)) << "the case should be large enough to split";
  const std::map<double, double> serialRegions = regionAreas(serial), partRegions = regionAreas(parts);
  ASSERT_EQ(partRegions.size(), serialRegions.size());
  for (const auto& [attribute, area] : serialRegions)
  {
    EXPECT_NEAR(partRegions.at(attribute), area, 1e-9 * d.area) << "region " << attribute;
  }
  // Every input point inside the domain is a vertex, as serially.
  for (std::size_t i = 0; i < serial.inputPointToVertex.size(); ++i)
  {
    EXPECT_EQ(parts.inputPointToVertex[i] == kNoVertex, serial.inputPointToVertex[i] == kNoVertex) << "point " << i;
  }
  std::printf("[ parts ] %-28s q=%2.0f j=%d serial %8u parts %8u ratio %.4f min %.2f\n", c.file.c_str(), c.angle,
    c.threads, serial.stats.triangles, parts.stats.triangles, ratio, parts.stats.minAngleDegrees);
}

// At 33 degrees the count moves several percent either way with any change
// of the run (serially too: the bound is near what refinement can reach),
// and fewer triangles meeting the same bounds are no loss. Spokes at 2
// degrees and crossings at 0.5 degrees grade the mesh far out; an interface
// through that grading costs 6% and, for the spokes, refused points
// (exempt: they sit at the small input angles).
constexpr const char* kSmallInputAngles = "interfaces through the grading around 0.5-2 degree input angles";
INSTANTIATE_TEST_SUITE_P(Corpus, InParts,
  testing::Values(ParallelCase{ "square-with-holes.poly", 30, 2 },
    ParallelCase{ "square-with-holes.poly", 33, 3, 0.94, 1.03 }, ParallelCase{ "lake-like.poly", 30, 2 },
    ParallelCase{ "letter-a.poly", 33, 2, 0.94, 1.03 }, ParallelCase{ "map-enclaves.poly", 30, 3 },
    ParallelCase{ "real-benelux.poly", 25, 2 }, ParallelCase{ "spokes.poly", 30, 2, 0.97, 1.07, kSmallInputAngles },
    ParallelCase{ "crossing-segments.poly", 28, 2, 0.97, 1.07, kSmallInputAngles },
    ParallelCase{ "random-pslg-3.poly", 33, 2, 0.94, 1.03 }, ParallelCase{ "grid-3x3.poly", 30, 4 },
    ParallelCase{ "hole-by-point-only.poly", 20, 2 }, ParallelCase{ "nested-squares-d100.poly", 30, 2 }),
  caseName);

// A maximum angle bound holds across the interfaces: a part refuses a
// circumcenter next to an interface as it does an off-center (the repair
// round cuts finer there too), and a large angle between two interface
// pieces is no input angle (the verifier exempts only those between input
// segments).
TEST(InParts, MaximumAngleBoundHoldsAcrossInterfaces)
{
  for (const char* file : { "lake-like.poly", "square-with-holes.poly", "letter-a.poly" })
  {
    for (const double maxAngle : { 100.0, 110.0 })
    {
      const testsupport::DataInput d = testsupport::loadDataInput(file);
      MeshOptions o;
      o.minAngleDegrees = 30.0;
      o.maxAngleDegrees = maxAngle;
      o.maxArea = d.area / 44000.0;
      const MeshOutput serial = generateMesh(d.mesh, o);
      o.threads = 2;
      const MeshOutput parts = generateMesh(d.mesh, o);
      EXPECT_TRUE(parts.stats.converged) << file << " at most " << maxAngle << ": " << parts.stats.triangles;
      const meshcheck::Report report = testsupport::verify(parts, d.mesh, o, d.area);
      EXPECT_TRUE(report.ok) << file << " at most " << maxAngle << ": " << report.summary();
      EXPECT_GT(parts.stats.triangles, 40000u) << "the case should be large enough to split";
      const double ratio = double(parts.stats.triangles) / double(serial.stats.triangles);
      EXPECT_NEAR(ratio, 1.0, 0.03) << file << " at most " << maxAngle;
      std::printf("[ parts ] %-24s q=30 max=%3.0f j=2 serial %7u parts %7u ratio %.4f max %.2f\n", file, maxAngle,
        serial.stats.triangles, parts.stats.triangles, ratio, parts.stats.maxAngleDegrees);
    }
  }
}

// lake-like at 30 degrees with an area bound that makes it large enough to be
// meshed in two parts on two threads (over 40 000 triangles).
static MeshOptions lakeLikeOnTwoThreads(const testsupport::DataInput& d)
{
  MeshOptions o;
  o.minAngleDegrees = 30;
  o.maxArea = d.area / 60000.0;
  o.threads = 2;
  return o;
}

TEST(InParts, SameMeshOnEveryRun)
{
  const testsupport::DataInput d = testsupport::loadDataInput("lake-like.poly");
  const MeshOptions o = lakeLikeOnTwoThreads(d);
  const MeshOutput first = generateMesh(d.mesh, o);
  const MeshOutput second = generateMesh(d.mesh, o);
  EXPECT_EQ(first.points, second.points);
  EXPECT_EQ(first.triangles, second.triangles);
  EXPECT_GT(first.triangles.size() / 3, 40000u);
}

// The union grows the first part's arrays in place (their capacity was
// reserved for the whole, so more of it is left than the mesh fills), and
// every step reports its CPU seconds: each part's meshing and each of the
// union's two copy threads under its part, the serial steps under -1.
TEST(InParts, UnionInPlaceAndStepTimes)
{
  const testsupport::DataInput d = testsupport::loadDataInput("lake-like.poly");
  MeshOptions o = lakeLikeOnTwoThreads(d);
  const MeshOutput out = generateMesh(d.mesh, o);
  const meshcheck::Report r = testsupport::verify(out, d.mesh, o, d.area);
  EXPECT_TRUE(r.ok) << r.summary();
  // Reserved: 1.5x the expected count (the estimate is within 10% here); a
  // vector grown by resize alone holds the first part plus the larger part.
  EXPECT_GT(double(out.triangles.capacity()), 1.2 * double(out.triangles.size()));
  EXPECT_GT(double(out.points.capacity()), 1.2 * double(out.points.size()));
  std::map<std::string, std::set<int>> partsOf;
  for (const MeshStats::Phase& phase : out.stats.phases)
  {
    EXPECT_GE(phase.cpuSeconds, 0.0) << phase.step;
    partsOf[phase.step].insert(phase.part);
  }
  EXPECT_EQ(partsOf["parts"], (std::set<int>{ 0, 1 }));
  EXPECT_EQ(partsOf["union"], (std::set<int>{ -1, 0, 1 }));
  EXPECT_EQ(partsOf["coarse mesh"], (std::set<int>{ -1 }));
  EXPECT_EQ(partsOf["partition"], (std::set<int>{ -1 }));
  // The serial engine reports none.
  o.threads = 1;
  EXPECT_TRUE(generateMesh(d.mesh, o).stats.phases.empty());
}

TEST(InParts, SizeFieldAndRegionBoundsAreHonoured)
{
  // A size field graded across the square, and a region with its own bound.
  testsupport::DataInput d = testsupport::loadDataInput("square-with-holes.poly");
  MeshOptions o;
  o.minAngleDegrees = 30;
  o.sizeField = [](double x, double) { return 0.03 + 0.01 * x; };
  o.threads = 2;
  const MeshOutput out = generateMesh(d.mesh, o);
  EXPECT_TRUE(out.stats.converged);
  EXPECT_GT(out.stats.triangles, 40000u);
  const meshcheck::Report r = testsupport::verify(out, d.mesh, o, d.area);
  EXPECT_TRUE(r.ok) << r.summary();
  const std::uint32_t tooLong = testsupport::trianglesLongerThanField(out, o.sizeField, 1e-9);
  EXPECT_EQ(tooLong, 0u) << "triangles longer than the size field at their centroid";
}

TEST(InParts, AreaFieldIsHonoured)
{
  // The parts see the area field (and the coarse mesh and the work
  // estimate count it): every triangle meets it, deterministically.
  testsupport::DataInput d = testsupport::loadDataInput("square-with-holes.poly");
  MeshOptions o;
  o.minAngleDegrees = 30;
  o.areaField = [](double x, double) { return x < 5.0 ? 1e-3 : 3e-3; };
  o.threads = 2;
  const MeshOutput out = generateMesh(d.mesh, o);
  EXPECT_TRUE(out.stats.converged);
  EXPECT_GT(out.stats.triangles, 40000u);
  const meshcheck::Report r = testsupport::verify(out, d.mesh, o, d.area);
  EXPECT_TRUE(r.ok) << r.summary();
  EXPECT_EQ(testsupport::trianglesLargerThanAreaField(out, o.areaField, 1e-12), 0u);
  const MeshOutput again = generateMesh(d.mesh, o);
  EXPECT_EQ(out.triangles, again.triangles);
  MeshOptions serial = o;
  serial.threads = 1;
  const MeshOutput one = generateMesh(d.mesh, serial);
  std::printf("area field on square-with-holes: %u triangles in 2 parts, %u serially\n", unsigned(out.stats.triangles),
    unsigned(one.stats.triangles));
  EXPECT_LT(double(out.stats.triangles), 1.1 * double(one.stats.triangles));
}

TEST(InParts, SmallMeshesAndBudgetsStaySerialBitForBit)
{
  const testsupport::DataInput d = testsupport::loadDataInput("letter-a.poly");
  MeshOptions o;
  o.minAngleDegrees = 30;
  o.maxArea = 0.05; // a few thousand triangles: not worth a thread
  const MeshOutput serial = generateMesh(d.mesh, o);
  o.threads = 4;
  const MeshOutput small = generateMesh(d.mesh, o);
  EXPECT_EQ(small.points, serial.points);
  EXPECT_EQ(small.triangles, serial.triangles);
  o.maxArea = d.area / 200000.0;
  o.maxSteinerPoints = 1000;
  const MeshOutput budget = generateMesh(d.mesh, o);
  EXPECT_EQ(budget.stats.steinerPoints, 1000u);
}

TEST(InParts, AbortStopsEveryPart)
{
  const testsupport::DataInput d = testsupport::loadDataInput("lake-like.poly");
  MeshOptions o;
  o.minAngleDegrees = 30;
  o.maxArea = d.area / 400000.0;
  o.threads = 2;
  int calls = 0;
  o.progress = [&calls](double fraction, const char*) { return ++calls < 3 || fraction < 0.15; };
  EXPECT_THROW(generateMesh(d.mesh, o), Aborted);
}

TEST(InParts, ThreadCountIsChecked)
{
  MeshInput in;
  testsupport::addSquare(in, 0, 0, 1);
  MeshOptions o;
  o.threads = 0;
  EXPECT_THROW(generateMesh(in, o), InputError);
}

namespace
{

// Processes simulated by threads: an all-gather through a barrier, as the
// filter's MPI controller gives it.
class SimulatedRanks
{
public:
  explicit SimulatedRanks(int ranks) : ranks_(ranks), deposits_(std::size_t(ranks)) {}

  std::vector<std::uint64_t> allGather(int rank, const std::vector<std::uint64_t>& mine)
  {
    std::unique_lock<std::mutex> lock(mutex_);
    const std::uint64_t round = round_;
    deposits_[std::size_t(rank)] = mine;
    if (++arrived_ == ranks_)
    {
      gathered_.clear();
      for (const auto& d : deposits_)
      {
        gathered_.insert(gathered_.end(), d.begin(), d.end());
      }
      arrived_ = 0;
      ++round_;
      changed_.notify_all();
    }
    else
    {
      changed_.wait(lock, [&] { return round_ != round; });
    }
    return gathered_; // read before anyone can start the next round: they wait for us below
  }

private:
  int ranks_;
  std::vector<std::vector<std::uint64_t>> deposits_;
  std::vector<std::uint64_t> gathered_;
  int arrived_ = 0;
  std::uint64_t round_ = 0;
  std::mutex mutex_;
  std::condition_variable changed_;
};

} // namespace

TEST(InRanks, TheRanksPartsMakeTheThreadsMesh)
{
  // Each simulated rank refines only its part; joined by their global vertex
  // ids the parts are the mesh that as many threads make, triangle for
  // triangle, and the union passes the verifier.
  const testsupport::DataInput d = testsupport::loadDataInput("map-enclaves.poly");
  MeshOptions o;
  o.minAngleDegrees = 30;
  o.maxArea = d.area / 80000.0;
  for (const int ranks : { 2, 3 })
  {
    SCOPED_TRACE(std::to_string(ranks) + " ranks");
    // One gather at a time per round: a fresh barrier for every run.
    SimulatedRanks world(ranks);
    std::vector<RankPart> results(static_cast<std::size_t>(ranks));
    std::vector<char> split(std::size_t(ranks), 0);
    std::vector<std::thread> processes;
    for (int r = 0; r < ranks; ++r)
    {
      processes.emplace_back([&, r] {
        PartExchange exchange;
        exchange.rank = r;
        exchange.ranks = ranks;
        exchange.allGather = [&world, r](const std::vector<std::uint64_t>& mine) { return world.allGather(r, mine); };
        split[std::size_t(r)] = generateMeshOfRank(d.mesh, o, exchange, results[std::size_t(r)]);
      });
    }
    for (std::thread& p : processes)
    {
      p.join();
    }
    ASSERT_TRUE(split[0]) << "large enough to split";
    // The union by global ids.
    const std::uint64_t vertices = results[0].totalVertices;
    std::vector<double> points(2 * vertices, std::nan(""));
    std::vector<std::uint32_t> triangles;
    std::vector<int> owners(vertices, 0);
    std::uint64_t triangleCount = 0;
    for (const RankPart& part : results)
    {
      EXPECT_EQ(part.totalTriangles, results[0].totalTriangles);
      for (std::size_t v = 0; v < part.globalVertexIds.size(); ++v)
      {
        const std::uint64_t g = part.globalVertexIds[v];
        ASSERT_LT(g, vertices);
        if (!std::isnan(points[2 * g]))
        {
          EXPECT_EQ(points[2 * g], part.mesh.points[2 * v]) << "global vertex " << g << " differs between ranks";
        }
        points[2 * g] = part.mesh.points[2 * v];
        points[2 * g + 1] = part.mesh.points[2 * v + 1];
        owners[g] += part.ownsVertex[v];
      }
      for (const std::uint32_t v : part.mesh.triangles)
      {
        triangles.push_back(std::uint32_t(part.globalVertexIds[v]));
      }
      triangleCount += part.mesh.triangles.size() / 3;
    }
    EXPECT_EQ(triangleCount, results[0].totalTriangles);
    for (std::uint64_t g = 0; g < vertices; ++g)
    {
      if (!std::isnan(points[2 * g]))
      {
        EXPECT_EQ(owners[g], 1) << "global vertex " << g << " should have exactly one owner";
      }
    }
    // Unused shared numbers (an interface point no triangle uses) get a
    // far-away point the verifier ignores: no triangle refers to them.
    for (std::uint64_t g = 0; g < vertices; ++g)
    {
      if (std::isnan(points[2 * g]))
      {
        points[2 * g] = 1e6 + double(g);
        points[2 * g + 1] = 1e6;
      }
    }
    meshcheck::Criteria c;
    c.minAngleDegrees = 30;
    c.maxArea = o.maxArea;
    c.expectedArea = d.area;
    const meshcheck::Report r = meshcheck::verifyMesh(points, triangles, testsupport::verifierInput(d.mesh, false), c);
    EXPECT_TRUE(r.ok) << r.summary();
    MeshOptions threaded = o;
    threaded.threads = ranks;
    const MeshOutput same = generateMesh(d.mesh, threaded);
    EXPECT_EQ(same.stats.triangles, triangleCount) << "the threads' parts are the ranks' parts";
  }
}
