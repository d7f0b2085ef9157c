// TestAbort.cxx — aborting from the progress callback, at every kind of
// progress call: the run ends with ruppert::Aborted naming the phase, hands
// back no output, leaves no allocation behind (counted here by replacing
// the global operator new; under AddressSanitizer LeakSanitizer checks the
// same at exit, see scripts/run-sanitizers.sh), and a run after it gives the
// same mesh bit for bit as a run before it.
#include "MeshVerifier.h"
#include "RuppertMesher.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>
#include <vector>

// ---------------------------------------------------------------------------
// Live allocations: operator new counts up, operator delete down. The array
// and sized forms forward to these. Out of line, so the compiler does not
// pair an inlined malloc/free with new/delete.
namespace
{
std::atomic<long long> liveAllocations{ 0 };
std::atomic<std::size_t> largestAllocation{ 0 };
}

[[gnu::noinline]] void* operator new(std::size_t size)
{
  std::size_t seen = largestAllocation.load(std::memory_order_relaxed);
  while (size > seen && !largestAllocation.compare_exchange_weak(seen, size, std::memory_order_relaxed))
  {
  }
  if (void* p = std::malloc(size ? size : 1))
  {
    liveAllocations.fetch_add(1, std::memory_order_relaxed);
    return p;
  }
  throw std::bad_alloc();
}

[[gnu::noinline]] void operator delete(void* p) noexcept
{
  if (p)
  {
    liveAllocations.fetch_sub(1, std::memory_order_relaxed);
    std::free(p);
  }
}

[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept
{
  operator delete(p);
}

// The nothrow forms too (std::stable_sort's temporary buffer uses them), so
// that every new is paired with the delete above.
[[gnu::noinline]] void* operator new(std::size_t size, const std::nothrow_t&) noexcept
{
  try
  {
    return operator new(size);
  }
  catch (const std::bad_alloc&)
  {
    return nullptr;
  }
}

[[gnu::noinline]] void operator delete(void* p, const std::nothrow_t&) noexcept
{
  operator delete(p);
}

namespace
{

using namespace ruppert;

// Big enough that every phase reports progress more than once: 70 000
// points (the triangulation reports every 65 536), a 5 000-segment zigzag
// (segments report every 4 096), and an area bound asking for about 60 000
// triangles (refinement reports every 4 096 insertions).
MeshInput largeInput()
{
  MeshInput in;
  in.points = { 0, 0, 1, 0, 1, 1, 0, 1 };
  in.segments = { 0, 1, 1, 2, 2, 3, 3, 0 };
  for (int i = 0; i < 264; ++i)
  {
    for (int j = 0; j < 264; ++j)
    {
      in.points.push_back((i + 0.5) / 264.0 + 1e-4 * ((i * 7 + j * 3) % 5));
      in.points.push_back((j + 0.5) / 264.0);
    }
  }
  const std::uint32_t first = std::uint32_t(in.points.size() / 2);
  for (int k = 0; k <= 5000; ++k)
  {
    in.points.push_back(0.05 + 0.9 * k / 5000.0);
    in.points.push_back(k % 2 ? 0.61 : 0.6);
    if (k > 0)
    {
      in.segments.push_back(first + k - 1);
      in.segments.push_back(first + k);
    }
  }
  return in;
}

MeshOptions largeOptions()
{
  MeshOptions o;
  o.minAngleDegrees = 25;
  o.maxArea = 1.0 / 30000.0;
  return o;
}

struct Call
{
  double fraction;
  std::string phase;
};

TEST(Abort, EveryProgressCallCanStopTheRunWithoutLeaks)
{
  const MeshInput in = largeInput();
  MeshOptions o = largeOptions();
  // A full run first: it sets up whatever a library sets up once, so that
  // the counts below see only what one run allocates.
  std::vector<Call> calls;
  o.progress = [&calls](double fraction, const char* phase) {
    calls.push_back({ fraction, phase });
    return true;
  };
  const MeshOutput reference = generateMesh(in, o);
  const meshcheck::Report r = meshcheck::verifyMesh(reference.points, reference.triangles,
    meshcheck::Pslg{ in.points, in.segments, {} }, meshcheck::Criteria{});
  ASSERT_TRUE(r.ok) << r.summary();
  std::vector<std::string> phases;
  for (const Call& c : calls)
  {
    EXPECT_GE(c.fraction, 0.0);
    EXPECT_LE(c.fraction, 1.0);
    if (phases.empty() || phases.back() != c.phase)
    {
      phases.push_back(c.phase);
    }
  }
  ASSERT_GE(calls.size(), 6u);
  EXPECT_EQ(phases.front(), "triangulating");
  EXPECT_EQ(phases.back(), "done");
  for (const char* phase : { "inserting segments", "refining" })
  {
    EXPECT_NE(std::find(phases.begin(), phases.end(), phase), phases.end()) << phase;
  }

  // Stop at each call in turn (the first and last of each phase, and a few
  // between).
  std::vector<std::size_t> stops;
  for (std::size_t i = 0; i < calls.size(); ++i)
  {
    const bool firstOfPhase = i == 0 || calls[i - 1].phase != calls[i].phase;
    const bool lastOfPhase = i + 1 == calls.size() || calls[i + 1].phase != calls[i].phase;
    if (firstOfPhase || lastOfPhase || i % 5 == 0)
    {
      stops.push_back(i);
    }
  }
  for (const std::size_t stop : stops)
  {
    std::size_t seen = 0;
    o.progress = [&seen, stop](double, const char*) { return seen++ != stop; };
    const long long before = liveAllocations.load();
    bool aborted = false;
    std::string message;
    MeshOutput out;
    out.points = { 42.0 };
    try
    {
      out = generateMesh(in, o);
    }
    catch (const Aborted& error)
    {
      aborted = true;
      message = error.what();
    }
    // Nothing was handed back: the output still holds what it held.
    EXPECT_EQ(out.points, std::vector<double>{ 42.0 }) << "stop " << stop;
    EXPECT_TRUE(out.triangles.empty());
    out = MeshOutput();
    message.shrink_to_fit();
    const long long leaked = liveAllocations.load() - before - (message.capacity() > 15 ? 1 : 0);
    EXPECT_TRUE(aborted) << "stop " << stop << " (" << calls[stop].phase << ")";
    EXPECT_EQ(seen, stop + 1) << "the run went on after the callback said stop";
    EXPECT_NE(message.find(calls[stop].phase == "done" ? "end" : calls[stop].phase.substr(0, 5)), std::string::npos)
      << message << " (stopped in " << calls[stop].phase << ")";
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_EQ(leaked, 0) << leaked << " allocations left behind by the run stopped at call " << stop << " ("
                         << calls[stop].phase << ")";
  }
  std::printf("aborted at %zu of the %zu progress calls, phases:", stops.size(), calls.size());
  for (const std::string& p : phases)
  {
    std::printf(" %s;", p.c_str());
  }
  std::printf("\n");

  // The engine keeps no state between runs: a run after the aborted ones is
  // the reference bit for bit.
  o.progress = nullptr;
  const MeshOutput again = generateMesh(in, o);
  ASSERT_EQ(again.points.size(), reference.points.size());
  EXPECT_EQ(0, std::memcmp(again.points.data(), reference.points.data(), again.points.size() * sizeof(double)));
  EXPECT_EQ(again.triangles, reference.triangles);
}

TEST(Abort, ACallbackThatThrowsPropagatesWithoutLeaks)
{
  // A callback may throw its own exception instead of returning false: it
  // passes through the engine unchanged, and nothing is left allocated.
  const MeshInput in = largeInput();
  MeshOptions o = largeOptions();
  o.progress = [](double, const char* phase) {
    if (std::strcmp(phase, "refining") == 0)
    {
      throw std::runtime_error("user cancelled");
    }
    return true;
  };
  {
    MeshOptions warm = o;
    warm.progress = nullptr;
    warm.maxSteinerPoints = 10;
    generateMesh(in, warm);
  }
  const long long before = liveAllocations.load();
  bool caught = false;
  try
  {
    generateMesh(in, o);
  }
  catch (const std::runtime_error& error)
  {
    caught = std::string(error.what()) == "user cancelled";
  }
  EXPECT_TRUE(caught);
  EXPECT_EQ(liveAllocations.load() - before, 0);
}

// The refinement reserves storage from the vertex count the size bounds call
// for, capped by the Steiner budget: a small maximum area with a budget of
// 100 points must not reserve gigabytes (it once did: std::bad_alloc under
// a memory limit instead of a mesh).
TEST(Abort, TheSteinerBudgetBoundsTheStorageReserved)
{
  MeshInput in;
  in.points = { 0, 0, 1, 0, 1, 1, 0, 1 };
  in.segments = { 0, 1, 1, 2, 2, 3, 3, 0 };
  MeshOptions o;
  o.maxArea = 1e-8;          // about 8e7 vertices without a budget
  o.maxSteinerPoints = 100;
  largestAllocation = 0;
  const MeshOutput out = generateMesh(in, o);
  EXPECT_FALSE(out.stats.converged);
  EXPECT_LT(largestAllocation.load(), std::size_t{ 1 } << 20) << "a 100-point budget reserved "
                                                              << largestAllocation.load() << " bytes at once";
}

} // namespace
