// ViewScript: the commands of `flythrough view --script FILE`, one per line, run in order by the
// viewer between frames; for tests and for reproducible demos. Blank lines and text after '#' are
// ignored. Commands (K a knot index, numbers in scene units, pixels in framebuffer pixels from the
// top-left corner):
//
//   key CHORD              handle a key press as if typed (key_chord.h names: space, ctrl+s, ...)
//   wait-key CHORD         wait for that key to arrive from the window system (xdotool key ...);
//                          presses that came earlier count; the key is handled as usual
//   wait SECONDS           let the viewer run (and play, if playing) for SECONDS of wall time
//   frame K | time T       go to frame K of the render grid / to time T, paused
//   play | pause
//   camera path|free|orbit
//   pose X Y Z TX TY TZ    free camera at (X, Y, Z) looking at (TX, TY, TZ)
//   overlay on|off   hud on|off   help on|off
//   select K|none
//   move K X Y Z           move knot K to (X, Y, Z)
//   translate K DX DY DZ
//   insert-param U         insert a knot on the curve at global curve parameter U
//   insert-at X Y Z        insert a knot at (X, Y, Z)
//   delete K   break K   reset-tangents K
//   tangent K in|out X Y Z
//   ease | orientation     cycle the ease / the orientation mode
//   undo | redo
//   click X Y              left click at a pixel (selects a knot or handle near it)
//   drag X0 Y0 X1 Y1       left-button drag from one pixel to another (moves what is under X0 Y0)
//   drag-knot K DX DY      drag knot K from where it shows on screen by (DX, DY) pixels
//   save [FILE]            write the path (format v1); default: where Ctrl+S writes
//   reload                 reload the path file
//   wait-reload            wait until the watched path file changes and is reloaded (or fails to)
//                          (a reload since the previous command started counts: no race with it)
//   wait-check             wait until `flythrough check` of the path as it is now has finished (the HUD,
//                          overlay strokes and J then show it)
//   screenshot FILE        write the next frame the window shows to FILE (PNG)
//   print                  one line of state on stdout: t=, frame=, s=, u=, speed= (playback), camera=,
//                          position=, knots=, selected=, playing=, overlay=, modified=, and check's
//                          clearance= (nan: no geometry or no check yet) and findings= (kinds, none, ?)
//   quit                   close the viewer (exit 0)
//
// A script that ends without `quit` leaves the viewer open. A command that fails (an edit refused, a
// wait that times out) stops the viewer with exit 1 and the line that failed.
//
//   Result<ViewScript> script = parse_view_script(text, "demo.txt");
//   if (!script) { std::cerr << script.error().message() << "\n"; }   // "demo.txt:3: ..."
#pragma once

#include "base/error.h"
#include "viewer/key_chord.h"

#include <glm/vec3.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace flythrough {

enum class ScriptOp {
  Key,
  WaitKey,
  Wait,
  Frame,
  Time,
  Play,
  Pause,
  Camera,
  Pose,
  Overlay,
  Hud,
  Help,
  Select,
  Move,
  Translate,
  InsertParam,
  InsertAt,
  Delete,
  Break,
  ResetTangents,
  Tangent,
  Ease,
  Orientation,
  Undo,
  Redo,
  Click,
  Drag,
  DragKnot,
  Save,
  Reload,
  WaitReload,
  WaitCheck,
  Screenshot,
  Print,
  Quit
};

struct ScriptCommand {
  ScriptOp op = ScriptOp::Quit;
  int line = 0;                 // 1-based line in the script file
  std::string text;             // the line as written, for messages
  KeyChord key;                 // key, wait-key
  int knot = -1;                // knot commands; select: -1 = none
  std::vector<double> numbers;  // the numeric arguments, in order
  std::string word;             // camera mode, in|out, on|off, file name
};

using ViewScript = std::vector<ScriptCommand>;

// Never throws; the first bad line is the error, its message "FILE:LINE: what is wrong".
Result<ViewScript> parse_view_script(std::string_view text, const std::string& file_name);

// The same, reading the file (errors: "FILE: cannot read: ...").
Result<ViewScript> load_view_script(const std::string& file);

}  // namespace flythrough
