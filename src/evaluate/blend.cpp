// ModelBlockAnimation.getPartTransform: the weighted average of the joint matrices that hold
// one model element (forge-behaviour.md, "Element blending").
#include <algorithm>

#include "armlint/evaluate.hpp"
#include "matrix_ops.hpp"

namespace armlint {

namespace {

EvalError element_error(EvalErrorKind kind, const Joint& joint, std::int32_t element_index,
                        std::string detail) {
    EvalError error;
    error.kind = kind;
    error.joint = joint.name;
    error.element_index = element_index;
    error.detail = std::move(detail);
    return error;
}

// getJoint builds one map for the whole armature at the first bake; two keys of one joint
// that parse to the same int make ImmutableMap.Builder throw, for every element.
std::optional<EvalError> duplicate_index_error(const Armature& armature) {
    for (const Joint& joint : armature.joints) {
        std::vector<std::int32_t> indices;
        for (const JointElement& element : joint.elements)
            indices.push_back(element.element_index);
        std::sort(indices.begin(), indices.end());
        auto repeated = std::adjacent_find(indices.begin(), indices.end());
        if (repeated != indices.end()) {
            return element_error(EvalErrorKind::duplicate_element_index, joint, *repeated,
                                 "two index keys of the joint give the same int: Forge throws "
                                 "IllegalArgumentException at bake and uses the missing model");
        }
    }
    return std::nullopt;
}

const JointElement* find_element(const Joint& joint, std::int32_t element_index) {
    for (const JointElement& element : joint.elements) {
        if (element.element_index == element_index) return &element;
    }
    return nullptr;
}

}  // namespace

std::vector<std::int32_t> element_indices(const Armature& armature) {
    std::vector<std::int32_t> indices;
    for (const Joint& joint : armature.joints) {
        for (const JointElement& element : joint.elements)
            indices.push_back(element.element_index);
    }
    std::sort(indices.begin(), indices.end());
    indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
    return indices;
}

EvalResult<std::optional<Matrix4>> element_transform(const Armature& armature, const Clip& clip,
                                                     std::int32_t element_index, float t) {
    if (auto error = duplicate_index_error(armature)) return *error;
    Matrix4 sum = vecmath::zero();
    float weight_sum = 0;
    // The multimap lists the joints holding the element in file order.
    for (const Joint& joint : armature.joints) {
        const JointElement* element = find_element(joint, element_index);
        if (element == nullptr) continue;
        EvalResult<Matrix4> matrix = clip_joint_transform(clip, joint.name, t);
        if (!matrix) {
            EvalError error = matrix.error();
            error.element_index = element_index;
            return error;
        }
        // A joint exactly at identity is skipped and its weight not counted.
        if (trsr::is_identity(*matrix)) continue;
        if (element->weights.empty()) {
            EvalError error = element_error(EvalErrorKind::empty_weights, joint, element_index,
                                            "the weight array is empty and the joint is not at "
                                            "identity: Forge throws "
                                            "ArrayIndexOutOfBoundsException when baking");
            error.clip = clip.name;
            return error;
        }
        float weight = element->weights[0];  // only weights[0] is ever read
        Matrix4 weighted = *matrix;
        vecmath::scale_entries(weighted, weight);
        vecmath::add_entries(sum, weighted);
        weight_sum += weight;
    }
    // `weight > 1e-5` compares the float sum with a double; then m.mul(1f / weight).
    if (!(static_cast<double>(weight_sum) > 1e-5)) return std::optional<Matrix4>{};
    vecmath::scale_entries(sum, 1.0f / weight_sum);
    return std::optional<Matrix4>{sum};
}

}  // namespace armlint
