// The blended pose of `armlint sample ASM --state` for a state whose tree reaches a slerp: each
// joint's matrix at each time, as a table, CSV rows or a JSON member (internal to
// src/render/sample).
#pragma once

#include <string>

#include "armlint/state_sample_report.hpp"

namespace armlint {

// "blend" and a table t, joint, row, c0..c3 (four rows per matrix).
std::string render_blend_table(const StateSampleReport& report);

// Rows `state:NAME,t,joint,m<row><column>,value` (or `…,joint,error,message`).
void render_blend_csv(std::string& out, const StateSampleReport& report);

// `,"blend":[{"t":…,"joints":[{"joint":…,"matrix":[16 numbers]} or {…,"error":{…}}]}]`.
void render_blend_json(std::string& out, const StateSampleReport& report);

}  // namespace armlint
