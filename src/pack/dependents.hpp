// The files of a pack whose verdict depends on the files named on the command line, so that a
// pre-commit run on one changed model reports the M602 it causes in its armature:
//   - a model: the armatures whose model chain (the model of the same name, then its parents)
//     reaches it;
//   - a model or an armature (named, or brought by a model): the ASMs whose `<model>@<clip>`
//     references name its location.
// An ASM's own references (armatures and models it needs) are read by the ASM rules anyway.
#pragma once

#include <functional>
#include <vector>

#include "pack/pack_index.hpp"
#include "pack/state_machine_rules.hpp"

namespace armlint::pack {

// Whether a file's content is an animation state machine, judged from its first keys only (an
// ASM may sit under armatures/, as Solar's do), without checking it.
using IsStateMachine = std::function<bool(PackEntry& file)>;

// `named`: the index entries of the named files. `read_quietly` reads a file's facts for this
// question only; `is_state_machine` keeps it from reading every armature of a pack to find the
// few ASMs among them. The result holds no named file and no file twice.
std::vector<PackEntry*> dependents_of(PackIndex& index, const std::vector<PackEntry*>& named,
                                      const FactsOf& read_quietly,
                                      const IsStateMachine& is_state_machine);

// The pack folders dependents_of looks through for `named`, to be listed first: none for ASMs
// alone, those that can hold armatures and ASMs for an armature, and models/ too once a model
// is named (its armatures are found through their models' parents). A one-file run on an
// armature lists no models.
std::vector<std::string_view> dependent_folders(const std::vector<PackEntry*>& named);

}  // namespace armlint::pack
