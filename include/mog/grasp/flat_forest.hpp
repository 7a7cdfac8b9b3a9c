#pragma once
// Regression trees laid out for evaluation: each tree a complete binary tree in one
// contiguous array, walked without branches (docs/design.md, "Ranking", cost). The
// success model (success_model.hpp) evaluates its trees with it.

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

namespace mog::grasp {

/// The vector instructions FlatForest::sums() uses for complete trees of depth 1-5:
/// none (the portable walk), AVX2, or AVX2 with AVX-512VL's 32 registers.
enum class ForestSimd : std::uint8_t { portable, avx2, avx512vl };

/// The best this processor runs (x86-64, GCC or Clang): what a FlatForest's sums() uses
/// unless limited.
ForestSimd processor_forest_simd();

/// One tree node: a split (feature >= 0) or a leaf (feature == -1).
struct TreeNode {
  std::int32_t feature = -1;  ///< feature index; -1 for a leaf
  float threshold = 0.0f;     ///< go to `yes` when float(feature value) < threshold
  std::int32_t yes = -1;      ///< node indices within the tree
  std::int32_t no = -1;
  float value = 0.0f;         ///< a leaf's contribution to the sum
};

/// Trees deeper than this (splits on the longest path from the root) are not made
/// complete (2^depth leaves each); FlatForest keeps them as linked nodes instead.
inline constexpr int kMaxCompleteDepth = 8;

/// The trees of a sum of regression trees, flattened. When no tree is deeper than
/// kMaxCompleteDepth, every tree becomes a complete tree of the deepest one's depth D:
/// breadth-first, node i's children at 2i + 1 (yes) and 2i + 2 (no), a leaf above depth D
/// repeated down to it under splits whose both sides are the same; a walk is then D steps
/// of index arithmetic. Otherwise all nodes go into one array with their children's
/// indices. Either way sum() reaches the leaf the linked trees reach, and adds the
/// leaves in tree order, so it is bit-identical to walking the trees. Copyable value
/// type; read-only use is thread-safe.
class FlatForest {
 public:
  FlatForest() = default;
  /// `trees`: each a tree's nodes, the root first; each non-empty, every split's feature in [0, 256) and children after the
  /// split within its tree (as SuccessModel validates; asserted).
  explicit FlatForest(std::span<const std::vector<TreeNode>> trees);

  /// `start` plus each tree's leaf for the features `x` (indexed by a split's feature;
  /// at least as many as the largest one read), in tree order, each leaf added as a double.
  [[nodiscard]] double sum(std::span<const float> x, double start) const;
  /// sum(vector j, start) into out[j] for out.size() feature vectors, `x` holding them one
  /// after the other (`stride` floats each); bit-identical to sum(), faster per vector
  /// (the walks of several vectors overlap). On x86-64 processors with AVX2 (forest_simd),
  /// complete trees of depth 1-5 on at most 32 features are evaluated for 8 vectors at
  /// once in vector registers, 16 at a time: every split compared, each vector's path then
  /// picked out by blends.
  void sums(std::span<const float> x, std::size_t stride, double start, std::span<double> out) const;

  /// What sums() uses: processor_forest_simd() at most `limit` (to compare the paths, as
  /// the tests do; all give the same sums, bit for bit).
  void limit_simd(ForestSimd limit) { simd_ = std::min(processor_forest_simd(), limit); }
  [[nodiscard]] ForestSimd simd() const { return simd_; }

  /// Splits on the longest root-to-leaf path of any tree (0: every tree is a leaf).
  [[nodiscard]] int depth() const { return depth_; }
  /// Whether the trees are complete ones (depth() <= kMaxCompleteDepth).
  [[nodiscard]] bool complete() const { return complete_; }

 private:
  struct Split {
    float threshold;
    std::uint16_t feature;
    std::uint16_t lanes;  // 8 * feature: where the AVX2 walk finds the feature's 8 values
  };
  struct Linked {
    float threshold;
    std::int32_t feature;  // -1: a leaf, whose value is in `threshold`
    std::uint32_t yes;     // indices into linked_
    std::uint32_t no;
  };

  std::size_t trees_ = 0;
  std::size_t features_ = 0;  // 1 + the largest feature a split reads
  ForestSimd simd_ = processor_forest_simd();
  int depth_ = 0;
  bool complete_ = true;
  std::vector<Split> splits_;  // complete: 2^D - 1 per tree, tree after tree
  std::vector<float> leaves_;  // complete: 2^D per tree
  std::vector<Linked> linked_; // otherwise: every tree's nodes, tree after tree
  std::vector<std::uint32_t> roots_;  // otherwise: each tree's root in linked_
};

}  // namespace mog::grasp
