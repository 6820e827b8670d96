// `armlint schema`: prints the JSON Schema of armature files, for editors. The committed
// schemas/armature.schema.json is this output (tests/schema_test.cpp keeps them equal).
#include "armlint/schema.hpp"
#include "cli/commands.hpp"

namespace armlint::cli {

Runner add_schema_command(Parser& parser) {
    parser.add_command("schema",
                       "Print the JSON Schema (draft-07) of armature files, for editor support");
    return [](const CommandLine&) {
        write_stdout(armature_schema());
        return kExitClean;
    };
}

}  // namespace armlint::cli
