#include "lsp/references.hpp"

#include <filesystem>

#include "lsp/json_cursor.hpp"
#include "pack/resource_location.hpp"

namespace armlint::lsp {

namespace {

// What the cursor names: a section's entry (its key, or a value of `states`) or a use.
struct Named {
    std::string section;  // "clips", "parameters", "states", "joints"
    std::string name;
};

std::optional<Named> named_in_machine(const Cursor& c) {
    if (c.path.empty()) return std::nullopt;
    const std::string& section = c.path[0].key;
    if (c.on == Cursor::On::key && c.path.size() == 2 &&
        (section == "clips" || section == "parameters")) {
        return Named{section, c.text};
    }
    if (c.on != Cursor::On::value && c.on != Cursor::On::key) return std::nullopt;
    if (c.on == Cursor::On::value && c.text.starts_with("#")) {
        return Named{section == "parameters" ? "parameters" : "clips", c.text.substr(1)};
    }
    if (section == "states" || section == "transitions" || section == "start_state") {
        return Named{"states", c.text};
    }
    return std::nullopt;
}

void machine_uses(const std::string& path, std::string_view text, const Named& n, bool declaration,
                  std::vector<Place>& out) {
    for (const Token& t : string_tokens(text)) {
        const std::string& section = t.path.empty() ? std::string() : t.path[0].key;
        bool use = false, declares = false;
        if (n.section == "states") {
            declares = section == "states" && !t.is_key && t.path.size() == 2 && t.text == n.name;
            use = (section == "transitions" || section == "start_state") && t.text == n.name;
        } else {
            declares = section == n.section && t.is_key && t.path.size() == 2 && t.text == n.name;
            use = !t.is_key && t.text == "#" + n.name;
        }
        if (use || (declares && declaration)) out.push_back({path, t.begin, t.end});
    }
}

// The ASMs of the pack that name `reference` (`ns:path@clip`), at each use.
void pack_uses(const std::string& armature_path, const std::string& clip, const TextOf& text_of,
               std::vector<Place>& out) {
    namespace fs = std::filesystem;
    const std::optional<pack::AssetFile> file =
        pack::split_asset_path(armature_path, "armatures", ".json");
    if (!file) return;
    const pack::ResourceLocation wanted{pack::lower_ascii(file->location.domain),
                                        pack::lower_ascii(file->location.path)};
    std::error_code ec;
    std::size_t files = 0;
    for (fs::directory_iterator ns(file->pack_root + "assets", ec), end; !ec && ns != end;
         ns.increment(ec)) {
        std::error_code walk_ec;
        for (fs::recursive_directory_iterator it(ns->path() / "asms", walk_ec), stop;
             !walk_ec && it != stop && files < 2000; it.increment(walk_ec)) {
            const std::string path = it->path().generic_string();
            if (!path.ends_with(".json")) continue;
            ++files;
            const std::shared_ptr<const std::string> text = text_of(path);
            if (!text) continue;
            for (const Token& t : string_tokens(*text)) {
                const std::optional<pack::ModelClipReference> reference =
                    t.is_key ? std::nullopt : pack::split_model_clip(t.text);
                if (!reference || reference->clip != clip) continue;
                if (pack::parse_resource_location(reference->location) == wanted) {
                    out.push_back({path, t.begin, t.end});
                }
            }
        }
    }
}

void armature_uses(const std::string& path, std::string_view text, const Cursor& c,
                   bool declaration, const TextOf& text_of, std::vector<Place>& out) {
    if (c.on != Cursor::On::key || c.path.empty()) return;
    const bool joint =
        (c.path.size() == 2 && c.path[0].key == "joints") ||
        (c.path.size() == 4 && c.path[0].key == "clips" && c.path[2].key == "joint_clips");
    if (joint) {
        for (const Token& t : string_tokens(text, 4)) {
            if (!t.is_key || t.text != c.text) continue;
            const bool declares = t.path.size() == 2 && t.path[0].key == "joints";
            const bool use =
                t.path.size() == 4 && t.path[0].key == "clips" && t.path[2].key == "joint_clips";
            if (use || (declares && declaration)) out.push_back({path, t.begin, t.end});
        }
        return;
    }
    if (c.path.size() == 2 && c.path[0].key == "clips") {
        if (declaration) out.push_back({path, c.begin, c.end});
        pack_uses(path, c.text, text_of, out);
    }
}

}  // namespace

std::vector<Place> references_at(const std::string& path, std::string_view text, FileKind kind,
                                 std::size_t offset, bool include_declaration,
                                 const TextOf& text_of) {
    std::vector<Place> out;
    const Cursor c = cursor_at(text, offset);
    if (kind == FileKind::state_machine) {
        if (const std::optional<Named> n = named_in_machine(c)) {
            machine_uses(path, text, *n, include_declaration, out);
        }
    } else if (kind == FileKind::armature) {
        armature_uses(path, text, c, include_declaration, text_of, out);
    }
    return out;
}

}  // namespace armlint::lsp
