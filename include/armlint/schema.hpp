// The JSON Schema of armature files that editors use (schemas/armature.schema.json), generated
// from the grammar table so that it cannot disagree with the checker about the file's structure.
#pragma once

#include <string>
#include <string_view>

namespace armlint {

// Where the schema is published; files name it in their "$schema" key.
inline constexpr std::string_view kSchemaId = "https://armlint.dev/schemas/armature.schema.json";

// The schema (JSON Schema draft-07) as pretty-printed JSON ending in a newline: exactly the text
// of schemas/armature.schema.json. Regenerate that file with
// `./build/armlint schema > schemas/armature.schema.json`.
std::string armature_schema();

}  // namespace armlint
