// In-memory overlays (RunOptions::overlays, SourceManager::set_overlays): the text an editor
// holds for a file wins over the disk, for the named file and for the files of its pack.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "core/source_manager.hpp"
#include "pack/pipeline.hpp"
#include "support/temp_dir.hpp"

namespace armlint {
namespace {

using testing::TempDir;

constexpr const char* kArmature =
    R"({"joints": {"lid": {"2": [1.0]}}, "clips": {"open": {"loop": true, "joint_clips": {}, )"
    R"("events": {}}}})";
std::string model_with(int elements) {
    std::string list;
    for (int i = 0; i < elements; ++i) {
        list += std::string(i ? ", " : "") + R"({"from": [0, 0, 0], "to": [1, 1, 1], "faces": {}})";
    }
    return R"({"elements": [)" + list + "]}";
}

std::string absolute(const std::string& path) {
    return std::filesystem::absolute(path).lexically_normal().string();
}

// The codes reported for `file` by a check of `named` with these overlays.
std::vector<std::string> codes_of(const std::string& named, const std::string& file,
                                  std::shared_ptr<const Overlays> overlays) {
    RunOptions options;
    options.paths = {named};
    options.overlays = std::move(overlays);
    std::vector<std::string> codes;
    for (const FileReport& r : run_check(options).reports) {
        if (absolute(r.file_path) != absolute(file)) continue;
        for (const Diagnostic& d : r.diagnostics)
            codes.emplace_back(rule_info(d.rule).code);
    }
    return codes;
}

bool has(const std::vector<std::string>& codes, const std::string& code) {
    return std::find(codes.begin(), codes.end(), code) != codes.end();
}

TEST(Overlays, TheOpenModelDecidesTheArmaturesVerdictWithoutBeingSaved) {
    TempDir dir("overlay-model");
    const std::string armature = dir.write("assets/m/armatures/block/lid.json", kArmature);
    const std::string model = dir.write("assets/m/models/block/lid.json", model_with(1));
    EXPECT_TRUE(has(codes_of(armature, armature, nullptr), "M602"));  // element 2 of 1
    auto overlays = std::make_shared<Overlays>();
    (*overlays)[absolute(model)] = std::make_shared<const std::string>(model_with(3));
    EXPECT_FALSE(has(codes_of(armature, armature, overlays), "M602"));
    // Named, the model brings its armature (a dependent), judged against the overlay too.
    EXPECT_FALSE(has(codes_of(model, armature, overlays), "M602"));
    EXPECT_TRUE(has(codes_of(model, armature, nullptr), "M602"));
}

TEST(Overlays, TheNamedFileIsReadFromItsOverlay) {
    TempDir dir("overlay-named");
    const std::string armature = dir.write("assets/m/armatures/block/lid.json", "{}");
    dir.write("assets/m/models/block/lid.json", model_with(3));
    EXPECT_TRUE(has(codes_of(armature, armature, nullptr), "K103"));  // no joints, no clips
    auto overlays = std::make_shared<Overlays>();
    (*overlays)[absolute(armature)] = std::make_shared<const std::string>(kArmature);
    EXPECT_FALSE(has(codes_of(armature, armature, overlays), "K103"));
    EXPECT_TRUE(has(codes_of(armature, armature, overlays), "C303"));  // the overlay's empty clip
}

TEST(Overlays, AnOverlayForAnotherPathChangesNothing) {
    SourceManager sources;
    TempDir dir("overlay-other");
    const FileId id = sources.add_file(dir.write("a.json", "disk"), "a.json");
    auto overlays = std::make_shared<Overlays>();
    (*overlays)[absolute(dir.str() + "/b.json")] = std::make_shared<const std::string>("memory");
    sources.set_overlays(overlays);
    std::string error;
    auto read = [&](FileId file) {
        std::unique_ptr<Source> source = sources.open(file, error);
        std::string bytes(16, '\0');
        bytes.resize(source->read_at(0, bytes.data(), bytes.size()));
        return bytes;
    };
    EXPECT_EQ(read(id), "disk");
    (*overlays)[absolute(dir.str() + "/a.json")] = std::make_shared<const std::string>("memory");
    EXPECT_EQ(read(id), "memory");
    // A relative path (as a walk from the working folder finds it) matches its absolute key.
    const std::string relative =
        std::filesystem::relative(dir.str() + "/a.json", std::filesystem::current_path()).string();
    EXPECT_EQ(read(sources.add_file(relative, "a.json")), "memory");
}

}  // namespace
}  // namespace armlint
