// THE rule table. One entry per rule, in RuleId order (a test checks the order). Facts about
// what Forge does come from ../shared/forge-behaviour.md, measured on Forge 1.12.2 and Gson 2.8.0.
#include "armlint/rules.hpp"

#include <algorithm>
#include <cctype>

namespace armlint {

namespace {

using enum RuleId;
constexpr Severity E = Severity::error;
constexpr Severity W = Severity::warning;
constexpr Severity I = Severity::info;
constexpr RuleKind SYN = RuleKind::syntax;
constexpr RuleKind VAL = RuleKind::value;
constexpr RuleKind PACK = RuleKind::pack;

constexpr Rule kRules[] = {
    // ---- S: syntax and encoding -------------------------------------------------------------
    {not_json, "S001", "not-json", E, SYN, "The file is not valid JSON.",
     "armlint reads armature files as standard JSON. Anything RapidJSON rejects is reported with "
     "its position: a missing comma or quote, a truncated file, anything after the top-level "
     "object, or the lenient forms Gson tolerates (single quotes, unquoted names, `=` or `;`).",
     "Gson throws JsonSyntaxException for real syntax errors and for anything after the top-level "
     "value; Forge logs it and the model loads with no animation. Lenient forms load in Forge but "
     "break every other JSON tool.",
     "Fix the syntax at the reported position.", R"({"joints": {} "clips": {}})",
     R"({"joints": {}, "clips": {}})", ""},
    {comment, "S002", "comment", W, SYN, "The file contains a comment.",
     "JSON has no comments. Forge's lenient reader skips `//` and `/* */` comments before or "
     "inside the top-level value, but editors, schema validators and other tools reject them.",
     "Gson in lenient mode skips the comment; the file loads.",
     R"(Remove the comment, or move the explanation into an unused key such as `"_comment"`.)",
     "{\"joints\": {}, // the lid\n \"clips\": {}}",
     R"({"joints": {}, "_comment": "the lid", "clips": {}})", "", FixKind::safe,
     "Deletes the comment (with its line when nothing else is on it)."},
    {trailing_comma, "S003", "trailing-comma", E, SYN, "A comma before a closing bracket or brace.",
     "A trailing comma is not JSON. In an object Gson rejects it outright; in an array lenient "
     "Gson "
     "adds an implicit null element, which Forge cannot bind.",
     R"(Object: JsonSyntaxException ("Expected name"), the animation is skipped. Array: the extra )"
     "null makes the model fail to load (IllegalArgumentException in `samples`/weights, "
     "NullPointerException in a joint's variable list).",
     "Delete the comma.", R"("samples": [0, 90,])", R"("samples": [0, 90])",
     R"("samples": [0, 90])", FixKind::safe, "Deletes the comma."},
    {invalid_utf8, "S004", "invalid-utf8", W, SYN, "A string contains bytes that are not UTF-8.",
     "Armature files must be UTF-8. Invalid bytes usually mean the file was saved in a legacy "
     "encoding, so names may not match what the Java code or another file uses.",
     "Gson replaces each invalid byte with U+FFFD without an error; names containing them match "
     "only other names with the same replacement.",
     "Re-save the file as UTF-8.", "\"0.5\": \"ouvert\xE9\"", R"("0.5": "ouvert")",
     R"("0.5": "opened")"},
    {empty_document, "S005", "empty-document", E, SYN, "The file is empty, blank or only comments.",
     "An armature file must hold one JSON object with `joints` and `clips`.",
     "Gson returns null; Forge stores a null animation and the model throws NullPointerException "
     "when it is baked or a clip is requested.",
     "Write the armature object, or delete the file.", "", R"({"joints": {}, "clips": {}})", ""},
    {comment_after_value, "S006", "comment-after-value", E, SYN,
     "A comment after the top-level object.",
     "Forge's reader accepts comments inside the document but checks the end of the document "
     "strictly: a comment after the closing brace is a syntax error.",
     R"(JsonIOException/JsonSyntaxException ("document not fully consumed"): the animation is )"
     "skipped.",
     "Move the comment inside the object or delete it.", R"({"joints": {}, "clips": {}} // end)",
     R"({"joints": {}, "clips": {}})", "", FixKind::safe,
     "Deletes the comment after the top-level value."},
    {top_level_not_object, "S007", "top-level-not-object", E, SYN,
     "The top-level value is not an object.",
     "An armature file is one JSON object with the keys `joints` and `clips`.",
     "An array or string is rejected at load (JsonSyntaxException, animation skipped); a literal "
     "null gives a null animation that throws NullPointerException at bake.",
     R"(Wrap the content in `{"joints": {...}, "clips": {...}}`.)",
     R"([{"joints": {}, "clips": {}}])", R"({"joints": {}, "clips": {}})", ""},
    {deep_nesting, "S008", "deep-nesting", E, SYN,
     "Values nested more than 1000 levels (`--max-depth`) deep under `joints` or `clips`.",
     "Gson 2.8.0 builds the maps under `joints` and `clips` as trees, recursively; very deep "
     "nesting (even under an unknown key) overflows the Java stack. 300 levels are known to load; "
     "100000 are known to crash; the limit depends on the thread's stack size.",
     "StackOverflowError, which is not an Exception: nothing in the model loader catches it.",
     "Flatten the value; armature files never need deep nesting.",
     R"({"joints": {}, "clips": {"c": {"x": [[[[[[ ... ]]]]]]}}})",
     R"({"joints": {}, "clips": {"c": {"x": []}}})", ""},
    {non_standard_literal, "S009", "non-standard-literal", E, SYN,
     "`NaN` or `Infinity` written as a bare literal.",
     "JSON has no NaN or Infinity. Lenient Gson reads them, but strict tools reject the file, and "
     "in an armature file they can only break a transform.",
     "Gson reads the literal as a double; as a sample it makes the joint's matrix NaN.",
     "Write a finite number.", R"("samples": [0, NaN])", R"("samples": [0, 90])",
     R"("samples": [0, 90])"},
    {byte_order_mark, "S010", "byte-order-mark", I, SYN, "The file starts with a UTF-8 BOM.",
     "A byte order mark is allowed but unnecessary in UTF-8; some JSON tools reject it.",
     "Forge skips the BOM.", "Save the file as UTF-8 without BOM.",
     "\xEF\xBB\xBF{\"joints\": {}, \"clips\": {}}", R"({"joints": {}, "clips": {}})", "",
     FixKind::safe, "Deletes the byte order mark."},
    {asm_file, "S011", "asm-file", I, SYN,
     "The file is an animation state machine, not an armature.",
     "Forge recognises files by how they are loaded, not by folder: a file with `parameters`, "
     "`states`, `transitions` or `start_state` and no `joints` is an animation state machine "
     "(some mods keep them under `armatures/`). armlint checks it as a state machine (the A "
     "rules) instead of as an armature.",
     "Forge loads it with AnimationStateMachine.load when mod code asks for it; the model loader "
     "never reads it as an armature unless a model of the same name exists.",
     "Nothing to fix if it is meant to be an ASM; consider moving it to `asms/`.",
     R"({"parameters": {}, "clips": {}, "states": ["a"], "start_state": "a"})",
     R"({"joints": {}, "clips": {}})", ""},

    // ---- K: keys and kinds ------------------------------------------------------------------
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
     "Use the key the documentation names (see the suggestion), or delete it.",
     R"("interp": "nearest")", R"("interpolation": "nearest")", R"("interpolation": "nearest")",
     FixKind::unsafe,
     "Renames the key to the one known key it is closest to, when there is exactly one."},
    {missing_key, "K103", "missing-key", E, VAL, "A required key is missing.",
     "`joints` and `clips` (top level), `joint_clips` and `events` (clip), `variable`, `type`, "
     "`interpolation` and `samples` (variable clip) are required.",
     "A missing field becomes null: no `joints` fails at bake, no `clips` when a clip is looked "
     "up, "
     "no `joint_clips` or `events` when the clip is first used, no `variable` at clip init, no "
     "`interpolation` or `samples` on every evaluation (NullPointerException).",
     "Add the key; an empty object `{}` is fine for `events` and `joint_clips`.",
     R"("joint_clips": {...})", R"("joint_clips": {...}, "events": {})",
     R"("joint_clips": {...}, "events": {"0.5": "opened"})", FixKind::safe,
     "Adds `\"events\": {}` to a clip or `\"type\": \"uniform\"` to a variable clip; other keys "
     "have no evident value."},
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

    // ---- J: joints --------------------------------------------------------------------------
    {invalid_element_index, "J201", "invalid-element-index", E, VAL,
     "A joint's element index key is not an integer.",
     R"(The keys of a joint are model element indices: decimal integers such as "0" or "12".)",
     "Integer.parseInt throws NumberFormatException when the model is baked; the baker uses the "
     "missing model for the whole block.",
     "Use the 0-based index of the element in the model's `elements` list.",
     R"("lid": {"0.0": [1.0]})", R"("lid": {"0": [1.0]})", R"("lid": {"0": [1.0]})"},
    {colliding_element_index, "J202", "colliding-element-index", E, VAL,
     "Two index keys of one joint name the same element.",
     R"("1" and "01" are different JSON keys but the same element index.)",
     "IllegalArgumentException (duplicate key) at bake: the whole model becomes the missing model.",
     "Keep one entry per element.", R"("lid": {"0": [1.0], "00": [0.5]})", R"("lid": {"0": [1.0]})",
     R"("lid": {"0": [1.0]})"},
    {unusual_element_index, "J203", "unusual-element-index", W, VAL,
     "An index key with a sign or a leading zero.",
     "Element indices are written as plain non-negative integers. A negative index never names "
     "an element; `+2` and `01` work but look like mistakes.",
     "Integer.parseInt accepts the key; a negative index never matches, so the entry does nothing.",
     "Write the plain index (`2`, `1`).", R"("lid": {"+0": [1.0]})", R"("lid": {"0": [1.0]})",
     R"("lid": {"0": [1.0]})", FixKind::safe,
     "Writes the index as the plain integer Integer.parseInt reads (not for negative ones)."},
    {empty_weights, "J204", "empty-weights", E, VAL, "A weight array with no weight.",
     R"(Each element entry needs exactly one weight: `"0": [1.0]`.)",
     "Forge reads weights[0]: ArrayIndexOutOfBoundsException at render time, as soon as the joint "
     "is not at identity.",
     "Write one weight, usually 1.0.", R"("lid": {"0": []})", R"("lid": {"0": [1.0]})",
     R"("lid": {"0": [1.0]})"},
    {extra_weights, "J205", "extra-weights", W, VAL, "A weight array with more than one weight.",
     "The documentation expects exactly one value in the array.",
     "Only the first weight is used; the rest are ignored.", "Keep only the first weight.",
     R"("lid": {"0": [1.0, 0.5]})", R"("lid": {"0": [1.0]})", R"("lid": {"0": [1.0]})",
     FixKind::safe, "Deletes every weight after the first."},
    {non_finite_weight, "J206", "non-finite-weight", E, VAL,
     "A weight that is NaN, infinite or beyond float range.",
     "A weight is averaged into the element's matrix.",
     "The weighted average becomes NaN or infinite and the element is drawn with a broken "
     "transform.",
     "Use a weight between 0 and 1.", R"("lid": {"0": [1e39]})", R"("lid": {"0": [1.0]})",
     R"("lid": {"0": [1.0]})"},
    {weight_out_of_range, "J207", "weight-out-of-range", W, VAL, "A weight outside [0, 1].",
     "The documentation defines weights between 0 and 1.",
     "Forge divides by the sum of weights: a lone weight of 2 acts like 1; negative weights can "
     "cancel other joints or make the element untransformed (sum <= 1e-5).",
     "Use a weight between 0 and 1.", R"("lid": {"0": [2]})", R"("lid": {"0": [1.0]})",
     R"("lid": {"0": [1.0]})", FixKind::unsafe, "Clamps the weight into [0, 1]."},
    {zero_weight, "J208", "zero-weight", W, VAL, "A weight of 0.",
     "A joint with weight 0 contributes nothing to the element.",
     "If no other joint moves the element, the sum of weights is below 1e-5 and the element is "
     "drawn untransformed.",
     "Use a positive weight, or remove the element from the joint.", R"("lid": {"0": [0]})",
     R"("lid": {"0": [1.0]})", R"("lid": {"0": [1.0]})"},
    {undeclared_joint, "J209", "undeclared-joint", E, VAL,
     "`joint_clips` names a joint that `joints` does not declare.",
     "A clip can only move joints that exist; an undeclared name is usually a typo.",
     "Forge evaluates the variables but no element follows them: the clip does nothing there.",
     "Declare the joint under `joints` or fix the name.", R"("joint_clips": {"lidd": [)",
     R"("joint_clips": {"lid": [)", R"("joint_clips": {"lid": [)", FixKind::unsafe,
     "Renames the joint to the one declared joint it is closest to, when there is exactly one."},
    {unused_joint, "J210", "unused-joint", I, VAL, "A joint that no clip animates.",
     "Every declared joint is usually moved by at least one clip.",
     "The joint's elements are never transformed.", "Animate the joint in a clip, or remove it.",
     R"("joints": {"lid": {"0": [1.0]}, "spare": {"1": [1.0]}})",
     R"("joints": {"lid": {"0": [1.0]}})", R"("joints": {"lid": {"0": [1.0]}})"},
    {empty_joint, "J211", "empty-joint", I, VAL, "A joint that controls no element.",
     "A joint with an empty index map moves nothing.", "Nothing is drawn differently.",
     "Add the element indices the joint moves, or remove the joint.", R"("lid": {})",
     R"("lid": {"0": [1.0]})", R"("lid": {"0": [1.0]})"},

    // ---- C: clips ---------------------------------------------------------------------------
    {missing_loop, "C301", "missing-loop", W, VAL, "A clip without `loop` (or with `loop: null`).",
     "The documentation lists `loop` for every clip; leaving it out hides a decision.",
     "Missing or null means false: the clip does not loop (and its time still wraps at 1).",
     R"(Write `"loop": true` or `"loop": false`.)", R"({"joint_clips")",
     R"({"loop": true, "joint_clips")", R"({"loop": true, "joint_clips")", FixKind::safe,
     "Adds `\"loop\": false` (or replaces `null` with `false`), what Forge reads."},
    {loop_as_string, "C302", "loop-as-string", W, VAL, "`loop` written as a string.",
     "`loop` is a boolean.",
     R"(Boolean.parseBoolean: only "true" in any case is true; "yes" or "1" mean false.)",
     "Write `true` or `false` without quotes.", R"("loop": "true")", R"("loop": true)",
     R"("loop": true)", FixKind::safe,
     "Writes the boolean Boolean.parseBoolean reads from the string."},
    {empty_clip, "C303", "empty-clip", I, VAL, "A clip that animates nothing and fires no events.",
     "Such clips are sometimes used as a rest pose on purpose; otherwise they are unfinished.",
     "The clip is the identity: nothing moves.", "Add joint clips or events, or remove it.",
     R"("joint_clips": {}, "events": {})", R"("joint_clips": {...}, "events": {"0.5": "opened"})",
     R"("joint_clips": {...}, "events": {"0.5": "opened"})"},
    {non_looping_events_hang, "C304", "non-looping-events-hang", E, VAL,
     "A non-looping clip with two or more events.",
     "Forge never updates the stored time of a non-looping clip, so every event offset is "
     "+Infinity.",
     "The first poll that fires an event with an earlier event hangs the client thread forever "
     "(`while (key + inf >= stop + 1) stop++` stops counting at 2^24): the game freezes.",
     "Make the clip loop, or keep at most one event in it.",
     R"("loop": false, ...{"0.25": "a", "0.75": "b"})",
     R"("loop": true, ...{"0.25": "a", "0.75": "b"})", R"("loop": true, ...{"0.5": "opened"})"},

    // ---- V: variable clips ------------------------------------------------------------------
    {unknown_variable, "V401", "unknown-variable", E, VAL, "`variable` is not one of the 14.",
     "Valid names (case-sensitive): offset_x/y/z, scale, scale_x/y/z, axis_x/y/z, angle, "
     "origin_x/y/z.",
     "Gson turns an unknown name into null; EnumSet.add(null) throws NullPointerException when the "
     "clip is first used, and the clip fails on every later use too.",
     "Use one of the 14 names (see the suggestion).", R"("variable": "Angle")",
     R"("variable": "angle")", R"("variable": "angle")", FixKind::unsafe,
     "Replaces the name with the one variable it is closest to, when there is exactly one."},
    {type_not_uniform, "V402", "type-not-uniform", E, VAL, R"(`type` is not "uniform".)",
     R"(The documentation: the type attribute is currently ignored, but must be "uniform".)",
     R"(Forge never reads `type`; any value behaves like "uniform".)",
     R"(Write `"type": "uniform"`.)", R"("type": "keyframed")", R"("type": "uniform")",
     R"("type": "uniform")", FixKind::safe, "Writes `\"uniform\"` (Forge never reads `type`)."},
    {unknown_interpolation, "V403", "unknown-interpolation", E, VAL,
     "`interpolation` is not `linear` or `nearest`.",
     "Only `linear` and `nearest` exist (case-sensitive).",
     "Gson turns an unknown name into null; every evaluation of that variable throws "
     "NullPointerException at render time.",
     "Use `linear` or `nearest`.", R"("interpolation": "LINEAR")", R"("interpolation": "linear")",
     R"("interpolation": "linear")", FixKind::unsafe,
     "Replaces the name with the one interpolation it is closest to, when there is exactly one."},
    {empty_samples, "V404", "empty-samples", E, VAL, "`samples` is an empty array.",
     "A variable needs at least one sample.",
     "Every evaluation throws ArrayIndexOutOfBoundsException at render time.",
     "Add the sample values.", R"("samples": [])", R"("samples": [0, 90])",
     R"("samples": [0, 90])"},
    {non_finite_sample, "V405", "non-finite-sample", E, VAL, "A sample that is NaN or infinite.",
     "Samples are finite floats.",
     "The whole 4x4 matrix becomes NaN (except the entry holding an infinite translation); "
     "interpolating towards an infinite sample gives NaN.",
     "Write a finite number.", R"("samples": [0, "Infinity"])", R"("samples": [0, 90])",
     R"("samples": [0, 90])"},
    {sample_out_of_range, "V406", "sample-out-of-range", E, VAL,
     "A sample beyond the range of a float.",
     "Samples are stored as 32-bit floats (largest about 3.4e38).",
     "The double is cast to float and becomes Infinity, then NaN in the matrix.",
     "Use a smaller value.", R"("samples": [0, 1e39])", R"("samples": [0, 90])",
     R"("samples": [0, 90])"},
    {duplicate_variable, "V407", "duplicate-variable", E, VAL,
     "The same variable twice in one joint's list.",
     "Each variable may be animated once per joint per clip.",
     "IllegalArgumentException when the clip is first used; the clip fails for good.",
     "Merge the two variable clips into one.", R"({"variable": "axis_x")",
     R"({"variable": "angle")", R"({"variable": "angle")"},
    {single_sample_linear, "V408", "single-sample-linear", E, VAL,
     "A single-sample `linear` variable in a non-looping clip.",
     "With one sample and no loop the clip has length 0, so Forge indexes sample -1.",
     "ArrayIndexOutOfBoundsException on every evaluation (`nearest` works: it picks sample 0).",
     "Use `nearest` for a constant, add a second sample, or make the clip loop.",
     R"("loop": false, ..."linear", "samples": [1])",
     R"("loop": false, ..."nearest", "samples": [1])",
     R"("loop": true, ..."nearest", "samples": [1])"},
    {angle_without_axis, "V409", "angle-without-axis", W, VAL,
     "`angle` is animated but the joint has no axis.",
     "A rotation needs an axis: add axis_x, axis_y or axis_z to the same joint.",
     "With no axis the quaternion is all zeros: the angle is silently ignored.",
     "Add an axis variable (e.g. `axis_y` with samples [1]).", R"({"variable": "offset_x")",
     R"({"variable": "axis_x")", R"({"variable": "axis_x")"},
    {axis_without_angle, "V410", "axis-without-angle", W, VAL,
     "An axis is animated but the joint has no `angle`.", "An axis alone does not rotate anything.",
     "An axis with no angle means angle 0: the identity.",
     "Add an `angle` variable or remove the axis.", R"({"variable": "offset_y")",
     R"({"variable": "angle")", R"({"variable": "angle")"},

    // ---- E: events --------------------------------------------------------------------------
    {invalid_event_time, "E501", "invalid-event-time", E, VAL,
     "An event time that is not a number.", "Event keys are times, read with Float.parseFloat.",
     "NumberFormatException on the clip's first use; the clip works afterwards but without any "
     "events.",
     R"(Write the time as a number between 0 and 1, e.g. "0.5".)", R"("half": "opened")",
     R"("0.5": "opened")", R"("0.5": "opened")"},
    {non_finite_event_time, "E502", "non-finite-event-time", E, VAL,
     "An event time that is NaN or infinite.", "An event time is a point between 0 and 1.",
     "In looping clips NaN and Infinity times fire on almost every poll.",
     "Write a finite time between 0 and 1.", R"("NaN": "opened")", R"("0.5": "opened")",
     R"("0.5": "opened")"},
    {event_time_out_of_range, "E503", "event-time-out-of-range", W, VAL,
     "An event time outside [0, 1].",
     "The clip's time runs from 0 to 1; events are usually placed inside that range.",
     "Only the fractional part of the time is polled; negative times and times above 1 are "
     "reached only through Forge's wrap-around rules.",
     "Use a time between 0 and 1.", R"("1.5": "opened")", R"("0.5": "opened")",
     R"("0.5": "opened")"},
    {unusual_event_time, "E504", "unusual-event-time", W, VAL,
     "An event time written in an unusual form.",
     R"(Write times as plain decimals (`0.5`). Forms like `" 0.5"`, `+0.5`, `5e-1`, `0x1p-1` or )"
     "`0.5f` work in Java only.",
     "Float.parseFloat accepts the form.", "Write the plain decimal.", R"("+0.5": "opened")",
     R"("0.5": "opened")", R"("0.5": "opened")", FixKind::safe,
     "Writes the time in its plain form, the same float."},
    {duplicate_event_time, "E505", "duplicate-event-time", W, VAL,
     "Two event times that are the same float.",
     R"(`"0.5"` and `"0.50"` are different keys but the same time.)",
     "The events collapse: the key later in the file wins and the other event never fires.",
     "Keep one event per time.", R"("0.5": "opened", "0.50": "closed")", R"("0.5": "opened")",
     R"("0.5": "opened")", FixKind::safe,
     "Deletes the earlier event, which Forge replaces with the later one (only for times that are "
     "the same float)."},
    {event_not_string, "E506", "event-not-string", W, VAL, "An event text that is not a string.",
     "Event texts are strings.",
     R"(Gson converts numbers and booleans to text (`5` becomes "5", but `-0` becomes "0").)",
     "Quote the event text.", R"("0.5": 5)", R"("0.5": "5")", R"("0.5": "opened")"},
    {unknown_special_event, "E507", "unknown-special-event", W, VAL,
     "An event text starting with `!` that Forge does not know.",
     "The animation state machine consumes every event whose text starts with `!`. The only "
     "special event is `!transition:NAME`.",
     R"(Forge logs "Unknown special event" and drops the event; the mod's handleEvents never )"
     "sees it.",
     "Use `!transition:STATE`, or drop the `!` so the mod receives the event.",
     R"("0.5": "!action:open")", R"("0.5": "action:open")", R"("0.5": "opened")"},

    // ---- M: models, across the pack ---------------------------------------------------------
    {missing_model, "M601", "missing-model", W, PACK,
     "An armature without the model of the same name.",
     "Forge reads `assets/<ns>/armatures/<P>.json` only as the armature of the model "
     "`assets/<ns>/models/<P>.json` (same namespace and sub-path). Without that model nothing "
     "ever loads the armature.",
     "The vanilla model loader never asks for the file: no clip of it can play, and a state "
     "machine's `<model>@<clip>` reference finds no clip (an identity clip).",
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
    // ---- A: animation state machines --------------------------------------------------------
    {unknown_start_state, "A701", "unknown-start-state", E, VAL,
     "The start state is not a state with a clip.",
     "`start_state` must be listed in `states` and be a key of `clips`: the clip of that name is "
     "what the machine plays first.",
     R"(IllegalStateException "unknown state: <name>" escapes AnimationStateMachine.load to the )"
     "mod's code, usually a tile entity's constructor: the game crashes when the block is placed "
     "or loaded.",
     "Name a state that is in `states` and has a clip, or add the state and its clip.",
     R"({"parameters": {}, "clips": {"idle": "#identity"}, "states": ["idle"], "transitions": {}, "start_state": "open"})",
     R"({"parameters": {}, "clips": {"idle": "#identity"}, "states": ["idle"], "transitions": {}, "start_state": "idle"})",
     ""},
    {state_without_clip, "A702", "state-without-clip", E, VAL, "A state without a clip.",
     "A state plays the clip of its own name; a state that `clips` lacks cannot be entered.",
     R"(The file loads, but a transition to the state throws IllegalStateException "unknown )"
     R"(state: <name>" at run time: a "Rendering Block Entity" crash.)",
     "Add a clip named after the state (\"#identity\" for a still pose), or remove the state.",
     R"({"parameters": {}, "clips": {"idle": "#identity"}, "states": ["idle", "open"], "transitions": {"idle": "open"}, "start_state": "idle"})",
     R"({"parameters": {}, "clips": {"idle": "#identity", "open": "#identity"}, "states": ["idle", "open"], "transitions": {"idle": "open"}, "start_state": "idle"})",
     ""},
    {transition_from_unknown_state, "A703", "transition-from-unknown-state", W, VAL,
     "A transition from a name that is not a state.",
     "The keys of `transitions` are the states a transition starts from; a key that is not in "
     "`states` is usually a typo or a state that was removed.",
     "It loads and is never used.", "Use the state's name, or delete the entry.",
     R"({"parameters": {}, "clips": {"idle": "#identity"}, "states": ["idle"], "transitions": {"stopped": "idle"}, "start_state": "idle"})",
     R"({"parameters": {}, "clips": {"idle": "#identity"}, "states": ["idle"], "transitions": {"idle": "idle"}, "start_state": "idle"})",
     ""},
    {transition_to_unknown_state, "A704", "transition-to-unknown-state", E, VAL,
     "A transition to a name that is not a state with a clip.",
     "Every target in `transitions` must be listed in `states` and have a clip.",
     R"(The file loads; taking the transition throws IllegalStateException "unknown state: )"
     R"(<name>" at run time.)",
     "Use the state's name, or add the state and its clip.",
     R"({"parameters": {}, "clips": {"idle": "#identity"}, "states": ["idle"], "transitions": {"idle": "opn"}, "start_state": "idle"})",
     R"({"parameters": {}, "clips": {"idle": "#identity"}, "states": ["idle"], "transitions": {"idle": "idle"}, "start_state": "idle"})",
     ""},
    {invalid_clip, "A705", "invalid-clip", E, VAL, "A clip Forge cannot read.",
     "A clip is \"#identity\", \"#clip\", \"<model>@<clip>\", or an array: [\"apply\", clip, "
     "time], [\"slerp\", from, to, input, progress] or [\"trigger_positive\", clip, time, "
     "event], with exactly that many elements and the head spelled in lower case.",
     R"(Gson's clip reader throws; Forge logs "Exception loading Animation State Machine" and )"
     "uses an empty machine (one state `missingno`): the block is not animated, and the mod's "
     "first transition crashes.",
     "Use one of the forms above.",
     R"({"parameters": {}, "clips": {"idle": ["Apply", "#identity", 0]}, "states": ["idle"], "transitions": {}, "start_state": "idle"})",
     R"({"parameters": {}, "clips": {"idle": ["apply", "#identity", 0]}, "states": ["idle"], "transitions": {}, "start_state": "idle"})",
     ""},
    {clip_without_at, "A706", "clip-without-at", E, VAL,
     "A clip string that is neither a `#` reference nor `<model>@<clip>`.",
     "A clip string without a leading `#` names a model's clip, `<model>@<clip>`; without the "
     "`@` it names nothing.",
     "StringIndexOutOfBoundsException escapes AnimationStateMachine.load to the mod's code: the "
     "game crashes.",
     "Add the clip name (`mymod:block/chest@open`), or write `#name` for a clip of this file.",
     R"({"parameters": {}, "clips": {"idle": "mymod:block/chest"}, "states": ["idle"], "transitions": {}, "start_state": "idle"})",
     R"({"parameters": {}, "clips": {"idle": "mymod:block/chest@idle"}, "states": ["idle"], "transitions": {}, "start_state": "idle"})",
     ""},
    {invalid_time_value, "A707", "invalid-time-value", E, VAL, "A time value Forge cannot read.",
     "A time value is a number, \"#identity\", \"#parameter\", [\"compose\", g, f] or an "
     "arithmetic array whose head is made of the operator characters + - * / m M r R f F. A "
     "quoted number (\"0.5\") is not a number here.",
     R"(Gson's time value reader throws; Forge logs "Exception loading Animation State Machine" )"
     "and uses an empty machine: the block is not animated.",
     "Write the number without quotes, or use one of the forms above.",
     R"({"parameters": {"speed": "0.5"}, "clips": {"idle": "#identity"}, "states": ["idle"], "transitions": {}, "start_state": "idle"})",
     R"({"parameters": {"speed": 0.5}, "clips": {"idle": "#identity"}, "states": ["idle"], "transitions": {}, "start_state": "idle"})",
     "", FixKind::safe, "A number in quotes: writes it without quotes, as the same float."},
    {missing_operator_argument, "A708", "missing-operator-argument", E, VAL,
     "An arithmetic time value with fewer arguments than operators.",
     "Each operator character takes the argument at its position: `[\"-/\", offset, length]` "
     "has two.",
     "It loads; every evaluation throws IndexOutOfBoundsException (wrapped in "
     "UncheckedExecutionException): a \"Rendering Block Entity\" crash once the clip plays.",
     "Give one argument per operator character.",
     R"({"parameters": {"t": ["-/", 0.5]}, "clips": {"idle": "#identity"}, "states": ["idle"], "transitions": {}, "start_state": "idle"})",
     R"({"parameters": {"t": ["-/", 0.5, 2]}, "clips": {"idle": "#identity"}, "states": ["idle"], "transitions": {}, "start_state": "idle"})",
     ""},
    {extra_operator_argument, "A709", "extra-operator-argument", W, VAL,
     "An arithmetic time value with more arguments than operators.",
     "Each operator character takes the argument at its position; arguments after the last "
     "character are never used.",
     "Silently ignored.", "Delete the extra arguments, or add the operators they were meant for.",
     R"({"parameters": {"t": ["/", 2, 3]}, "clips": {"idle": "#identity"}, "states": ["idle"], "transitions": {}, "start_state": "idle"})",
     R"({"parameters": {"t": ["/", 2]}, "clips": {"idle": "#identity"}, "states": ["idle"], "transitions": {}, "start_state": "idle"})",
     ""},
    {undefined_clip, "A710", "undefined-clip", E, VAL,
     "A `#clip` reference to no clip of this file.",
     "In a clip's place, `#name` names an entry of this file's `clips` (mod code cannot supply "
     "clips).",
     R"(It loads; the first time a state that uses it plays, IllegalArgumentException "Couldn't )"
     R"(resolve clip <name>" is thrown: a "Rendering Block Entity" crash.)",
     "Use the name of a clip in `clips` (see the suggestion), or add the clip.",
     R"({"parameters": {}, "clips": {"idle": "#rest"}, "states": ["idle"], "transitions": {}, "start_state": "idle"})",
     R"({"parameters": {}, "clips": {"idle": "#rest", "rest": "#identity"}, "states": ["idle"], "transitions": {}, "start_state": "idle"})",
     ""},
    {parameter_from_code, "A711", "parameter-from-code", I, VAL,
     "Parameters this file uses but does not define: the mod's code must supply them.",
     "A `#name` in a time value's place is looked up in `parameters` first, then among the "
     "custom parameters the mod passes to ModelLoaderRegistry.loadASM (`cycle_length`, "
     "`click_time`, ...). armlint cannot see the mod's code, so it lists them once per file. "
     "Declare the ones your code supplies in the configuration (`asm-parameters`): then every "
     "other undefined name is an error (A712).",
     R"(A name in neither place throws IllegalArgumentException "Couldn't resolve parameter )"
     "value <name>\" the first time it is evaluated.",
     "Make sure the mod's code supplies them, and list them under `asm-parameters` in "
     "armlint.toml.",
     R"({"parameters": {}, "clips": {"idle": ["apply", "#identity", "#click_time"]}, "states": ["idle"], "transitions": {}, "start_state": "idle"})",
     R"({"parameters": {"click_time": 0}, "clips": {"idle": ["apply", "#identity", "#click_time"]}, "states": ["idle"], "transitions": {}, "start_state": "idle"})",
     ""},
    {undefined_parameter, "A712", "undefined-parameter", E, VAL,
     "A `#parameter` defined neither in the file nor in the configuration's `asm-parameters`.",
     "When the configuration lists the parameters the mod's code supplies (`asm-parameters`), "
     "every other name must be a key of `parameters`.",
     R"(IllegalArgumentException "Couldn't resolve parameter value <name>" the first time it is )"
     "evaluated: a \"Rendering Block Entity\" crash.",
     "Define the parameter, fix its name (see the suggestion), or add it to `asm-parameters`. "
     "(The examples assume `asm-parameters = [\"click_time\"]`.)",
     R"({"parameters": {}, "clips": {"idle": ["apply", "#identity", "#clik_time"]}, "states": ["idle"], "transitions": {}, "start_state": "idle"})",
     R"({"parameters": {}, "clips": {"idle": ["apply", "#identity", "#click_time"]}, "states": ["idle"], "transitions": {}, "start_state": "idle"})",
     ""},
    {reference_cycle, "A713", "reference-cycle", E, VAL,
     "Clips or parameters that refer to themselves, directly or through others.",
     "`#name` references are followed when a clip or time value is evaluated; a loop never ends.",
     "It loads; the first evaluation recurses until StackOverflowError: a \"Rendering Block "
     "Entity\" crash.",
     "Break the loop: one of the entries must not refer back.",
     R"({"parameters": {}, "clips": {"idle": "#idle"}, "states": ["idle"], "transitions": {}, "start_state": "idle"})",
     R"({"parameters": {}, "clips": {"idle": "#identity"}, "states": ["idle"], "transitions": {}, "start_state": "idle"})",
     ""},
    {unreachable_identity_name, "A714", "unreachable-identity-name", W, VAL,
     "A clip or parameter named `identity`.",
     "`#identity` always means the identity clip or time value, so an entry named `identity` "
     "can never be referenced.",
     "The entry is never used (a state named `identity` still plays it).",
     "Rename the entry, and the references to it.",
     R"({"parameters": {"identity": 2}, "clips": {"idle": "#identity"}, "states": ["idle"], "transitions": {}, "start_state": "idle"})",
     R"({"parameters": {"scale": 2}, "clips": {"idle": "#identity"}, "states": ["idle"], "transitions": {}, "start_state": "idle"})",
     ""},
    {model_clip_not_found, "A715", "model-clip-not-found", E, PACK,
     "A `<model>@<clip>` reference that finds no clip.",
     "`mymod:block/chest@open` is the clip `open` of the armature `assets/mymod/armatures/block/"
     "chest.json`, read through the model `assets/mymod/models/block/chest.json`. The location "
     "is lower-cased and nothing is trimmed: a leading `/`, a `.json` suffix or a one-letter "
     "namespace all name other files.",
     R"(Forge logs "Unable to find clip <clip> in the model <location>" and plays an identity )"
     "clip instead: the block is drawn but does not move.",
     "Fix the location or the clip name (see the suggestion).",
     R"("open": "mymod:block/chest.json@open")", R"("open": "mymod:block/chest@open")", ""},
    {armature_without_clips, "A716", "armature-without-clips", E, PACK,
     "A `<model>@<clip>` reference to an armature that has no `clips` key.",
     "The armature a state machine plays from must have a `clips` object.",
     "NullPointerException in the model's getClip escapes AnimationStateMachine.load to the "
     "mod's code: the game crashes.",
     "Add `\"clips\": {...}` with the clip to the armature.", R"(armature: {"joints": {...}})",
     R"(armature: {"joints": {...}, "clips": {"open": {...}}})", ""},
    {transition_event_target, "A717", "transition-event-target", E, PACK,
     "A `!transition:NAME` event the state machine cannot take.",
     "When a state plays an armature clip, each `!transition:NAME` event of that clip makes the "
     "machine go to NAME: NAME must be a state with a clip, and `transitions` must list the "
     "edge from the playing state.",
     R"(IllegalStateException "unknown state: NAME", or IllegalArgumentException "no transition )"
     R"(from current clip ..." when the event fires: a "Rendering Block Entity" crash.)",
     "Use a state's name, or add the edge to `transitions`.",
     R"("0.5": "!transition:closed" without "open": ["closed"] in transitions)",
     R"("0.5": "!transition:closed" with "open": ["closed"] in transitions)", ""},
};

static_assert(std::size(kRules) == kRuleCount, "every RuleId needs exactly one table entry");

bool iequals(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) ==
                      std::tolower(static_cast<unsigned char>(y));
           });
}

}  // namespace

std::string example_document(const Rule& rule, std::string_view fragment) {
    const std::string_view base = kExampleArmature;
    const std::string_view target = rule.example_target;
    if (target.empty()) return std::string(fragment);
    constexpr std::string_view kGap = "...";
    const std::size_t target_gap = target.find(kGap);
    if (target_gap == std::string_view::npos) {
        std::string out(base);
        const std::size_t at = out.find(target);
        if (at != std::string::npos) out.replace(at, target.size(), fragment);
        return out;
    }
    // "A...B": from the first A to the first B after it; a fragment "C...D" keeps what was in
    // between, a fragment without "..." replaces all of it.
    const std::string_view before = target.substr(0, target_gap);
    const std::string_view after = target.substr(target_gap + kGap.size());
    const std::size_t from = base.find(before);
    if (from == std::string_view::npos) return std::string(base);
    const std::size_t middle = from + before.size();
    const std::size_t to = base.find(after, middle);
    if (to == std::string_view::npos) return std::string(base);
    std::string replacement(fragment);
    if (const std::size_t gap = fragment.find(kGap); gap != std::string_view::npos) {
        replacement = std::string(fragment.substr(0, gap)) +
                      std::string(base.substr(middle, to - middle)) +
                      std::string(fragment.substr(gap + kGap.size()));
    }
    return std::string(base.substr(0, from)) + replacement +
           std::string(base.substr(to + after.size()));
}

std::string_view fix_kind_name(FixKind kind) {
    switch (kind) {
        case FixKind::none:
            return "none";
        case FixKind::safe:
            return "safe";
        case FixKind::unsafe:
            return "unsafe";
    }
    return "none";
}

std::span<const Rule> all_rules() {
    return kRules;
}

const Rule& rule_info(RuleId id) {
    return kRules[static_cast<std::size_t>(id)];
}

const Rule* find_rule(std::string_view code_or_name) {
    for (const Rule& r : kRules) {
        if (iequals(r.code, code_or_name) || r.name == code_or_name) return &r;
    }
    return nullptr;
}

std::string_view severity_name(Severity s) {
    switch (s) {
        case Severity::error:
            return "error";
        case Severity::warning:
            return "warning";
        case Severity::info:
            return "info";
    }
    return "error";
}

std::optional<Severity> severity_from_name(std::string_view name) {
    if (name == "error") return Severity::error;
    if (name == "warning") return Severity::warning;
    if (name == "info") return Severity::info;
    return std::nullopt;
}

}  // namespace armlint
