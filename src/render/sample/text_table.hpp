// Aligned plain-text tables for the `table` sample format (internal to src/render/sample).
// Whole (render_text_table) or line by line, for a table whose rows are made twice instead of
// held: once to measure the columns (widen), once per column group to print them (table_line).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace armlint {

struct TextColumn {
    std::string header;
    bool right_aligned = true;  // numbers right, names left
};

struct TextTable {
    std::vector<TextColumn> columns;
    std::vector<std::vector<std::string>> rows;  // each as long as `columns`
};

// The table with two spaces between columns and no trailing blanks. When it is wider than
// `max_width`, the columns after the first `key_columns` are split over several tables
// (separated by a blank line), each repeating the key columns.
std::string render_text_table(const TextTable& table, std::size_t key_columns,
                              std::size_t max_width);

// The same, a line at a time. The widths start at the headers' and take each row's cells.
std::vector<std::size_t> header_widths(const std::vector<TextColumn>& columns);
void widen(std::vector<std::size_t>& widths, const std::vector<std::string>& cells);
std::size_t display_width(const std::string& text);
// The tables the columns are split over: the column indices each shows, key columns first.
std::vector<std::vector<std::size_t>> column_groups(const std::vector<std::size_t>& widths,
                                                    std::size_t key_columns, std::size_t max_width);
// One line of one of those tables (the headers are a line too), with its newline.
std::string table_line(const std::vector<TextColumn>& columns,
                       const std::vector<std::size_t>& widths,
                       const std::vector<std::size_t>& shown,
                       const std::vector<std::string>& cells);
std::vector<std::string> header_cells(const std::vector<TextColumn>& columns);

}  // namespace armlint
