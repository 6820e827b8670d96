// The pieces every `sample --format json` document writes the same way: a 4x4 matrix, and the
// `"error"` member of what Forge could not evaluate.
#pragma once

#include <string>

#include "armlint/evaluate.hpp"
#include "armlint/float_format.hpp"
#include "report/escape.hpp"

namespace armlint {

inline void json_matrix(std::string& out, const Matrix4& m) {
    out += '[';
    for (std::size_t i = 0; i < m.size(); ++i) {
        if (i > 0) out += ',';
        append_float_json(out, m[i]);
    }
    out += ']';
}

inline void json_error(std::string& out, const EvalError& error) {
    out += ",\"error\":{\"kind\":";
    json_string(out, eval_error_kind_name(error.kind));
    out += ",\"message\":";
    json_string(out, error.message());
    out += '}';
}

}  // namespace armlint
