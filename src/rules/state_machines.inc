// Rows of THE rule table (src/rules.cpp, which includes this file inside kRules): A: animation state machines.
// In RuleId order; a test checks it.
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
 "Use the name of a clip in `clips`, or add the clip.",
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
 "Define the parameter, fix its name, or add it to `asm-parameters`. "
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
 "Fix the location or the clip name so that both name files and a clip that exist.",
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
 "Each `!transition:NAME` event a state can fire makes the machine go to NAME: NAME must be a "
 "state with a clip, and `transitions` must list the edge from that state. The events come "
 "from the armature clips the state's tree plays (directly, through `apply`, either side of a "
 "`slerp`) and from its `trigger_positive` clips; an `apply` or `slerp` held at a constant "
 "time fires none.",
 R"(IllegalStateException "unknown state: NAME", or IllegalArgumentException "no transition )"
 R"(from current clip ..." when the event fires: a "Rendering Block Entity" crash.)",
 "Use a state's name, or add the edge to `transitions`.",
 R"("0.5": "!transition:closed" without "open": ["closed"] in transitions)",
 R"("0.5": "!transition:closed" with "open": ["closed"] in transitions)", ""},
{event_never_fires, "A718", "event-never-fires", W, VAL,
 "An event that no poll of the clip can fire.",
 "An animation state machine polls a clip's events over the window between two frames; only "
 "the fractional parts of the window's ends count. In a clip that does not loop, an event at "
 "exactly `1` is never inside a window: armlint polls the clip with the windows that could "
 "fire it, as Forge's pastEvents does, and none does.",
 "Forge's pastEvents starts at the newest event not after the window's end (whose fraction is "
 "below 1) and only goes back: the event never fires, and a `!transition:` there never "
 "happens. In a looping clip the same event fires through the wrap to the last event.",
 "Move the event just below 1 (e.g. `0.99`), or make the clip loop.",
 R"("loop": false, ...{"1": "opened"})", R"("loop": false, ...{"0.99": "opened"})",
 R"("loop": true, ...{"0.5": "opened"})"},
