#pragma once
// What `ccpilot replay` and `ccpilot run --gui` show in sumo-gui, and the X
// display they need.
#include <optional>
#include <stdexcept>
#include <string>

namespace ccpilot::sumo {

/// sumo-gui cannot open a window: DISPLAY is not set or names no X server.
class NoDisplayError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct WindowSize {
  int width = 0, height = 0;  ///< [px]
};

/// At this scale SUMO's 0.1 m lane markings are at least a pixel wide (below
/// it they show in some frames only, and below 5 px/m sumo-gui skips them).
inline constexpr double kMinMarkingScale = 10.0;  // [px/m]

struct ViewOptions {
  /// Metres of road across the view, centred on the ego in every frame. 100 m
  /// on a 1280 px screen is 12.7 px/m, above kMinMarkingScale.
  double width_m = 100.0;
  /// sumo-gui's window; unset: the size of the X screen.
  std::optional<WindowSize> window;
};

/// The size of the X screen DISPLAY names; NoDisplayError, saying why, when
/// DISPLAY is unset or cannot be opened.
WindowSize screenSize();

/// Whether sumo-gui can open a window (screenSize() succeeds).
bool displayAvailable();

}  // namespace ccpilot::sumo
