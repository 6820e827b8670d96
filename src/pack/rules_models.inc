// Rows of THE rule table (src/core/rules.cpp includes this file inside kRules), beside the code that
// emits them: the pack's model rules emit them (model_rules.cpp). Family M: models, across the
// pack. In RuleId order: a static_assert in src/core/rules.cpp checks order and uniqueness.
{.id = missing_model,
 .code = "M601",
 .name = "missing-model",
 .severity = W,
 .kind = PACK,
 .summary = "An armature without the model of the same name.",
 .description = "Forge reads `assets/<ns>/armatures/<P>.json` only as the armature of the model "
    "`assets/<ns>/models/<P>.json` (same namespace and sub-path). Without that model nothing "
    "ever loads the armature.",
 .forge = "The vanilla model loader never asks for the file: no clip of it can play, and a state "
    "machine's `<model>@<clip>` reference finds no clip (an identity clip). The armature's other "
    "findings stay reported: they are what Forge does once the model exists.",
 .fix = "Rename the armature (or the model) so their paths below `armatures/` and `models/` are "
    "the same.",
 .bad = "armatures/block/chest_lid.json, models/block/chest.json",
 .good = "armatures/block/chest.json, models/block/chest.json",
 .example_target = ""},
{.id = element_index_past_end,
 .code = "M602",
 .name = "element-index-past-end",
 .severity = E,
 .kind = PACK,
 .summary = "A joint's element index at or past the end of its model's elements.",
 .description = "A joint's index keys name elements of the model's `elements` list (its own, or its "
    "parent's when it has none), counting from 0. An index past the end names nothing.",
 .forge = "Forge bakes the model element by element and never asks for that index: the joint "
    "silently moves nothing there, with no log.",
 .fix = "Use the index of the element in the model's `elements` (0-based), or add the element.",
 .bad = R"("lid": {"6": [1.0]} with a model of 6 elements)",
 .good = R"("lid": {"5": [1.0]} with a model of 6 elements)",
 .example_target = ""},
{.id = element_count_unknown,
 .code = "M603",
 .name = "element-count-unknown",
 .severity = I,
 .kind = PACK,
 .summary = "The model's elements come from a parent outside the pack.",
 .description = "The model has no `elements` of its own, and its parent is vanilla's, `builtin/`, or "
    "another mod's, so armlint cannot count the elements the armature's indices name.",
 .forge = "Forge takes the parent's elements at bake time.",
 .fix = "Nothing to fix; give armlint the parent's assets with `--assets DIR` to check the indices.",
 .bad = R"("parent": "block/cube_all")",
 .good = R"("parent": "mymod:block/base")",
 .example_target = ""},
{.id = parent_cycle,
 .code = "M604",
 .name = "parent-cycle",
 .severity = E,
 .kind = PACK,
 .summary = "A model whose parents lead back to itself.",
 .description = "Each model's `parent` names another; followed, they must end at a model with elements or "
    "without a parent.",
 .forge = "Minecraft's model loader finds the loop (\"circular model dependencies\") and the model "
    "loads as the missing model, a purple and black cube.",
 .fix = "Break the loop: one of the models must not name the other as its parent.",
 .bad = R"(a.json: "parent": "mymod:block/b", b.json: "parent": "mymod:block/a")",
 .good = R"(a.json: "parent": "mymod:block/b", b.json: "parent": "block/cube")",
 .example_target = ""},
{.id = unreadable_model,
 .code = "M605",
 .name = "unreadable-model",
 .severity = E,
 .kind = PACK,
 .summary = "The armature's model cannot be read, so Forge cannot use it.",
 .description = "The model file (or a parent it inherits its elements from) is not valid JSON, or its "
    "`elements` is not a list of objects.",
 .forge = "Minecraft's model loader throws, and Forge draws the missing model instead of the "
    "animated one.",
 .fix = "Fix the model at the position the related location gives.",
 .bad = R"("elements": {"from": [0, 0, 0]})",
 .good = R"("elements": [{"from": [0, 0, 0]}])",
 .example_target = ""},
{.id = uppercase_path,
 .code = "M606",
 .name = "uppercase-path",
 .severity = E,
 .kind = PACK,
 .summary = "A resource path with an upper-case letter.",
 .description = "Forge 1.12.2 lower-cases every resource location before it looks a file up, and later "
    "versions refuse upper-case letters outright.",
 .forge = "The file is never found in a jar (the lower-cased name does not match); on a development "
    "machine with a case-insensitive file system it is, which hides the mistake until release.",
 .fix = "Rename the file and its folders to lower case, and the references to it.",
 .bad = "armatures/block/blockCrusher.json",
 .good = "armatures/block/block_crusher.json",
 .example_target = ""},
