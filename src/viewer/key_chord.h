// KeyChord: a key with its modifiers (GLFW key codes and GLFW_MOD_* bits), parsed from the names a
// user writes in a script (`key ctrl+s`, `wait-key Right`): xdotool's keysym names and short forms,
// case-insensitive, so a test can send the very chord the script waits for.
//
//   auto chord = parse_key_chord("ctrl+shift+z");   // {GLFW_KEY_Z, GLFW_MOD_CONTROL | GLFW_MOD_SHIFT}
//   if (!chord) error("unknown key");
//   std::string text = key_chord_name(*chord);       // "ctrl+shift+z"
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace flythrough {

struct KeyChord {
  int key = 0;   // GLFW_KEY_*
  int mods = 0;  // GLFW_MOD_SHIFT | GLFW_MOD_CONTROL | GLFW_MOD_ALT | GLFW_MOD_SUPER
  friend bool operator==(const KeyChord&, const KeyChord&) = default;
};

// Modifier prefixes ctrl+ (control+), shift+, alt+, super+; then a key: a-z, 0-9, f1-f12, space,
// tab, enter (return), escape (esc), backspace, delete, insert, home, end, pageup (prior),
// pagedown (next), left, right, up, down, [ (bracketleft), ] (bracketright), + (plus), = (equal),
// - (minus), comma, period, slash, kp_add, kp_subtract. nullopt for anything else.
std::optional<KeyChord> parse_key_chord(std::string_view text);

// The canonical name, e.g. "ctrl+s", "shift+tab", "[".
std::string key_chord_name(const KeyChord& chord);

}  // namespace flythrough
