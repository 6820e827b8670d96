// Hovers that evaluate or resolve: on a joint_clips entry, its variables sampled as Forge
// samples them at a few clip times; on an ASM's `<model>@<clip>`, the armature clip it
// resolves to (or why it does not).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "lsp/json_cursor.hpp"
#include "lsp/navigation.hpp"

namespace armlint::lsp {

// The clip times of the table.
inline constexpr float kSampleTimes[] = {0.0f, 0.25f, 0.5f, 0.75f, 1.0f};

// Markdown; none when the cursor is not on a joint_clips entry of a readable armature.
std::optional<std::string> joint_clip_hover(std::string_view text, const Cursor& cursor);

// Markdown; none when the cursor is not on a `<model>@<clip>` of an ASM's clips.
std::optional<std::string> clip_reference_hover(const std::string& asm_path, const Cursor& cursor,
                                                const TextOf& text_of);

}  // namespace armlint::lsp
