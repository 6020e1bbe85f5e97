#pragma once
// A CSV table (one record a line, RFC 4180 quotes) read back by column name.
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fracture::test {

// Rows as maps from the header's column names to the cells.
inline std::vector<std::map<std::string, std::string>> readCsv(const std::string& text) {
  auto split = [](const std::string& line) {  // RFC 4180 quoting: "a, b" and "" inside quotes
    std::vector<std::string> cells(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"')
        cells.back() += '"', ++i;
      else if (c == '"')
        quoted = !quoted;
      else if (c == ',' && !quoted)
        cells.emplace_back();
      else
        cells.back() += c;
    }
    return cells;
  };
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> head = split(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < head.size() && i < cells.size(); ++i) row[head[i]] = cells[i];
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace fracture::test
