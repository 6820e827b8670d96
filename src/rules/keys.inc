// Rows of THE rule table (src/rules.cpp, which includes this file inside kRules): K: keys and kinds.
// In RuleId order; a test checks it.
{duplicate_key, "K101", "duplicate-key", W, VAL, "The same key appears twice in one object.",
 "Only one of the two values is used, so the other is dead text that misleads readers.",
 "The last value wins. In maps it keeps the position of the first key; inside clip and "
 "variable-clip objects the earlier value is discarded unread. At the top level both copies "
 "are bound in order, so an invalid first copy still fails the load.",
 "Delete one of the two entries, or merge them.", R"("0": [1.0], "0": [0.5])", R"("0": [0.5])",
 R"("0": [1.0])", FixKind::safe,
 "Deletes the copy Forge ignores (the earlier one); in a map only when the two copies are next "
 "to each other, since there the first one's position counts."},
{unknown_key, "K102", "unknown-key", W, VAL, "A key that Forge does not read.",
 "Only the documented keys have an effect; an unknown key is usually a typo of a real one.",
 "Gson ignores unknown keys at every level, so the intended setting silently has no effect.",
 "Use the key the documentation names for this object, or delete it.",
 R"("interp": "nearest")", R"("interpolation": "nearest")", R"("interpolation": "nearest")",
 FixKind::unsafe,
 "Renames the key to the one known key it is closest to, when there is exactly one."},
{missing_key, "K103", "missing-key", E, VAL, "A required key is missing.",
 "`joints` and `clips` (top level), `joint_clips` and `events` (clip), `variable`, "
 "`interpolation` and `samples` (variable clip) are required, and so are the five keys of an "
 "animation state machine.",
 "A missing field becomes null: no `joints` fails at bake, no `clips` when a clip is looked "
 "up, "
 "no `joint_clips` or `events` when the clip is first used, no `variable` at clip init, no "
 "`interpolation` or `samples` on every evaluation (NullPointerException).",
 "Add the key; an empty object `{}` is fine for `events` and `joint_clips`.",
 R"("joint_clips": {...})", R"("joint_clips": {...}, "events": {})",
 R"("joint_clips": {...}, "events": {"0.5": "opened"})", FixKind::safe,
 "Adds `\"events\": {}` to a clip; other keys have no evident value."},
{null_value, "K104", "null-value", E, VAL, "`null` where Forge binds a value.",
 "null is never a valid joint, clip, weight, sample, event text, variable clip or setting.",
 "Guava's immutable maps and lists throw NullPointerException at load (the model fails); null "
 "`variable`, `interpolation` or `samples` throw when the clip is used.",
 "Replace null with a value, or delete the entry.", R"("lid": null)", R"("lid": {"0": [1.0]})",
 R"("lid": {"0": [1.0]})"},
{wrong_kind, "K105", "wrong-kind", E, VAL, "A value of the wrong JSON kind.",
 "Every key has a fixed kind: maps are objects, `samples` and weights are arrays of numbers, "
 "`loop` is a boolean, a joint's variable clips are an array of objects, event texts are "
 "strings.",
 "Gson throws JsonSyntaxException (the animation is skipped) or the value cannot be bound.",
 "Write the value in the documented form.", R"("samples": 90)", R"("samples": [0, 90])",
 R"("samples": [0, 90])"},
{pair_array_map, "K106", "pair-array-map", W, VAL,
 "A map written as an array of [key, value] pairs.",
 "The documented form of `joints`, `clips`, `joint_clips`, `events` and a joint's index map "
 "is an object. Gson also accepts `[[key, value], ...]`, but no other tool understands it.",
 "Gson's map adapter loads the pair form like the object form.", "Write the map as an object.",
 R"("joints": [["lid", {"0": [1.0]}]])", R"("joints": {"lid": {"0": [1.0]}})",
 R"("joints": {"lid": {"0": [1.0]}})", FixKind::safe,
 "Rewrites the pairs as an object with the same keys in the same order (not when a key "
 "repeats)."},
{duplicate_pair_key, "K107", "duplicate-pair-key", E, VAL,
 "A key repeated in a map written as pairs.",
 "In the pair-array form Gson builds the map itself and refuses repeated keys.",
 R"(JsonSyntaxException "duplicate key": the animation is skipped.)",
 "Remove the repeated pair, or write the map as an object.",
 R"("joints": [["lid", {"0": [1.0]}], ["lid", {"1": [1.0]}]])",
 R"("joints": [["lid", {"0": [1.0]}]])", R"("joints": {"lid": {"0": [1.0]}})"},
{number_as_string, "K108", "number-as-string", W, VAL, "A number written as a string.",
 "Samples and weights are numbers. Forge parses quoted numbers with Double.parseDouble, but "
 "the grammar says float and strict tools disagree.",
 R"(The string is parsed as a number (`" 2 "`, `"1e1"` and `"0x1p-1"` all work).)",
 "Remove the quotes.", R"("samples": [0, "90"])", R"("samples": [0, 90])",
 R"("samples": [0, 90])", FixKind::safe,
 "Writes the number without quotes, as the same double."},
{invalid_number, "K109", "invalid-number", E, VAL,
 "A string where a number is expected that is not a number.",
 "Forge reads a string in `samples` or a weight array with Double.parseDouble.",
 "NumberFormatException escapes the loader: the model becomes the missing model.",
 "Write a number.", R"("samples": [0, "ninety"])", R"("samples": [0, 90])",
 R"("samples": [0, 90])"},
