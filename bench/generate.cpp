#include "generate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include <fmt/format.h>
#include <zip.h>

namespace armlint::bench {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kGeneratorVersion = "armlint-bench-generator 2";
constexpr double kPi = 3.14159265358979323846;

// splitmix64: small, fast and the same on every platform, so the files are byte-identical.
class Rng {
  public:
    explicit Rng(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    int range(int lo, int hi) {  // inclusive
        return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1));
    }
    bool chance(int percent) { return range(1, 100) <= percent; }

  private:
    std::uint64_t state_;
};

// A decimal with at most `decimals` fraction digits, trailing zeros removed, never "-0".
void append_number(std::string& out, double v, int decimals) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    std::string_view s(buf);
    if (s.find('.') != std::string_view::npos) {
        while (s.back() == '0')
            s.remove_suffix(1);
        if (s.back() == '.') s.remove_suffix(1);
    }
    if (s == "-0") s = "0";
    out += s;
}

void indent(std::string& out, int depth) {
    out.append(static_cast<std::size_t>(depth) * 2, ' ');
}

// What a joint does in one clip; each motion is a few tracks with no variable twice.
enum Motion : unsigned { kRotate = 1, kTranslate = 2, kScale = 4 };

struct TrackSpec {
    std::string_view variable;
    bool linear;
};

class ClipWriter {
  public:
    // `rich`: any mix of motions per joint (the large file); otherwise mostly one motion, like
    // the small files of the corpus.
    ClipWriter(Rng& rng, int min_samples, int max_samples, bool rich)
        : rng_(rng), min_samples_(min_samples), max_samples_(max_samples), rich_(rich) {}

    // One `"name": { ... }` clip entry at `depth`, without a trailing comma or newline.
    void clip(std::string& out, int depth, std::string_view name,
              const std::vector<std::string>& joints, bool loop, int max_events) {
        indent(out, depth);
        out += '"';
        out += name;
        out += "\": {\n";
        indent(out, depth + 1);
        out += loop ? "\"loop\": true,\n" : "\"loop\": false,\n";
        indent(out, depth + 1);
        out += "\"joint_clips\": {\n";
        for (std::size_t j = 0; j < joints.size(); ++j) {
            joint_clip(out, depth + 2, joints[j]);
            out += j + 1 < joints.size() ? ",\n" : "\n";
        }
        indent(out, depth + 1);
        out += "},\n";
        events(out, depth + 1, loop ? max_events : std::min(max_events, 1));
        indent(out, depth);
        out += '}';
    }

  private:
    void joint_clip(std::string& out, int depth, const std::string& joint) {
        unsigned motions = static_cast<unsigned>(rng_.range(1, 7));
        if (!rich_ && rng_.chance(75)) motions = 1u << rng_.range(0, 2);
        std::vector<TrackSpec> tracks;
        if (motions & kRotate) {
            static constexpr std::array<std::string_view, 3> axes = {"axis_x", "axis_y", "axis_z"};
            static constexpr std::array<std::string_view, 3> origins = {"origin_x", "origin_y",
                                                                        "origin_z"};
            tracks.push_back({axes[static_cast<std::size_t>(rng_.range(0, 2))], false});
            for (std::string_view o : origins)
                if (rng_.chance(50)) tracks.push_back({o, false});
            tracks.push_back({"angle", true});
        }
        if (motions & kTranslate) {
            for (std::string_view o : {"offset_x", "offset_y", "offset_z"})
                if (rng_.chance(60)) tracks.push_back({o, true});
            if (tracks.empty() || tracks.back().variable.substr(0, 6) != "offset")
                tracks.push_back({"offset_y", true});
        }
        if (motions & kScale) {
            if (rng_.chance(50)) {
                tracks.push_back({"scale", true});
            } else {
                for (std::string_view s : {"scale_x", "scale_y", "scale_z"})
                    tracks.push_back({s, rng_.chance(70)});
            }
        }
        indent(out, depth);
        out += '"';
        out += joint;
        out += "\": [\n";
        for (std::size_t t = 0; t < tracks.size(); ++t) {
            track(out, depth + 1, tracks[t]);
            out += t + 1 < tracks.size() ? ",\n" : "\n";
        }
        indent(out, depth);
        out += ']';
    }

    void track(std::string& out, int depth, const TrackSpec& spec) {
        indent(out, depth);
        out += "{\n";
        indent(out, depth + 1);
        out += "\"variable\": \"";
        out += spec.variable;
        out += "\",\n";
        indent(out, depth + 1);
        out += "\"type\": \"uniform\",\n";
        indent(out, depth + 1);
        out +=
            spec.linear ? "\"interpolation\": \"linear\",\n" : "\"interpolation\": \"nearest\",\n";
        indent(out, depth + 1);
        out += "\"samples\": [";
        samples(out, spec);
        out += "]\n";
        indent(out, depth);
        out += '}';
    }

    void samples(std::string& out, const TrackSpec& spec) {
        const std::string_view v = spec.variable;
        if (!spec.linear) {
            if (v.starts_with("axis")) {
                out += rng_.chance(80) ? "1" : "-1";
            } else if (v.starts_with("origin")) {
                append_number(out, rng_.range(0, 16) / 16.0, 4);
            } else {
                append_number(out, 1 + rng_.range(-4, 4) / 16.0, 4);
            }
            return;
        }
        const int n = rng_.range(min_samples_, max_samples_);
        const double phase = rng_.range(0, 7) * kPi / 4;
        const double amplitude = rng_.range(1, 8) / 32.0;
        for (int i = 0; i < n; ++i) {
            if (i) out += ", ";
            const double t = 2 * kPi * i / n + phase;
            if (v == "angle") {
                // Keyframed rotations: multiples of 7.5 degrees, like exported models.
                append_number(out, std::round(std::sin(t) * 12) * 7.5, 1);
            } else if (v.starts_with("offset")) {
                append_number(out, std::sin(t) * amplitude, 5);
            } else {
                append_number(out, 1 + std::sin(t) * 0.125, 4);
            }
        }
    }

    void events(std::string& out, int depth, int max_events) {
        const int count = max_events > 0 ? rng_.range(0, max_events) : 0;
        if (count == 0) {
            indent(out, depth);
            out += "\"events\": {}\n";
            return;
        }
        static constexpr std::array<std::string_view, 6> texts = {
            "sound:click", "step", "puff_smoke", "spin_up", "latch_closed", "particles:spark"};
        indent(out, depth);
        out += "\"events\": {\n";
        // Distinct eighths of the cycle, in order: plain decimals, never the same float twice.
        const int first = rng_.range(0, 8 - count);
        for (int e = 0; e < count; ++e) {
            indent(out, depth + 1);
            out += '"';
            append_number(out, (first + e) / 8.0, 3);
            out += "\": \"";
            out += texts[static_cast<std::size_t>(rng_.range(0, 5))];
            out += e + 1 < count ? "\",\n" : "\"\n";
        }
        indent(out, depth);
        out += "}\n";
    }

    Rng& rng_;
    int min_samples_;
    int max_samples_;
    bool rich_;
};

// `"joints": { ... },` with one joint per name, each of 1 to 3 elements.
// Returns how many model elements the joints name (indices 0 to that - 1).
int write_joints(std::string& out, Rng& rng, const std::vector<std::string>& names) {
    static constexpr std::array<std::string_view, 4> weights = {"1.0", "1.0", "0.75", "0.5"};
    out += "  \"joints\": {\n";
    int element = 0;
    for (std::size_t j = 0; j < names.size(); ++j) {
        out += "    \"" + names[j] + "\": {\n";
        const int elements = rng.range(1, 3);
        for (int e = 0; e < elements; ++e) {
            out += "      \"" + std::to_string(element++) + "\": [";
            out += weights[static_cast<std::size_t>(rng.range(0, 3))];
            out += e + 1 < elements ? "],\n" : "]\n";
        }
        out += j + 1 < names.size() ? "    },\n" : "    }\n";
    }
    out += "  },\n";
    return element;
}

void write_file(const std::string& path, const std::string& bytes) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) throw std::runtime_error("cannot write " + path);
    const bool written = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    if (std::fclose(f) != 0 || !written) throw std::runtime_error("cannot write " + path);
}

// One small file in the style of the corpus: a few joints, one or two clips. `elements` is how
// many model elements its joints name.
std::string small_file(Rng& rng, std::size_t index, int& elements) {
    static constexpr std::array<std::string_view, 10> parts = {
        "lid", "door", "fan", "arm", "piston", "gear", "drawer", "blade", "latch", "wheel"};
    static constexpr std::array<std::string_view, 8> clips = {
        "open", "close", "spin", "idle", "working", "moving", "extend", "retract"};
    std::vector<std::string> joints;
    const int joint_count = rng.range(2, 4);
    for (int j = 0; j < joint_count; ++j) {
        std::string name(parts[(index + static_cast<std::size_t>(j) * 3) % parts.size()]);
        if (j > 0) name.append(1, '_').append(std::to_string(j));
        joints.push_back(std::move(name));
    }
    std::string out = "{\n";
    elements = write_joints(out, rng, joints);
    out += "  \"clips\": {\n";
    ClipWriter writer(rng, 2, 8, false);
    const int clip_count = rng.chance(35) ? 2 : 1;
    const std::size_t first_clip = index % clips.size();
    for (int c = 0; c < clip_count; ++c) {
        // The first clip animates every joint (no unused joint), later ones a subset.
        std::vector<std::string> animated = joints;
        if (c > 0) animated.resize(static_cast<std::size_t>(rng.range(1, joint_count)));
        writer.clip(out, 2, clips[(first_clip + static_cast<std::size_t>(c)) % clips.size()],
                    animated, rng.chance(70), 2);
        out += c + 1 < clip_count ? ",\n" : "\n";
    }
    out += "  }\n}\n";
    return out;
}

std::string manifest_text(std::uint64_t large_target, std::size_t pack_count,
                          std::uint64_t large_bytes, std::uint64_t pack_bytes) {
    std::ostringstream s;
    s << kGeneratorVersion << "\nlarge_target " << large_target << "\npack_count " << pack_count
      << "\nlarge_bytes " << large_bytes << "\npack_bytes " << pack_bytes << "\n";
    return s.str();
}

// Every JSON file of the pack (armatures and models), and their total size.
std::vector<std::string> list_pack(const std::string& dir, std::uint64_t& bytes) {
    std::vector<std::string> files;
    bytes = 0;
    std::error_code ec;
    for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        if (it->is_regular_file() && it->path().extension() == ".json") {
            files.push_back(it->path().string());
            bytes += it->file_size();
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

std::vector<std::string> armatures_of(const std::vector<std::string>& files) {
    std::vector<std::string> out;
    for (const std::string& f : files) {
        if (f.find("/armatures/") != std::string::npos) out.push_back(f);
    }
    return out;
}

}  // namespace

std::uint64_t write_large_file(const std::string& path, std::uint64_t target_bytes) {
    Rng rng(0xA11CE);
    std::vector<std::string> joints;
    for (int j = 0; j < 256; ++j) {
        char name[32];
        std::snprintf(name, sizeof name, "bone_%03d", j);
        joints.emplace_back(name);
    }
    std::string out = "{\n";
    write_joints(out, rng, joints);
    out += "  \"clips\": {\n";
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) throw std::runtime_error("cannot write " + path);
    std::uint64_t written = 0;
    ClipWriter writer(rng, 24, 96, true);
    for (std::size_t c = 0;; ++c) {
        // Consecutive joints from a moving start, so every joint is animated by some clip.
        std::vector<std::string> animated;
        const int count = rng.range(8, 14);
        for (int k = 0; k < count; ++k)
            animated.push_back(joints[(c * 8 + static_cast<std::size_t>(k)) % joints.size()]);
        char name[32];
        std::snprintf(name, sizeof name, "clip_%05zu", c);
        writer.clip(out, 2, name, animated, rng.chance(80), 4);
        const bool last = written + out.size() + 8 >= target_bytes;
        out += last ? "\n  }\n}\n" : ",\n";
        if (out.size() >= (1 << 20) || last) {
            if (std::fwrite(out.data(), 1, out.size(), f) != out.size()) break;
            written += out.size();
            out.clear();
        }
        if (last) break;
    }
    if (std::fclose(f) != 0 || fs::file_size(path) != written) {
        throw std::runtime_error("cannot write " + path);
    }
    return written;
}

// The block model an armature belongs to: `elements` cuboids (and a spare one now and then),
// textured like the corpus's models.
std::string model_file(Rng& rng, int elements) {
    std::string out =
        "{\n  \"parent\": \"block/block\",\n  \"textures\": {\"side\": "
        "\"minecraft:blocks/iron_block\", \"particle\": \"#side\"},\n"
        "  \"elements\": [\n";
    const int count = elements + (rng.chance(30) ? 1 : 0);
    for (int e = 0; e < count; ++e) {
        const int x = rng.range(0, 12), y = rng.range(0, 12), z = rng.range(0, 12);
        out += fmt::format(
            "    {{\"from\": [{}, {}, {}], \"to\": [{}, {}, {}], \"faces\": {{"
            "\"north\": {{\"uv\": [0, 0, 4, 4], \"texture\": \"#side\"}}, "
            "\"south\": {{\"uv\": [0, 0, 4, 4], \"texture\": \"#side\"}}, "
            "\"up\": {{\"uv\": [0, 0, 4, 4], \"texture\": \"#side\"}}}}}}{}\n",
            x, y, z, x + 4, y + 4, z + 4, e + 1 < count ? "," : "");
    }
    return out + "  ]\n}\n";
}

std::vector<std::string> write_pack(const std::string& dir, std::size_t count) {
    static constexpr std::array<std::string_view, 4> namespaces = {"ironworks", "mechanica",
                                                                   "arcanetech", "farmstead"};
    static constexpr std::array<std::string_view, 6> blocks = {"press",   "mill", "chest",
                                                               "furnace", "pump", "crusher"};
    std::vector<std::string> files;
    Rng rng(0x5EED);
    for (std::size_t i = 0; i < count; ++i) {
        const fs::path domain = fs::path(dir) / "assets" / namespaces[i % namespaces.size()];
        fs::create_directories(domain / "armatures" / "block");
        fs::create_directories(domain / "models" / "block");
        // Redraw until the file is in the corpus's typical range of 1 to 3 KB.
        std::string bytes;
        int elements = 0;
        for (int attempt = 0; attempt < 64; ++attempt) {
            bytes = small_file(rng, i, elements);
            if (bytes.size() >= 1024 && bytes.size() <= 3072) break;
        }
        char name[64];
        std::snprintf(name, sizeof name, "%s_%05zu.json",
                      std::string(blocks[(i / namespaces.size()) % blocks.size()]).c_str(), i);
        files.push_back((domain / "armatures" / "block" / name).string());
        write_file(files.back(), bytes);
        write_file((domain / "models" / "block" / name).string(), model_file(rng, elements));
    }
    std::sort(files.begin(), files.end());
    return files;
}

// The pack as a mod jar: its assets/ at the root, deflated (libzip, which armlint reads jars with).
void write_jar(const std::string& jar, const std::string& root,
               const std::vector<std::string>& files) {
    std::error_code ec;
    fs::remove(jar, ec);
    int error = 0;
    zip_t* z = zip_open(jar.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &error);
    if (z == nullptr) throw std::runtime_error("cannot write " + jar);
    for (const std::string& file : files) {
        const std::string name = fs::relative(file, root).generic_string();
        zip_source_t* source = zip_source_file(z, file.c_str(), 0, -1);
        if (source == nullptr || zip_file_add(z, name.c_str(), source, ZIP_FL_ENC_UTF_8) < 0) {
            zip_discard(z);
            throw std::runtime_error("cannot add " + file + " to " + jar);
        }
    }
    if (zip_close(z) != 0) throw std::runtime_error("cannot write " + jar);
}

// The noisy pack (Inputs::noisy_dir): each armature of the pack copied under `noisy_dir` with
// the first (up to six) numbers of its first `samples` written as strings.
void write_noisy_pack(Inputs& in) {
    std::error_code ec;
    fs::remove_all(in.noisy_dir, ec);
    for (const std::string& armature : in.pack_armatures) {
        std::ifstream file(armature, std::ios::binary);
        std::stringstream bytes;
        bytes << file.rdbuf();
        std::string text = bytes.str();
        std::size_t at = text.find("\"samples\": [");
        if (at == std::string::npos) throw std::runtime_error("no samples in " + armature);
        at += 12;
        for (int quoted = 0; quoted < 6 && at < text.size() && text[at] != ']'; ++quoted) {
            const std::size_t end = text.find_first_of(",]", at);
            text.insert(end, 1, '"');
            text.insert(at, 1, '"');
            at = end + 2;
            if (text[at] == ',') at += 2;  // past ", "
        }
        const fs::path target = fs::path(in.noisy_dir) / fs::relative(armature, in.pack_dir);
        fs::create_directories(target.parent_path());
        write_file(target.string(), text);
    }
    in.noisy_files = list_pack(in.noisy_dir, in.noisy_bytes);
}

Inputs prepare_inputs(const std::string& dir, std::uint64_t large_target, std::size_t pack_count) {
    Inputs in;
    in.large_path = (fs::path(dir) / "large.json").string();
    in.pack_dir = (fs::path(dir) / "pack").string();
    in.noisy_dir = (fs::path(dir) / "noisy-pack").string();
    const std::string manifest_path = (fs::path(dir) / "manifest.txt").string();
    std::error_code ec;
    {
        std::ifstream manifest(manifest_path);
        std::stringstream text;
        text << manifest.rdbuf();
        const std::uint64_t large_bytes = fs::file_size(in.large_path, ec);
        if (!ec && manifest) {
            in.pack_files = list_pack(in.pack_dir, in.pack_bytes);
            in.pack_armatures = armatures_of(in.pack_files);
            in.pack_jar = (fs::path(dir) / "pack.jar").string();
            if (text.str() == manifest_text(large_target, pack_count, large_bytes, in.pack_bytes) &&
                in.pack_armatures.size() == pack_count && fs::exists(in.pack_jar, ec)) {
                in.large_bytes = large_bytes;
                in.reused = true;
                write_noisy_pack(in);
                return in;
            }
        }
    }
    fs::create_directories(dir);
    fs::remove(manifest_path, ec);
    fs::remove_all(in.pack_dir, ec);
    in.large_bytes = write_large_file(in.large_path, large_target);
    in.pack_armatures = write_pack(in.pack_dir, pack_count);
    in.pack_files = list_pack(in.pack_dir, in.pack_bytes);
    in.pack_jar = (fs::path(dir) / "pack.jar").string();
    write_jar(in.pack_jar, in.pack_dir, in.pack_files);
    write_file(manifest_path,
               manifest_text(large_target, pack_count, in.large_bytes, in.pack_bytes));
    write_noisy_pack(in);
    return in;
}

}  // namespace armlint::bench
