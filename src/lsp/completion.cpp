#include "lsp/completion.hpp"

#include <algorithm>
#include <filesystem>
#include <functional>

#include "kinds/state_machine/grammar.hpp"
#include "lsp/grammar_path.hpp"
#include "lsp/json_cursor.hpp"
#include "pack/resource_location.hpp"

namespace armlint::lsp {

namespace {

// LSP CompletionItemKind values.
constexpr int kProperty = 10, kEnumMember = 20, kFunction = 3, kVariable = 6, kReference = 18,
              kKeyword = 14;

struct Place {
    const Cursor& cursor;
    std::vector<CompletionItem>& out;

    // A string (key or value) replacing the token under the cursor, or typed at the slot.
    void add(const std::string& text, int kind, std::string detail, std::string doc,
             bool as_key) const {
        std::string quoted = "\"" + text + "\"";
        if (as_key && cursor.on == Cursor::On::key_slot) quoted += ": ";
        // At a slot, begin and end are both the cursor: an insertion.
        out.push_back(
            {text, kind, std::move(detail), std::move(doc), quoted, cursor.begin, cursor.end});
    }
};

// The keys (or values) of a top-level section: `joints` names, `clips` names, `states` values.
std::vector<std::string> names_in(std::string_view text, std::string_view section, bool keys) {
    std::vector<std::string> out;
    for (const Token& t : string_tokens(text, 2)) {
        if (t.path.size() == 2 && t.path[0].key == section && t.is_key == keys) {
            out.push_back(t.text);
        }
    }
    return out;
}

bool written(const Cursor& c, const std::string& key) {
    // The key under the cursor is being typed: it does not count as written.
    const std::size_t count =
        static_cast<std::size_t>(std::count(c.sibling_keys.begin(), c.sibling_keys.end(), key));
    return count > (c.on == Cursor::On::key && c.text == key ? 1u : 0u);
}

void grammar_keys(const Grammar& g, const Place& p) {
    const Cursor& c = p.cursor;
    std::vector<PathStep> container = c.path;
    if (c.on == Cursor::On::key && !container.empty()) container.pop_back();
    const std::optional<NodeId> node = node_at(g, container);
    if (!node || g.node(*node).shape != Shape::object) return;
    for (const Field& f : g.node(*node).fields) {
        if (written(c, std::string(f.key))) continue;
        const NodeSpec& value = g.node(f.value);
        p.add(std::string(f.key), kProperty, std::string(value.label),
              std::string(value.markdown.empty() ? value.description : value.markdown), true);
    }
}

void grammar_values(const Grammar& g, const Place& p) {
    const std::optional<NodeId> node = node_at(g, p.cursor.path);
    if (!node) return;
    const NodeSpec& spec = g.node(*node);
    for (std::size_t i = 0; i < spec.values.size(); ++i) {
        p.add(std::string(spec.values[i]), kEnumMember, std::string(spec.label),
              i < spec.value_docs.size() ? std::string(spec.value_docs[i]) : "", false);
    }
    if (spec.shape == Shape::boolean) {
        for (const char* b : {"true", "false"}) {
            // A literal, not a string: inserted without quotes.
            p.out.push_back({b, kKeyword, std::string(spec.label), std::string(spec.description), b,
                             p.cursor.begin, p.cursor.end});
        }
    }
}

void armature_names(std::string_view text, const Place& p) {
    const std::vector<PathStep>& path = p.cursor.path;
    // joint_clips keys: the joints the file declares.
    const bool joint_key =
        (p.cursor.on == Cursor::On::key && path.size() == 4 && path[2].key == "joint_clips") ||
        (p.cursor.on == Cursor::On::key_slot && path.size() == 3 && path[2].key == "joint_clips");
    if (!joint_key || path[0].key != "clips") return;
    for (const std::string& joint : names_in(text, "joints", true)) {
        if (!written(p.cursor, joint)) p.add(joint, kReference, "joint", "", true);
    }
}

void machine_names(std::string_view text, const Place& p, const std::vector<PackClip>& clips) {
    const Cursor& c = p.cursor;
    if (c.path.empty()) return;
    const std::string& section = c.path[0].key;
    const bool value = c.on == Cursor::On::value || c.on == Cursor::On::value_slot;
    if (section == "transitions" || (section == "start_state" && value)) {
        for (const std::string& state : names_in(text, "states", false))
            p.add(state, kEnumMember, "state", "", !value);
        return;
    }
    if (!value || (section != "clips" && section != "parameters")) return;
    if (section == "clips") {
        for (const std::string& clip : names_in(text, "clips", true))
            p.add("#" + clip, kFunction, "clip of this state machine", "", false);
        for (const PackClip& clip : clips)
            p.add(clip.reference, kReference, "clip of " + clip.armature, "", false);
        if (c.path.size() == 3 && c.path[2].is_index && c.path[2].index == 0) {
            const Grammar& asm_grammar = machine::grammar();
            for (const TaggedForm& form : asm_grammar.node(machine::id(machine::Node::clip)).forms)
                p.add(std::string(form.head), kKeyword, "clip form", "", false);
        }
    }
    for (const std::string& parameter : names_in(text, "parameters", true))
        p.add("#" + parameter, kVariable, "parameter", "", false);
}

}  // namespace

std::vector<CompletionItem> completions(std::string_view text, FileKind kind, std::size_t offset,
                                        const std::vector<PackClip>& pack_clips) {
    std::vector<CompletionItem> out;
    const Cursor cursor = cursor_at(text, offset);
    const Place place{cursor, out};
    const Grammar& grammar = grammar_of(kind);
    switch (cursor.on) {
        case Cursor::On::key:
        case Cursor::On::key_slot:
            grammar_keys(grammar, place);
            break;
        case Cursor::On::value:
        case Cursor::On::value_slot:
            grammar_values(grammar, place);
            break;
        case Cursor::On::nothing:
            return out;
    }
    if (kind == FileKind::armature) armature_names(text, place);
    if (kind == FileKind::state_machine) machine_names(text, place, pack_clips);
    return out;
}

std::vector<PackClip> pack_clips(const std::string& pack_root,
                                 const std::function<std::string(const std::string&)>& read,
                                 std::size_t limit) {
    namespace fs = std::filesystem;
    std::vector<PackClip> out;
    std::error_code ec;
    std::size_t files = 0;
    for (fs::directory_iterator ns(pack_root + "assets", ec), end; !ec && ns != end;
         ns.increment(ec)) {
        std::error_code walk_ec;
        for (fs::recursive_directory_iterator it(ns->path() / "armatures", walk_ec), stop;
             !walk_ec && it != stop && files < limit; it.increment(walk_ec)) {
            const std::string path = it->path().generic_string();
            const std::optional<pack::AssetFile> file =
                pack::split_asset_path(path, "armatures", ".json");
            if (!file) continue;
            ++files;
            const std::string location = pack::to_string(file->location);
            for (const std::string& clip : names_in(read(path), "clips", true))
                out.push_back({location + "@" + clip, path.substr(pack_root.size())});
        }
    }
    return out;
}

}  // namespace armlint::lsp
