// The path file's optional "animation" object (internal to src/pathfile): which scene animations
// play and on what clock, read into AnimationSpec (motion/path_spec.h) with each member checked,
// failing with its JSON pointer, and written back as read.
//
//   {"play": ["Walk", 2], "offset": 1.5, "speed": 0.5, "loop": false}   // every key optional
//   AnimationSpec a = read_animation(doc["animation"], "/animation");    // throws Failure
//   doc["animation"] = animation_json(a);
#pragma once

#include "motion/path_spec.h"
#include "pathfile/detail/path_json.h"

#include <string>

namespace flythrough::pathfile {

// play: a name, a non-negative integer index, "all" or "none", or a non-empty array of names and
// indices; offset: a number >= 0; speed: a number > 0; loop: a boolean.
AnimationSpec read_animation(const Json& value, const std::string& pointer);

// The object as read: "play" as a string when one was named, an array otherwise; defaults left out.
Json animation_json(const AnimationSpec& animation);

}  // namespace flythrough::pathfile
