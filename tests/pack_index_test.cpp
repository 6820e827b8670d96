// What the pack index asks the disk (pack/pack_index.cpp): a file named on the command line
// brings lookups of the files beside it, and each must cost as little I/O as it can.
#include <gtest/gtest.h>

#include <string>

#include "core/source_manager.hpp"
#include "pack/pack_index.hpp"
#include "support/temp_dir.hpp"

namespace armlint {
namespace {

pack::PackEntry* add_armature(SourceManager& sources, pack::PackIndex& index,
                              const std::string& path) {
    return index.add(sources.add_file(path, path), FileKind::armature, path);
}

// A pack without models/ costs one stat for all its armatures' models, not one per armature.
TEST(PackIndex, AMissingFolderIsAskedOnceForAllItsFiles) {
    testing::TempDir dir("index-no-models");
    SourceManager sources;
    pack::PackIndex index(sources);
    std::vector<pack::PackEntry*> armatures;
    for (const char* name : {"a", "b", "c"}) {
        armatures.push_back(add_armature(
            sources, index,
            dir.write(std::string("assets/m/armatures/block/") + name + ".json", "{}")));
        ASSERT_NE(armatures.back(), nullptr);
    }
    for (pack::PackEntry* a : armatures)
        EXPECT_EQ(index.find(a->tree, "models", a->asset.location), nullptr);
    EXPECT_EQ(index.disk_reads(), 1u);
    // Asked again, nothing new is read.
    EXPECT_EQ(index.find(armatures[0]->tree, "models", armatures[0]->asset.location), nullptr);
    EXPECT_EQ(index.disk_reads(), 1u);
}

TEST(PackIndex, AFolderThatIsThereIsAskedOnceAndEachFileInIt) {
    testing::TempDir dir("index-some-models");
    SourceManager sources;
    pack::PackIndex index(sources);
    pack::PackEntry* a =
        add_armature(sources, index, dir.write("assets/m/armatures/block/a.json", "{}"));
    pack::PackEntry* b =
        add_armature(sources, index, dir.write("assets/m/armatures/block/b.json", "{}"));
    const std::string model = dir.write("assets/m/models/block/a.json", "{}");
    pack::PackEntry* found = index.find(a->tree, "models", a->asset.location);
    ASSERT_NE(found, nullptr);
    EXPECT_EQ(sources.path(found->id), model);
    EXPECT_EQ(index.find(b->tree, "models", b->asset.location), nullptr);
    EXPECT_EQ(index.disk_reads(), 3u);  // the folder, then a.json, then b.json
}

}  // namespace
}  // namespace armlint
