// The text of each file a check reported on, to turn its byte spans into LSP positions: the
// open buffer's (what was checked), else what the disk holds. Read once per check.
#pragma once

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

}  // namespace armlint::lsp
