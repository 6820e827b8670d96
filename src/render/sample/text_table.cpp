#include "render/sample/text_table.hpp"

#include <algorithm>

namespace armlint {

namespace {

constexpr std::size_t kGap = 2;

}  // namespace

// Columns on screen: one per code point (cells are printable() text, so no control characters;
// wide CJK characters are rare in armature names and counted as one).
std::size_t display_width(const std::string& text) {
    std::size_t width = 0;
    for (char c : text)
        width += (static_cast<unsigned char>(c) & 0xC0) == 0x80 ? 0 : 1;
    return width;
}

std::vector<std::size_t> header_widths(const std::vector<TextColumn>& columns) {
    std::vector<std::size_t> widths;
    for (const TextColumn& column : columns)
        widths.push_back(display_width(column.header));
    return widths;
}

void widen(std::vector<std::size_t>& widths, const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size() && i < widths.size(); ++i)
        widths[i] = std::max(widths[i], display_width(cells[i]));
}

std::vector<std::string> header_cells(const std::vector<TextColumn>& columns) {
    std::vector<std::string> headers;
    for (const TextColumn& column : columns)
        headers.push_back(column.header);
    return headers;
}

std::string table_line(const std::vector<TextColumn>& columns,
                       const std::vector<std::size_t>& widths,
                       const std::vector<std::size_t>& shown,
                       const std::vector<std::string>& cells) {
    std::string line;
    for (std::size_t n = 0; n < shown.size(); ++n) {
        std::size_t column = shown[n];
        const std::string& cell = column < cells.size() ? cells[column] : std::string();
        const std::size_t cell_width = display_width(cell);
        std::string padding(widths[column] - std::min(widths[column], cell_width), ' ');
        if (n > 0) line += std::string(kGap, ' ');
        line += columns[column].right_aligned ? padding + cell : cell + padding;
    }
    line.erase(line.find_last_not_of(' ') + 1);
    return line + "\n";
}

// Greedy split of the non-key columns into groups that fit the width with the key columns.
std::vector<std::vector<std::size_t>> column_groups(const std::vector<std::size_t>& widths,
                                                    std::size_t key_columns,
                                                    std::size_t max_width) {
    std::vector<std::size_t> keys;
    std::size_t key_width = 0;
    for (std::size_t i = 0; i < key_columns && i < widths.size(); ++i) {
        keys.push_back(i);
        key_width += (i > 0 ? kGap : 0) + widths[i];
    }
    std::vector<std::vector<std::size_t>> groups;
    std::vector<std::size_t> group = keys;
    std::size_t group_width = key_width;
    for (std::size_t i = keys.size(); i < widths.size(); ++i) {
        std::size_t added = (group.empty() ? 0 : kGap) + widths[i];
        if (group.size() > keys.size() && group_width + added > max_width) {
            groups.push_back(group);
            group = keys;
            group_width = key_width;
            added = (group.empty() ? 0 : kGap) + widths[i];
        }
        group.push_back(i);
        group_width += added;
    }
    groups.push_back(group);
    return groups;
}

std::string render_text_table(const TextTable& table, std::size_t key_columns,
                              std::size_t max_width) {
    std::vector<std::size_t> widths = header_widths(table.columns);
    for (const auto& row : table.rows)
        widen(widths, row);
    const std::vector<std::string> headers = header_cells(table.columns);
    std::string out;
    for (const auto& shown : column_groups(widths, key_columns, max_width)) {
        if (!out.empty()) out += "\n";
        out += table_line(table.columns, widths, shown, headers);
        for (const auto& row : table.rows)
            out += table_line(table.columns, widths, shown, row);
    }
    return out;
}

}  // namespace armlint
