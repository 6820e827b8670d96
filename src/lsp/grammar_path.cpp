#include "lsp/grammar_path.hpp"

#include "armlint/armature_grammar.hpp"
#include "armlint/source.hpp"
#include "kinds/model/grammar.hpp"
#include "kinds/sniff_kind.hpp"
#include "kinds/state_machine/grammar.hpp"

namespace armlint::lsp {

FileKind kind_of_document(std::string_view path, std::string_view text) {
    MemorySource source("", std::string(text.substr(0, 64 * 1024)));
    switch (sniff_content(source)) {
        case ContentKind::armature:
            return FileKind::armature;
        case ContentKind::state_machine:
            return FileKind::state_machine;
        case ContentKind::block_model:
            return FileKind::block_model;
        default:
            break;
    }
    if (path.find("/asms/") != std::string_view::npos) return FileKind::state_machine;
    if (path.find("/models/") != std::string_view::npos) return FileKind::block_model;
    return FileKind::armature;
}

const Grammar& grammar_of(FileKind kind) {
    switch (kind) {
        case FileKind::state_machine:
            return machine::grammar();
        case FileKind::block_model:
            return model::grammar();
        case FileKind::armature:
            break;
    }
    return armature::grammar();
}

std::optional<NodeId> node_at(const Grammar& grammar, const std::vector<PathStep>& path) {
    NodeId node = grammar.root;
    for (const PathStep& step : path) {
        const NodeSpec& spec = grammar.node(node);
        switch (spec.shape) {
            case Shape::object: {
                if (step.is_index) return std::nullopt;
                const Field* field = grammar.find_field(node, step.key);
                if (field == nullptr) return std::nullopt;
                node = field->value;
                break;
            }
            case Shape::map:
            case Shape::list:
                node = spec.element;
                break;
            default:
                return std::nullopt;
        }
    }
    return node;
}

}  // namespace armlint::lsp
