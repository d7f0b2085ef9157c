// BadTriangleQueue.h — the order in which triangles awaiting a split are served.
//
// Skinny triangles come before oversized ones, and among skinny triangles
// the one with the shortest shortest edge comes first: refinement works from
// the finest features outward, so each split is placed next to a
// neighbourhood that is already graded. Serving the skinniest first instead
// (the paper's "worst first") lets the off-centers and circumcenters of long
// slivers land before the small features around them have settled; measured
// with off-centers at 33 degrees, smallest-first makes 18 665 triangles on
// Data/lake-like.poly against 53 268 worst-first (Triangle: 17 458), and 626
// against 12 097 on the nested squares with d = 10^6 (Triangle: 1 987).
// Oversized triangles are served largest excess first.
//
// A binary heap over millions of entries spends its time in cache misses, and
// the order is needed only up to a fine quantisation of the key, so entries go
// into buckets: skinny triangles by log2 of their shortest edge squared, 16 per
// doubling, oversized ones by log2 of their size excess, 8 per doubling. The
// highest non-empty bucket is served first, last in first out within a
// bucket: a triangle whose split gave way to subsegment splits is pushed back
// and comes straight back once they are done, and the newest triangles are
// the ones still in cache. Push and pop are O(1) amortised; the order is
// deterministic.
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
  // Shortest edges squared from 2^-100 to 2^12 in the engine's scaled units
  // (coordinates below 1; the resolution limit keeps edges above 2^-46).
  static constexpr int kSkinnyBuckets = 16 * 112;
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

  // A skinny triangle with shortest edge squared `shortestSquared`: the
  // shorter, the higher the bucket.
  static int skinnyBucketByShortestEdge(double shortestSquared)
  {
    const double scaled = shortestSquared * 0x1p100;
    const int k = scaled >= 1.0 ? int(16.0 * roughLog2(scaled)) : 0;
    const int fromTop = k >= kSkinnyBuckets ? kSkinnyBuckets - 1 : k;
    return kBuckets - 1 - fromTop;
  }
  // Worst first: a skinny triangle `excess` > 1 times over the allowed
  // (circumradius / shortest edge)^2, 16 buckets per doubling. The better
  // order for circumcenters alone (SteinerPlacement::Circumcenter: 61 397
  // triangles on lake-like at 33 degrees against 70 917 shortest-first).
  static int skinnyBucketByExcess(double excess)
  {
    const int k = kSizeBuckets + int(16.0 * roughLog2(excess));
    return k < kSizeBuckets ? kSizeBuckets : (k >= kBuckets ? kBuckets - 1 : k);
  }
  // An oversized triangle, excess > 1 times over its area or edge bound.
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
