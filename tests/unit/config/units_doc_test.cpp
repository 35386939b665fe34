// docs/units.md lists the units files may write: it must be the parser's table, row for row.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <string>

#include "hil/config/quantity.hpp"

namespace hil::config {
namespace {

TEST(UnitsDoc, TheTableIsTheParsersTable) {
  std::ifstream in(std::string(HIL_SOURCE_DIR) + "/docs/units.md");
  ASSERT_TRUE(in.good()) << "docs/units.md is missing";
  std::map<std::string, std::string> documented;  // kind -> "`m`, `cm`, `mm`"
  const std::regex row(R"(^\| ([a-zA-Z -]+) \| (`.*`) \|$)");
  std::string line;
  std::smatch match;
  while (std::getline(in, line)) {
    if (std::regex_match(line, match, row)) documented[match[1]] = match[2];
  }
  std::map<std::string, std::string> table;
  for (const Unit& unit : unit_table()) {
    std::string& cell = table[std::string(dimension_name(unit.dimension))];
    cell += (cell.empty() ? "`" : ", `") + std::string(unit.symbol) + "`";
  }
  EXPECT_EQ(documented, table);
}

}  // namespace
}  // namespace hil::config
