// The viewer's keys in one table: each binding is a chord (a GLFW key and what its Ctrl and Shift
// must be), the action it runs and the help line that documents it. The key handler
// (ViewerState::press_key) looks keys up here and the help screen (H) is generated from the same
// table, so a key cannot be bound without being in the help.
//
//   if (const KeyBinding* b = find_key_binding(GLFW_KEY_Z, GLFW_MOD_CONTROL, false))
//     state.perform(b->action, GLFW_MOD_CONTROL);   // KeyAction::Undo
//   std::vector<std::string> lines = help_lines();  // "PLAYBACK", "Space\tplay / pause", ...
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace flythrough {

enum class KeyAction {
  None,  // a help line for the mouse: no key
  TogglePlaying,
  PreviousFrame,
  NextFrame,
  ScrubBack,
  ScrubForward,
  Faster,
  Slower,
  Home,
  End,
  ToggleLooping,
  ToggleCamera,
  ToggleOrbit,
  ToggleOverlay,
  ToggleHud,
  ToggleHelp,
  ToggleShadows,
  Screenshot,
  Reload,
  SelectNext,
  SelectPrevious,
  NudgeLeft,
  NudgeRight,
  NudgeForward,
  NudgeBack,
  NudgeUp,
  NudgeDown,
  InsertAtPathCamera,
  InsertAtFreeCamera,
  DeleteKnot,
  ToggleBroken,
  ResetTangents,
  CycleEase,
  CycleOrientation,
  Undo,
  Redo,
  Save,
  Escape,
  TurnEnvironmentLeft,
  TurnEnvironmentRight,  // the environment about +Y (render's --environment-rotation)
  CycleVariant,          // the next KHR_materials_variants variant (render's --variant)
  NextFinding,           // the next / previous frame `check` flags (path_diagnostics.h)
  PreviousFinding
};

// What a modifier must be for a binding to match.
enum class ModifierRule { Any, Held, NotHeld };

struct KeyBinding {
  int key = 0;  // GLFW_KEY_*; 0 for a mouse line (KeyAction::None)
  ModifierRule ctrl = ModifierRule::Any, shift = ModifierRule::Any;
  bool repeats = false;  // also runs on the key repeats of a held key
  KeyAction action = KeyAction::None;
  std::string_view section;  // the help's heading above the line
  std::string_view help;     // "KEYS\tWHAT"; bindings sharing a line repeat its text, shown once
};

// Every binding, in the help's order. No two bindings match the same chord.
std::span<const KeyBinding> key_bindings();

// The binding a key press runs (mods: GLFW_MOD_* bits), or nullptr. A repeat only runs bindings
// that repeat.
const KeyBinding* find_key_binding(int key, int mods, bool repeat);

// The help screen: each section's heading, then its bindings' lines, each line once.
std::vector<std::string> help_lines();

}  // namespace flythrough
