// Rows of THE rule table (src/rules.cpp, which includes this file inside kRules): M: models, across the pack.
// In RuleId order; a test checks it.
{missing_model, "M601", "missing-model", W, PACK,
 "An armature without the model of the same name.",
 "Forge reads `assets/<ns>/armatures/<P>.json` only as the armature of the model "
 "`assets/<ns>/models/<P>.json` (same namespace and sub-path). Without that model nothing "
 "ever loads the armature.",
 "The vanilla model loader never asks for the file: no clip of it can play, and a state "
 "machine's `<model>@<clip>` reference finds no clip (an identity clip). The armature's other "
 "findings stay reported: they are what Forge does once the model exists.",
 "Rename the armature (or the model) so their paths below `armatures/` and `models/` are "
 "the same.",
 "armatures/block/chest_lid.json, models/block/chest.json",
 "armatures/block/chest.json, models/block/chest.json", ""},
{element_index_past_end, "M602", "element-index-past-end", E, PACK,
 "A joint's element index at or past the end of its model's elements.",
 "A joint's index keys name elements of the model's `elements` list (its own, or its "
 "parent's when it has none), counting from 0. An index past the end names nothing.",
 "Forge bakes the model element by element and never asks for that index: the joint "
 "silently moves nothing there, with no log.",
 "Use the index of the element in the model's `elements` (0-based), or add the element.",
 R"("lid": {"6": [1.0]} with a model of 6 elements)",
 R"("lid": {"5": [1.0]} with a model of 6 elements)", ""},
{element_count_unknown, "M603", "element-count-unknown", I, PACK,
 "The model's elements come from a parent outside the pack.",
 "The model has no `elements` of its own, and its parent is vanilla's, `builtin/`, or "
 "another mod's, so armlint cannot count the elements the armature's indices name.",
 "Forge takes the parent's elements at bake time.",
 "Nothing to fix; give armlint the parent's assets with `--assets DIR` to check the indices.",
 R"("parent": "block/cube_all")", R"("parent": "mymod:block/base")", ""},
{parent_cycle, "M604", "parent-cycle", E, PACK, "A model whose parents lead back to itself.",
 "Each model's `parent` names another; followed, they must end at a model with elements or "
 "without a parent.",
 "Minecraft's model loader finds the loop (\"circular model dependencies\") and the model "
 "loads as the missing model, a purple and black cube.",
 "Break the loop: one of the models must not name the other as its parent.",
 R"(a.json: "parent": "mymod:block/b", b.json: "parent": "mymod:block/a")",
 R"(a.json: "parent": "mymod:block/b", b.json: "parent": "block/cube")", ""},
{unreadable_model, "M605", "unreadable-model", E, PACK,
 "The armature's model cannot be read, so Forge cannot use it.",
 "The model file (or a parent it inherits its elements from) is not valid JSON, or its "
 "`elements` is not a list of objects.",
 "Minecraft's model loader throws, and Forge draws the missing model instead of the "
 "animated one.",
 "Fix the model at the position the related location gives.",
 R"("elements": {"from": [0, 0, 0]})", R"("elements": [{"from": [0, 0, 0]}])", ""},
{uppercase_path, "M606", "uppercase-path", E, PACK,
 "A resource path with an upper-case letter.",
 "Forge 1.12.2 lower-cases every resource location before it looks a file up, and later "
 "versions refuse upper-case letters outright.",
 "The file is never found in a jar (the lower-cased name does not match); on a development "
 "machine with a case-insensitive file system it is, which hides the mistake until release.",
 "Rename the file and its folders to lower case, and the references to it.",
 "armatures/block/blockCrusher.json", "armatures/block/block_crusher.json", ""},
