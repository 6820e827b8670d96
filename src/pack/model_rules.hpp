// The rules that need an armature's model (M601-M606): is there a model of the same name, how
// many elements does it have (through its parents), and do the joints' element indices name
// them. They read the pack index and the files' facts only.
#pragma once

#include <functional>

#include "armlint/sink.hpp"
#include "pack/pack_index.hpp"

namespace armlint::pack {

// What the model of an armature resolves to, following `parent` within the trees it may come
// from (the armature's own, then the --assets folders).
struct ElementCount {
    enum class Outcome { known, outside, cycle, unreadable, no_model };
    Outcome outcome = Outcome::no_model;
    std::size_t count = 0;
    const PackEntry* defined_by = nullptr;  // the model whose `elements` count (known)
    std::string outside;                    // the parent outside the packs (outside)
    const PackEntry* stuck = nullptr;       // the model where it stopped (cycle, unreadable)
    std::vector<const PackEntry*> chain;    // from the armature's model up, as followed
};

// Follows the chain from `model`, over the models' facts.
ElementCount count_elements(PackIndex& index, PackEntry& model, const FactsOf& facts_of);

// The parent `model` names, in its tree or an --assets folder; nullptr when it is outside them
// (or is `builtin/`).
PackEntry* parent_of(PackIndex& index, const PackEntry& model, const FileFacts& facts);

using SinkOf = std::function<DiagnosticSink&(FileId)>;

// Runs M601-M606 for every armature of the index that was read.
void check_models(PackIndex& index, const FactsOf& facts_of, const SinkOf& sink_of);

}  // namespace armlint::pack
