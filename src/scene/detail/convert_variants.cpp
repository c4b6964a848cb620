// KHR_materials_variants: the file's variant names into Scene::variants, and the material of each
// primitive under the variant SceneLoadOptions::variant names (its mapping's, else the primitive's
// own). An unknown variant name is an error that lists the file's variants.
#include "scene/detail/converter.h"

namespace flythrough::detail {

Status Converter::variants() {
  const std::string where = "extensions.KHR_materials_variants";
  const auto it = model_.extensions.find("KHR_materials_variants");
  if (it != model_.extensions.end()) {
    const tinygltf::Value* list = member(it->second, "variants");
    if (list == nullptr || !list->IsArray()) {
      ctx_.warn(where, "has no variants array; ignored");
    } else {
      for (std::size_t i = 0; i < list->ArrayLen(); ++i) {
        const tinygltf::Value* name = member(list->Get(static_cast<int>(i)), "name");
        scene_.variants.push_back(name != nullptr && name->IsString() ? name->Get<std::string>()
                                                                      : "variants[" + std::to_string(i) + "]");
      }
    }
  }
  const std::string& wanted = ctx_.options.variant;
  if (wanted.empty()) return {};
  for (std::size_t i = 0; i < scene_.variants.size(); ++i) {
    if (scene_.variants[i] == wanted) {
      variant_ = static_cast<int>(i);
      return {};
    }
  }
  if (scene_.variants.empty()) return ctx_.fail(where, "no variant " + quoted(wanted) + ": the file has no variants");
  std::string names;
  for (const std::string& n : scene_.variants) names += (names.empty() ? "" : ", ") + quoted(n);
  return ctx_.fail(where, "no variant " + quoted(wanted) + "; the file's variants: " + names);
}

// The material of primitive `tp` under the chosen variant: its mapping's, else `material`.
Result<int> Converter::variant_material(const tinygltf::Primitive& tp, const std::string& where, int material) {
  const auto it = tp.extensions.find("KHR_materials_variants");
  if (it == tp.extensions.end()) return material;
  const tinygltf::Value* mappings = member(it->second, "mappings");
  if (mappings == nullptr || !mappings->IsArray()) return material;
  const std::string mwhere = where + ".extensions.KHR_materials_variants.mappings";
  // Every mapping is checked, chosen or not: a file is valid or not whatever --variant says.
  int chosen = -1;
  for (std::size_t i = 0; i < mappings->ArrayLen(); ++i) {
    const tinygltf::Value& mapping = mappings->Get(static_cast<int>(i));
    const std::optional<int> m = integer(member(mapping, "material"));
    if (!m || *m < 0 || static_cast<std::size_t>(*m) >= model_.materials.size()) {
      return ctx_.fail(mwhere + "[" + std::to_string(i) + "].material",
                       "must be a material index below " + std::to_string(model_.materials.size()));
    }
    const tinygltf::Value* list = member(mapping, "variants");
    if (variant_ < 0 || chosen >= 0 || list == nullptr || !list->IsArray()) continue;
    for (std::size_t k = 0; k < list->ArrayLen(); ++k) {
      if (integer(&list->Get(static_cast<int>(k))) == variant_) chosen = *m;
    }
  }
  return chosen >= 0 ? chosen : material;
}

}  // namespace flythrough::detail
