#include "mog/io/results_folder.hpp"

#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "input_error_text.hpp"

#include "mog/io/file_io.hpp"
#include "mog/model/input_error.hpp"
#include "temp_folder.hpp"

namespace mog::io {
namespace {

using ::testing::HasSubstr;
using ResultsFolderTest = test::TempFolderTest;

ResultsHeader header(std::uint64_t seed = 7) {
  return {"toy", Json{{"seed", seed}, {"sizes", {1, 2}}}, 4};
}

const auto error_of = test::input_error_of;

TEST_F(ResultsFolderTest, WritesHeaderAndRecordsAndResumes) {
  const std::string dir = path("run");
  {
    ResultsWriter w = ResultsWriter::open(dir, header());  // creates the folder
    EXPECT_TRUE(w.finished().empty());
    w.append(2, Json{{"x", 2}});
    w.append(0, Json::array({1, 2}));
  }
  const ResultsFolder f = read_results_folder(dir);
  EXPECT_EQ(f.header.experiment, "toy");
  EXPECT_EQ(f.header.scenes, 4u);
  EXPECT_EQ(f.header.options, header().options);
  ASSERT_EQ(f.scenes.size(), 2u);
  EXPECT_EQ(f.scenes[0].scene, 2u);
  EXPECT_EQ(f.scenes[1].records, Json::array({1, 2}));
  ResultsWriter again = ResultsWriter::open(dir, header());
  ASSERT_EQ(again.finished().size(), 2u);
  EXPECT_EQ(again.finished()[0].records, (Json{{"x", 2}}));
}

TEST_F(ResultsFolderTest, OtherOptionsAreRefusedNamingTheField) {
  const std::string dir = path("run");
  (void)ResultsWriter::open(dir, header(7));
  const std::string e = error_of([&] { (void)ResultsWriter::open(dir, header(8)); });
  EXPECT_THAT(e, HasSubstr("experiment.json"));
  EXPECT_THAT(e, HasSubstr("options.seed: 7 in " + dir + ", 8 in this run"));
  ResultsHeader other = header();
  other.experiment = "other";
  other.scenes = 5;
  EXPECT_THAT(error_of([&] { (void)ResultsWriter::open(dir, other); }), HasSubstr("scenes: 4 in"));
  EXPECT_EQ(read_results_folder(dir).header.options, header(7).options);  // untouched
}

TEST_F(ResultsFolderTest, MalformedFoldersAreInputErrors) {
  EXPECT_THAT(error_of([&] { (void)read_results_folder(path("missing")); }), HasSubstr("no such folder"));
  std::filesystem::create_directories(dir_ / "empty");
  EXPECT_THAT(error_of([&] { (void)read_results_folder(path("empty")); }), HasSubstr("no experiment.json"));
  const std::string dir = path("run");
  (void)ResultsWriter::open(dir, header());
  const std::string records = dir + "/records.jsonl";
  write_file_atomic(records, "{\"scene\": 1, \"records\": 1}\n{\"scene\": 1, \"records\": 2}\n");
  EXPECT_THAT(error_of([&] { (void)read_results_folder(dir); }), HasSubstr("records.jsonl line 2: scene: 1 is recorded twice"));
  write_file_atomic(records, "{\"scene\": 4, \"records\": 1}\n");
  EXPECT_THAT(error_of([&] { (void)read_results_folder(dir); }), HasSubstr("beyond the experiment's 4 scenes"));
  write_file_atomic(records, "{\"scene\": 0}\n");
  EXPECT_THAT(error_of([&] { (void)read_results_folder(dir); }), HasSubstr("line 1: records: required field is missing"));
  EXPECT_THAT(error_of([&] { (void)ResultsWriter::open(dir, header()); }), HasSubstr("records"));
  write_file_atomic(dir + "/experiment.json", "{\"format\": \"other\"}");
  EXPECT_THAT(error_of([&] { (void)read_results_folder(dir); }), HasSubstr("format"));
  // records without a header: not a folder mog wrote.
  const std::string orphan = path("orphan");
  std::filesystem::create_directories(orphan);
  write_file_atomic(orphan + "/records.jsonl", "{\"scene\": 0, \"records\": 1}\n");
  EXPECT_THAT(error_of([&] { (void)ResultsWriter::open(orphan, header()); }), HasSubstr("no experiment.json"));
}

TEST_F(ResultsFolderTest, ATornLastLineIsASceneInFlight) {
  const std::string dir = path("run");
  {
    ResultsWriter w = ResultsWriter::open(dir, header());
    w.append(0, Json(10));
  }
  const std::string records = dir + "/records.jsonl";
  write_file_atomic(records, read_text_file(records) + "{\"scene\": 1, \"rec");
  EXPECT_EQ(read_results_folder(dir).scenes.size(), 1u);
  ResultsWriter w = ResultsWriter::open(dir, header());
  EXPECT_EQ(w.finished().size(), 1u);
  w.append(1, Json(11));
  EXPECT_EQ(read_results_folder(dir).scenes.size(), 2u);
}

TEST(JsonDifferences, NamesPathsAndBothSides) {
  const Json a{{"x", 1}, {"o", {{"p", "grid"}, {"q", {1, 2}}}}, {"only_a", true}};
  const Json b{{"x", 1}, {"o", {{"p", "random"}, {"q", {1, 3}}}}, {"only_b", 0}};
  const std::vector<JsonDifference> d = json_differences(a, b);
  ASSERT_EQ(d.size(), 4u);
  EXPECT_EQ(d[0].path, "o.p");
  EXPECT_EQ(d[0].a, "\"grid\"");
  EXPECT_EQ(d[1].path, "o.q[1]");
  EXPECT_EQ(d[2].b, "(absent)");
  EXPECT_EQ(d[3].path, "only_b");
  EXPECT_EQ(json_differences(a, b, 1).size(), 1u);
  EXPECT_TRUE(json_differences(a, a).empty());
  EXPECT_EQ(json_differences(Json::array({1}), Json::array({1, 2}))[0].path, "");
  EXPECT_EQ(describe_differences({{"seed", "1", "2"}}, "A", "B"), "seed: 1 in A, 2 in B");
}

}  // namespace
}  // namespace mog::io
