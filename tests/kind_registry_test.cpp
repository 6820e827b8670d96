// The kind registry: every FileKind has exactly one row, every pack folder names one kind, and
// each row's check reads a file of its kind into facts of that kind.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "armlint/source.hpp"
#include "kinds/registry.hpp"

namespace armlint {
namespace {

TEST(KindRegistry, EveryKindHasOneRowAndOneFolder) {
    std::set<FileKind> ids;
    std::set<std::string_view> folders;
    for (const kinds::Kind& kind : kinds::all_kinds()) {
        EXPECT_TRUE(ids.insert(kind.id).second) << kind.name;
        EXPECT_TRUE(folders.insert(kind.folder).second) << kind.folder;
        EXPECT_EQ(&kinds::kind_info(kind.id), &kind);
        EXPECT_EQ(kinds::kind_of_folder(kind.folder), &kind);
        EXPECT_EQ(file_kind_name(kind.id), kind.name);
        EXPECT_NE(kind.check, nullptr);
    }
    EXPECT_EQ(ids.size(), kFileKinds);
    EXPECT_EQ(kinds::kind_of_folder("blockstates"), nullptr);
    // The pack line's order: armatures, then state machines, then models.
    ASSERT_EQ(kinds::all_kinds().size(), 3u);
    EXPECT_EQ(kinds::all_kinds()[0].folder, "armatures");
    EXPECT_EQ(kinds::all_kinds()[1].folder, "asms");
    EXPECT_EQ(kinds::all_kinds()[2].folder, "models");
}

TEST(KindRegistry, EachCheckFillsTheFactsOfItsKind) {
    const struct {
        FileKind kind;
        const char* text;
    } files[] = {
        {FileKind::armature, R"({"joints": {"lid": {"0": [1.0]}}, "clips": {}})"},
        {FileKind::state_machine,
         R"({"parameters": {}, "clips": {"idle": "#identity"}, "states": ["idle"], )"
         R"("transitions": {}, "start_state": "idle"})"},
        {FileKind::block_model, R"({"elements": [{"from": [0, 0, 0], "to": [1, 1, 1]}]})"},
    };
    for (const auto& file : files) {
        MemorySource source("f.json", file.text);
        const FileCheck check = check_file(source, file.kind);
        EXPECT_EQ(check.facts.kind, file.kind) << file_kind_name(file.kind);
        EXPECT_TRUE(check.facts.syntax_ok) << file_kind_name(file.kind);
    }
    MemorySource armature("a.json", files[0].text);
    EXPECT_EQ(check_file(armature, FileKind::armature).facts.armature().joints.size(), 1u);
    MemorySource model("m.json", files[2].text);
    EXPECT_EQ(check_file(model, FileKind::block_model).facts.model().element_count, 1u);
    // Facts of another kind read as empty, never as a crash.
    EXPECT_EQ(check_file(model, FileKind::block_model).facts.armature().joints.size(), 0u);
}

TEST(KindRegistry, LenientReadingIsForTheKindsGsonReads) {
    // A single-quoted key: Gson's lenient mode reads it in an armature, not in a model.
    MemorySource armature("a.json", R"({'joints': {}, "clips": {}})");
    EXPECT_TRUE(check_file(armature, FileKind::armature).facts.syntax_ok);
    MemorySource model("m.json", R"({'elements': []})");
    EXPECT_FALSE(check_file(model, FileKind::block_model).facts.syntax_ok);
    EXPECT_TRUE(kinds::kind_info(FileKind::armature).lenient);
    EXPECT_FALSE(kinds::kind_info(FileKind::block_model).lenient);
}

}  // namespace
}  // namespace armlint
