// Forge 1.12.2's resource locations and the pack paths they name (asm-behaviour.md §1).
#include "pack/resource_location.hpp"

#include <gtest/gtest.h>

namespace armlint::pack {
namespace {

TEST(ResourceLocation, NamespaceBeforeAColonAtIndexTwoOrLater) {
    EXPECT_EQ(parse_resource_location("mod:block/x"), (ResourceLocation{"mod", "block/x"}));
    EXPECT_EQ(parse_resource_location("ab:x"), (ResourceLocation{"ab", "x"}));
}

TEST(ResourceLocation, AColonAtIndexZeroOrOneMeansMinecraft) {
    EXPECT_EQ(parse_resource_location("z:block/x"), (ResourceLocation{"minecraft", "block/x"}));
    EXPECT_EQ(parse_resource_location(":x"), (ResourceLocation{"minecraft", "x"}));
    EXPECT_EQ(parse_resource_location("block/x"), (ResourceLocation{"minecraft", "block/x"}));
}

TEST(ResourceLocation, LowerCasesBothPartsAndKeepsFurtherColons) {
    EXPECT_EQ(parse_resource_location("MyMod:Block/Crusher"),
              (ResourceLocation{"mymod", "block/crusher"}));
    EXPECT_EQ(parse_resource_location("mod:a:b"), (ResourceLocation{"mod", "a:b"}));
    EXPECT_EQ(to_string(parse_resource_location("block/cube_all")), "minecraft:block/cube_all");
}

TEST(ResourceLocation, NothingIsTrimmed) {
    EXPECT_EQ(parse_resource_location(" mod:x.json"), (ResourceLocation{" mod", "x.json"}));
}

TEST(ResourceLocation, ArmatureToModelKeepsDomainAndSubPath) {
    EXPECT_EQ(model_path_for_armature("pack/assets/mod/armatures/block/sub/lid.json"),
              "pack/assets/mod/models/block/sub/lid.json");
    EXPECT_EQ(model_path_for_armature("assets/mod/armatures/item/x.json"),
              "assets/mod/models/item/x.json");
    // The last assets/ folder decides.
    EXPECT_EQ(model_path_for_armature("assets/a/armatures/assets/b/armatures/y.json"),
              "assets/a/armatures/assets/b/models/y.json");
}

TEST(ResourceLocation, PathsOutsideAnArmaturesFolderHaveNoModel) {
    EXPECT_FALSE(model_path_for_armature("samples/good/piston.json"));
    EXPECT_FALSE(model_path_for_armature("assets/mod/models/block/x.json"));
    EXPECT_FALSE(model_path_for_armature("myassets/mod/armatures/x.json"));
    EXPECT_FALSE(model_path_for_armature("assets/mod/armatures/.json"));
    EXPECT_FALSE(model_path_for_armature("assets/mod/armatures/x.txt"));
}

TEST(ResourceLocation, ParentAndTextureFiles) {
    EXPECT_EQ(parent_model_path("p/", "mod:block/base"), "p/assets/mod/models/block/base.json");
    EXPECT_EQ(parent_model_path("", "block/cube_all"),
              "assets/minecraft/models/block/cube_all.json");
    EXPECT_FALSE(parent_model_path("", "builtin/generated"));
    EXPECT_FALSE(parent_model_path("", "minecraft:builtin/entity"));
    EXPECT_EQ(texture_path("p/", "Mod:Blocks/Lid"), "p/assets/mod/textures/blocks/lid.png");
}

TEST(ResourceLocation, ForgeFindsOnlyLowerCaseFiles) {
    auto file = split_asset_path("r/assets/mod/models/block/blockCrusher.json", "models", ".json");
    ASSERT_TRUE(file);
    EXPECT_EQ(file->pack_root, "r/");
    EXPECT_EQ(file->location.path, "block/blockCrusher");
    EXPECT_FALSE(forge_can_find(*file));
    file->location.path = "block/blockcrusher";
    EXPECT_TRUE(forge_can_find(*file));
}

// `--assets DIR`: an assets/ folder stands for the folder above it; any other folder holds one.
TEST(ResourceLocation, AssetsFolderRoots) {
    EXPECT_EQ(asset_folder_root("vanilla/assets"), "vanilla/");
    EXPECT_EQ(asset_folder_root("vanilla/assets/"), "vanilla/");
    EXPECT_EQ(asset_folder_root("/x/vanilla/assets//"), "/x/vanilla/");
    EXPECT_EQ(asset_folder_root("vanilla"), "vanilla/");
    EXPECT_EQ(asset_folder_root("vanilla/"), "vanilla/");
    EXPECT_EQ(asset_folder_root("assets"), "");
    EXPECT_EQ(asset_folder_root("/assets"), "/");
    EXPECT_EQ(asset_folder_root("my_assets"), "my_assets/");
    EXPECT_EQ(parent_model_path(asset_folder_root("v/assets/"), "block/cube_all"),
              "v/assets/minecraft/models/block/cube_all.json");
}

// A walk's folders: the namespace and folder after the last `/assets/`.
TEST(ResourceLocation, AssetFolderOfAWalkedFolder) {
    const auto models = asset_folder_of("/pack/assets/mod/models/block/");
    ASSERT_TRUE(models.has_value());
    EXPECT_EQ(models->domain, "mod");
    EXPECT_EQ(models->folder, "models");
    const auto in_namespace = asset_folder_of("/assets/mod/");
    ASSERT_TRUE(in_namespace.has_value());
    EXPECT_EQ(in_namespace->folder, "");
    EXPECT_FALSE(asset_folder_of("/pack/assets/").has_value());
    EXPECT_FALSE(asset_folder_of("/pack/my_assets/mod/models/").has_value());
    EXPECT_EQ(asset_folder_path("p/", "mod", "armatures"), "p/assets/mod/armatures");
    EXPECT_TRUE(is_builtin(parse_resource_location("Builtin/generated")));
    EXPECT_FALSE(is_builtin(parse_resource_location("builtin:x")));
}

}  // namespace
}  // namespace armlint::pack
