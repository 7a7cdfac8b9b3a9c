#include "mog/io/json_lines.hpp"

#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mog/io/file_io.hpp"
#include "mog/model/input_error.hpp"
#include "temp_folder.hpp"

namespace mog::io {
namespace {

using ::testing::HasSubstr;
using JsonLinesTest = test::TempFolderTest;

TEST_F(JsonLinesTest, AppendsAndReadsBack) {
  const std::string p = path("log.jsonl");
  EXPECT_TRUE(read_json_lines(p).values.empty());  // a missing file holds nothing
  {
    JsonLinesWriter w = JsonLinesWriter::open(p);
    w.append(Json{{"scene", 0}, {"text", "two\nlines"}});
    w.append(Json::array({1.5, 0.1, 1e-300}));
  }
  const JsonLines r = read_json_lines(p);
  ASSERT_EQ(r.values.size(), 2u);
  EXPECT_EQ(r.values[0]["text"], "two\nlines");  // escaped: one value per line
  EXPECT_EQ(r.values[1][1].get<double>(), 0.1);  // doubles round-trip exactly
  EXPECT_EQ(r.values[1][2].get<double>(), 1e-300);
  EXPECT_EQ(r.torn_bytes, 0u);
  std::vector<Json> existing;
  JsonLinesWriter again = JsonLinesWriter::open(p, &existing);
  EXPECT_EQ(existing, r.values);
}

// a kill can cut the file anywhere in the last line: every cut reads as the complete lines
// before it, and the next writer removes the rest before appending.
TEST_F(JsonLinesTest, EveryCutOfTheLastLineIsATornTailAndIsRepaired) {
  const std::string full = path("full.jsonl");
  {
    JsonLinesWriter w = JsonLinesWriter::open(full);
    for (int i = 0; i < 3; ++i) w.append(Json{{"scene", i}, {"records", {{"x", i * 0.25}}}});
  }
  const std::string text = read_text_file(full);
  for (std::size_t cut = 0; cut <= text.size(); ++cut) {
    const std::string p = file("cut.jsonl", text.substr(0, cut));
    std::size_t complete = 0;
    for (std::size_t i = 0; i < cut; ++i) complete += text[i] == '\n' ? 1u : 0u;
    const JsonLines r = read_json_lines(p);
    ASSERT_EQ(r.values.size(), complete) << "cut at " << cut;
    EXPECT_EQ(r.torn_bytes > 0, cut > 0 && text[cut - 1] != '\n') << "cut at " << cut;
    {
      std::vector<Json> existing;
      JsonLinesWriter w = JsonLinesWriter::open(p, &existing);
      EXPECT_EQ(existing.size(), complete);
      w.append(Json{{"scene", 9}});
    }
    const JsonLines after = read_json_lines(p);
    ASSERT_EQ(after.values.size(), complete + 1) << "cut at " << cut;
    EXPECT_EQ(after.values.back()["scene"], 9);
    EXPECT_EQ(after.torn_bytes, 0u);
  }
}

TEST_F(JsonLinesTest, ACompleteLineThatIsNotJsonIsAnError) {
  const std::string p = file("bad.jsonl", "{\"a\": 1}\n{\"a\": \n{\"a\": 3}\n");
  try {
    (void)read_json_lines(p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(p + " line 2"));
  }
  EXPECT_THROW((void)JsonLinesWriter::open(p), InputError);
  EXPECT_THROW((void)read_json_lines(file("empty_line.jsonl", "{}\n\n")), InputError);
}

TEST_F(JsonLinesTest, OneWriterAtATime) {
  const std::string p = path("log.jsonl");
  {
    JsonLinesWriter first = JsonLinesWriter::open(p);
    try {
      (void)JsonLinesWriter::open(p);
      FAIL() << "a second writer was let in";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("another run"));
    }
    JsonLinesWriter moved = std::move(first);  // the lock moves with the writer
    EXPECT_THROW((void)JsonLinesWriter::open(p), InputError);
    moved.append(Json(1));
  }
  JsonLinesWriter next = JsonLinesWriter::open(p);  // released with the writer
  next.append(Json(2));
  EXPECT_EQ(read_json_lines(p).values.size(), 2u);
}

TEST_F(JsonLinesTest, UnopenableFilesAreInputErrors) {
  EXPECT_THROW((void)JsonLinesWriter::open(path("no/such/folder/log.jsonl")), InputError);
  EXPECT_THROW((void)JsonLinesWriter::open(dir_.string()), InputError);  // a folder
  EXPECT_THROW((void)read_json_lines(dir_.string()), InputError);
}

}  // namespace
}  // namespace mog::io
