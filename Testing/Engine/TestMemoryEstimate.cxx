// TestMemoryEstimate.cxx — a request that cannot fit is refused before
// refinement (MeshEstimate.h), one that fits is not, the estimate is close
// to (and below) the triangles a run makes, and memory running out during a
// run ends in the same kind of one-line error. Every mesh made goes through
// the independent verifier.
#include "EngineTestSupport.h"
#include "MeshEstimate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <regex>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace ruppert;

namespace
{

MeshInput unitSquare()
{
  MeshInput input;
  testsupport::addSquare(input, 0.0, 0.0, 1.0);
  return input;
}

// A progress callback that stops the run once refinement makes progress: a
// refusal that did not happen fails the test instead of filling the memory.
ProgressCallback stopIfRefining()
{
  return [](double fraction, const char*) { return fraction <= 0.2; };
}

// The message of the TooLarge that meshing `input` throws ("" if none).
std::string refusal(const MeshInput& input, const MeshOptions& options)
{
  try
  {
    generateMesh(input, options);
  }
  catch (const TooLarge& error)
  {
    return error.what();
  }
  return std::string();
}

} // namespace

TEST(MemoryEstimate, TinyAreaOnAUnitSquareIsRefusedAtOnce)
{
  // 1e12 size-bound triangles, 1.4e12 estimated: 78 TB at 60 bytes each.
  MeshOptions o;
  o.maxArea = 1e-12;
  o.maxMemoryBytes = std::int64_t(16) << 30;
  o.progress = stopIfRefining();
  const std::string message = refusal(unitSquare(), o);
  EXPECT_TRUE(std::regex_search(message,
    std::regex("^the area bound asks for about 1\\.[0-9]e12 triangles \\(about [0-9.]+ TB\\); the memory limit is "
               "16 GB \\(MeshOptions::maxMemoryBytes")))
    << message;
  EXPECT_EQ(message.find('\n'), std::string::npos);

  // The default limit, the machine's available memory, refuses it too (or,
  // where that is unknown, the 32-bit indices do).
  o.maxMemoryBytes = 0;
  const std::string byDefault = refusal(unitSquare(), o);
  EXPECT_TRUE(std::regex_search(byDefault, std::regex("^the area bound asks for about 1\\.[0-9]e12 triangles")))
    << byDefault;
  EXPECT_TRUE(availableMemoryBytes() == 0 || byDefault.find(" are available") != std::string::npos) << byDefault;

  // Without a memory check, 1.4e12 triangles still cannot be indexed.
  o.maxMemoryBytes = -1;
  const std::string unchecked = refusal(unitSquare(), o);
  EXPECT_NE(unchecked.find("the engine's 32-bit indices hold at most about 1.4e9"), std::string::npos) << unchecked;
}

TEST(MemoryEstimate, TooLargeIsAnInputError)
{
  MeshOptions o;
  o.maxEdgeLength = 1e-7;
  o.maxMemoryBytes = std::int64_t(1) << 30;
  o.progress = stopIfRefining();
  try
  {
    generateMesh(unitSquare(), o);
    FAIL() << "not refused";
  }
  catch (const InputError& error)
  {
    EXPECT_NE(std::string(error.what()).find("the edge bound asks for about"), std::string::npos) << error.what();
  }
}

TEST(MemoryEstimate, ARequestThatFitsIsNotRefused)
{
  // lake-like at 1e-4: about 620 000 triangles, 40 MB (at 1e-5, 6.2 M and
  // 0.4 GB, the verifier alone takes 20 s).
  const testsupport::DataInput d = testsupport::loadDataInput("lake-like.poly");
  MeshOptions o;
  o.holes = HoleRule::Seeds;
  o.maxArea = 1e-4;
  const MeshOutput out = generateMesh(d.mesh, o);
  EXPECT_TRUE(out.stats.converged);
  EXPECT_GT(out.stats.triangles, 400000u);
  EXPECT_LE(out.stats.estimatedTriangles, out.stats.triangles);
  const meshcheck::Report r = testsupport::verify(out, d.mesh, o, d.triangleArea);
  EXPECT_TRUE(r.ok) << r.summary();
}

namespace
{

struct EstimateCase
{
  const char* file;
  char bound; // 'a' area, 'e' edge, 'f' size field, 'r' region areas
  double sizeBoundTriangles; // what the bound asks for over the domain
  double minAngle;
};

} // namespace

TEST(MemoryEstimate, EstimateIsBelowTheTrianglesMadeAndWithinAFactorTwo)
{
  const EstimateCase cases[] = {
    { "letter-a.poly", 'a', 1e5, 20 },
    { "letter-a.poly", 'a', 1e5, 33 },
    { "lake-like.poly", 'a', 1e5, 30 },
    { "real-italy-50m.poly", 'a', 1e5, 30 },
    { "square-with-holes.poly", 'e', 1e5, 20 },
    { "lake-like.poly", 'e', 1e5, 33 },
    { "letter-a.poly", 'f', 1e5, 20 },
    { "real-italy-50m.poly", 'f', 1e5, 33 },
    { "square-with-holes.poly", 'f', 1e4, 25 },
    { "map-enclaves.poly", 'r', 1e5, 30 },
  };
  for (const EstimateCase& c : cases)
  {
    testsupport::DataInput d = testsupport::loadDataInput(c.file);
    MeshOptions o;
    o.holes = HoleRule::Seeds;
    o.minAngleDegrees = c.minAngle;
    const double area = d.triangleArea;
    if (c.bound == 'a')
    {
      o.maxArea = area / c.sizeBoundTriangles;
    }
    else if (c.bound == 'e')
    {
      o.maxEdgeLength = std::sqrt(area / c.sizeBoundTriangles / (std::sqrt(3.0) / 4.0));
    }
    else if (c.bound == 'r')
    {
      // Every region its own bound; the regions' areas differ, so the bound
      // over the whole domain is only the right order of magnitude.
      ASSERT_FALSE(d.mesh.regions.empty()) << c.file;
      for (RegionSeed& seed : d.mesh.regions)
      {
        seed.maxArea = area / c.sizeBoundTriangles;
      }
    }
    else
    {
      // Edges growing 10x from left to right (x in [x0, x0 + span]).
      double lo = HUGE_VAL, hi = -HUGE_VAL;
      for (std::size_t i = 0; i < d.mesh.points.size(); i += 2)
      {
        lo = std::min(lo, d.mesh.points[i]);
        hi = std::max(hi, d.mesh.points[i]);
      }
      // Over x, 1 / h^2 with h = h0 (1 + 9 t) integrates to 1 / (10 h0^2):
      // h0 from the wanted count on a domain of about this area.
      const double h0 = std::sqrt(area / (10.0 * c.sizeBoundTriangles * std::sqrt(3.0) / 4.0));
      o.sizeField = [lo, hi, h0](double x, double) { return h0 * (1.0 + 9.0 * (x - lo) / (hi - lo)); };
    }
    const MeshOutput out = generateMesh(d.mesh, o);
    const double made = out.stats.triangles;
    std::printf("[ estimate ] %-24s %c q=%2.0f  estimated %9.0f  made %8.0f  ratio %.3f\n", c.file, c.bound,
      c.minAngle, out.stats.estimatedTriangles, made, out.stats.estimatedTriangles / made);
    EXPECT_TRUE(out.stats.converged) << c.file;
    EXPECT_LE(out.stats.estimatedTriangles, made) << c.file << " " << c.bound;
    EXPECT_GE(out.stats.estimatedTriangles, 0.5 * made) << c.file << " " << c.bound;
    const meshcheck::Report r = testsupport::verify(out, d.mesh, o, area);
    EXPECT_TRUE(r.ok) << c.file << ": " << r.summary();
  }
}

TEST(MemoryEstimate, ASmallLimitRefusesARunThatOtherwiseWorks)
{
  // letter-a at 1e-4: about 460 000 triangles estimated, 26 MB.
  const testsupport::DataInput d = testsupport::loadDataInput("letter-a.poly");
  MeshOptions o;
  o.maxArea = 1e-4;
  o.maxMemoryBytes = 1 << 20;
  const std::string message = refusal(d.mesh, o);
  EXPECT_TRUE(std::regex_search(message,
    std::regex("^the area bound asks for about 4[0-9]{5} triangles \\(about 2[0-9] MB\\); the memory limit is 1\\.0 MB")))
    << message;

  o.maxMemoryBytes = 0;
  const MeshOutput out = generateMesh(d.mesh, o);
  EXPECT_TRUE(out.stats.converged);
  EXPECT_GT(out.stats.triangles, 400000u);
  const meshcheck::Report r = testsupport::verify(out, d.mesh, o, d.area);
  EXPECT_TRUE(r.ok) << r.summary();

  // The bytes per triangle a caller gives count: at 1 kB a triangle, 64 MB
  // are too little for the same mesh.
  o.maxMemoryBytes = std::int64_t(64) << 20;
  o.bytesPerTriangle = 1024.0;
  EXPECT_NE(refusal(d.mesh, o).find("the memory limit is 64 MB"), std::string::npos);
}

TEST(MemoryEstimate, AHugeLimitAccepts)
{
  const testsupport::DataInput d = testsupport::loadDataInput("letter-r.poly");
  MeshOptions o;
  o.minAngleDegrees = 30;
  o.maxArea = 1e-3;
  o.maxMemoryBytes = std::int64_t(1) << 60;
  const MeshOutput out = generateMesh(d.mesh, o);
  EXPECT_TRUE(out.stats.converged);
  EXPECT_GT(out.stats.estimatedTriangles, 0.0);
  const meshcheck::Report r = testsupport::verify(out, d.mesh, o, d.area);
  EXPECT_TRUE(r.ok) << r.summary();
}

TEST(MemoryEstimate, ASteinerBudgetCapsTheEstimate)
{
  // 1e12 triangles asked for, but 1000 Steiner points allowed: it fits.
  MeshOptions o;
  o.maxArea = 1e-12;
  o.maxSteinerPoints = 1000;
  o.maxMemoryBytes = 1 << 20;
  const MeshInput square = unitSquare();
  const MeshOutput out = generateMesh(square, o);
  EXPECT_FALSE(out.stats.converged);
  EXPECT_LE(out.stats.estimatedTriangles, 2.0 * 1000 + 2);
  const meshcheck::Report r = testsupport::verify(out, square, o, 1.0);
  EXPECT_TRUE(r.ok) << r.summary();
}

TEST(MemoryEstimate, RegionAreaBoundsAloneAreRefinedToTheEnd)
{
  // A region bound with no global one: the internal Steiner limit counts it
  // (it used to stop at 10^5 + 200 per vertex, 200 k triangles, unconverged).
  MeshInput square = unitSquare();
  square.regions.push_back({ 0.5, 0.5, 7.0, 2e-6 });
  MeshOptions o;
  const MeshOutput out = generateMesh(square, o);
  EXPECT_TRUE(out.stats.converged);
  EXPECT_GT(out.stats.triangles, 500000u);
  EXPECT_LE(out.stats.estimatedTriangles, out.stats.triangles);
  EXPECT_GE(out.stats.estimatedTriangles, 0.5 * out.stats.triangles);
  for (const std::string& w : out.warnings)
  {
    EXPECT_EQ(w.find("internal limit"), std::string::npos) << w;
  }
  const meshcheck::Report r = testsupport::verify(out, square, o, 1.0);
  EXPECT_TRUE(r.ok) << r.summary();
}

TEST(MemoryEstimate, WithoutSizeBoundsNothingIsEstimated)
{
  const testsupport::DataInput d = testsupport::loadDataInput("letter-a.poly");
  MeshOptions o;
  o.minAngleDegrees = 30;
  o.maxMemoryBytes = 1; // one byte: only a size bound could be refused
  const MeshOutput out = generateMesh(d.mesh, o);
  EXPECT_EQ(out.stats.estimatedTriangles, 0.0);
  const meshcheck::Report r = testsupport::verify(out, d.mesh, o, d.area);
  EXPECT_TRUE(r.ok) << r.summary();
}

TEST(MemoryEstimate, BytesAreWrittenInPowersOf1024)
{
  EXPECT_EQ(formatBytes(512.0), "512 bytes");
  EXPECT_EQ(formatBytes(1024.0 * 1024.0), "1.0 MB");
  EXPECT_EQ(formatBytes(22.4 * 1024.0 * 1024.0 * 1024.0), "22 GB");
  EXPECT_EQ(formatBytes(1.5 * 1024.0 * 1024.0 * 1024.0 * 1024.0), "1.5 TB");
}

#if defined(__SANITIZE_ADDRESS__)
#define RUPPERT_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RUPPERT_ASAN 1
#endif
#endif

TEST(MemoryEstimate, MemoryRunningOutIsAOneLineErrorNotACrash)
{
#ifdef RUPPERT_ASAN
  GTEST_SKIP() << "AddressSanitizer reserves terabytes of shadow address space: an address-space limit "
                  "(RLIMIT_AS) cannot be set under it";
#else
  // In a child process limited to its current address space plus 256 MB,
  // a run of about 15 M triangles (0.9 GB) with the check off must run out
  // of memory, and say so in one line.
  int pipeEnds[2];
  ASSERT_EQ(pipe(pipeEnds), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0)
  {
    close(pipeEnds[0]);
    std::size_t pages = 0;
    std::ifstream("/proc/self/statm") >> pages; // total program size, in pages
    rlimit limit;
    limit.rlim_cur = limit.rlim_max = rlim_t(pages) * rlim_t(sysconf(_SC_PAGESIZE)) + (rlim_t(256) << 20);
    int code = 2;
    std::string message = "setrlimit failed";
    if (setrlimit(RLIMIT_AS, &limit) == 0)
    {
      MeshOptions o;
      o.maxArea = 1e-7;
      o.maxMemoryBytes = -1;
      try
      {
        const MeshOutput out = generateMesh(unitSquare(), o);
        message = "meshed " + std::to_string(out.stats.triangles) + " triangles";
        code = 3;
      }
      catch (const TooLarge& error)
      {
        message = error.what();
        code = 0;
      }
      catch (const std::exception& error)
      {
        message = std::string("not a TooLarge: ") + error.what();
        code = 4;
      }
    }
    const ssize_t written = write(pipeEnds[1], message.data(), message.size());
    (void)written;
    close(pipeEnds[1]);
    _exit(code);
  }
  close(pipeEnds[1]);
  std::string message;
  char buffer[512];
  for (ssize_t n; (n = read(pipeEnds[0], buffer, sizeof(buffer))) > 0;)
  {
    message.append(buffer, std::size_t(n));
  }
  close(pipeEnds[0]);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "the child did not exit normally (signal " << WTERMSIG(status) << ")";
  EXPECT_EQ(WEXITSTATUS(status), 0) << message;
  EXPECT_TRUE(std::regex_search(message,
    std::regex("^out of memory after [0-9]+ triangles \\(about [0-9.]+ [kMG]B\\); ask for fewer triangles")))
    << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  std::printf("[ child ] %s\n", message.c_str());
#endif
}
