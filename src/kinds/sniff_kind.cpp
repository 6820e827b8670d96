#include "kinds/sniff_kind.hpp"

#include <rapidjson/reader.h>

#include <algorithm>
#include <optional>
#include <string_view>

#include "json/chunked_stream.hpp"
#include "json/lenient.hpp"
#include "json/reader_flags.hpp"

namespace armlint {

namespace {

constexpr std::string_view kArmatureKeys[] = {"joints"};
constexpr std::string_view kStateMachineKeys[] = {"states", "start_state", "transitions",
                                                  "parameters"};
constexpr std::string_view kModelKeys[] = {"parent",           "elements",  "textures", "display",
                                           "ambientocclusion", "overrides", "gui_light"};
constexpr std::string_view kBlockstateKeys[] = {"variants", "multipart", "forge_marker"};

template <std::size_t N>
bool among(std::string_view key, const std::string_view (&keys)[N]) {
    for (std::string_view k : keys) {
        if (k == key) return true;
    }
    return false;
}

// A SAX handler that stops the reader (returns false) once the kind is known.
class Sniffer : public rapidjson::BaseReaderHandler<rapidjson::UTF8<>, Sniffer> {
  public:
    std::optional<ContentKind> kind;
    bool root_object = false;

    bool Default() { return value(false); }
    bool String(const char*, rapidjson::SizeType, bool) { return value(true); }
    bool RawNumber(const char*, rapidjson::SizeType, bool) { return value(false); }
    bool StartObject() {
        if (depth_ == 0) root_object = true;
        if (!value_starts(false, true)) return false;
        ++depth_;
        return true;
    }
    bool EndObject(rapidjson::SizeType) {
        if (--depth_ == 0) return decide(ContentKind::other_object);
        return true;
    }
    bool StartArray() {
        if (depth_ == 0) return decide(ContentKind::unknown);
        if (!value_starts(true, false)) return false;
        ++depth_;
        return true;
    }
    bool EndArray(rapidjson::SizeType) {
        --depth_;
        return true;
    }
    // The file is read through a lenient reading's patches: its tokens hold the real names.
    const json::LenientReading* lenient = nullptr;
    const json::ChunkedStream* stream = nullptr;

    bool Key(const char* text, rapidjson::SizeType length, bool) {
        std::string_view key(text, length);
        if (lenient != nullptr) {
            const auto& tokens = lenient->tokens;
            const std::size_t end = stream->Tell();
            auto it = std::lower_bound(
                tokens.begin(), tokens.end(), end,
                [](const json::LenientToken& t, std::size_t at) { return t.end < at; });
            if (it != tokens.end() && it->end == end) key = it->text;
        }
        if (depth_ == 1) {
            in_clips_ = key == "clips";
            if (among(key, kArmatureKeys)) return decide(ContentKind::armature);
            if (among(key, kStateMachineKeys)) return decide(ContentKind::state_machine);
            if (among(key, kModelKeys)) return decide(ContentKind::block_model);
            if (among(key, kBlockstateKeys)) return decide(ContentKind::blockstate);
        }
        return true;
    }

  private:
    // A scalar value (string or not).
    bool value(bool is_string) {
        if (depth_ == 0) return decide(ContentKind::unknown);
        return value_starts(is_string, false);
    }
    // An armature's clips are objects; an ASM's are strings or arrays (clip forms).
    bool value_starts(bool string_or_array, bool object) {
        if (depth_ == 2 && in_clips_) {
            if (object) return decide(ContentKind::armature);
            if (string_or_array) return decide(ContentKind::state_machine);
        }
        return true;
    }
    bool decide(ContentKind k) {
        kind = k;
        return false;
    }

    int depth_ = 0;
    bool in_clips_ = false;
};

}  // namespace

ContentKind sniff_content(Source& source) {
    std::optional<ContentKind> kind;
    {
        json::ChunkedStream stream(source, 16 * 1024);
        Sniffer sniffer;
        rapidjson::Reader reader;
        reader.Parse<json::kReaderFlags>(stream, sniffer);
        kind = sniffer.kind;
    }
    if (kind) return *kind;
    // Not JSON before its kind showed: maybe the lenient syntax Forge reads (json/lenient.hpp).
    const json::LenientReading lenient = json::read_lenient(source);
    if (!lenient.changes_anything()) return ContentKind::unknown;
    json::PatchedSource patched(source, lenient);
    json::ChunkedStream stream(patched, 16 * 1024);
    Sniffer sniffer;
    sniffer.lenient = &lenient;
    sniffer.stream = &stream;
    rapidjson::Reader reader;
    reader.Parse<json::kReaderFlags>(stream, sniffer);
    return sniffer.kind.value_or(ContentKind::unknown);
}

KindVerdict judge_kind(Source& source, FileKind folder_kind, Placement placement) {
    const ContentKind content = sniff_content(source);
    switch (placement) {
        case Placement::kind_folder:
            // A model is a model, whatever it holds; armatures and ASMs trade places (Solar
            // keeps its ASMs under armatures/).
            if (folder_kind == FileKind::armature && content == ContentKind::state_machine) {
                return {FileKind::state_machine, true};
            }
            if (folder_kind == FileKind::state_machine && content == ContentKind::armature) {
                return {FileKind::armature, true};
            }
            return {folder_kind, false};
        case Placement::other_folder:
            if (content == ContentKind::state_machine) return {FileKind::state_machine, false};
            if (content == ContentKind::armature) return {FileKind::armature, true};
            return {};
        case Placement::loose:
            break;
    }
    switch (content) {
        case ContentKind::state_machine:
            return {FileKind::state_machine, false};
        case ContentKind::block_model:
            return {FileKind::block_model, false};
        case ContentKind::blockstate:
            return {};
        default:
            // What cannot be told apart is checked as an armature, so that a broken file is
            // still reported.
            return {FileKind::armature, false};
    }
}

}  // namespace armlint
