// BadTriangleQueue.h — worst-first order for triangles awaiting a split.
//
// A binary heap over millions of entries spends its time in cache misses. The
// refinement needs "worst first" only up to a fine quantisation of the key, so
// entries go into buckets by key — skinny triangles by log2 of their
// (circumradius / shortest edge)^2 excess, 32 buckets per doubling, above all
// oversized ones, bucketed by log2 of their size excess, 8 per doubling — and
// the highest non-empty bucket is served first, last in first out within a
// bucket. LIFO matters: a triangle whose split gave way to subsegment splits
// is pushed back and comes straight back once they are done (first in first
// out let other triangles of its rank go first, placing their circumcenters
// before the neighbourhood settled: 1.5x the triangles on the nested squares
// at 33 degrees), and the newest triangles are the ones still in cache.
// Push and pop are O(1); the order is deterministic.
#pragma once

#include <cmath>
#include <cstring>
#include <cstdint>
#include <vector>

namespace ruppert
{

struct BadTriangle
{
  std::uint32_t triangle;
  std::uint32_t a, b, c;   // corners when queued, to recognise a reused slot
  std::uint32_t deferrals; // times its split gave way to subsegment splits
};

class BadTriangleQueue
{
public:
  static constexpr int kSizeBuckets = 64;
  static constexpr int kSkinnyBuckets = 448;
  static constexpr int kBuckets = kSizeBuckets + kSkinnyBuckets;

  BadTriangleQueue()
    : buckets_(kBuckets)
  {
  }

  // log2(x) for x >= 1, to within 0.09, monotone: the exponent plus the
  // mantissa's fraction read straight from the bits (no libm call).
  static double roughLog2(double x)
  {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    const int exponent = int((bits >> 52) & 0x7ff) - 1023;
    const double fraction = double(bits & ((std::uint64_t(1) << 52) - 1)) * 0x1p-52;
    return exponent + fraction;
  }

  // excess > 1: how far the triangle is over its bound (ratio / allowed ratio).
  static int skinnyBucket(double excess)
  {
    const int k = kSizeBuckets + int(32.0 * roughLog2(excess));
    return k < kSizeBuckets ? kSizeBuckets : (k >= kBuckets ? kBuckets - 1 : k);
  }
  static int sizeBucket(double excess)
  {
    const int k = int(8.0 * roughLog2(excess));
    return k < 0 ? 0 : (k >= kSizeBuckets ? kSizeBuckets - 1 : k);
  }

  void push(int bucket, const BadTriangle& t)
  {
    buckets_[bucket].push_back(t);
    ++size_;
    if (bucket > top_)
    {
      top_ = bucket;
    }
  }

  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }

  // Remove and return the newest entry of the highest non-empty bucket,
  // reporting its bucket (to push it back at the same rank).
  BadTriangle pop(int& bucket)
  {
    while (buckets_[top_].empty())
    {
      --top_;
    }
    bucket = top_;
    --size_;
    const BadTriangle t = buckets_[top_].back();
    buckets_[top_].pop_back();
    return t;
  }

private:
  std::vector<std::vector<BadTriangle>> buckets_;
  std::size_t size_ = 0;
  int top_ = 0;
};

} // namespace ruppert
