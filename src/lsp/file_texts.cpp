#include "lsp/file_texts.hpp"

#include <fstream>
#include <sstream>

namespace armlint::lsp {

const IndexedText* FileTexts::of(const std::string& path) {
    if (auto it = read_.find(path); it != read_.end()) return it->second.get();
    std::shared_ptr<const std::string> text;
    if (overlays_) {
        if (auto it = overlays_->find(path); it != overlays_->end()) text = it->second;
    }
    if (!text) {
        std::ifstream in(path, std::ios::binary);
        if (!in) return read_.emplace(path, nullptr).first->second.get();
        std::ostringstream bytes;
        bytes << in.rdbuf();
        text = std::make_shared<const std::string>(std::move(bytes).str());
    }
    return read_.emplace(path, std::make_unique<IndexedText>(std::move(text))).first->second.get();
}

TextOf text_of(FileTexts& texts) {
    return [&texts](const std::string& path) -> std::shared_ptr<const std::string> {
        const IndexedText* t = texts.of(path);
        return t ? t->text : nullptr;
    };
}

}  // namespace armlint::lsp
