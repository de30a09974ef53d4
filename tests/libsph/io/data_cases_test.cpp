// Every case shipped in data/cases/ must load (house style §9).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sph/io/case_reader.hpp"

namespace {

std::vector<std::filesystem::path> shippedCases() {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(SPH_SOURCE_DIR) / "data" / "cases")) {
    if (entry.is_regular_file() && entry.path().extension() == ".json") files.push_back(entry.path());
  }
  return files;
}

TEST(DataCases, EveryShippedCaseLoads) {
  const auto files = shippedCases();
  ASSERT_FALSE(files.empty()) << "no *.json in " << SPH_SOURCE_DIR << "/data/cases";
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    EXPECT_NO_THROW({
      const sph::CaseConfig c = sph::io::readCaseFile(file);
      // The resolved form must read back too (it is what outputs record).
      (void)sph::io::parseCase(sph::io::caseToJson(c));
    });
  }
}

TEST(DataCases, EveryJsonExampleInTheInputFormatDocParses) {
  const auto doc = std::filesystem::path(SPH_SOURCE_DIR) / "docs" / "input_format.md";
  std::ifstream in(doc);
  ASSERT_TRUE(in) << doc;
  std::stringstream text;
  text << in.rdbuf();
  const std::string md = text.str();
  const std::string open = "```json\n";
  std::size_t examples = 0;
  for (auto pos = md.find(open); pos != std::string::npos; pos = md.find(open, pos)) {
    pos += open.size();
    const auto end = md.find("```", pos);
    ASSERT_NE(end, std::string::npos);
    SCOPED_TRACE("example " + std::to_string(examples));
    EXPECT_NO_THROW((void)sph::io::parseCase(nlohmann::json::parse(md.substr(pos, end - pos))));
    ++examples;
    pos = end;
  }
  EXPECT_GE(examples, 1u);
}

}  // namespace
