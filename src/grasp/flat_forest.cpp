#include "mog/grasp/flat_forest.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <type_traits>
#include <utility>

// x86-64 with GCC or Clang: sums() uses AVX2 where the processor has it (processor_simd).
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

// Complete trees of depth D (1 <= D <= kMaxAvx2Depth) for 8 B feature vectors at once:
// B blocks of 8, one vector in each lane of AVX2 registers, block b's at xt + b *
// kAvx2Block, feature by feature (8 floats per feature). Every split of a tree is
// compared in all lanes (the trees are shallow: 2^D - 1 compares instead of D dependent
// steps; the blocks share each split's loads), then each lane's path picked out of those
// comparisons level by level: at level l, the 2^l comparisons of the level narrowed down
// by the lane's decisions at levels 0 ... l-1, with blends. A lane goes yes where
// x < threshold (ordered: NaN goes no, as in the walk), reaches the leaf the walk reaches
// and adds it as a double in tree order, so every sum is the walk's, bit for bit.
constexpr std::size_t kAvx2Block = 8 * kMaxAvx2Features;
// blocks of 8 vectors that go through each tree together.
constexpr std::size_t kAvx2Blocks = 2;  // 3 is no faster: more registers spill

template <std::size_t B>
struct Lanes {
  __m256 v[B];
};

#define MOG_AVX2_INLINE __attribute__((target("avx2"), always_inline)) inline
#define MOG_AVX2_LAMBDA __attribute__((target("avx2"), always_inline))

// the lanes that go yes at `split`, in each block.
template <std::size_t B>
MOG_AVX2_INLINE Lanes<B> goes_yes(const auto& split, const float* xt) {
  const __m256 threshold = _mm256_set1_ps(split.threshold);
  Lanes<B> r;
  for (std::size_t b = 0; b < B; ++b) {
    // threshold > x, ordered: x < threshold, false for NaN (the order lets x be a memory operand).
    r.v[b] = _mm256_cmp_ps(threshold, _mm256_load_ps(xt + b * kAvx2Block + split.lanes), _CMP_GT_OQ);
  }
  return r;
}

// of the 2^H slots from `first` at level L (each lane reaches one of them by its decisions
// went[L-H] ... went[L-1]), the one each lane reaches, in `from` (yes or the leaf values):
// the slots' halves are where went[L-H] goes yes and no. Depth first, so that few
// registers are live.
template <std::size_t H, std::size_t L, std::size_t B>
MOG_AVX2_INLINE Lanes<B> narrow(const auto& from, std::size_t first, const Lanes<B>* went) {
  if constexpr (H == 0) {
    return from(first);
  } else {
    const Lanes<B> yes = narrow<H - 1, L>(from, first, went);
    const Lanes<B> no = narrow<H - 1, L>(from, first + (std::size_t{1} << (H - 1)), went);
    Lanes<B> r;
    for (std::size_t b = 0; b < B; ++b) r.v[b] = _mm256_blendv_ps(no.v[b], yes.v[b], went[L - H].v[b]);
    return r;
  }
}

// went[l] for l = 1 ... D-1: the comparison at the slot of level l each lane reaches.
template <std::size_t D, std::size_t B, std::size_t... L>
MOG_AVX2_INLINE void decide(const auto* splits, const float* xt, [[maybe_unused]] Lanes<B>* went,
                            std::index_sequence<L...>) {
  [[maybe_unused]] const auto compare = [&](std::size_t slot) MOG_AVX2_LAMBDA { return goes_yes<B>(splits[slot], xt); };
  ((went[L + 1] = narrow<L + 1, L + 1>(compare, (std::size_t{2} << L) - 1, went)), ...);
}

template <int D, std::size_t B>
MOG_AVX2_INLINE void complete_sums_avx2(const auto* splits, const float* leaves, std::size_t trees, const float* xt,
                                        double* sums) {
  constexpr auto kDepth = static_cast<std::size_t>(D);
  constexpr std::size_t kSplits = (std::size_t{1} << kDepth) - 1;
  constexpr std::size_t kLeaves = kSplits + 1;
  // leaves in groups of 8, looked up by a leaf index's low 3 bits (vpermps); the group by
  // the decisions at levels 0 ... kGroupLevels-1.
  constexpr std::size_t kGroupLevels = kDepth > 3 ? kDepth - 3 : 0;
  __m256d sum[2 * B];
  for (std::size_t b = 0; b < 2 * B; ++b) sum[b] = _mm256_loadu_pd(sums + 4 * b);
  for (std::size_t k = 0; k < trees; ++k) {
    Lanes<B> went[kDepth];  // the lane's decision at each level (all ones: yes)
    went[0] = goes_yes<B>(splits[0], xt);
    decide<kDepth>(splits, xt, went, std::make_index_sequence<kDepth - 1>{});
    // the leaf index: bit D-1-l is 1 where the lane went no at level l.
    Lanes<B> index;
    for (std::size_t b = 0; b < B; ++b) {
      __m256i i = _mm256_setzero_si256();
      for (std::size_t l = 0; l < kDepth; ++l) {
        const __m256i bit = _mm256_set1_epi32(1 << (kDepth - 1 - l));
        i = _mm256_or_si256(i, _mm256_andnot_si256(_mm256_castps_si256(went[l].v[b]), bit));
      }
      index.v[b] = _mm256_castsi256_ps(i);
    }
    const auto group = [&](std::size_t g) MOG_AVX2_LAMBDA {
      __m256 table;
      if constexpr (kLeaves >= 8) {
        table = _mm256_loadu_ps(leaves + 8 * g);
      } else {
        std::array<float, 8> padded{};
        std::copy(leaves, leaves + kLeaves, padded.begin());
        table = _mm256_loadu_ps(padded.data());
      }
      Lanes<B> r;
      for (std::size_t b = 0; b < B; ++b) r.v[b] = _mm256_permutevar8x32_ps(table, _mm256_castps_si256(index.v[b]));
      return r;
    };
    const Lanes<B> leaf = narrow<kGroupLevels, kGroupLevels>(group, 0, went);
    for (std::size_t b = 0; b < B; ++b) {
      sum[2 * b] = _mm256_add_pd(sum[2 * b], _mm256_cvtps_pd(_mm256_castps256_ps128(leaf.v[b])));
      sum[2 * b + 1] = _mm256_add_pd(sum[2 * b + 1], _mm256_cvtps_pd(_mm256_extractf128_ps(leaf.v[b], 1)));
    }
    splits += kSplits;
    leaves += kLeaves;
  }
  for (std::size_t b = 0; b < 2 * B; ++b) _mm256_storeu_pd(sums + 4 * b, sum[b]);
}

// complete_sums_avx2 compiled for AVX2, and for AVX2 with AVX-512VL: the same
// instructions, with 32 vector registers instead of 16 (the sums and constants no
// longer spill to the stack).
struct Avx2 {
  template <int D, std::size_t B>
  __attribute__((target("avx2"), noinline)) static void run(const auto* splits, const float* leaves, std::size_t trees,
                                                            const float* xt, double* sums) {
    complete_sums_avx2<D, B>(splits, leaves, trees, xt, sums);
  }
};
struct Avx512vl {
  template <int D, std::size_t B>
  __attribute__((target("avx2,avx512f,avx512vl"), noinline)) static void run(const auto* splits, const float* leaves,
                                                                             std::size_t trees, const float* xt,
                                                                             double* sums) {
    complete_sums_avx2<D, B>(splits, leaves, trees, xt, sums);
  }
};

// the best of them the processor runs.
ForestSimd processor_simd() {
  static const ForestSimd best = __builtin_cpu_supports("avx512f") != 0 && __builtin_cpu_supports("avx512vl") != 0
                                     ? ForestSimd::avx512vl
                                 : __builtin_cpu_supports("avx2") != 0 ? ForestSimd::avx2
                                                                       : ForestSimd::portable;
  return best;
}
#else
ForestSimd processor_simd() { return ForestSimd::portable; }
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
  const ForestSimd simd = simd_;
  if (depth_ >= 1 && depth_ <= kMaxAvx2Depth && features_ <= kMaxAvx2Features && simd != ForestSimd::portable) {
    // up to kAvx2Blocks blocks of 8 vectors at a time, sharing each split's loads; a last,
    // partial block repeats the last vector.
    alignas(32) std::array<float, kAvx2Blocks * kAvx2Block> xt;
    for (std::size_t first = 0; first < out.size();) {
      const std::size_t blocks = std::min(kAvx2Blocks, (out.size() - first + 7) / 8);
      for (std::size_t j = 0; j < 8 * blocks; ++j) {
        const float* v = x.data() + std::min(first + j, out.size() - 1) * stride;
        for (std::size_t f = 0; f < features_; ++f) xt[(j / 8) * kAvx2Block + 8 * f + j % 8] = v[f];
      }
      std::array<double, 8 * kAvx2Blocks> block_sums;
      block_sums.fill(start);
      with_depth(depth_, Avx2Depths{}, [&](auto depth) {
        constexpr int kD = decltype(depth)::value;
        const auto run = [&](auto b) {
          constexpr std::size_t kB = decltype(b)::value;
          if (simd == ForestSimd::avx512vl) {
            Avx512vl::run<kD, kB>(splits_.data(), leaves_.data(), trees_, xt.data(), block_sums.data());
          } else {
            Avx2::run<kD, kB>(splits_.data(), leaves_.data(), trees_, xt.data(), block_sums.data());
          }
        };
        static_assert(kAvx2Blocks == 2);
        if (blocks == 2) {
          run(std::integral_constant<std::size_t, 2>{});
        } else {
          run(std::integral_constant<std::size_t, 1>{});
        }
      });
      for (std::size_t j = 0; j < 8 * blocks && first + j < out.size(); ++j) out[first + j] = block_sums[j];
      first += 8 * blocks;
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

ForestSimd processor_forest_simd() { return processor_simd(); }

}  // namespace mog::grasp
