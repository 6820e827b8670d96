// The text of each file a check reported on, to turn its byte spans into LSP positions: the
// open buffer's (what was checked), else what the disk holds. Read once per check.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>

#include "core/source_manager.hpp"
#include "lsp/positions.hpp"

namespace armlint::lsp {

struct IndexedText {
    std::shared_ptr<const std::string> text;
    LineIndex index;
    explicit IndexedText(std::shared_ptr<const std::string> t) : text(std::move(t)), index(*text) {}
};

class FileTexts {
  public:
    explicit FileTexts(std::shared_ptr<const Overlays> overlays) : overlays_(std::move(overlays)) {}
    // nullptr when the file cannot be read.
    const IndexedText* of(const std::string& path);

  private:
    std::shared_ptr<const Overlays> overlays_;
    std::map<std::string, std::unique_ptr<IndexedText>> read_;
};

// The text of another file (an open buffer's or the disk's); null when it cannot be read.
using TextOf = std::function<std::shared_ptr<const std::string>(const std::string& path)>;
// TextOf over `texts`, which must outlive it.
TextOf text_of(FileTexts& texts);

}  // namespace armlint::lsp
