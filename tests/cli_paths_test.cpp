// Issue 20 through the real binary: one answer from every working folder, for every input form
// (a path, an absolute path, standard input with --stdin-filename, a jar member, a pipe), named
// files judged by what they are and bringing the files whose verdict depends on them, and
// discovery problems that are never silent.
#include <gtest/gtest.h>
#include <rapidjson/document.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/checking.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace armlint {
namespace {

namespace fs = std::filesystem;
using testing::run_armlint;
using testing::source_dir;

// Every diagnostic of a JSON report, as one comparable line each (the checked file by name
// only: its path is printed as it was given).
// Related locations by their real file, which is the same from every working folder.
std::vector<std::string> findings(const std::string& json, const std::string& cwd = "") {
    rapidjson::Document doc;
    doc.Parse(json.c_str());
    std::vector<std::string> out;
    if (doc.HasParseError() || !doc.HasMember("files")) return {"<not json> " + json};
    for (const auto& file : doc["files"].GetArray()) {
        const std::string path = file["path"].GetString();
        const std::string name = path.substr(path.rfind('/') + 1);
        for (const auto& d : file["diagnostics"].GetArray()) {
            std::ostringstream line;
            line << name << " " << d["code"].GetString() << " " << d["severity"].GetString() << " "
                 << d["line"].GetInt() << ":" << d["column"].GetInt() << " "
                 << d["pointer"].GetString();
            for (const auto& r : d["related"].GetArray()) {
                if (!r.HasMember("path")) continue;
                const std::string related = r["path"].GetString();
                const fs::path real = fs::weakly_canonical(fs::path(cwd) / related);
                line << " -> " << real.string() << ":" << r["line"].GetInt();
            }
            out.push_back(line.str());
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<std::string> check_from(const std::string& cwd, const std::string& path) {
    return findings(
        run_armlint({"check", "--format", "json", "--severity", "info", path}, "", {}, cwd).out,
        cwd);
}

std::vector<fs::path> animation_files(const fs::path& pack) {
    std::vector<fs::path> out;
    for (const auto& e : fs::recursive_directory_iterator(pack)) {
        const std::string p = e.path().generic_string();
        if (e.is_regular_file() && p.ends_with(".json") &&
            (p.find("/armatures/") != std::string::npos || p.find("/asms/") != std::string::npos)) {
            out.push_back(e.path());
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

TEST(Paths, EveryFileOfThePackGivesTheSameAnswerFromEveryFolder) {
    const fs::path root = source_dir();
    const std::vector<fs::path> files = animation_files(root / "samples/pack");
    ASSERT_GT(files.size(), 10u);
    std::size_t with_cross_file = 0;
    for (const fs::path& file : files) {
        const std::string relative = fs::relative(file, root).generic_string();
        const std::vector<std::string> expected = check_from(root.string(), relative);
        for (const auto& d : expected)
            with_cross_file +=
                d.find(" M60") != std::string::npos || d.find(" A71") != std::string::npos;
        // assets/<ns>/ of the file, its own folder, and its absolute path from elsewhere.
        const std::string rel = fs::relative(file, root / "samples/pack").generic_string();
        const fs::path ns = root / "samples/pack" / rel.substr(0, rel.find('/', 7));
        EXPECT_EQ(check_from(ns.string(), fs::relative(file, ns).string()), expected) << relative;
        EXPECT_EQ(check_from(file.parent_path().string(), file.filename().string()), expected)
            << relative;
        EXPECT_EQ(check_from("/", file.string()), expected) << relative;
    }
    EXPECT_GT(with_cross_file, 5u);  // the cross-file findings are among those compared
}

TEST(Paths, EveryCorpusFileGivesTheSameAnswerFromItsOwnFolder) {
    const fs::path corpus = ARMLINT_SHARED_DIR "/corpus";
    if (!fs::exists(corpus)) GTEST_SKIP() << "no ../shared/corpus";
    const std::vector<fs::path> files = animation_files(corpus);
    ASSERT_GT(files.size(), 100u);
    for (const fs::path& file : files) {
        const std::vector<std::string> expected = check_from("/", file.string());
        EXPECT_EQ(check_from(file.parent_path().string(), file.filename().string()), expected)
            << file;
    }
}

TEST(Paths, StandardInputAndAJarMemberAgreeWithTheFile) {
    const fs::path root = source_dir();
    testing::TempDir dir("paths-jar");
    const std::string jar = (dir.path() / "pack.jar").string();
    const std::string zip =
        "cd '" + (root / "samples/pack").string() + "' && zip -qr '" + jar + "' assets";
    ASSERT_EQ(std::system(zip.c_str()), 0);
    for (const char* member :
         {"assets/asmpack/asms/block/chest.json", "assets/packdemo/armatures/block/lever.json"}) {
        const std::string file = "samples/pack/" + std::string(member);
        const std::vector<std::string> expected = check_from(root.string(), file);
        ASSERT_FALSE(expected.empty()) << file;
        std::ifstream in(root / file);
        std::stringstream bytes;
        bytes << in.rdbuf();
        const auto piped = run_armlint(
            {"check", "--format", "json", "--severity", "info", "-", "--stdin-filename", file},
            bytes.str());
        EXPECT_EQ(findings(piped.out, root.string()), expected) << file;
        // The same findings, the related files being the jar's members.
        std::vector<std::string> in_jar = check_from(root.string(), jar + "!/" + member);
        for (std::string& line : in_jar) {
            for (std::size_t at; (at = line.find(jar + "!/")) != std::string::npos;)
                line.replace(at, jar.size() + 2, (root / "samples/pack/").string());
        }
        EXPECT_EQ(in_jar, expected) << file;
        // A pipe (what `armlint check <(git show HEAD:F)` passes) is read once, into memory.
        const auto pipe =
            run_armlint({"check", "--format", "concise", "--no-config", "/dev/stdin"}, bytes.str());
        EXPECT_NE(pipe.exit_code, 2) << pipe.out << pipe.err;
        EXPECT_EQ(pipe.out.find("Illegal seek"), std::string::npos) << pipe.out;
    }
    const auto missing = run_armlint({"check", jar + "!/assets/nope/armatures/x.json"});
    EXPECT_EQ(missing.exit_code, 2);
    EXPECT_NE(missing.out.find("the archive has no member of that name"), std::string::npos)
        << missing.out;
}

TEST(Paths, SamplePlotAndPreviewFindThePackFromInsideIt) {
    const fs::path ns = fs::path(source_dir()) / "samples/pack/assets/asmdemo";
    const auto sample = run_armlint(
        {"sample", "asms/block/fan.json", "--state", "idle", "--poll", "0:1"}, "", {}, ns.string());
    EXPECT_EQ(sample.exit_code, 0) << sample.out << sample.err;
    EXPECT_EQ(sample.err.find("not inside an assets"), std::string::npos) << sample.err;
    EXPECT_NE(sample.out.find("asmdemo:block/fan@"), std::string::npos) << sample.out;
    const auto preview =
        run_armlint({"preview", "armatures/block/fan.json", "-o", "-"}, "", {}, ns.string());
    EXPECT_EQ(preview.exit_code, 0) << preview.err;
    EXPECT_NE(preview.out.find("<svg"), std::string::npos);
}

TEST(Paths, NamedFilesAreJudgedByWhatTheyAre) {
    testing::TempDir dir("paths-kinds");
    const std::string armature = R"({"joints": {"lid": {"0": [1]}}, "clips": {}})";
    dir.write("assets/m/blockstates/door.json", R"({"variants": {"normal": {"model": "m:door"}}})");
    dir.write("assets/m/lang/en_us.lang", "tile.door.name=Door\n");
    dir.write("assets/m/sounds.json", R"({"door.open": {"sounds": ["m:open"]}})");
    dir.write("assets/m/asms/block/door.json", armature);
    dir.write("assets/m/models/block/door.json", R"({"elements": [{}]})");
    const auto skipped = run_armlint({"check", "--color", "never", "assets/m/blockstates/door.json",
                                      "assets/m/lang/en_us.lang", "assets/m/sounds.json"},
                                     "", {}, dir.str());
    EXPECT_EQ(skipped.exit_code, 0) << skipped.out;
    EXPECT_EQ(skipped.out,
              "0 errors, 0 warnings in 0 of 0 files; 3 files skipped (no armature, "
              "ASM or model)\n");
    EXPECT_EQ(skipped.err, "");
    // An armature kept under asms/ is checked as an armature (S012 says where it belongs).
    const auto moved = run_armlint(
        {"check", "--format", "concise", "--severity", "info", "assets/m/asms/block/door.json"}, "",
        {}, dir.str());
    EXPECT_EQ(moved.exit_code, 0) << moved.out;
    EXPECT_NE(moved.out.find("door.json:1:1: info[S012]"), std::string::npos) << moved.out;
    EXPECT_EQ(moved.out.find("error["), std::string::npos) << moved.out;
}

TEST(Paths, AChangedModelReportsItsArmatureAndTheAsmsThatPlayIt) {
    testing::TempDir dir("paths-dependents");
    dir.write("assets/mod/armatures/block/press.json",
              R"({"joints": {"arm": {"2": [1]}}, "clips": {"push": {"loop": false,)"
              R"( "joint_clips": {}, "events": {}}}})");
    dir.write("assets/mod/armatures/block/other.json", R"({"joints": {}, "clips": {}, "x": 1})");
    dir.write("assets/mod/models/block/press.json",
              R"({"parent": "mod:block/base", "elements": []})");
    dir.write("assets/mod/models/block/base.json", R"({"elements": [{}, {}, {}]})");
    dir.write(
        "assets/mod/asms/block/press.json",
        R"({"parameters": {}, "clips": {"s": "mod:block/press@push"}, "states": ["s"], "transitions": {}, "start_state": "s"})");
    dir.write(
        "assets/mod/asms/block/unrelated.json",
        R"({"parameters": {}, "clips": {"s": "mod:block/other@nope"}, "states": ["s"], "transitions": {}, "start_state": "s"})");
    auto run = [&](const std::string& path, const std::string& cwd) {
        return run_armlint({"check", "--format", "concise", path}, "", {}, dir.str() + cwd);
    };
    const auto good = run("assets/mod/models/block/base.json", "");
    EXPECT_EQ(good.exit_code, 0) << good.out;
    // Cutting the parent's elements breaks the armature two models away, from any folder.
    dir.write("assets/mod/models/block/base.json", R"({"elements": [{}]})");
    for (const auto& [path, cwd] :
         {std::pair<std::string, std::string>{"assets/mod/models/block/base.json", ""},
          {"models/block/base.json", "/assets/mod"},
          {"base.json", "/assets/mod/models/block"}}) {
        const auto cut = run(path, cwd);
        EXPECT_EQ(cut.exit_code, 1) << cut.out;
        EXPECT_NE(cut.out.find("armatures/block/press.json:1:21: error[M602]"), std::string::npos)
            << path << "\n"
            << cut.out;
        EXPECT_EQ(cut.out.find("other.json"), std::string::npos) << cut.out;
        EXPECT_EQ(cut.out.find("unrelated.json"), std::string::npos) << cut.out;
    }
    // Deleting the clip an ASM plays: the armature named alone brings the ASM.
    dir.write("assets/mod/armatures/block/press.json",
              R"({"joints": {"arm": {"0": [1]}}, "clips": {}})");
    const auto clip = run("assets/mod/armatures/block/press.json", "");
    EXPECT_EQ(clip.exit_code, 1) << clip.out;
    EXPECT_NE(clip.out.find("asms/block/press.json:1:35: error[A715]"), std::string::npos)
        << clip.out;
    EXPECT_EQ(clip.out.find("unrelated.json"), std::string::npos) << clip.out;
    // An ASM kept under armatures/ (as Solar's are) is found by its first keys, and brought too.
    dir.write(
        "assets/mod/armatures/kept_asm.json",
        R"({"parameters": {}, "clips": {"s": "mod:block/press@push"}, "states": ["s"], "transitions": {}, "start_state": "s"})");
    const auto kept = run("assets/mod/armatures/block/press.json", "");
    EXPECT_NE(kept.out.find("armatures/kept_asm.json:1:35: error[A715]"), std::string::npos)
        << kept.out;
    EXPECT_EQ(kept.out.find("other.json"), std::string::npos) << kept.out;
}

TEST(Paths, AModelThatIsNotJsonIsReportedOnTheModel) {
    testing::TempDir dir("paths-model-syntax");
    dir.write("assets/m/armatures/block/a.json", R"({"joints": {"j": {"0": [1]}}, "clips": {}})");
    dir.write("assets/m/models/block/a.json", "{\n  \"elements\": [{}]\n  \"textures\": {}\n}\n");
    const auto run = run_armlint(
        {"check", "--format", "concise", "assets/m/armatures/block/a.json"}, "", {}, dir.str());
    EXPECT_EQ(run.exit_code, 1) << run.out;
    EXPECT_NE(run.out.find("assets/m/models/block/a.json:2:19: error[S001]"), std::string::npos)
        << run.out;
    EXPECT_EQ(run.out.find("armatures/block/a.json:1:1"), std::string::npos) << run.out;
}

TEST(Paths, DiscoveryProblemsAreNeverSilent) {
    testing::TempDir dir("paths-discovery");
    dir.write("assets/m/armatures/ok.json", R"({"joints": {}, "clips": {}})");
    const std::string bad = R"({"joints": {}, "clips": {"c": {"loop": false, "x": 1}}})";
    dir.write("assets/m/armatures/locked/bad.json", bad);
    fs::create_symlink("loop.json", dir.path() / "assets/m/armatures/loop.json");
    const auto loop = run_armlint({"check", "--format", "concise", "."}, "", {}, dir.str());
    EXPECT_EQ(loop.exit_code, 2) << loop.out;
    EXPECT_NE(loop.out.find("assets/m/armatures/loop.json: error: cannot read the file: symbolic "
                            "link loop"),
              std::string::npos)
        << loop.out;
    fs::remove(dir.path() / "assets/m/armatures/loop.json");
    // A folder the user cannot list (root lists anything: run as nobody, as CI runs as root).
    std::vector<std::string> argv;
    if (::geteuid() == 0) {
        if (::access("/usr/bin/setpriv", X_OK) != 0) GTEST_SKIP() << "root, and no setpriv";
        argv = {"/usr/bin/setpriv", "--reuid=65534", "--regid=65534", "--clear-groups"};
    }
    fs::permissions(dir.path() / "assets/m/armatures/locked", fs::perms::none);
    argv.insert(argv.end(), {ARMLINT_BINARY, "check", "--format", "concise", "--no-config", "."});
    const auto locked = testing::run_process(argv, {}, {}, dir.str());
    fs::permissions(dir.path() / "assets/m/armatures/locked", fs::perms::owner_all);
    EXPECT_EQ(locked.exit_code, 2) << locked.out << locked.err;
    EXPECT_NE(locked.out.find("assets/m/armatures/locked/: error: cannot read the folder: "
                              "Permission denied"),
              std::string::npos)
        << locked.out;
}

}  // namespace
}  // namespace armlint
