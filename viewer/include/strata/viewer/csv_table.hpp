#pragma once
/// @file A CSV file with a header row (metrics.csv, decisions.csv of a run), cells kept as text.

#include <optional>
#include <string>
#include <vector>

namespace strata::viewer {

/// Rows of a CSV file with a header. Cells are separated by commas and may be quoted ("a, b");
/// blank lines are skipped. A value type.
struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;  ///< Each as long as `columns`.
  std::vector<std::size_t> lines;              ///< File line of each row (1-based).

  /// Index of a column, nullopt when absent.
  std::optional<std::size_t> column(const std::string& name) const;
  /// The cell of row `row` in column `name` as a number.
  /// @throws std::invalid_argument when the column is absent or the cell is not a number
  /// (nan and inf count as numbers).
  double number(std::size_t row, const std::string& name) const;
};

/// Reads a CSV file.
/// @throws data::ParseError naming file and line on a row whose cell count differs from the
/// header's, an unterminated quote, or an empty file.
CsvTable read_csv(const std::string& path);

/// Throws data::ParseError naming `path` when one of `required` is not a column of `table`.
void require_columns(const CsvTable& table, const std::string& path,
                     const std::vector<std::string>& required);

}  // namespace strata::viewer
