// The animations stage of the Converter (converter.h): glTF animations into Scene::animations.
// The rules for bad input (docs/animation.md, "Bad input"): data that cannot be played is an error
// (a sampler or node index out of range, an accessor of the wrong type, key times that are not
// finite or not strictly increasing, an output count that does not match the keys: 1x, or 3x for
// CUBICSPLINE, values that are not finite or past 1e15); a channel that can be played but should not be is
// dropped with a warning (it targets a node given by `matrix`, morph weights of a node without
// that many morph targets, a second channel for the same node and path in one animation,
// KHR_animation_pointer). A channel without a target node is ignored, as glTF says; tinygltf drops
// it while parsing (tests/scene/tinygltf_shims_test.cpp, TinygltfDropsAnAnimationChannelWithoutNode).
#include "scene/detail/converter.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

namespace flythrough::detail {
namespace {

std::optional<AnimationPath> to_path(const std::string& path) {
  if (path == "translation") return AnimationPath::Translation;
  if (path == "rotation") return AnimationPath::Rotation;
  if (path == "scale") return AnimationPath::Scale;
  if (path == "weights") return AnimationPath::Weights;
  return std::nullopt;
}

AccessorUse output_use(AnimationPath path) {
  switch (path) {
    case AnimationPath::Rotation: return AccessorUse::AnimationRotation;
    case AnimationPath::Weights: return AccessorUse::AnimationWeights;
    default: return AccessorUse::AnimationVec3;
  }
}

// The morph target count of a mesh: its first primitive's (glTF requires all to agree).
std::size_t target_count(const tinygltf::Model& model, int mesh) {
  if (mesh < 0 || static_cast<std::size_t>(mesh) >= model.meshes.size()) return 0;
  const auto& prims = model.meshes[static_cast<std::size_t>(mesh)].primitives;
  return prims.empty() ? 0 : prims.front().targets.size();
}

}  // namespace

Status Converter::sampler_times(const tinygltf::AnimationSampler& s, const std::string& where, AnimationSampler& out) {
  const Result<AccessorInfo> checked =
      check_accessor(ctx_, model_, s.input, AccessorUse::AnimationInput, where + ".input");
  if (!checked) return fail(checked.error());
  const AccessorInfo& info = *checked;
  if (Status charged = ctx_.charge(info.count * sizeof(float), where + ".input", "animation key times"); !charged) {
    return charged;
  }
  out.times.resize(info.count);
  decode_floats(model_, info, out.times.data(), 1);
  for (std::size_t k = 0; k < out.times.size(); ++k) {
    if (!std::isfinite(out.times[k])) {
      return ctx_.fail(where + ".input", "key time " + std::to_string(k) + " is not finite");
    }
    if (k > 0 && !(out.times[k] > out.times[k - 1])) {
      return ctx_.fail(where + ".input", "key times must increase: time " + std::to_string(k) + " (" +
                                             short_number(out.times[k]) + ") is not after time " +
                                             std::to_string(k - 1) + " (" + short_number(out.times[k - 1]) + ")");
    }
  }
  return {};
}

// Decodes sampler `s` for a channel of `path`; `where` is "animations[i].samplers[j]".
Result<AnimationSampler> Converter::animation_sampler(const tinygltf::AnimationSampler& s, AnimationPath path,
                                                      const std::string& where) {
  AnimationSampler out;
  if (s.interpolation == "LINEAR" || s.interpolation.empty()) out.interpolation = Interpolation::Linear;
  else if (s.interpolation == "STEP") out.interpolation = Interpolation::Step;
  else if (s.interpolation == "CUBICSPLINE") out.interpolation = Interpolation::CubicSpline;
  else
    return ctx_.fail(where + ".interpolation", "must be LINEAR, STEP or CUBICSPLINE, got " + quoted(s.interpolation));
  if (Status times = sampler_times(s, where, out); !times) return fail(std::move(times.error()));
  const Result<AccessorInfo> checked = check_accessor(ctx_, model_, s.output, output_use(path), where + ".output");
  if (!checked) return fail(checked.error());
  const AccessorInfo& info = *checked;
  const std::size_t per_key = out.interpolation == Interpolation::CubicSpline ? 3 : 1;
  const std::size_t keys = out.times.size();
  const std::size_t elements = info.count * static_cast<std::size_t>(info.components);
  if (path == AnimationPath::Weights) {
    if (info.count % (keys * per_key) != 0) {
      return ctx_.fail(where + ".output", std::to_string(info.count) + " weights are not a whole number per key (" +
                                              std::to_string(keys) + " keys" +
                                              (per_key == 3 ? ", 3 per key for CUBICSPLINE)" : ")"));
    }
    out.components = static_cast<int>(info.count / (keys * per_key));
  } else {
    out.components = info.components;
    if (info.count != keys * per_key) {
      return ctx_.fail(where + ".output", "has " + std::to_string(info.count) + " values for " + std::to_string(keys) +
                                              " keys (expected " + std::to_string(keys * per_key) +
                                              (per_key == 3 ? ": in-tangent, value, out-tangent per key)" : ")"));
    }
  }
  if (Status charged = ctx_.charge(elements * sizeof(float), where + ".output", "animation values"); !charged) {
    return fail(std::move(charged.error()));
  }
  out.values.resize(elements);
  decode_floats(model_, info, out.values.data(), info.components);
  // The node rule (convert_nodes.cpp): a transform entry past 1e15 leaves no precision to draw with.
  for (float v : out.values)
    if (!(std::abs(v) <= 1e15f))
      return ctx_.fail(where + ".output",
                       "has a value of " + short_number(v) + " (not finite, or past the limit of 1e15)");
  return out;
}

// Whether to keep the channel: false (with a warning) for a channel that is dropped.
Result<bool> Converter::check_channel(const tinygltf::AnimationChannel& c, std::size_t a, const std::string& where) {
  const tinygltf::Animation& anim = model_.animations[a];
  if (c.sampler < 0 || static_cast<std::size_t>(c.sampler) >= anim.samplers.size()) {
    return ctx_.fail(where + ".sampler", "sampler " + std::to_string(c.sampler) + " does not exist (" +
                                             std::to_string(anim.samplers.size()) + " samplers)");
  }
  if (c.target_path == "pointer") {
    // Named once: by the extensionsUsed warning (extensions()) when the file declares it, else here.
    const auto& used = model_.extensionsUsed;
    const bool declared = std::find(used.begin(), used.end(), "KHR_animation_pointer") != used.end();
    if (!warned_pointer_ && !declared)
      ctx_.warn(where, "KHR_animation_pointer is not supported; its channels are ignored");
    warned_pointer_ = true;
    return false;
  }
  if (!to_path(c.target_path)) {
    return ctx_.fail(where + ".target.path",
                     "must be translation, rotation, scale or weights, got " + quoted(c.target_path));
  }
  if (c.target_node < 0 || static_cast<std::size_t>(c.target_node) >= model_.nodes.size()) {
    return ctx_.fail(where + ".target.node", "node " + std::to_string(c.target_node) + " does not exist (" +
                                                 std::to_string(model_.nodes.size()) + " nodes)");
  }
  if (!model_.nodes[static_cast<std::size_t>(c.target_node)].matrix.empty()) {
    ctx_.warn(where, "targets nodes[" + std::to_string(c.target_node) +
                         "], which has a matrix (glTF forbids animating it); channel ignored");
    return false;
  }
  return true;
}

Status Converter::animation(std::size_t a) {
  const tinygltf::Animation& anim = model_.animations[a];
  const std::string where = indexed("animations", a);
  Animation out;
  out.name = anim.name.empty() ? where : anim.name;
  std::vector<int> sampler_map(anim.samplers.size() * 4, -1);  // by (sampler, path): a sampler is read per use
  std::set<std::pair<int, AnimationPath>> driven;
  for (std::size_t k = 0; k < anim.channels.size(); ++k) {
    const tinygltf::AnimationChannel& c = anim.channels[k];
    const std::string cwhere = where + ".channels[" + std::to_string(k) + "]";
    const Result<bool> keep = check_channel(c, a, cwhere);
    if (!keep) return fail(keep.error());
    if (!*keep) continue;
    const AnimationPath path = *to_path(c.target_path);
    const std::size_t j = static_cast<std::size_t>(c.sampler);
    int& mapped = sampler_map[j * 4 + static_cast<std::size_t>(path)];
    if (mapped < 0) {
      const std::string swhere = where + ".samplers[" + std::to_string(j) + "]";
      Result<AnimationSampler> sampler = animation_sampler(anim.samplers[j], path, swhere);
      if (!sampler) return fail(std::move(sampler.error()));
      mapped = static_cast<int>(out.samplers.size());
      out.samplers.push_back(std::move(*sampler));
    }
    const AnimationSampler& sampler = out.samplers[static_cast<std::size_t>(mapped)];
    const int node = c.target_node;
    const std::size_t targets = target_count(model_, model_.nodes[static_cast<std::size_t>(node)].mesh);
    if (path == AnimationPath::Weights && targets != static_cast<std::size_t>(sampler.components)) {
      ctx_.warn(cwhere, "animates " + std::to_string(sampler.components) + " morph weights but nodes[" +
                            std::to_string(node) + "] has " + std::to_string(targets) +
                            " morph targets; channel ignored");
      continue;
    }
    if (!driven.insert({node, path}).second) {
      ctx_.warn(cwhere, "drives nodes[" + std::to_string(node) + "]." + c.target_path +
                            " again in the same animation; the first channel wins");
      continue;
    }
    out.end_time = std::max(out.end_time, static_cast<double>(sampler.times.back()));
    out.channels.push_back({mapped, node, path});
  }
  scene_.animations.push_back(std::move(out));
  return {};
}

Status Converter::animations() {
  scene_.animations.reserve(model_.animations.size());
  for (std::size_t a = 0; a < model_.animations.size(); ++a)
    if (Status s = animation(a); !s) return s;
  scene_.stats.animations = scene_.animations.size();
  return {};
}

}  // namespace flythrough::detail
