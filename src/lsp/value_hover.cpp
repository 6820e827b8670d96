#include "lsp/value_hover.hpp"

#include "armlint/check.hpp"
#include "armlint/evaluate.hpp"
#include "armlint/float_format.hpp"
#include "pack/resource_location.hpp"

namespace armlint::lsp {

namespace {

std::string sampled_table(const Clip& clip, const JointClip& joint_clip) {
    std::string table = "| t |";
    std::string rule = "|---|";
    for (const Track& track : joint_clip.tracks) {
        table += " " + std::string(variable_name(track.variable)) + " |";
        rule += "---|";
    }
    table += "\n" + rule + "\n";
    for (const float t : kSampleTimes) {
        table += "| " + format_float(t) + " |";
        for (const Track& track : joint_clip.tracks) {
            const EvalResult<float> value = sample_variable(track, clip.loop, t);
            table += " " + (value ? format_float(*value) : "fails: " + value.error().detail) + " |";
        }
        table += "\n";
    }
    return table;
}

}  // namespace

std::optional<std::string> joint_clip_hover(std::string_view text, const Cursor& cursor) {
    const std::vector<PathStep>& path = cursor.path;
    if (cursor.on != Cursor::On::key || path.size() != 4 || path[0].key != "clips" ||
        path[2].key != "joint_clips") {
        return std::nullopt;
    }
    MemorySource source("", std::string(text));
    CheckOptions options;
    options.build_armature = true;
    const FileCheck check = check_file(source, FileKind::armature, options);
    if (!check.armature) return std::nullopt;  // not read to the end: nothing to evaluate
    for (const Clip& clip : check.armature->clips) {
        if (clip.name != path[1].key) continue;
        const JointClip* joint_clip = find_joint_clip(clip, path[3].key);
        if (joint_clip == nullptr || joint_clip->tracks.empty()) return std::nullopt;
        if (const std::optional<EvalError> error = clip_init_error(clip)) {
            return "Forge cannot use the clip `" + clip.name + "`: " + error->message();
        }
        return "**`" + path[3].key + "`** in `" + clip.name + "` (" +
               (clip.loop ? "looping" : "not looping") + "), as Forge samples it:\n\n" +
               sampled_table(clip, *joint_clip);
    }
    return std::nullopt;
}

std::optional<std::string> clip_reference_hover(const std::string& asm_path, const Cursor& cursor,
                                                const TextOf& text_of) {
    if (cursor.on != Cursor::On::value || !cursor.is_string || cursor.path.empty() ||
        cursor.path[0].key != "clips" || cursor.text.find('@') == std::string::npos) {
        return std::nullopt;
    }
    const std::optional<pack::AssetFile> asm_file = pack::split_asset_path(asm_path, "", ".json");
    if (!asm_file) return std::nullopt;
    const std::optional<pack::ModelClipReference> reference = pack::split_model_clip(cursor.text);
    const pack::AssetFile armature{asm_file->pack_root, "armatures",
                                   pack::parse_resource_location(reference->location)};
    const std::string path = pack::asset_path(armature, ".json");
    const std::string shown = path.substr(asm_file->pack_root.size());
    const std::string& clip = reference->clip;
    const std::shared_ptr<const std::string> text = text_of(path);
    if (!text) return "No armature `" + shown + "`: Forge finds no clip here.";
    std::vector<PathStep> clip_path = {{false, "clips", 0}, {false, clip, 0}};
    if (!find_at(*text, clip_path, true)) {
        return "The armature `" + shown + "` has no clip `" + clip + "`.";
    }
    std::string joints;
    for (const Token& t : string_tokens(*text, 4)) {
        if (t.is_key && t.path.size() == 4 && t.path[1].key == clip &&
            t.path[2].key == "joint_clips") {
            joints += (joints.empty() ? "" : ", ") + ("`" + t.text + "`");
        }
    }
    clip_path.push_back({false, "loop", 0});
    const auto loop = find_at(*text, clip_path, false);
    return "The clip `" + clip + "` of `" + shown + "`" +
           (loop ? " (loop: " + text->substr(loop->first, loop->second - loop->first) + ")" : "") +
           (joints.empty() ? ", animating no joint." : ", animating " + joints + ".");
}

}  // namespace armlint::lsp
