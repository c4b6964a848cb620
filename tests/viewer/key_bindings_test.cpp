// The viewer's one key table: the help screen is generated from it, every bound key is documented
// there, no chord is bound twice, and lookups run the actions the keys always ran.
#include "viewer/key_bindings.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace flythrough {
namespace {

TEST(KeyBindings, HelpIsGeneratedFromTheTable) {
  // Each section heading where it starts, then each binding's line once, in table order.
  std::vector<std::string> expected;
  for (const KeyBinding& b : key_bindings()) {
    if (expected.empty() || std::find(expected.begin(), expected.end(), b.section) == expected.end())
      expected.emplace_back(b.section);
    if (expected.back() != b.help) expected.emplace_back(b.help);
  }
  EXPECT_EQ(help_lines(), expected);
}

TEST(KeyBindings, HelpTextIsUnchanged) {
  const std::vector<std::string> help = {
      "PLAYBACK",
      "Space\tplay / pause",
      "Left  Right\tone frame back / forward",
      "[  ]  wheel\tscrub 1 s back / forward",
      "+  -\tplayback speed",
      "Home  End\tstart / end",
      "L\tloop on / off",
      "J  Shift+J\tnext / previous frame that flythrough check flags",
      "VIEW",
      "C\tpath camera / free camera",
      "O\torbit the scene center",
      "right drag\tlook; with W A S D Q E: fly (Shift: faster)",
      "P  I  H\toverlay, HUD, this help",
      "G\tshadows on / off",
      "M\tnext material variant, then the default ones",
      "S\tscreenshot (flythrough_view_NNNNN.png)",
      "R\treload the path (the file is also watched)",
      ",  .\tturn the environment 15 degrees (Shift: 90)",
      "EDIT (free camera)",
      "click  Tab\tselect a knot (Shift+Tab: previous)",
      "drag\tmove a knot or a tangent handle",
      "Ctrl+arrows, PgUp/PgDn\tmove the knot along x, z / y (Shift: 10x)",
      "N  Shift+N\tnew knot at the path camera / free camera",
      "Delete\tdelete the knot",
      "B  T\tbreak or join / reset its tangents",
      "V  F\tnext ease / orientation mode",
      "Ctrl+Z  Ctrl+Y  Ctrl+S\tundo, redo, save the path",
      "Esc\tdeselect; quit",
  };
  EXPECT_EQ(help_lines(), help);
}

TEST(KeyBindings, EveryBoundKeyAppearsInTheHelp) {
  const std::vector<std::string> help = help_lines();
  int keys = 0;
  for (const KeyBinding& b : key_bindings()) {
    EXPECT_NE(b.help.find('\t'), std::string_view::npos) << b.help;  // "KEYS\tWHAT"
    if (b.key == 0) {
      EXPECT_EQ(b.action, KeyAction::None) << b.help;  // mouse lines run nothing
      continue;
    }
    ++keys;
    EXPECT_NE(b.action, KeyAction::None) << "key " << b.key;
    EXPECT_NE(std::find(help.begin(), help.end(), b.help), help.end()) << "key " << b.key << " is not in the help";
    // Its line sits under its section.
    const auto line = std::find(help.begin(), help.end(), b.help);
    const auto heading = std::find(help.begin(), help.end(), b.section);
    EXPECT_LT(heading - help.begin(), line - help.begin()) << b.help;
  }
  EXPECT_EQ(keys, 49);
}

TEST(KeyBindings, NoChordIsBoundTwice) {
  for (const KeyBinding& b : key_bindings()) {
    if (b.key == 0) continue;
    for (int mods : {0, GLFW_MOD_SHIFT, GLFW_MOD_CONTROL, GLFW_MOD_CONTROL | GLFW_MOD_SHIFT}) {
      for (bool repeat : {false, true}) {
        int matches = 0;
        for (const KeyBinding& other : key_bindings()) {
          const bool ctrl = mods & GLFW_MOD_CONTROL, shift = mods & GLFW_MOD_SHIFT;
          const auto ok = [](ModifierRule rule, bool held) {
            return rule == ModifierRule::Any || (rule == ModifierRule::Held) == held;
          };
          if (other.key == b.key && (other.repeats || !repeat) && ok(other.ctrl, ctrl) && ok(other.shift, shift))
            ++matches;
        }
        EXPECT_LE(matches, 1) << "key " << b.key << " mods " << mods;
      }
    }
  }
}

TEST(KeyBindings, LookupsRunTheKeysActions) {
  const auto action = [](int key, int mods, bool repeat = false) {
    const KeyBinding* b = find_key_binding(key, mods, repeat);
    return b ? b->action : KeyAction::None;
  };
  EXPECT_EQ(action(GLFW_KEY_SPACE, 0), KeyAction::TogglePlaying);
  EXPECT_EQ(action(GLFW_KEY_SPACE, 0, true), KeyAction::None);  // held Space does not flicker
  EXPECT_EQ(action(GLFW_KEY_RIGHT, 0, true), KeyAction::NextFrame);
  EXPECT_EQ(action(GLFW_KEY_RIGHT, GLFW_MOD_CONTROL, true), KeyAction::NudgeRight);
  EXPECT_EQ(action(GLFW_KEY_UP, 0), KeyAction::None);
  EXPECT_EQ(action(GLFW_KEY_S, 0), KeyAction::Screenshot);
  EXPECT_EQ(action(GLFW_KEY_S, GLFW_MOD_CONTROL), KeyAction::Save);
  EXPECT_EQ(action(GLFW_KEY_Z, 0), KeyAction::None);
  EXPECT_EQ(action(GLFW_KEY_Z, GLFW_MOD_CONTROL), KeyAction::Undo);
  EXPECT_EQ(action(GLFW_KEY_Z, GLFW_MOD_CONTROL | GLFW_MOD_SHIFT), KeyAction::Redo);
  EXPECT_EQ(action(GLFW_KEY_Y, GLFW_MOD_CONTROL), KeyAction::Redo);
  EXPECT_EQ(action(GLFW_KEY_TAB, GLFW_MOD_SHIFT), KeyAction::SelectPrevious);
  EXPECT_EQ(action(GLFW_KEY_INSERT, GLFW_MOD_SHIFT), KeyAction::InsertAtFreeCamera);
  EXPECT_EQ(action(GLFW_KEY_X, GLFW_MOD_CONTROL), KeyAction::DeleteKnot);
  EXPECT_EQ(action(GLFW_KEY_KP_ADD, 0), KeyAction::Faster);
  EXPECT_EQ(action(GLFW_KEY_W, 0), KeyAction::None);
}

}  // namespace
}  // namespace flythrough
