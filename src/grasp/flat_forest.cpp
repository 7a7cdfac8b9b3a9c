#include "mog/grasp/flat_forest.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <type_traits>
#include <utility>

// x86-64 with GCC or Clang: sums() uses AVX2 where the processor has it (have_avx2).
#if defined(__x86_64__) && defined(__GNUC__)
#define MOG_FOREST_AVX2 1
#include <immintrin.h>
#else
#define MOG_FOREST_AVX2 0
#endif

namespace mog::grasp {

namespace {

// splits on the longest path from each node to a leaf; children come after their split,
// so one pass from the end sees them first.
int tree_depth(const std::vector<TreeNode>& t) {
  std::vector<int> below(t.size(), 0);
  for (std::size_t i = t.size(); i-- > 0;) {
    const TreeNode& n = t[i];
    if (n.feature == -1) continue;
    assert(n.yes > static_cast<std::int32_t>(i) && n.no > static_cast<std::int32_t>(i));
    assert(static_cast<std::size_t>(n.yes) < t.size() && static_cast<std::size_t>(n.no) < t.size());
    below[i] = 1 + std::max(below[static_cast<std::size_t>(n.yes)], below[static_cast<std::size_t>(n.no)]);
  }
  return below.front();
}

// D steps down each complete tree of depth D for B feature vectors at once, level by
// level, so that the B walks' steps, which do not wait on each other, come side by side:
// from slot i, yes to 2i + 1, no to 2i + 2 (also when the feature is NaN, as in the
// linked walk); then sums[j] += the leaf reached by x[j].
template <int D, std::size_t B>
void complete_sums(const auto* splits, const float* leaves, std::size_t trees, const std::array<const float*, B>& x,
                   std::array<double, B>& sums) {
  constexpr std::size_t kSplits = (std::size_t{1} << D) - 1;
  for (std::size_t k = 0; k < trees; ++k) {
    std::array<std::size_t, B> i{};
    for (int level = 0; level < D; ++level) {
#pragma GCC unroll 16
      for (std::size_t j = 0; j < B; ++j) {
        const bool no = !(x[j][splits[i[j]].feature] < splits[i[j]].threshold);
        i[j] = 2 * i[j] + 1 + static_cast<std::size_t>(no);
      }
    }
#pragma GCC unroll 16
    for (std::size_t j = 0; j < B; ++j) sums[j] += static_cast<double>(leaves[i[j] - kSplits]);
    splits += kSplits;
    leaves += kSplits + 1;
  }
}

// f(std::integral_constant<int, depth>{}) for the depth among D...
template <int... D>
void with_depth(int depth, std::integer_sequence<int, D...>, const auto& f) {
  (void)((depth == D && (f(std::integral_constant<int, D>{}), true)) || ...);
}

using CompleteDepths = std::make_integer_sequence<int, kMaxCompleteDepth + 1>;

#if MOG_FOREST_AVX2
// the AVX2 walk's limits: deeper trees compare too many splits they do not reach, and
// more features than this take the portable walk (the built-in model: depth 4, 14).
constexpr int kMaxAvx2Depth = 5;
constexpr std::size_t kMaxAvx2Features = 32;
using Avx2Depths = std::integer_sequence<int, 1, 2, 3, 4, 5>;

// Complete trees of depth D (1 <= D <= kMaxAvx2Depth) for 8 feature vectors at once, one
// in each lane of AVX2 registers, `xt` holding them feature by feature (8 floats per
// feature). Every split of a tree is compared in all lanes (the trees are shallow: 2^D - 1
// compares instead of D dependent steps), then each lane's path picked out of those
// comparisons level by level: at level l, the 2^l comparisons of the level narrowed down
// by the lane's earlier decisions (the deepest first), with blends. A lane goes yes where
// x < threshold (ordered: NaN goes no, as in the walk), reaches the leaf the walk reaches
// and adds it as a double in tree order, so every sum is the walk's, bit for bit.
template <int D>
__attribute__((target("avx2"))) void complete_sums_avx2(const auto* splits, const float* leaves, std::size_t trees,
                                                        const float* xt, std::array<double, 8>& sums) {
  constexpr std::size_t kSplits = (std::size_t{1} << D) - 1;
  constexpr std::size_t kLeaves = kSplits + 1;
  constexpr auto kDepth = static_cast<std::size_t>(D);
  __m256d lo = _mm256_loadu_pd(sums.data());
  __m256d hi = _mm256_loadu_pd(sums.data() + 4);
  for (std::size_t k = 0; k < trees; ++k) {
    __m256 yes[kSplits];  // all ones in the lanes that go yes at the split
#pragma GCC unroll 32
    for (std::size_t s = 0; s < kSplits; ++s) {
      // threshold > x, ordered: x < threshold, false for NaN (the order lets x be a memory operand).
      yes[s] = _mm256_cmp_ps(_mm256_set1_ps(splits[s].threshold), _mm256_load_ps(xt + splits[s].lanes), _CMP_GT_OQ);
    }
    // went[l]: the lane's decision at level l (all ones: yes).
    __m256 went[kDepth];
    went[0] = yes[0];
#pragma GCC unroll 8
    for (std::size_t l = 1; l < kDepth; ++l) {
      // the level's comparisons, slots 2^l - 1 ... 2^(l+1) - 2, narrowed by levels l-1 ... 0:
      // of each pair (a yes child, then its no sibling) the one the decision picks.
      __m256 level[kLeaves / 2];
      const std::size_t first = (std::size_t{1} << l) - 1;
      std::size_t n = std::size_t{1} << l;
#pragma GCC unroll 16
      for (std::size_t i = 0; i < n; ++i) level[i] = yes[first + i];
#pragma GCC unroll 8
      for (std::size_t u = 1; u <= l; ++u) {
        const std::size_t up = l - u;
        n /= 2;
#pragma GCC unroll 16
        for (std::size_t i = 0; i < n; ++i) level[i] = _mm256_blendv_ps(level[2 * i + 1], level[2 * i], went[up]);
      }
      went[l] = level[0];
    }
    // the leaf: its index's bit D-1-l is 1 where the lane went no at level l. Leaves in
    // groups of 8 looked up by the low 3 bits (vpermps), the group picked by the others.
    __m256i index = _mm256_setzero_si256();
#pragma GCC unroll 8
    for (std::size_t l = 0; l < kDepth; ++l) {
      const __m256i bit = _mm256_set1_epi32(1 << (D - 1 - static_cast<int>(l)));
      index = _mm256_or_si256(index, _mm256_andnot_si256(_mm256_castps_si256(went[l]), bit));
    }
    constexpr std::size_t kGroups = (kLeaves + 7) / 8;
    __m256 group[kGroups];
#pragma GCC unroll 8
    for (std::size_t g = 0; g < kGroups; ++g) {
      __m256 table;
      if constexpr (kLeaves >= 8) {
        table = _mm256_loadu_ps(leaves + 8 * g);
      } else {
        std::array<float, 8> padded{};
        std::copy(leaves, leaves + kLeaves, padded.begin());
        table = _mm256_loadu_ps(padded.data());
      }
      group[g] = _mm256_permutevar8x32_ps(table, index);
    }
    std::size_t n = kGroups;
    constexpr std::size_t kGroupLevels = kDepth > 3 ? kDepth - 3 : 0;  // the levels that pick the group
#pragma GCC unroll 8
    for (std::size_t u = 1; u <= kGroupLevels; ++u) {
      const std::size_t l = kGroupLevels - u;
      n /= 2;
#pragma GCC unroll 8
      for (std::size_t i = 0; i < n; ++i) group[i] = _mm256_blendv_ps(group[2 * i + 1], group[2 * i], went[l]);
    }
    lo = _mm256_add_pd(lo, _mm256_cvtps_pd(_mm256_castps256_ps128(group[0])));
    hi = _mm256_add_pd(hi, _mm256_cvtps_pd(_mm256_extractf128_ps(group[0], 1)));
    splits += kSplits;
    leaves += kLeaves;
  }
  _mm256_storeu_pd(sums.data(), lo);
  _mm256_storeu_pd(sums.data() + 4, hi);
}

// whether complete_sums_avx2 runs here: the processor has AVX2.
bool have_avx2() {
  static const bool have = __builtin_cpu_supports("avx2") != 0;
  return have;
}
#endif

// feature vectors walked together by sums(): enough to keep the core busy, few enough
// for their sums to stay in registers.
constexpr std::size_t kBlock = 8;

}  // namespace

FlatForest::FlatForest(std::span<const std::vector<TreeNode>> trees) : trees_(trees.size()) {
  for (const std::vector<TreeNode>& t : trees) {
    assert(!t.empty());
    depth_ = std::max(depth_, tree_depth(t));
    for (const TreeNode& n : t) features_ = std::max(features_, static_cast<std::size_t>(n.feature + 1));
  }
  complete_ = depth_ <= kMaxCompleteDepth;
  if (complete_) {
    const std::size_t n_splits = (std::size_t{1} << depth_) - 1;
    splits_.assign(trees_ * n_splits, Split{0.0f, 0, 0});
    leaves_.assign(trees_ * (n_splits + 1), 0.0f);
    for (std::size_t k = 0; k < trees_; ++k) {
      const std::vector<TreeNode>& t = trees[k];
      Split* splits = splits_.data() + k * n_splits;
      float* leaves = leaves_.data() + k * (n_splits + 1);
      // (slot, node) in breadth-first order; a leaf above depth D stays the node of both
      // children of its slot, under a split that sends both ways to it.
      std::vector<std::int32_t> node_of(2 * n_splits + 1, 0);
      for (std::size_t slot = 0; slot < n_splits; ++slot) {
        const TreeNode& n = t[static_cast<std::size_t>(node_of[slot])];
        if (n.feature == -1) {
          node_of[2 * slot + 1] = node_of[2 * slot + 2] = node_of[slot];
        } else {
          assert(n.feature >= 0 && n.feature < 256);
          splits[slot] = {n.threshold, static_cast<std::uint16_t>(n.feature), static_cast<std::uint16_t>(8 * n.feature)};
          node_of[2 * slot + 1] = n.yes;
          node_of[2 * slot + 2] = n.no;
        }
      }
      for (std::size_t leaf = 0; leaf <= n_splits; ++leaf) {
        leaves[leaf] = t[static_cast<std::size_t>(node_of[n_splits + leaf])].value;
      }
    }
    return;
  }
  for (const std::vector<TreeNode>& t : trees) {
    const auto base = static_cast<std::uint32_t>(linked_.size());
    roots_.push_back(base);
    for (const TreeNode& n : t) {
      if (n.feature == -1) {
        linked_.push_back({n.value, -1, 0, 0});
      } else {
        linked_.push_back({n.threshold, n.feature, base + static_cast<std::uint32_t>(n.yes),
                           base + static_cast<std::uint32_t>(n.no)});
      }
    }
  }
}

double FlatForest::sum(std::span<const float> x, double start) const {
  assert(x.size() >= features_);
  if (complete_) {
    std::array<double, 1> sum{start};
    with_depth(depth_, CompleteDepths{}, [&](auto depth) {
      complete_sums<decltype(depth)::value>(splits_.data(), leaves_.data(), trees_, std::array{x.data()}, sum);
    });
    return sum[0];
  }
  double sum = start;
  for (const std::uint32_t root : roots_) {
    const Linked* n = &linked_[root];
    while (n->feature != -1) {
      n = &linked_[x[static_cast<std::size_t>(n->feature)] < n->threshold ? n->yes : n->no];
    }
    sum += static_cast<double>(n->threshold);
  }
  return sum;
}

void FlatForest::sums(std::span<const float> x, std::size_t stride, double start, std::span<double> out) const {
  assert(stride >= features_ && x.size() >= out.size() * stride);
  if (!complete_) {
    for (std::size_t j = 0; j < out.size(); ++j) out[j] = sum(x.subspan(j * stride, stride), start);
    return;
  }
#if MOG_FOREST_AVX2
  if (depth_ >= 1 && depth_ <= kMaxAvx2Depth && features_ <= kMaxAvx2Features && have_avx2()) {
    for (std::size_t first = 0; first < out.size(); first += kBlock) {
      // the block feature by feature; a last, partial block repeats its last vector.
      alignas(32) std::array<float, 8 * kMaxAvx2Features> xt;
      for (std::size_t j = 0; j < kBlock; ++j) {
        const float* v = x.data() + std::min(first + j, out.size() - 1) * stride;
        for (std::size_t f = 0; f < features_; ++f) xt[8 * f + j] = v[f];
      }
      std::array<double, kBlock> block_sums;
      block_sums.fill(start);
      with_depth(depth_, Avx2Depths{}, [&](auto depth) {
        complete_sums_avx2<decltype(depth)::value>(splits_.data(), leaves_.data(), trees_, xt.data(), block_sums);
      });
      for (std::size_t j = 0; j < kBlock && first + j < out.size(); ++j) out[first + j] = block_sums[j];
    }
    return;
  }
#endif
  for (std::size_t first = 0; first < out.size(); first += kBlock) {
    // a last, partial block repeats its last vector.
    std::array<const float*, kBlock> block{};
    for (std::size_t j = 0; j < kBlock; ++j) block[j] = x.data() + std::min(first + j, out.size() - 1) * stride;
    std::array<double, kBlock> block_sums;
    block_sums.fill(start);
    with_depth(depth_, CompleteDepths{}, [&](auto depth) {
      complete_sums<decltype(depth)::value>(splits_.data(), leaves_.data(), trees_, block, block_sums);
    });
    for (std::size_t j = 0; j < kBlock && first + j < out.size(); ++j) out[first + j] = block_sums[j];
  }
}

}  // namespace mog::grasp
