#include "viewer/key_bindings.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <array>

namespace flythrough {

namespace {

using enum ModifierRule;
using enum KeyAction;

constexpr std::string_view kPlayback = "PLAYBACK", kView = "VIEW", kEdit = "EDIT (free camera)";
constexpr std::string_view kFrameLine = "Left  Right\tone frame back / forward";
constexpr std::string_view kScrubLine = "[  ]  wheel\tscrub 1 s back / forward";
constexpr std::string_view kSpeedLine = "+  -\tplayback speed";
constexpr std::string_view kEndsLine = "Home  End\tstart / end";
constexpr std::string_view kShowLine = "P  I  H\toverlay, HUD, this help";
constexpr std::string_view kSelectLine = "click  Tab\tselect a knot (Shift+Tab: previous)";
constexpr std::string_view kNudgeLine = "Ctrl+arrows, PgUp/PgDn\tmove the knot along x, z / y (Shift: 10x)";
constexpr std::string_view kInsertLine = "N  Shift+N\tnew knot at the path camera / free camera";
constexpr std::string_view kDeleteLine = "Delete\tdelete the knot";
constexpr std::string_view kTangentLine = "B  T\tbreak or join / reset its tangents";
constexpr std::string_view kModeLine = "V  F\tnext ease / orientation mode";
constexpr std::string_view kEnvironmentLine = ",  .\tturn the environment 15 degrees (Shift: 90)";
constexpr std::string_view kFindingLine = "J  Shift+J\tnext / previous frame that flythrough check flags";
constexpr std::string_view kHistoryLine = "Ctrl+Z  Ctrl+Y  Ctrl+S\tundo, redo, save the path";

constexpr std::array kBindings = {
    KeyBinding{GLFW_KEY_SPACE, Any, Any, false, TogglePlaying, kPlayback, "Space\tplay / pause"},
    KeyBinding{GLFW_KEY_LEFT, NotHeld, Any, true, PreviousFrame, kPlayback, kFrameLine},
    KeyBinding{GLFW_KEY_RIGHT, NotHeld, Any, true, NextFrame, kPlayback, kFrameLine},
    KeyBinding{GLFW_KEY_LEFT_BRACKET, Any, Any, true, ScrubBack, kPlayback, kScrubLine},
    KeyBinding{GLFW_KEY_RIGHT_BRACKET, Any, Any, true, ScrubForward, kPlayback, kScrubLine},
    KeyBinding{GLFW_KEY_EQUAL, Any, Any, false, Faster, kPlayback, kSpeedLine},
    KeyBinding{GLFW_KEY_KP_ADD, Any, Any, false, Faster, kPlayback, kSpeedLine},
    KeyBinding{GLFW_KEY_MINUS, Any, Any, false, Slower, kPlayback, kSpeedLine},
    KeyBinding{GLFW_KEY_KP_SUBTRACT, Any, Any, false, Slower, kPlayback, kSpeedLine},
    KeyBinding{GLFW_KEY_HOME, Any, Any, false, Home, kPlayback, kEndsLine},
    KeyBinding{GLFW_KEY_END, Any, Any, false, End, kPlayback, kEndsLine},
    KeyBinding{GLFW_KEY_L, Any, Any, false, ToggleLooping, kPlayback, "L\tloop on / off"},
    KeyBinding{GLFW_KEY_J, Any, NotHeld, false, NextFinding, kPlayback, kFindingLine},
    KeyBinding{GLFW_KEY_J, Any, Held, false, PreviousFinding, kPlayback, kFindingLine},
    KeyBinding{GLFW_KEY_C, Any, Any, false, ToggleCamera, kView, "C\tpath camera / free camera"},
    KeyBinding{GLFW_KEY_O, Any, Any, false, ToggleOrbit, kView, "O\torbit the scene center"},
    KeyBinding{0, Any, Any, false, None, kView, "right drag\tlook; with W A S D Q E: fly (Shift: faster)"},
    KeyBinding{GLFW_KEY_P, Any, Any, false, ToggleOverlay, kView, kShowLine},
    KeyBinding{GLFW_KEY_I, Any, Any, false, ToggleHud, kView, kShowLine},
    KeyBinding{GLFW_KEY_H, Any, Any, false, ToggleHelp, kView, kShowLine},
    KeyBinding{GLFW_KEY_G, Any, Any, false, ToggleShadows, kView, "G\tshadows on / off"},
    KeyBinding{GLFW_KEY_M, Any, Any, false, CycleVariant, kView, "M\tnext material variant, then the default ones"},
    KeyBinding{GLFW_KEY_S, NotHeld, Any, false, Screenshot, kView, "S\tscreenshot (flythrough_view_NNNNN.png)"},
    KeyBinding{GLFW_KEY_R, Any, Any, false, Reload, kView, "R\treload the path (the file is also watched)"},
    KeyBinding{GLFW_KEY_COMMA, Any, Any, true, TurnEnvironmentLeft, kView, kEnvironmentLine},
    KeyBinding{GLFW_KEY_PERIOD, Any, Any, true, TurnEnvironmentRight, kView, kEnvironmentLine},
    KeyBinding{GLFW_KEY_TAB, Any, NotHeld, false, SelectNext, kEdit, kSelectLine},
    KeyBinding{GLFW_KEY_TAB, Any, Held, false, SelectPrevious, kEdit, kSelectLine},
    KeyBinding{0, Any, Any, false, None, kEdit, "drag\tmove a knot or a tangent handle"},
    KeyBinding{GLFW_KEY_LEFT, Held, Any, true, NudgeLeft, kEdit, kNudgeLine},
    KeyBinding{GLFW_KEY_RIGHT, Held, Any, true, NudgeRight, kEdit, kNudgeLine},
    KeyBinding{GLFW_KEY_UP, Held, Any, true, NudgeForward, kEdit, kNudgeLine},
    KeyBinding{GLFW_KEY_DOWN, Held, Any, true, NudgeBack, kEdit, kNudgeLine},
    KeyBinding{GLFW_KEY_PAGE_UP, Held, Any, true, NudgeUp, kEdit, kNudgeLine},
    KeyBinding{GLFW_KEY_PAGE_DOWN, Held, Any, true, NudgeDown, kEdit, kNudgeLine},
    KeyBinding{GLFW_KEY_N, Any, NotHeld, false, InsertAtPathCamera, kEdit, kInsertLine},
    KeyBinding{GLFW_KEY_INSERT, Any, NotHeld, false, InsertAtPathCamera, kEdit, kInsertLine},
    KeyBinding{GLFW_KEY_N, Any, Held, false, InsertAtFreeCamera, kEdit, kInsertLine},
    KeyBinding{GLFW_KEY_INSERT, Any, Held, false, InsertAtFreeCamera, kEdit, kInsertLine},
    KeyBinding{GLFW_KEY_DELETE, Any, Any, false, DeleteKnot, kEdit, kDeleteLine},
    KeyBinding{GLFW_KEY_BACKSPACE, Any, Any, false, DeleteKnot, kEdit, kDeleteLine},
    KeyBinding{GLFW_KEY_X, Any, Any, false, DeleteKnot, kEdit, kDeleteLine},
    KeyBinding{GLFW_KEY_B, Any, Any, false, ToggleBroken, kEdit, kTangentLine},
    KeyBinding{GLFW_KEY_T, Any, Any, false, ResetTangents, kEdit, kTangentLine},
    KeyBinding{GLFW_KEY_V, Any, Any, false, CycleEase, kEdit, kModeLine},
    KeyBinding{GLFW_KEY_F, Any, Any, false, CycleOrientation, kEdit, kModeLine},
    KeyBinding{GLFW_KEY_Z, Held, NotHeld, false, Undo, kEdit, kHistoryLine},
    KeyBinding{GLFW_KEY_Z, Held, Held, false, Redo, kEdit, kHistoryLine},
    KeyBinding{GLFW_KEY_Y, Held, Any, false, Redo, kEdit, kHistoryLine},
    KeyBinding{GLFW_KEY_S, Held, Any, false, Save, kEdit, kHistoryLine},
    KeyBinding{GLFW_KEY_ESCAPE, Any, Any, false, Escape, kEdit, "Esc\tdeselect; quit"},
};

bool satisfies(ModifierRule rule, bool held) { return rule == Any || (rule == Held) == held; }

}  // namespace

std::span<const KeyBinding> key_bindings() { return kBindings; }

const KeyBinding* find_key_binding(int key, int mods, bool repeat) {
  if (key == 0) return nullptr;
  const bool ctrl = (mods & GLFW_MOD_CONTROL) != 0, shift = (mods & GLFW_MOD_SHIFT) != 0;
  for (const KeyBinding& b : kBindings)
    if (b.key == key && (b.repeats || !repeat) && satisfies(b.ctrl, ctrl) && satisfies(b.shift, shift)) return &b;
  return nullptr;
}

std::vector<std::string> help_lines() {
  std::vector<std::string> lines;
  std::string_view section, line;
  for (const KeyBinding& b : kBindings) {
    if (b.section != section) lines.emplace_back(section = b.section);
    if (b.help != line) lines.emplace_back(line = b.help);
  }
  return lines;
}

}  // namespace flythrough
