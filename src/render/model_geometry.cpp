#include "render/model_geometry.hpp"

#include <fmt/format.h>
#include <rapidjson/document.h>
#include <rapidjson/error/en.h>

#include <cmath>

namespace armlint::render {

namespace {

using Value = rapidjson::Value;

// Gson's extras. Not kParseFullPrecisionFlag: a picture does not need correctly rounded
// doubles, and RapidJSON 1.1.0's full-precision conversion is undefined on `0e-45`
// (__builtin_clzll(0)); its normal-precision one is not.
constexpr unsigned kLenientFlags = rapidjson::kParseCommentsFlag |
                                   rapidjson::kParseTrailingCommasFlag |
                                   rapidjson::kParseNanAndInfFlag;

std::optional<std::array<float, 3>> read_vector(const Value& object, const char* key) {
    auto it = object.FindMember(key);
    if (it == object.MemberEnd() || !it->value.IsArray() || it->value.Size() != 3) {
        return std::nullopt;
    }
    std::array<float, 3> out{};
    for (rapidjson::SizeType i = 0; i < 3; ++i) {
        if (!it->value[i].IsNumber()) return std::nullopt;
        out[i] = static_cast<float>(it->value[i].GetDouble());
    }
    return out;
}

std::optional<ElementRotation> read_rotation(const Value& element,
                                             std::vector<std::string>& problems,
                                             std::size_t index) {
    auto it = element.FindMember("rotation");
    if (it == element.MemberEnd() || !it->value.IsObject()) return std::nullopt;
    const Value& object = it->value;
    ElementRotation rotation;
    if (auto origin = read_vector(object, "origin")) rotation.origin = *origin;
    auto axis = object.FindMember("axis");
    if (axis != object.MemberEnd() && axis->value.IsString()) {
        const std::string_view name = axis->value.GetString();
        rotation.axis = name == "x" ? 0 : name == "z" ? 2 : 1;
    }
    auto angle = object.FindMember("angle");
    if (angle != object.MemberEnd() && angle->value.IsNumber()) {
        rotation.angle = static_cast<float>(angle->value.GetDouble());
    }
    auto rescale = object.FindMember("rescale");
    rotation.rescale =
        rescale != object.MemberEnd() && rescale->value.IsBool() && rescale->value.GetBool();
    // BlockPart.Deserializer.parseAngle accepts only these five angles.
    const float a = rotation.angle;
    if (a != 0 && std::fabs(a) != 22.5f && std::fabs(a) != 45) {
        problems.push_back(fmt::format(
            "element {}: rotation angle {} (vanilla allows only -45, -22.5, 0, 22.5, 45 and "
            "shows the missing model)",
            index, a));
    }
    return rotation;
}

std::optional<ModelFace> read_face(const Value& face) {
    if (!face.IsObject()) return std::nullopt;
    ModelFace out;
    auto texture = face.FindMember("texture");
    if (texture != face.MemberEnd() && texture->value.IsString()) {
        out.texture = texture->value.GetString();
        if (!out.texture.empty() && out.texture[0] == '#') out.texture.erase(0, 1);
    }
    auto uv = face.FindMember("uv");
    if (uv != face.MemberEnd() && uv->value.IsArray() && uv->value.Size() == 4) {
        std::array<float, 4> values{};
        bool numbers = true;
        for (rapidjson::SizeType i = 0; i < 4; ++i) {
            numbers = numbers && uv->value[i].IsNumber();
            if (numbers) values[i] = static_cast<float>(uv->value[i].GetDouble());
        }
        if (numbers) out.uv = values;
    }
    auto rotation = face.FindMember("rotation");
    if (rotation != face.MemberEnd() && rotation->value.IsInt()) {
        out.rotation = ((rotation->value.GetInt() / 90) % 4 + 4) % 4 * 90;
    }
    return out;
}

ModelElement read_element(const Value& element, std::vector<std::string>& problems,
                          std::size_t index) {
    ModelElement out;
    auto name = element.FindMember("name");
    if (name != element.MemberEnd() && name->value.IsString()) out.name = name->value.GetString();
    if (auto from = read_vector(element, "from")) out.from = *from;
    if (auto to = read_vector(element, "to")) out.to = *to;
    for (int i = 0; i < 3; ++i) {
        for (float v : {out.from[i], out.to[i]}) {
            // BlockPart.Deserializer rejects coordinates outside [-16, 32].
            if (v < -16 || v > 32) {
                problems.push_back(fmt::format(
                    "element {}: coordinate {} is outside -16..32 (vanilla rejects the model)",
                    index, v));
            }
        }
    }
    out.rotation = read_rotation(element, problems, index);
    auto shade = element.FindMember("shade");
    out.shade = shade == element.MemberEnd() || !shade->value.IsBool() || shade->value.GetBool();
    auto faces = element.FindMember("faces");
    if (faces != element.MemberEnd() && faces->value.IsObject()) {
        for (auto& face : faces->value.GetObject()) {
            const std::string_view facing = face.name.GetString();
            for (std::size_t f = 0; f < kFacingNames.size(); ++f) {
                if (facing == kFacingNames[f]) out.faces[f] = read_face(face.value);
            }
        }
    }
    return out;
}

}  // namespace

ModelParse parse_model(std::string_view json) {
    if (json.substr(0, 3) == "\xEF\xBB\xBF") json.remove_prefix(3);
    rapidjson::Document document;
    document.Parse<kLenientFlags>(json.data(), json.size());
    if (document.HasParseError()) {
        return {std::nullopt, fmt::format("not JSON at byte {}: {}", document.GetErrorOffset(),
                                          rapidjson::GetParseError_En(document.GetParseError()))};
    }
    if (!document.IsObject()) return {std::nullopt, "the model is not a JSON object"};
    ModelFile model;
    auto parent = document.FindMember("parent");
    if (parent != document.MemberEnd() && parent->value.IsString()) {
        model.parent = parent->value.GetString();
    }
    auto textures = document.FindMember("textures");
    if (textures != document.MemberEnd() && textures->value.IsObject()) {
        for (auto& entry : textures->value.GetObject()) {
            if (entry.value.IsString()) {
                model.textures.emplace_back(entry.name.GetString(), entry.value.GetString());
            }
        }
    }
    auto elements = document.FindMember("elements");
    if (elements != document.MemberEnd() && elements->value.IsArray()) {
        for (auto& element : elements->value.GetArray()) {
            const std::size_t index = model.elements.size();
            if (element.IsObject()) {
                model.elements.push_back(read_element(element, model.problems, index));
            } else {
                // Kept as an element without faces, so that later indices stay the model's.
                model.problems.push_back(fmt::format("element {} is not an object", index));
                model.elements.emplace_back();
            }
        }
    }
    return {std::move(model), ""};
}

}  // namespace armlint::render
