// Replays the fuzz target's seed corpus and every input it ever found a fault with.

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scene_fuzz_body.hpp"

namespace mog::fuzz {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> files_in(const char* folder) {
  std::vector<fs::path> out;
  const fs::path dir = fs::path(MOG_TEST_DATA_DIR) / folder;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().filename() != "README.md") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

int replay(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return run_scene_input(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

TEST(FuzzScene, SeedCorpusRunsCleanAndValidSeedsAreValid) {
  const auto files = files_in("fuzz_corpus");
  ASSERT_GE(files.size(), 5u);
  for (const fs::path& p : files) {
    const int valid = replay(p);
    EXPECT_EQ(valid, p.filename().string().rfind("bad_", 0) == 0 ? 0 : 1) << p;
  }
}

TEST(FuzzScene, EveryFoundFaultStaysFixed) {
  for (const fs::path& p : files_in("fuzz_regressions")) EXPECT_NO_THROW((void)replay(p)) << p;
}

}  // namespace
}  // namespace mog::fuzz
