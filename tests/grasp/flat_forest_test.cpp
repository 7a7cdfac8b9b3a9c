#include "mog/grasp/flat_forest.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "mog/grasp/success_model.hpp"
#include "mog/model/rng.hpp"

namespace mog::grasp {
namespace {

using Trees = std::vector<std::vector<TreeNode>>;

// the oracle: each tree walked along its linked nodes, the leaves summed in tree order.
double walk(const Trees& trees, std::span<const float> x, double start) {
  double sum = start;
  for (const std::vector<TreeNode>& t : trees) {
    std::size_t i = 0;
    while (t[i].feature != -1) {
      const TreeNode& n = t[i];
      i = static_cast<std::size_t>(x[static_cast<std::size_t>(n.feature)] < n.threshold ? n.yes : n.no);
    }
    sum += static_cast<double>(t[i].value);
  }
  return sum;
}

// a random tree of at most `depth` splits on any path, on `features` features; leaves
// appear at every level, and some splits send both ways to one node.
std::vector<TreeNode> random_tree(model::Rng& rng, int depth, std::size_t features) {
  std::vector<TreeNode> t;
  const auto grow = [&](const auto& self, int left) -> std::int32_t {
    const auto i = static_cast<std::int32_t>(t.size());
    t.emplace_back();
    if (left == 0 || rng.uniform() < 0.2) {
      t.back().value = static_cast<float>(rng.uniform(-1.0, 1.0));
      return i;
    }
    const auto feature = static_cast<std::int32_t>(rng.below(features));
    const auto threshold = static_cast<float>(rng.uniform(-1.0, 1.0));
    const std::int32_t yes = self(self, left - 1);
    const std::int32_t no = rng.uniform() < 0.1 ? yes : self(self, left - 1);
    t[static_cast<std::size_t>(i)] = {.feature = feature, .threshold = threshold, .yes = yes, .no = no};
    return i;
  };
  grow(grow, depth);
  return t;
}

// feature values that land on, just beside and away from the trees' thresholds, and
// the values without an order (NaN) or at the ends.
std::vector<float> random_features(model::Rng& rng, const Trees& trees, std::size_t features) {
  std::vector<float> thresholds;
  for (const auto& t : trees) {
    for (const TreeNode& n : t) {
      if (n.feature != -1) thresholds.push_back(n.threshold);
    }
  }
  constexpr float kInf = std::numeric_limits<float>::infinity();
  std::vector<float> x(features);
  for (float& v : x) {
    const float near = thresholds.empty() ? 0.0f : thresholds[rng.below(thresholds.size())];
    switch (rng.below(8)) {
      case 0: v = near; break;
      case 1: v = std::nextafter(near, kInf); break;
      case 2: v = std::nextafter(near, -kInf); break;
      case 3: v = std::numeric_limits<float>::quiet_NaN(); break;
      case 4: v = rng.uniform() < 0.5 ? kInf : -kInf; break;
      case 5: v = rng.uniform() < 0.5 ? 0.0f : -0.0f; break;
      default: v = static_cast<float>(rng.uniform(-1.2, 1.2)); break;
    }
  }
  return x;
}

// expect_same_sums with the vector instructions `simd`, at most.
void expect_same_sums_with(const Trees& trees, std::size_t features, std::uint64_t seed, ForestSimd simd) {
  FlatForest forest(trees);
  forest.limit_simd(simd);
  model::Rng rng(seed);
  std::vector<float> run;
  for (int k = 0; k < 2000; ++k) {
    const std::vector<float> x = random_features(rng, trees, features);
    const double start = rng.uniform(-2.0, 2.0);
    ASSERT_EQ(forest.sum(x, start), walk(trees, x, start)) << "vector " << k;
    run.insert(run.end(), x.begin(), x.end());
    const std::size_t count = run.size() / features;
    if (count < 1 + static_cast<std::size_t>(k % 19)) continue;
    std::vector<double> sums(count);
    forest.sums(run, features, start, sums);
    for (std::size_t j = 0; j < count; ++j) {
      ASSERT_EQ(sums[j], walk(trees, std::span(run).subspan(j * features, features), start)) << "run " << k << ", " << j;
    }
    run.clear();
  }
}

// each vector instruction set this processor runs.
std::vector<ForestSimd> each_simd() {
  std::vector<ForestSimd> sets;
  for (const ForestSimd s : {ForestSimd::portable, ForestSimd::avx2, ForestSimd::avx512vl}) {
    if (s <= processor_forest_simd()) sets.push_back(s);
  }
  return sets;
}

// the flattened forest's sum against the walk, bit for bit, on many feature vectors;
// and its sums of runs of 1 to 19 vectors (whole and partial blocks) against the walk,
// with each vector instruction set the processor runs (depths 1-5 take the AVX2 walks
// where there is one, the others the portable one).
void expect_same_sums(const Trees& trees, std::size_t features, std::uint64_t seed) {
  for (const ForestSimd simd : each_simd()) {
    SCOPED_TRACE(static_cast<int>(simd));
    expect_same_sums_with(trees, features, seed, simd);
  }
}

TEST(FlatForest, LimitingTheVectorInstructions) {
  FlatForest forest;
  for (const ForestSimd simd : each_simd()) {
    forest.limit_simd(simd);
    EXPECT_EQ(forest.simd(), simd);
  }
  forest.limit_simd(ForestSimd::avx512vl);
  EXPECT_EQ(forest.simd(), processor_forest_simd());
#if defined(__x86_64__)
  // the processors the tests run on have AVX2: the path the built-in model takes is tested.
  EXPECT_GE(each_simd().size(), 2u) << "no AVX2 on this processor";
#endif
}

TEST(FlatForest, CompleteTreesSumAsTheLinkedOnes) {
  model::Rng rng(11);
  for (int depth = 0; depth <= kMaxCompleteDepth; ++depth) {
    Trees trees;
    for (int k = 0; k < 40; ++k) trees.push_back(random_tree(rng, depth, 5));
    const FlatForest forest(trees);
    EXPECT_TRUE(forest.complete());
    EXPECT_LE(forest.depth(), depth);
    expect_same_sums(trees, 5, 100 + static_cast<std::uint64_t>(depth));
  }
}

TEST(FlatForest, DeeperTreesStayLinkedAndSumAsTheWalk) {
  model::Rng rng(12);
  Trees trees;
  for (int k = 0; k < 20; ++k) trees.push_back(random_tree(rng, kMaxCompleteDepth + 3, 6));
  // and one path of kMaxCompleteDepth + 1 splits, however the draws went: split 2k has
  // the leaf 2k + 1 on its yes side and the next split (after the last, a leaf) on its no side.
  std::vector<TreeNode> chain;
  for (int k = 0; k <= kMaxCompleteDepth; ++k) {
    chain.push_back({.feature = 0, .threshold = static_cast<float>(k), .yes = 2 * k + 1, .no = 2 * k + 2});
    chain.push_back({.value = static_cast<float>(k)});
  }
  chain.back().value = -1.0f;
  chain.push_back({.value = 0.5f});
  trees.push_back(chain);
  const FlatForest forest(trees);
  EXPECT_FALSE(forest.complete());
  EXPECT_GT(forest.depth(), kMaxCompleteDepth);
  expect_same_sums(trees, 6, 200);
}

TEST(FlatForest, DepthIsTheLongestPath) {
  const Trees leaf_only{{TreeNode{.value = 1.0f}}};
  EXPECT_EQ(FlatForest(leaf_only).depth(), 0);
  EXPECT_EQ(FlatForest(leaf_only).sum(std::vector<float>{}, 0.5), 1.5);
  // root -> (leaf, split -> (leaf, leaf)): depth 2.
  const Trees lopsided{{{.feature = 1, .threshold = 0.0f, .yes = 1, .no = 2},
                        {.value = -1.0f},
                        {.feature = 0, .threshold = 0.5f, .yes = 3, .no = 4},
                        {.value = 2.0f},
                        {.value = 3.0f}}};
  const FlatForest f(lopsided);
  EXPECT_EQ(f.depth(), 2);
  EXPECT_EQ(f.sum(std::vector<float>{0.0f, -1.0f}, 0.0), -1.0);
  EXPECT_EQ(f.sum(std::vector<float>{0.0f, 1.0f}, 0.0), 2.0);
  EXPECT_EQ(f.sum(std::vector<float>{0.5f, 1.0f}, 0.0), 3.0);
  EXPECT_EQ(f.sum(std::vector<float>{std::nanf(""), std::nanf("")}, 0.0), 3.0);  // NaN: never below
}

TEST(FlatForest, TheBuiltInModelMarginIsTheWalk) {
  const SuccessModel& model = builtin_success_model();
  EXPECT_TRUE(FlatForest(model.trees()).complete());
  const Trees trees(model.trees().begin(), model.trees().end());
  model::Rng rng(13);
  for (int k = 0; k < 20000; ++k) {
    const std::vector<float> x = random_features(rng, trees, kFeatureCount);
    CandidateFeatures f{};
    for (std::size_t i = 0; i < kFeatureCount; ++i) f[i] = static_cast<double>(x[i]);
    ASSERT_EQ(model.margin(f), walk(trees, x, model.base_margin())) << "vector " << k;
  }
}

// sums() of the built-in model (depth 4, 14 features: the AVX2 walk where the processor
// has it) against the walk, on runs of 1 to 19 vectors.
TEST(FlatForest, TheBuiltInModelSumsRunsAsTheWalk) {
  const SuccessModel& model = builtin_success_model();
  const Trees trees(model.trees().begin(), model.trees().end());
  expect_same_sums(trees, kFeatureCount, 15);
}

TEST(FlatForest, TheModelPredictsManyCandidatesAsEachAlone) {
  const SuccessModel& model = builtin_success_model();
  const Trees trees(model.trees().begin(), model.trees().end());
  model::Rng rng(14);
  std::vector<CandidateFeatures> many(37);
  for (CandidateFeatures& f : many) {
    const std::vector<float> x = random_features(rng, trees, kFeatureCount);
    for (std::size_t i = 0; i < kFeatureCount; ++i) f[i] = static_cast<double>(x[i]);
  }
  std::vector<double> p(many.size());
  model.predict(many, p);
  for (std::size_t j = 0; j < many.size(); ++j) EXPECT_EQ(p[j], model.predict(many[j])) << j;
}

}  // namespace
}  // namespace mog::grasp
