#include "mog/grasp/flat_forest.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <type_traits>
#include <utility>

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
    splits_.assign(trees_ * n_splits, Split{0.0f, 0});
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
          splits[slot] = {n.threshold, static_cast<std::uint32_t>(n.feature)};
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
