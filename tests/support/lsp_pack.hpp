// The pack and the helpers the protocol tests of `armlint lsp` share (tests/cli_lsp_*_test.cpp).
#pragma once

#include <rapidjson/document.h>

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "pack/input_path.hpp"
#include "support/checking.hpp"  // read_file
#include "support/lsp_client.hpp"
#include "support/temp_dir.hpp"

namespace armlint::testing {

// An armature without `loop` (C301, fixable), with an empty clip (C303, info) and an unused
// joint (J210, info), whose joint names element 2 of its model.
inline constexpr const char* kArmature =
    "{\n"
    "  \"joints\": {\"lid\": {\"2\": [1.0]}},\n"
    "  \"clips\": {\"open\": {\"joint_clips\": {}, \"events\": {}}}\n"
    "}\n";

// A model with this many elements.
std::string model_with(int elements);

struct Pack {
    TempDir dir;
    std::string armature, model;
    explicit Pack(const std::string& name, int elements = 1) : dir(name) {
        armature = real_path(dir.write("assets/mod/armatures/block/lid.json", kArmature));
        model = real_path(dir.write("assets/mod/models/block/lid.json", model_with(elements)));
    }
};

std::string uri(const std::string& path);
bool has(const std::vector<std::string>& codes, const std::string& code);

// The publishDiagnostics for `uri` whose codes satisfy `wanted` (earlier ones are skipped).
Message diagnostics_where(LspClient& client, const std::string& file_uri,
                          const std::function<bool(const std::vector<std::string>&)>& wanted);
// The first diagnostic of a publishDiagnostics with this code; nullptr when none.
const rapidjson::Value* diagnostic_with(const rapidjson::Document& publish, std::string_view code);

// Applies LSP TextEdits (line/character over ASCII text) to `text`, last first.
std::string apply_edits(std::string text, const rapidjson::Value& edits);
// A codeAction request's params for the empty range at line:character (`only`: one kind).
std::string code_action_params(const std::string& file_uri, int line, int character,
                               const std::string& only = "");

}  // namespace armlint::testing
