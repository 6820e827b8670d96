#include "lsp/navigation.hpp"

#include <span>

#include "lsp/json_cursor.hpp"
#include "pack/resource_location.hpp"

namespace armlint::lsp {

namespace {

// LSP SymbolKind values.
constexpr int kNamespace = 3, kField = 8, kFunction = 12, kVariable = 13, kEvent = 24;

std::vector<PathStep> keys(std::initializer_list<std::string> names) {
    std::vector<PathStep> path;
    for (const std::string& n : names)
        path.push_back({false, n, 0});
    return path;
}

std::optional<Place> key_in(const std::string& path, std::string_view text,
                            const std::vector<PathStep>& at) {
    const auto span = find_at(text, at, true);
    if (!span) return std::nullopt;
    return Place{path, span->first, span->second};
}

// `<model>@<clip>`: the clip's key in the armature of that location, in the ASM's pack.
std::optional<Place> clip_in_armature(const std::string& asm_path, const std::string& reference,
                                      const TextOf& text_of) {
    const std::optional<pack::ModelClipReference> split = pack::split_model_clip(reference);
    const std::optional<pack::AssetFile> asm_file = pack::split_asset_path(asm_path, "", ".json");
    if (!split || !asm_file) return std::nullopt;
    const pack::AssetFile armature{asm_file->pack_root, "armatures",
                                   pack::parse_resource_location(split->location)};
    const std::string path = pack::asset_path(armature, ".json");
    const std::shared_ptr<const std::string> text = text_of(path);
    if (!text) return std::nullopt;
    if (auto clip = key_in(path, *text, keys({"clips", split->clip}))) return clip;
    return Place{path, 0, 0};  // the armature, when it has no such clip
}

std::optional<Place> in_state_machine(const std::string& path, std::string_view text,
                                      const Cursor& c, const TextOf& text_of) {
    if (c.on != Cursor::On::value || !c.is_string || c.path.empty()) return std::nullopt;
    const std::string& section = c.path.front().key;
    if (c.text.starts_with("#")) {
        const std::string name = c.text.substr(1);
        // Under `clips` a name is first a clip's (a time argument's is a parameter's, and no
        // name is both in practice); under `parameters`, first a parameter's.
        const std::string first = section == "clips" ? "clips" : "parameters";
        const std::string second = section == "clips" ? "parameters" : "clips";
        if (auto p = key_in(path, text, keys({first, name}))) return p;
        if (auto p = key_in(path, text, keys({second, name}))) return p;
        return std::nullopt;
    }
    if (section == "clips" && c.text.find('@') != std::string::npos) {
        return clip_in_armature(path, c.text, text_of);
    }
    if (section == "transitions" || section == "start_state") {
        // A state: its entry in `states`.
        for (const Token& t : string_tokens(text, 2)) {
            if (!t.is_key && t.path.size() == 2 && t.path[0].key == "states" && t.text == c.text) {
                return Place{path, t.begin, t.end};
            }
        }
    }
    return std::nullopt;
}

std::optional<Place> in_armature(const std::string& path, std::string_view text, const Cursor& c,
                                 const TextOf& text_of) {
    if (c.on == Cursor::On::key && c.path.size() == 3 && c.path[0].key == "joints") {
        // An element index: that element of the model of the same name.
        const std::optional<pack::AssetFile> file =
            pack::split_asset_path(path, "armatures", ".json");
        if (!file) return std::nullopt;
        const std::string model =
            pack::asset_path({file->pack_root, "models", file->location}, ".json");
        const std::shared_ptr<const std::string> model_text = text_of(model);
        std::size_t index = 0;
        for (char ch : c.text) {
            if (ch < '0' || ch > '9') return std::nullopt;
            index = index * 10 + static_cast<std::size_t>(ch - '0');
        }
        if (!model_text) return std::nullopt;
        std::vector<PathStep> element = keys({"elements"});
        element.push_back({true, {}, index});
        if (const auto span = find_at(*model_text, element, false)) {
            return Place{model, span->first, span->second};
        }
        return Place{model, 0, 0};
    }
    if (c.on == Cursor::On::key && c.path.size() == 4 && c.path[0].key == "clips" &&
        c.path[2].key == "joint_clips") {
        return key_in(path, text, keys({"joints", c.text}));  // the joint it animates
    }
    return std::nullopt;
}

}  // namespace

std::optional<Place> definition_at(const std::string& path, std::string_view text, FileKind kind,
                                   std::size_t offset, const TextOf& text_of) {
    const Cursor c = cursor_at(text, offset);
    switch (kind) {
        case FileKind::state_machine:
            return in_state_machine(path, text, c, text_of);
        case FileKind::armature:
            return in_armature(path, text, c, text_of);
        case FileKind::block_model:
            break;
    }
    return std::nullopt;
}

std::vector<Symbol> document_symbols(std::string_view text, FileKind kind) {
    struct Section {
        std::string_view key;
        int kind, child_kind;
        bool values;  // its names are the values of an array (`states`), not keys
    };
    static constexpr Section kArmature[] = {{"joints", kNamespace, kField, false},
                                            {"clips", kNamespace, kFunction, false}};
    static constexpr Section kMachine[] = {{"parameters", kNamespace, kVariable, false},
                                           {"clips", kNamespace, kFunction, false},
                                           {"states", kNamespace, kEvent, true}};
    std::span<const Section> sections;
    if (kind == FileKind::armature) sections = kArmature;
    if (kind == FileKind::state_machine) sections = kMachine;
    std::vector<Symbol> out;
    const std::vector<Token> tokens = string_tokens(text, 2);
    for (const Section& s : sections) {
        Symbol section;
        for (const Token& t : tokens) {
            if (t.path.empty() || t.path[0].key != s.key) continue;
            if (t.is_key && t.path.size() == 1 && section.name.empty()) {
                section = {std::string(s.key), s.kind, t.begin, t.end, {}};
            } else if (t.path.size() == 2 && t.is_key != s.values && !section.name.empty()) {
                section.children.push_back({t.text, s.child_kind, t.begin, t.end, {}});
                section.end = t.end;
            }
        }
        if (!section.name.empty()) out.push_back(std::move(section));
    }
    return out;
}

}  // namespace armlint::lsp
