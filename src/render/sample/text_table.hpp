// Aligned plain-text tables for the `table` sample format (internal to src/evaluate).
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

}  // namespace armlint
