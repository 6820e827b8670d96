// The rules that follow an animation state machine's references into the pack (A715-A717):
// every `<model>@<clip>` finds its model, its armature and the clip, as Forge 1.12.2 resolves
// them (asm-behaviour.md §1), and every `!transition:` event of a clip a state plays can be
// taken. They read the pack index and the files' facts only.
#pragma once

#include <functional>

#include "pack/model_rules.hpp"

namespace armlint::pack {

// Runs A715-A717 for every state machine of the index that was read.
void check_state_machines(PackIndex& index, const FactsOf& facts_of, const SinkOf& sink_of);

}  // namespace armlint::pack
