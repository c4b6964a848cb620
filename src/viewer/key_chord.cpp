#include "viewer/key_chord.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <utility>

namespace flythrough {

namespace {

struct NamedKey {
  std::string_view name;
  int key;
};

// Canonical names first: key_chord_name prints the first name of a key.
constexpr std::array<NamedKey, 42> kNamedKeys{{
    {"space", GLFW_KEY_SPACE},
    {"tab", GLFW_KEY_TAB},
    {"enter", GLFW_KEY_ENTER},
    {"return", GLFW_KEY_ENTER},
    {"escape", GLFW_KEY_ESCAPE},
    {"esc", GLFW_KEY_ESCAPE},
    {"backspace", GLFW_KEY_BACKSPACE},
    {"delete", GLFW_KEY_DELETE},
    {"insert", GLFW_KEY_INSERT},
    {"home", GLFW_KEY_HOME},
    {"end", GLFW_KEY_END},
    {"pageup", GLFW_KEY_PAGE_UP},
    {"prior", GLFW_KEY_PAGE_UP},
    {"page_up", GLFW_KEY_PAGE_UP},
    {"pagedown", GLFW_KEY_PAGE_DOWN},
    {"next", GLFW_KEY_PAGE_DOWN},
    {"page_down", GLFW_KEY_PAGE_DOWN},
    {"left", GLFW_KEY_LEFT},
    {"right", GLFW_KEY_RIGHT},
    {"up", GLFW_KEY_UP},
    {"down", GLFW_KEY_DOWN},
    {"[", GLFW_KEY_LEFT_BRACKET},
    {"bracketleft", GLFW_KEY_LEFT_BRACKET},
    {"]", GLFW_KEY_RIGHT_BRACKET},
    {"bracketright", GLFW_KEY_RIGHT_BRACKET},
    {"+", GLFW_KEY_EQUAL},  // '+' is shift+'=' on the US layout; the viewer takes '=' as '+'
    {"plus", GLFW_KEY_EQUAL},
    {"=", GLFW_KEY_EQUAL},
    {"equal", GLFW_KEY_EQUAL},
    {"-", GLFW_KEY_MINUS},
    {"minus", GLFW_KEY_MINUS},
    {",", GLFW_KEY_COMMA},
    {"comma", GLFW_KEY_COMMA},
    {".", GLFW_KEY_PERIOD},
    {"period", GLFW_KEY_PERIOD},
    {"/", GLFW_KEY_SLASH},
    {"slash", GLFW_KEY_SLASH},
    {"kp_add", GLFW_KEY_KP_ADD},
    {"kp_subtract", GLFW_KEY_KP_SUBTRACT},
    {"kp_enter", GLFW_KEY_KP_ENTER},
    {"kp_4", GLFW_KEY_KP_4},
    {"kp_6", GLFW_KEY_KP_6},
}};

std::string lower(std::string_view text) {
  std::string s(text);
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::optional<int> parse_key(const std::string& name) {
  if (name.size() == 1 && name[0] >= 'a' && name[0] <= 'z') return GLFW_KEY_A + (name[0] - 'a');
  if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') return GLFW_KEY_0 + (name[0] - '0');
  if (name.size() >= 2 && name.size() <= 3 && name[0] == 'f') {
    int n = 0;
    for (size_t i = 1; i < name.size(); ++i) {
      if (!std::isdigit(static_cast<unsigned char>(name[i]))) return std::nullopt;
      n = n * 10 + (name[i] - '0');
    }
    if (n >= 1 && n <= 12) return GLFW_KEY_F1 + (n - 1);
    return std::nullopt;
  }
  for (const auto& k : kNamedKeys)
    if (k.name == name) return k.key;
  return std::nullopt;
}

}  // namespace

std::optional<KeyChord> parse_key_chord(std::string_view text) {
  std::string s = lower(text);
  KeyChord chord;
  constexpr std::array<std::pair<std::string_view, int>, 5> kMods{{{"ctrl+", GLFW_MOD_CONTROL},
                                                                   {"control+", GLFW_MOD_CONTROL},
                                                                   {"shift+", GLFW_MOD_SHIFT},
                                                                   {"alt+", GLFW_MOD_ALT},
                                                                   {"super+", GLFW_MOD_SUPER}}};
  for (bool found = true; found && s.size() > 1;) {
    found = false;
    for (const auto& [prefix, bit] : kMods) {
      if (s.size() > prefix.size() && s.compare(0, prefix.size(), prefix) == 0) {
        chord.mods |= bit;
        s.erase(0, prefix.size());
        found = true;
      }
    }
  }
  const auto key = parse_key(s);
  if (!key) return std::nullopt;
  chord.key = *key;
  return chord;
}

std::string key_chord_name(const KeyChord& chord) {
  std::string name;
  if (chord.mods & GLFW_MOD_CONTROL) name += "ctrl+";
  if (chord.mods & GLFW_MOD_SHIFT) name += "shift+";
  if (chord.mods & GLFW_MOD_ALT) name += "alt+";
  if (chord.mods & GLFW_MOD_SUPER) name += "super+";
  if (chord.key >= GLFW_KEY_A && chord.key <= GLFW_KEY_Z) return name + char('a' + (chord.key - GLFW_KEY_A));
  if (chord.key >= GLFW_KEY_0 && chord.key <= GLFW_KEY_9) return name + char('0' + (chord.key - GLFW_KEY_0));
  if (chord.key >= GLFW_KEY_F1 && chord.key <= GLFW_KEY_F12)
    return name + "f" + std::to_string(chord.key - GLFW_KEY_F1 + 1);
  for (const auto& k : kNamedKeys)
    if (k.key == chord.key) return name + std::string(k.name);
  return name + "key" + std::to_string(chord.key);
}

}  // namespace flythrough
