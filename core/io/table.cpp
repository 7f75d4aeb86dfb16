#include "core/io/table.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/common/input_error.h"

namespace magcal::io {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

bool isCommentOrBlank(const std::string& line) {
  const auto b = line.find_first_not_of(" \t\r");
  return b == std::string::npos || line[b] == '#';
}

}  // namespace

int Table::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

std::vector<std::string> splitLine(const std::string& line, char delimiter) {
  std::vector<std::string> cells;
  if (delimiter == ' ') {
    std::istringstream in(line);
    std::string cell;
    while (in >> cell) cells.push_back(cell);
    return cells;
  }
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == delimiter) {
      cells.push_back(trim(cell));
      cell.clear();
    } else {
      cell += c;
    }
  }
  cells.push_back(trim(cell));
  return cells;
}

char detectDelimiter(const std::string& line) {
  for (char d : {',', ';', '\t'})
    if (line.find(d) != std::string::npos) return d;
  return ' ';
}

Table parseTable(const std::string& text, const std::string& source, bool hasHeader,
                 char delimiter) {
  Table table;
  table.source = source;
  std::istringstream in(text);
  std::string line;
  long lineNo = 0;
  bool delimiterKnown = delimiter != 0;
  if (delimiterKnown) table.delimiter = delimiter;
  std::size_t width = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (isCommentOrBlank(line)) {
      if (table.columns.empty() && table.rows.empty() && line.find('#') != std::string::npos)
        table.comments.push_back(trim(line.substr(line.find('#') + 1)));
      continue;
    }
    if (!delimiterKnown) {
      table.delimiter = detectDelimiter(line);
      delimiterKnown = true;
    }
    auto cells = splitLine(line, table.delimiter);
    if (hasHeader && table.columns.empty()) {
      table.columns = std::move(cells);
      width = table.columns.size();
      continue;
    }
    if (width == 0) width = cells.size();
    if (cells.size() != width)
      throw InputError(
          source, lineNo,
          "expected " + std::to_string(width) + " cells, found " + std::to_string(cells.size()));
    table.rows.push_back({lineNo, std::move(cells)});
  }
  return table;
}

std::string readTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, 0, "read error");
  return text.str();
}

double parseNumber(const std::string& cell, const std::string& source, long line,
                   const std::string& column) {
  const std::string where = column.empty() ? "" : "column '" + column + "': ";
  if (cell.empty()) throw InputError(source, line, where + "empty cell where a number belongs");
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(cell.c_str(), &end);
  if (end == cell.c_str() || *end != '\0')
    throw InputError(source, line, where + "'" + cell + "' is not a number");
  if (!std::isfinite(value) || errno == ERANGE)
    throw InputError(source, line, where + "'" + cell + "' is not a finite number");
  return value;
}

}  // namespace magcal::io
