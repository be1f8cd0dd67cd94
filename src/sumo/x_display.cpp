// The X display sumo-gui will open (Xlib stays in this translation unit: its
// macros, such as None and Status, would clash with SUMO's headers).
#include <X11/Xlib.h>

#include <cstdlib>

#include "ccpilot/sumo/gui_view.hpp"

namespace ccpilot::sumo {

WindowSize screenSize() {
  const char* name = std::getenv("DISPLAY");
  if (!name || !*name) throw NoDisplayError("sumo-gui needs an X display and DISPLAY is not set");
  Display* display = XOpenDisplay(name);
  if (!display) throw NoDisplayError(std::string("cannot open the X display DISPLAY=") + name);
  const int screen = DefaultScreen(display);
  const WindowSize size{DisplayWidth(display, screen), DisplayHeight(display, screen)};
  XCloseDisplay(display);
  return size;
}

bool displayAvailable() {
  try {
    screenSize();
    return true;
  } catch (const NoDisplayError&) {
    return false;
  }
}

}  // namespace ccpilot::sumo
