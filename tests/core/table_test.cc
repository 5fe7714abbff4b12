#include "core/table.h"

#include <gtest/gtest.h>

namespace orangesim {
namespace {

TEST(Table, CsvQuotesFieldsWithCommas) {
  Table t{{"name", "value"}, {{"a,b", "1"}, {"say \"hi\"", "2"}}};
  EXPECT_EQ(t.toCsv(), "name,value\n\"a,b\",1\n\"say \"\"hi\"\"\",2\n");
}

TEST(Table, MarkdownHasHeaderRule) {
  Table t{{"x", "y"}, {{"1", "2"}}};
  EXPECT_EQ(t.toMarkdown(), "| x | y |\n| --- | --- |\n| 1 | 2 |\n");
}

TEST(Table, TextAlignsColumns) {
  Table t{{"representation", "v"}, {{"orange", "0.5"}}};
  EXPECT_EQ(t.toText(), "representation  v\n-------------------\norange          0.5\n");
}

}  // namespace
}  // namespace orangesim
