#include "pathfile/detail/animation_json.h"

#include "base/error.h"

#include <cmath>
#include <limits>

namespace flythrough::pathfile {

namespace {

// One entry of "play": a string, or an index written as a JSON integer (kept as its decimal text).
std::string play_entry(const Json& value, const std::string& pointer) {
  if (value.is_string()) {
    if (value.get<std::string>().empty()) fail(pointer, "is empty (give an animation name, an index, all or none)");
    return value.get<std::string>();
  }
  if (value.is_number()) {
    const double x = value.get<double>();
    if (!(x >= 0) || std::floor(x) != x || x > std::numeric_limits<int>::max())
      fail(pointer, "an animation index must be an integer >= 0, got " + number_text(x));
    return std::to_string(static_cast<long long>(x));
  }
  fail(pointer, std::string("expected an animation name or index, got ") + value.type_name());
}

double finite_at(const Json& value, const std::string& pointer) {
  if (!value.is_number()) fail(pointer, std::string("expected a number, got ") + value.type_name());
  const double x = value.get<double>();
  if (!std::isfinite(x)) fail(pointer, "must be finite");
  return x;
}

}  // namespace

AnimationSpec read_animation(const Json& value, const std::string& pointer) {
  if (!value.is_object()) {
    fail(pointer,
         std::string("expected an object such as {\"play\": \"all\", \"speed\": 1}, got ") + value.type_name());
  }
  AnimationSpec out;
  for (const auto& [key, member] : value.items()) {
    const std::string at = child(pointer, key);
    if (key == "play") {
      if (member.is_array()) {
        if (member.empty()) fail(at, "is an empty array (name at least one animation, or \"none\")");
        for (std::size_t i = 0; i < member.size(); ++i) out.play.push_back(play_entry(member[i], child(at, i)));
      } else {
        out.play.push_back(play_entry(member, at));
      }
    } else if (key == "offset") {
      out.offset = finite_at(member, at);
      if (out.offset < 0) fail(at, "must be >= 0 seconds, got " + number_text(out.offset));
    } else if (key == "speed") {
      out.speed = finite_at(member, at);
      if (!(out.speed > 0)) fail(at, "must be > 0, got " + number_text(out.speed));
    } else if (key == "loop") {
      if (!member.is_boolean()) fail(at, std::string("expected true or false, got ") + member.type_name());
      out.loop = member.get<bool>();
    } else {
      fail(at, "unknown key " + flythrough::quoted(key) + " (allowed: play, offset, speed, loop)");
    }
  }
  return out;
}

Json animation_json(const AnimationSpec& animation) {
  Json object = Json::object();
  if (animation.play.size() == 1) object["play"] = animation.play.front();
  else if (!animation.play.empty()) object["play"] = animation.play;
  if (animation.offset != 0) object["offset"] = animation.offset;
  if (animation.speed != 1) object["speed"] = animation.speed;
  if (!animation.loop) object["loop"] = false;
  return object;
}

}  // namespace flythrough::pathfile
