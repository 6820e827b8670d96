// Rows of THE rule table (src/rules.cpp, which includes this file inside kRules): S: syntax and encoding.
// In RuleId order; a test checks it.
{not_json, "S001", "not-json", E, SYN, "The file is not valid JSON.",
 "armlint reads files as JSON, with the lenient forms Forge's Gson accepts (rule S013). "
 "Anything else that is not JSON is reported with its position: a missing comma or quote, a "
 "truncated file, anything after the top-level object. armlint cannot read past it: the rest "
 "of the file is not checked. (An unquoted number Gson reads as a string, such as `.5` or `01`, "
 "and a one-letter unquoted name are reported here too.)",
 "Gson throws JsonSyntaxException for real syntax errors and for anything after the top-level "
 "value; Forge logs it and the model loads with no animation.",
 "Fix the syntax at the reported position.", R"({"joints": {} "clips": {}})",
 R"({"joints": {}, "clips": {}})", ""},
{comment, "S002", "comment", W, SYN, "The file contains a comment.",
 "JSON has no comments. Forge's lenient reader skips `//`, `/* */` and `#` comments before or "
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
{armature_outside_armatures, "S012", "armature-outside-armatures", I, PACK,
 "The file is an armature, kept outside `armatures/`.",
 "armlint judges a file by its content as well as its folder: a file with `joints`, or with "
 "`clips` whose entries are objects, is an armature wherever it is kept (here under `asms/` or "
 "another folder of the pack), and is checked as one. The examples are the same file, kept at "
 "`assets/m/asms/block/door.json` (bad) and at `assets/m/armatures/block/door.json` (good).",
 "Forge's model loader reads the armature of the model `models/<P>.json` only from "
 "`armatures/<P>.json`; from any other folder it never loads this file as an armature, and an "
 "ASM that loads it fails on its first token.",
 "Move the file to `armatures/`, under the path of its model.",
 R"({"joints": {}, "clips": {}})", R"({"joints": {}, "clips": {}})", ""},
{lenient_syntax, "S013", "lenient-syntax", W, SYN, "Syntax only Gson's lenient mode accepts.",
 "Forge reads files with Gson in lenient mode, which accepts names and strings in single quotes "
 "or without quotes, `=` or `=>` between a name and its value, `;` between members, and "
 "`True` or `NULL` in any case. armlint reads them as Forge does and checks the rest of the "
 "file, but editors, schema validators and other JSON tools reject them.",
 "Gson's lenient mode reads it as the JSON it stands for, so Forge loads the file; other JSON "
 "tools (editors, the schema) reject it.",
 "Write the JSON form: double quotes, `:` and `,`.", R"({'joints': {}, clips = {}})",
 R"({"joints": {}, "clips": {}})", "", FixKind::safe,
 "Writes the JSON form: double quotes (with `\\\"` and `'` inside as needed), `:` and `,`."},
