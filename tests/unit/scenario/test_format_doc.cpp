// docs/scenario-format.md against the format table the reader checks keys with
// (src/scenario/format_table.cpp): every section's key table in the page, marked
// <!-- keys: NAME -->, lists exactly the table's keys, with the same type, default
// and `for`. The page is parsed as written; nothing here knows its contents.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "scenario/format_table.hpp"

namespace {

namespace format = cadmus::scenario::format;

struct DocTable {
  int line = 0;                                       // of the marker, for the failure message
  std::vector<std::string> columns;                   // the header row's names
  std::vector<std::map<std::string, std::string>> rows;  // column -> cell, backticks removed
};

std::string trim(std::string s) {
  s.erase(0, s.find_first_not_of(" \t"));
  s.erase(s.find_last_not_of(" \t") + 1);
  return s;
}

std::string without_backticks(std::string s) {
  std::erase(s, '`');
  return trim(s);
}

// "| a | b |" -> {"a", "b"}.
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  for (std::size_t i = 1; i < line.size(); ++i) {
    if (line[i] == '|') {
      out.push_back(trim(cell));
      cell.clear();
    } else {
      cell += line[i];
    }
  }
  return out;
}

std::map<std::string, DocTable> read_doc(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot open " << path;
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::map<std::string, DocTable> tables;
  const std::string open = "<!-- keys: ", close = " -->";
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto& l = lines[i];
    if (l.rfind(open, 0) != 0) continue;
    const std::string name = l.substr(open.size(), l.size() - open.size() - close.size());
    EXPECT_EQ(l.substr(l.size() - close.size()), close) << "line " << i + 1;
    EXPECT_FALSE(tables.contains(name)) << "a second key table for '" << name << "' at line " << i + 1;
    DocTable t;
    t.line = static_cast<int>(i) + 1;
    EXPECT_TRUE(i + 2 < lines.size() && lines[i + 1].starts_with("| key |") && lines[i + 2].starts_with("|---"))
        << "the key table '" << name << "' (line " << i + 1
        << ") must follow its marker at once: a header row '| key | ...' and a '|---' row";
    if (i + 2 >= lines.size()) break;
    t.columns = cells(lines[i + 1]);
    for (std::size_t j = i + 3; j < lines.size() && lines[j].starts_with("|"); ++j) {
      const auto row = cells(lines[j]);
      EXPECT_EQ(row.size(), t.columns.size()) << "line " << j + 1 << " has another number of cells";
      std::map<std::string, std::string> r;
      for (std::size_t c = 0; c < row.size() && c < t.columns.size(); ++c) r[t.columns[c]] = row[c];
      EXPECT_TRUE(r["key"].size() > 2 && r["key"].front() == '`' && r["key"].back() == '`' &&
                  std::count(r["key"].begin(), r["key"].end(), '`') == 2)
          << "line " << j + 1 << ": the key cell must be one `name`, got " << r["key"];
      for (auto& [column, cell] : r) cell = without_backticks(cell);
      t.rows.push_back(r);
    }
    tables[name] = t;
  }
  return tables;
}

std::string joined(const std::vector<std::string_view>& values) {
  std::string out;
  for (const auto v : values) out += (out.empty() ? "" : ", ") + std::string(v);
  return out;
}

const std::map<std::string, DocTable>& doc() {
  static const auto tables = read_doc(std::string(CADMUS_SOURCE_DIR) + "/docs/scenario-format.md");
  return tables;
}

TEST(ScenarioFormatDoc, EverySectionOfTheTableHasOneKeyTableInThePage) {
  for (const auto& s : format::sections()) {
    EXPECT_TRUE(doc().contains(std::string(s.name))) << "no <!-- keys: " << s.name << " --> table";
  }
}

TEST(ScenarioFormatDoc, ThePageMarksNoSectionTheTableLacks) {
  std::set<std::string> known;
  for (const auto& s : format::sections()) known.emplace(s.name);
  for (const auto& [name, t] : doc()) EXPECT_TRUE(known.contains(name)) << "line " << t.line << ": " << name;
}

TEST(ScenarioFormatDoc, EachKeyTableHasTheFixedColumns) {
  for (const auto& [name, t] : doc()) {
    std::vector<std::string> expected = {"key", "type", "default", "meaning"};
    bool variants = false;
    for (const auto& s : format::sections()) {
      if (s.name != name) continue;
      for (const auto& k : s.keys) variants = variants || !k.only_for.empty();
    }
    if (variants) expected.insert(expected.begin() + 1, "for");
    EXPECT_EQ(t.columns, expected) << "the key table '" << name << "' at line " << t.line;
  }
}

TEST(ScenarioFormatDoc, ThePageListsExactlyTheTablesKeysWithTheirTypesAndDefaults) {
  for (const auto& s : format::sections()) {
    const auto it = doc().find(std::string(s.name));
    if (it == doc().end()) continue;
    std::map<std::string, std::map<std::string, std::string>> documented;
    for (const auto& row : it->second.rows) {
      const auto key = row.at("key");
      EXPECT_FALSE(documented.contains(key)) << s.name << ": '" << key << "' twice";
      documented[key] = row;
    }
    for (const auto& k : s.keys) {
      const std::string key(k.name);
      const auto row = documented.find(key);
      if (row == documented.end()) {
        ADD_FAILURE() << "section '" << s.name << "' (line " << it->second.line << "): key '" << key
                      << "' is not documented";
        continue;
      }
      EXPECT_EQ(row->second.at("type"), format::type_text(k)) << s.name << "." << key;
      EXPECT_EQ(row->second.at("default"), std::string(k.fallback)) << s.name << "." << key;
      if (row->second.contains("for")) {
        EXPECT_EQ(row->second.at("for"), joined(k.only_for)) << s.name << "." << key;
      }
      EXPECT_FALSE(row->second.at("meaning").empty()) << s.name << "." << key << " has no meaning";
      documented.erase(row);
    }
    for (const auto& [key, row] : documented) {
      ADD_FAILURE() << "section '" << s.name << "': the page documents '" << key << "', which the reader does not know";
    }
  }
}

TEST(ScenarioFormatDoc, ThePageStatesTheLimitOfTimes) {
  std::ifstream in(std::string(CADMUS_SOURCE_DIR) + "/docs/scenario-format.md");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find(std::string(format::max_seconds_text)), std::string::npos);
}

}  // namespace
