#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <strata/data/atomic_file.hpp>
#include <strata/data/parse_error.hpp>
#include <strata/viewer/csv_table.hpp>

namespace strata::viewer {
namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

std::vector<std::string> split(const std::string& line, const std::string& path, std::size_t n) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false, was_quoted = false;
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
      quoted = was_quoted = true;
    } else if (c == ',') {
      cells.push_back(was_quoted ? cell : trim(cell));
      cell.clear();
      was_quoted = false;
    } else {
      cell += c;
    }
  }
  if (quoted) throw data::ParseError::at_line(path, n, "unterminated quote");
  cells.push_back(was_quoted ? cell : trim(cell));
  return cells;
}

}  // namespace

std::optional<std::size_t> CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return i;
  }
  return std::nullopt;
}

double CsvTable::number(std::size_t row, const std::string& name) const {
  const auto c = column(name);
  if (!c) throw std::invalid_argument("CsvTable::number: no column '" + name + "'");
  const std::string& s = rows.at(row)[*c];
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size()) {
    throw std::invalid_argument("CsvTable::number: '" + s + "' in column '" + name + "', row " +
                                std::to_string(row + 1) + " is not a number");
  }
  return v;
}

CsvTable read_csv(const std::string& path) {
  std::istringstream in(data::read_file(path));
  CsvTable t;
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (trim(line).empty()) continue;
    std::vector<std::string> cells = split(line, path, n);
    if (t.columns.empty()) {
      t.columns = std::move(cells);
      continue;
    }
    if (cells.size() != t.columns.size()) {
      throw data::ParseError::at_line(path, n,
                                      std::to_string(cells.size()) + " cells, the header has " +
                                          std::to_string(t.columns.size()));
    }
    t.rows.push_back(std::move(cells));
    t.lines.push_back(n);
  }
  if (t.columns.empty()) throw data::ParseError::in_file(path, "empty, expected a header row");
  return t;
}

void require_columns(const CsvTable& table, const std::string& path,
                     const std::vector<std::string>& required) {
  for (const std::string& name : required) {
    if (!table.column(name)) throw data::ParseError::in_file(path, "no column '" + name + "'");
  }
}

}  // namespace strata::viewer
