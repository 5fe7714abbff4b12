// The bad-input corpus (tests/bad-input/): every case of cases.yaml run through the program. Each
// must exit with code 2 and one error line that names what it says (the file, and the key or
// the line), and write nothing: neither the case's {out} nor any file in the corpus folder.
#include <filesystem>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "testutil/command.h"
#include "testutil/temp_dir.h"

namespace {

namespace fs = std::filesystem;
using orangesim::testing::runCommand;
using orangesim::testing::TempDir;
using ::testing::HasSubstr;

const std::string kCorpus = std::string(ORANGESIM_SOURCE_DIR) + "/tests/bad-input";

struct Case {
  int line;  // in cases.yaml, for the test's name and its messages
  std::string args;
  std::vector<std::string> says;
};

// For gtest's messages: where the case is, not its bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << "cases.yaml:" << c.line; }

std::vector<Case> corpusCases() {
  std::vector<Case> out;
  const YAML::Node cases = YAML::LoadFile(kCorpus + "/cases.yaml");
  for (const YAML::Node& c : cases)
    out.push_back(
        {c.Mark().line + 1, c["args"].as<std::string>(), c["says"].as<std::vector<std::string>>()});
  return out;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at; (at = text.find(from)) != std::string::npos;)
    text.replace(at, from.size(), to);
  return text;
}

// Every file under the corpus with its size and time: what a case must leave as it was.
std::map<std::string, std::pair<std::uintmax_t, fs::file_time_type>> corpusFiles() {
  std::map<std::string, std::pair<std::uintmax_t, fs::file_time_type>> files;
  for (const auto& e : fs::recursive_directory_iterator(kCorpus)) {
    if (!e.is_regular_file()) continue;
    files[e.path().string()] = {e.file_size(), e.last_write_time()};
  }
  return files;
}

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, IsRefusedWithItsFileAndKeyAndNothingWritten) {
  const Case& c = GetParam();
  TempDir dir;
  const std::string out = dir / "out";
  const auto before = corpusFiles();
  const std::string args = replaced(replaced(c.args, "{in}", kCorpus), "{out}", out);
  const auto r = runCommand(std::string(ORANGESIM_BINARY) + " " + args + " 2>&1");
  SCOPED_TRACE("cases.yaml:" + std::to_string(c.line) + ": orangesim " + args + "\n" + r.out);
  EXPECT_EQ(r.status, 2);
  int errors = 0;
  for (std::size_t at = 0; (at = r.out.find("orangesim: error: ", at)) != std::string::npos; ++at)
    ++errors;
  EXPECT_EQ(errors, 1);
  EXPECT_THAT(r.out, ::testing::Not(HasSubstr("internal error")));
  for (const std::string& text : c.says) EXPECT_THAT(r.out, HasSubstr(text));
  EXPECT_FALSE(fs::exists(out)) << out << " was made";
  EXPECT_EQ(corpusFiles(), before) << "a file in tests/bad-input was written";
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(corpusCases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return "line" + std::to_string(info.param.line);
                         });

}  // namespace
