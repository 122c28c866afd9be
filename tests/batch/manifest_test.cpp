#include "batch/manifest.h"

#include <gtest/gtest.h>

#include <string>

#include "core/error.h"

namespace relievo {
namespace {

// The "NAME:ROW" prefix of the error a manifest raises, or "" when it parses.
std::string error_of(const std::string& text) {
  try {
    parse_manifest(text, "m.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Manifest, CsvRowsBecomeJobsWithTheirLines) {
  const std::vector<BatchJob> jobs = parse_manifest(
      "model,command,options,out\r\n"
      "spot.obj,generate,--style clay  --size 512,out/a\r\n"
      "\n"
      "\"my model, v2.ply\",canvas,,\"out/b \"\"quoted\"\"\"\n",
      "m.csv");
  ASSERT_EQ(jobs.size(), 2u);
  EXPECT_EQ(jobs[0].model, "spot.obj");
  EXPECT_EQ(jobs[0].command, "generate");
  EXPECT_EQ(jobs[0].options, (std::vector<std::string>{"--style", "clay", "--size", "512"}));
  EXPECT_EQ(jobs[0].out, "out/a");
  EXPECT_EQ(jobs[0].row, 2u);
  EXPECT_EQ(jobs[1].model, "my model, v2.ply");
  EXPECT_TRUE(jobs[1].options.empty());
  EXPECT_EQ(jobs[1].out, "out/b \"quoted\"");
  EXPECT_EQ(jobs[1].row, 4u);
}

TEST(Manifest, JsonArraysTakeOptionsAsAStringOrAList) {
  const std::vector<BatchJob> jobs = parse_manifest(
      R"([{"model": "a.obj", "command": "generate", "options": "--seed 3", "out": "o1"},
          {"model": "b.obj", "command": "canvas", "options": ["--size", "256"], "out": "o2"},
          {"model": "c.obj", "command": "strokes", "out": "o3"}])",
      "m.json");
  ASSERT_EQ(jobs.size(), 3u);
  EXPECT_EQ(jobs[0].options, (std::vector<std::string>{"--seed", "3"}));
  EXPECT_EQ(jobs[1].options, (std::vector<std::string>{"--size", "256"}));
  EXPECT_TRUE(jobs[2].options.empty());
  EXPECT_EQ(jobs[2].row, 3u);
}

TEST(Manifest, MalformedManifestsNameTheRowAndTheReason) {
  EXPECT_NE(error_of("").find("empty"), std::string::npos);
  EXPECT_NE(error_of("model,command,out\na,b,c\n").find("m.csv:1: the header"), std::string::npos);
  EXPECT_NE(error_of("model,command,options,out\n").find("no job"), std::string::npos);
  EXPECT_NE(error_of("model,command,options,out\na,generate,,o\nb,generate,x\n").find("m.csv:3: 3 fields"),
            std::string::npos);
  EXPECT_NE(error_of("model,command,options,out\n,generate,,o\n").find("m.csv:2: the model is empty"),
            std::string::npos);
  EXPECT_NE(error_of("model,command,options,out\na,generate,-o x,o\n").find("output folder"), std::string::npos);
  EXPECT_NE(error_of("model,command,options,out\na,generate,,o\nb,canvas,,./o/\n").find("m.csv:3:"),
            std::string::npos)
      << "two jobs writing one folder";
  EXPECT_NE(error_of("model,command,options,out\n\"a,generate,,o\n").find("never closes"), std::string::npos);
  EXPECT_NE(error_of("model,command,options,out\na\"b,generate,,o\n").find("quote"), std::string::npos);
  EXPECT_NE(error_of("[{\"model\": 1}]").find("m.csv:1: \"model\" must be a string"), std::string::npos);
  EXPECT_NE(error_of("[1]").find("must be an object"), std::string::npos);
  EXPECT_NE(error_of("{\"model\": \"a\"}").find("must be an array"), std::string::npos);
  EXPECT_NE(error_of("[{\"model\": \"a\", \"command\": \"c\", \"out\": \"o\", \"options\": 5}]").find("options"),
            std::string::npos);
  EXPECT_NE(error_of("model,command,options,out\n" + std::string(5000, 'a') + ",generate,,o\n").find("longer"),
            std::string::npos);
}

TEST(Manifest, OptionsSplitAtRunsOfWhitespace) {
  EXPECT_EQ(split_options("  --a 1\t--b\n2  "), (std::vector<std::string>{"--a", "1", "--b", "2"}));
  EXPECT_TRUE(split_options(" \t ").empty());
}

}  // namespace
}  // namespace relievo
