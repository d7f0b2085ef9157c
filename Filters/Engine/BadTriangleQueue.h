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
// the ones still in cache. Push and pop are O(1) amortised (the highest
// non-empty bucket comes from two levels of bits); the order is
// deterministic.
//
// Locality: served strictly largest excess first, the last few size levels
// would each be a sweep over the whole mesh (at a million triangles, tens of
// sweeps over ~75 MB: most of the run waiting for memory). So size buckets
// are also keyed by a tile: the domain is cut into a grid of tiles small
// enough for their triangles to stay in cache, taken in Hilbert order, and
// all of one tile's levels of a band are served, largest first, before the
// next tile's. Two bands of kTiledSizeLevels levels each: size excess below
// 16 on the fine grid, then excess 16 to 256 (16x fewer triangles) on a grid
// 4x coarser each way; the coarse band ranks above the fine one, so it is
// done everywhere before the fine band starts. Skinny triangles stay global,
// above everything. The mesh reaches the same bounds; only the order of the
// size splits is regional.
#pragma once

#include <algorithm>
#include "HilbertCurve.h"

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
  static constexpr int kSizeLevels = 64;      // 8 per doubling of the size excess
  static constexpr int kTiledSizeLevels = 32; // levels per band: 16x in size excess
  // Shortest edges squared from 2^-100 to 2^12 in the engine's scaled units
  // (coordinates below 1; the resolution limit keeps edges above 2^-46).
  static constexpr int kSkinnyLevels = 16 * 112;

  // tileGridOrder k: the fine band's grid is 2^k x 2^k tiles, the coarse
  // band's 2^(k-2) x 2^(k-2) (k = 0: one tile, the plain largest-first order).
  explicit BadTriangleQueue(int tileGridOrder = 0)
    : tileGridOrder_(tileGridOrder)
    , coarseGridOrder_(tileGridOrder > 2 ? tileGridOrder - 2 : 0)
    , fineTiles_(1 << (2 * tileGridOrder_))
    , coarseTiles_(1 << (2 * coarseGridOrder_))
    , firstSkinny_((fineTiles_ + coarseTiles_) * kTiledSizeLevels)
    , headOf_(std::size_t(firstSkinny_) + kSkinnyLevels, kNoNode)
    , nonEmpty_((headOf_.size() + 63) / 64, 0)
    , nonEmptyWords_((nonEmpty_.size() + 63) / 64, 0)
  {
    pool_.reserve(64); // a small mesh's whole queue in one allocation
  }

  int tileGridOrder() const { return tileGridOrder_; }
  bool isSkinnyBucket(int bucket) const { return bucket >= firstSkinny_; }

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

  // Skinny buckets rank above every size bucket.
  // A skinny triangle with shortest edge squared `shortestSquared`: the
  // shorter, the higher the bucket.
  int skinnyBucketByShortestEdge(double shortestSquared) const
  {
    const double scaled = shortestSquared * 0x1p100;
    const int k = scaled >= 1.0 ? int(16.0 * roughLog2(scaled)) : 0;
    const int fromTop = k >= kSkinnyLevels ? kSkinnyLevels - 1 : k;
    return firstSkinny_ + kSkinnyLevels - 1 - fromTop;
  }
  // Worst first: a skinny triangle `excess` > 1 times over the allowed
  // (circumradius / shortest edge)^2, 16 buckets per doubling. The better
  // order for circumcenters alone (SteinerPlacement::Circumcenter: 61 397
  // triangles on lake-like at 33 degrees against 70 917 shortest-first).
  int skinnyBucketByExcess(double excess) const
  {
    const int k = int(16.0 * roughLog2(excess));
    return firstSkinny_ + (k < 0 ? 0 : (k >= kSkinnyLevels ? kSkinnyLevels - 1 : k));
  }
  // An oversized triangle, excess > 1 times over its area or edge bound;
  // (x, y): its cell of the fine grid (each below 2^tileGridOrder). In each
  // band the first tile in Hilbert order ranks highest.
  int sizeBucket(double excess, std::uint32_t x, std::uint32_t y) const
  {
    int k = int(8.0 * roughLog2(excess));
    k = k < 0 ? 0 : (k >= kSizeLevels ? kSizeLevels - 1 : k);
    if (k < kTiledSizeLevels)
    {
      const int tile = int(hilbertIndex(x, y, tileGridOrder_));
      return (fineTiles_ - 1 - tile) * kTiledSizeLevels + k;
    }
    const int shift = tileGridOrder_ - coarseGridOrder_;
    const int tile = int(hilbertIndex(x >> shift, y >> shift, coarseGridOrder_));
    return (fineTiles_ + coarseTiles_ - 1 - tile) * kTiledSizeLevels + (k - kTiledSizeLevels);
  }

  void push(int bucket, const BadTriangle& t)
  {
    // The entry goes into a node of the one pool (a freed node first), at
    // the head of its bucket's chain: no allocation per bucket.
    std::uint32_t& head = headOf_[bucket];
    if (head == kNoNode)
    {
      const std::size_t word = std::size_t(bucket) / 64;
      nonEmpty_[word] |= std::uint64_t(1) << (bucket % 64);
      nonEmptyWords_[word / 64] |= std::uint64_t(1) << (word % 64);
      topSummary_ = std::max(topSummary_, word / 64);
    }
    std::uint32_t node = freeNode_;
    if (node != kNoNode)
    {
      freeNode_ = pool_[node].next;
    }
    else
    {
      node = std::uint32_t(pool_.size());
      pool_.emplace_back();
    }
    pool_[node].entry = t;
    pool_[node].next = head;
    head = node;
    ++size_;
  }

  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }

  // Remove and return the newest entry of the highest non-empty bucket,
  // reporting its bucket (to push it back at the same rank). Not empty().
  BadTriangle pop(int& bucket)
  {
    // The highest non-empty bucket from two levels of bits (one per bucket,
    // one per 64 buckets): a skinny triangle ranks tens of thousands of
    // buckets above the tile being refined, and stepping down through the
    // empty ones after each was half the run at 33 degrees and 10 M.
    while (nonEmptyWords_[topSummary_] == 0)
    {
      --topSummary_;
    }
    const std::size_t word = topSummary_ * 64 + highestBit(nonEmptyWords_[topSummary_]);
    bucket = int(word * 64 + highestBit(nonEmpty_[word]));
    --size_;
    std::uint32_t& head = headOf_[bucket];
    const std::uint32_t node = head;
    const BadTriangle t = pool_[node].entry;
    head = pool_[node].next;
    pool_[node].next = freeNode_;
    freeNode_ = node;
    if (head == kNoNode)
    {
      nonEmpty_[word] &= ~(std::uint64_t(1) << (bucket % 64));
      if (nonEmpty_[word] == 0)
      {
        nonEmptyWords_[word / 64] &= ~(std::uint64_t(1) << (word % 64));
      }
    }
    return t;
  }

private:
  static std::size_t highestBit(std::uint64_t bits) // bits != 0
  {
#if defined(__GNUC__) || defined(__clang__)
    return 63 - std::size_t(__builtin_clzll(bits));
#else
    std::size_t i = 63;
    while (!(bits >> i))
    {
      --i;
    }
    return i;
#endif
  }

  int tileGridOrder_;
  int coarseGridOrder_;
  int fineTiles_;
  int coarseTiles_;
  int firstSkinny_; // buckets below are size buckets
  // A bucket's entries are a chain of nodes of one pool, newest first
  // (headOf_[bucket], kNoNode when empty); popped nodes are reused, so the
  // pool holds at most the queue's largest size. One vector per bucket (they
  // were, made at a bucket's first push) cost a small mesh ~75 allocations
  // per run, and thousands of tile buckets that fill up and drain once each
  // kept their high-water capacity.
  struct Node
  {
    BadTriangle entry;
    std::uint32_t next;
  };
  static constexpr std::uint32_t kNoNode = 0xffffffffu;
  std::vector<std::uint32_t> headOf_;
  std::vector<Node> pool_;
  std::uint32_t freeNode_ = kNoNode;
  std::vector<std::uint64_t> nonEmpty_;      // bit b % 64 of word b / 64: bucket b has entries
  std::vector<std::uint64_t> nonEmptyWords_; // bit w % 64 of word w / 64: nonEmpty_[w] != 0
  std::size_t topSummary_ = 0;               // no nonEmptyWords_ word above this is non-zero
  std::size_t size_ = 0;
};

} // namespace ruppert
