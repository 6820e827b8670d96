// Pack mode through the real binary: the cross-file rules (M601-M606) on samples/pack, the same
// findings from a jar of it, archive limits, explicit files reading their models from disk,
// --assets, --forge, and output that does not depend on the number of jobs.
#include <gtest/gtest.h>
#include <rapidjson/document.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include "armlint/rules.hpp"
#include "support/checking.hpp"
#include "support/process.hpp"

namespace armlint {
namespace {

namespace fs = std::filesystem;
using testing::run_armlint;
using testing::source_dir;

struct Found {
    std::string code;
    int line = 0;
    int column = 0;
    std::string related_path;  // the first related location's file, when in another file
    int related_line = 0;
};

// file path (below the pack, or below the archive) -> its findings
using Findings = std::map<std::string, std::vector<Found>>;

Findings findings_of(const std::string& json_text, std::string_view cut_after) {
    rapidjson::Document doc;
    doc.Parse(json_text.c_str());
    Findings out;
    if (doc.HasParseError()) return out;
    for (const auto& file : doc["files"].GetArray()) {
        std::string path = file["path"].GetString();
        const std::size_t cut = path.find(cut_after);
        if (cut != std::string::npos) path = path.substr(cut + cut_after.size());
        std::vector<Found>& list = out[path];
        for (const auto& d : file["diagnostics"].GetArray()) {
            Found f{d["code"].GetString(), d["line"].GetInt(), d["column"].GetInt(), "", 0};
            if (d["related"].Size() > 0 && d["related"][0].HasMember("path")) {
                f.related_path = d["related"][0]["path"].GetString();
                f.related_line = d["related"][0]["line"].GetInt();
            }
            list.push_back(f);
        }
    }
    return out;
}

Findings check_json(const std::vector<std::string>& paths, std::string_view cut_after,
                    int* exit_code = nullptr, const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args{"check", "--format", "json", "--severity", "info"};
    args.insert(args.end(), extra.begin(), extra.end());
    args.insert(args.end(), paths.begin(), paths.end());
    const auto run = run_armlint(args);
    if (exit_code) *exit_code = run.exit_code;
    return findings_of(run.out, cut_after);
}

const Found* find(const Findings& all, const std::string& file, const std::string& code) {
    auto it = all.find(file);
    if (it == all.end()) return nullptr;
    for (const Found& f : it->second) {
        if (f.code == code) return &f;
    }
    return nullptr;
}

const std::string kDemo = "assets/packdemo/";
const std::string kAsm = "assets/asmpack/";

TEST(PackSamples, EveryPackRuleFiresWhereExpected) {
    int exit_code = 0;
    const Findings all = check_json({"samples/pack"}, "samples/pack/", &exit_code);
    EXPECT_EQ(exit_code, 1);
    struct Case {
        std::string file, code;
        int line, column;
        std::string related_suffix;
        int related_line;
    };
    const Case cases[] = {
        {kDemo + "armatures/block/fan_blade.json", "M601", 1, 1, "", 0},
        {kDemo + "armatures/block/lever.json", "M602", 4, 14, "models/block/lever.json", 3},
        {kDemo + "armatures/block/chest.json", "M603", 3, 13, "models/block/chest.json", 2},
        {kDemo + "models/block/spring.json", "M604", 2, 13, "models/block/spring_core.json", 2},
        {kDemo + "models/block/spring_core.json", "M604", 2, 13, "models/block/spring.json", 2},
        // A model that is not JSON: its own error, at its place (the armature is not blamed).
        {kDemo + "models/block/broken.json", "S001", 4, 4, "", 0},
        {kDemo + "armatures/block/BigGear.json", "M606", 1, 1, "", 0},
        // A state machine's references into the pack.
        {kAsm + "asms/block/chest.json", "A715", 8, 23, "", 0},
        {kAsm + "asms/block/chest.json", "A716", 10, 13, "armatures/block/lidless.json", 1},
        {kAsm + "asms/block/chest.json", "A717", 7, 23, "armatures/block/chest.json", 20},
        {kAsm + "asms/block/kept_here.json", "S012", 1, 1, "", 0},
    };
    for (const Case& c : cases) {
        const Found* f = find(all, c.file, c.code);
        ASSERT_NE(f, nullptr) << c.code << " not reported on " << c.file;
        EXPECT_EQ(f->line, c.line) << c.code;
        EXPECT_EQ(f->column, c.column) << c.code;
        EXPECT_TRUE(f->related_path.ends_with(c.related_suffix))
            << c.code << " " << f->related_path;
        EXPECT_EQ(f->related_line, c.related_line) << c.code;
    }
    // The near misses: a good pair, a model inheriting three elements from its parent (index 2),
    // the demo press (a parent in the pack), a model with 2 elements and index 1.
    for (const std::string& file :
         {kDemo + "armatures/block/door.json", kDemo + "armatures/block/crate.json",
          std::string("assets/armlint_demo/armatures/block/press.json")}) {
        auto it = all.find(file);
        ASSERT_NE(it, all.end()) << file;
        EXPECT_TRUE(it->second.empty()) << file << " has " << it->second.front().code;
    }
    ASSERT_NE(all.find(kDemo + "armatures/block/lever.json"), all.end());
    EXPECT_EQ(all.at(kDemo + "armatures/block/lever.json").size(), 1u);  // index 1 is fine
}

// M605 is for a model that armlint cannot use and that says nothing itself: its own error is
// turned off (or it cannot be read at all). With S001 ignored, the broken model's armature
// gets it.
TEST(PackSamples, AModelWhoseErrorIsNotShownMakesItsArmatureUnreadable) {
    const Findings all =
        check_json({"samples/pack"}, "samples/pack/", nullptr, {"--ignore", "S001"});
    const Found* f = find(all, kDemo + "armatures/block/broken.json", "M605");
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(f->line, 1);
    EXPECT_TRUE(f->related_path.ends_with("models/block/broken.json")) << f->related_path;
    EXPECT_EQ(f->related_line, 4);
    EXPECT_EQ(find(all, kDemo + "models/block/broken.json", "S001"), nullptr);
}

TEST(PackSamples, EveryPackRuleHasASample) {
    const Findings all = check_json({"samples/pack"}, "samples/pack/");
    for (const Rule& r : all_rules()) {
        if (r.kind != RuleKind::pack) continue;
        if (r.id == RuleId::unreadable_model) continue;  // the test above
        bool seen = false;
        for (const auto& [file, list] : all) {
            for (const Found& f : list)
                seen |= f.code == r.code;
        }
        EXPECT_TRUE(seen) << r.code << " fires nowhere in samples/pack";
    }
}

fs::path temp_path(const std::string& name) {
    return fs::temp_directory_path() / ("armlint-pack-" + std::to_string(::getpid()) + "-" + name);
}

// Zips `folder` (its contents at the archive's root) with Python's zipfile.
void zip_folder(const fs::path& folder, const fs::path& archive) {
    const std::string command =
        "cd '" + folder.string() +
        "' && python3 -c \"import sys, os, zipfile\n"
        "with zipfile.ZipFile(sys.argv[1], 'w', zipfile.ZIP_DEFLATED) as z:\n"
        "    for d, _, names in os.walk('.'):\n"
        "        for n in names: z.write(os.path.join(d, n), os.path.join(d, n)[2:])\" '" +
        archive.string() + "'";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
}

TEST(PackJar, AJarGivesTheSameFindingsAsTheFolder) {
    const fs::path jar = temp_path("demo.jar");
    zip_folder(source_dir() + "/samples/pack", jar);
    int folder_exit = 0, jar_exit = 0;
    const Findings folder = check_json({"samples/pack"}, "samples/pack/", &folder_exit);
    const Findings archive = check_json({jar.string()}, ".jar!/", &jar_exit);
    fs::remove(jar);
    EXPECT_EQ(folder_exit, jar_exit);
    ASSERT_EQ(folder.size(), archive.size());
    for (const auto& [file, list] : folder) {
        ASSERT_TRUE(archive.count(file)) << file;
        const auto& other = archive.at(file);
        ASSERT_EQ(other.size(), list.size()) << file;
        for (std::size_t i = 0; i < list.size(); ++i) {
            EXPECT_EQ(other[i].code, list[i].code) << file;
            EXPECT_EQ(other[i].line, list[i].line) << file;
            EXPECT_EQ(other[i].related_line, list[i].related_line) << file;
            if (!list[i].related_path.empty()) {
                EXPECT_NE(other[i].related_path.find(".jar!/assets/"), std::string::npos)
                    << other[i].related_path;
            }
        }
    }
}

// Writes an archive with Python's zipfile: `members` is a Python list of (name, content) pairs,
// where `doc` is a tiny armature.
void write_archive(const fs::path& archive, const std::string& members) {
    const fs::path script = temp_path("write-archive.py");
    std::ofstream(script) << "import os, sys, zipfile\n"
                             "doc = '{\"joints\": {}, \"clips\": {}}'\n"
                             "with zipfile.ZipFile(sys.argv[1], 'w', zipfile.ZIP_DEFLATED) as z:\n"
                             "    for name, content in "
                          << members
                          << ":\n"
                             "        z.writestr(name, content)\n";
    const std::string command = "python3 '" + script.string() + "' '" + archive.string() + "'";
    const int status = std::system(command.c_str());
    fs::remove(script);
    ASSERT_EQ(status, 0) << command;
}

TEST(PackJar, HostileMembersAreRefusedOneByOne) {
    const fs::path jar = temp_path("hostile.jar");
    write_archive(
        jar,
        "[('assets/m/armatures/ok.json', doc), "
        "('assets/m/armatures/big.json', os.urandom(10000000).hex()), "
        "('assets/m/armatures/bomb.json', doc + ' ' * (17 << 20)), "
        "('assets/m/armatures/repeats.json', doc[:-1] + ', \"x\": [' + '1.0, ' * 30000 + '1]}'), "
        "('assets/m/armatures/../../../escape.json', doc)]");
    const auto run =
        run_armlint({"check", "--format", "concise", "--max-file-size", "19000000", jar.string()});
    fs::remove(jar);
    EXPECT_EQ(run.signal, 0);
    EXPECT_EQ(run.exit_code, 2) << run.out << run.err;
    EXPECT_NE(run.out.find("big.json: error: cannot read the file: 20000000 bytes uncompressed, "
                           "more than --max-file-size 19000000"),
              std::string::npos)
        << run.out;
    // A bomb inflates past 100:1 and past 16 MiB; an ordinary file of repeated samples
    // (150 KB, over 100:1) is read.
    EXPECT_NE(run.out.find("bomb.json: error: cannot read the file: 17825819 bytes compressed"),
              std::string::npos)
        << run.out;
    EXPECT_EQ(run.out.find("repeats.json: error: cannot read"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("repeats.json:1:1: warning[M601]"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("escape.json: error: cannot read the file: its name leaves the archive"),
              std::string::npos)
        << run.out;
    // The good member is still checked (it has no model: M601).
    EXPECT_NE(run.out.find("hostile.jar!/assets/m/armatures/ok.json:1:1: warning[M601]"),
              std::string::npos)
        << run.out;
}

TEST(PackJar, ABrokenArchiveIsUnreadableNotACrash) {
    const fs::path jar = temp_path("broken.jar");
    std::ofstream(jar, std::ios::binary) << "PK\x03\x04 this is not really a zip file";
    const auto run = run_armlint({"check", "--format", "concise", jar.string(), "samples/pack"});
    fs::remove(jar);
    EXPECT_EQ(run.signal, 0);
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.out.find("broken.jar: error: cannot read the file: not a readable archive"),
              std::string::npos)
        << run.out;
    EXPECT_NE(run.out.find("lever.json:4:14: error[M602]"), std::string::npos) << run.out;
}

TEST(PackJobs, OutputIsTheSameForAnyNumberOfJobs) {
    for (const char* format : {"text", "json", "sarif"}) {
        const std::vector<std::string> common = {"check",      "--format", format,
                                                 "--severity", "info",     "samples"};
        std::vector<std::string> one = common, four = common;
        one.insert(one.begin() + 1, {"-j", "1"});
        four.insert(four.begin() + 1, {"-j", "4"});
        const auto a = run_armlint(one);
        const auto b = run_armlint(four);
        EXPECT_EQ(a.exit_code, b.exit_code) << format;
        EXPECT_EQ(a.out, b.out) << format;
        EXPECT_GT(a.out.size(), 1000u) << format;
    }
}

TEST(PackFiles, AnArmatureNamedAloneReadsItsModelFromDisk) {
    const std::string lever = "samples/pack/" + kDemo + "armatures/block/lever.json";
    const auto run = run_armlint({"check", "--color", "never", lever});
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_NE(run.out.find("lever.json:4:14: error[M602]: joint `knob` names element 2, but the "
                           "model has 2 elements"),
              std::string::npos)
        << run.out;
    EXPECT_NE(run.out.find("::: samples/pack/" + kDemo + "models/block/lever.json:3:3"),
              std::string::npos)
        << run.out;
    EXPECT_NE(run.out.find("^^^^^^^^^^ the model has 2 elements here"), std::string::npos)
        << run.out;
}

TEST(PackFiles, AssetsFoldersResolveParentsOutsideThePack) {
    const fs::path assets = temp_path("vanilla") / "assets";
    fs::create_directories(assets / "minecraft/models/block");
    std::ofstream(assets / "minecraft/models/block/cube_all.json")
        << R"({"elements": [{"from": [0, 0, 0], "to": [16, 16, 16]}]})";
    const std::string chest = "samples/pack/" + kDemo + "armatures/block/chest.json";
    const Findings without = check_json({chest}, "samples/pack/");
    const Findings with =
        check_json({chest}, "samples/pack/", nullptr, {"--assets", assets.string()});
    fs::remove_all(assets.parent_path());
    EXPECT_NE(find(without, kDemo + "armatures/block/chest.json", "M603"), nullptr);
    const Found* past = find(with, kDemo + "armatures/block/chest.json", "M602");
    ASSERT_NE(past, nullptr);  // cube_all has one element; the chest's lid names element 1
    EXPECT_TRUE(past->related_path.ends_with("minecraft/models/block/cube_all.json"))
        << past->related_path;
    EXPECT_EQ(find(with, kDemo + "armatures/block/chest.json", "M603"), nullptr);
}

// The project's fake vanilla folder, given as its assets/ folder with a trailing slash (as a
// shell completes it): the same tree as without the slash.
TEST(PackFiles, AssetsFolderWithATrailingSlash) {
    const std::string chest = "samples/pack/" + kDemo + "armatures/block/chest.json";
    for (const std::string dir : {"tests/data/fake-vanilla", "tests/data/fake-vanilla/assets/"}) {
        const Findings with = check_json({chest}, "samples/pack/", nullptr, {"--assets", dir});
        const Found* past = find(with, kDemo + "armatures/block/chest.json", "M602");
        ASSERT_NE(past, nullptr) << dir;
        EXPECT_TRUE(
            past->related_path.ends_with("fake-vanilla/assets/minecraft/models/block/cube.json"))
            << dir << ": " << past->related_path;
        EXPECT_EQ(find(with, kDemo + "armatures/block/chest.json", "M603"), nullptr) << dir;
    }
}

TEST(PackForge, OriginVariablesAreUnknownBeforeTheyExisted) {
    const std::string doc =
        R"({"joints": {"lid": {"0": [1]}}, "clips": {"open": {"loop": true, "joint_clips": {)"
        R"("lid": [{"variable": "origin_y", "type": "uniform", "interpolation": "nearest", )"
        R"("samples": [0.5]}]}, "events": {}}}})";
    const auto today = run_armlint({"check", "--format", "concise", "-"}, doc);
    EXPECT_EQ(today.exit_code, 0) << today.out;
    for (const char* version : {"1.10", "1.11", "1.12"}) {
        const auto old =
            run_armlint({"check", "--format", "concise", "--forge", version, "-"}, doc);
        EXPECT_EQ(old.exit_code, 1) << version;
        EXPECT_NE(old.out.find(std::string("error[V401]: `origin_y` is not a variable in Forge for "
                                           "Minecraft ") +
                               version),
                  std::string::npos)
            << old.out;
    }
    const auto late = run_armlint({"check", "--forge", "1.11.2", "-"}, doc);
    EXPECT_EQ(late.exit_code, 0) << late.out;
    const fs::path dir = temp_path("forge-config");
    fs::create_directories(dir);
    std::ofstream(dir / "armlint.toml") << "forge = \"1.10\"\n";
    const auto configured = run_armlint({"check", "-"}, doc, {}, dir.string());
    const auto bad_value = [&] {
        std::ofstream(dir / "armlint.toml") << "forge = \"1.7\"\n";
        return run_armlint({"check", "-"}, doc, {}, dir.string());
    }();
    fs::remove_all(dir);
    EXPECT_EQ(configured.exit_code, 1) << configured.out;
    EXPECT_EQ(bad_value.exit_code, 2);
    EXPECT_NE(bad_value.err.find("`forge` is a Minecraft version"), std::string::npos)
        << bad_value.err;
}

TEST(PackSummaryLine, SaysWhatThePackRunRead) {
    const auto run = run_armlint({"check", "samples/pack"});
    EXPECT_NE(run.out.find("\npack: 13 armatures, 3 state machines, 13 models read; 11 checked "
                           "against their model\n"),
              std::string::npos)
        << run.out.substr(run.out.size() > 400 ? run.out.size() - 400 : 0);
    const auto outside = run_armlint({"check", "samples/good"});
    EXPECT_EQ(outside.out.find("pack:"), std::string::npos);
}

}  // namespace
}  // namespace armlint
