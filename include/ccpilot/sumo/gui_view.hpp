#pragma once
// What `ccpilot replay` and `ccpilot run --gui` show in sumo-gui, and the X
// display they need.
#include <array>
#include <cstddef>
#include <cstdint>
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

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

/// The controlled vehicles' colours besides the followed ego's red, cycled in
/// fleet order; each vehicle's planned path is drawn in its colour. None is
/// near the ego's red (230,20,20), its path's blue (0,170,255), SUMO's default
/// vehicle yellow (255,255,0), the label's amber, the grass or the road greys.
inline constexpr std::array<Rgb, 10> kFleetPalette{{
    {255, 130, 0},    // orange
    {170, 60, 230},   // violet
    {0, 210, 140},    // teal
    {255, 80, 200},   // pink
    {30, 60, 200},    // dark blue
    {150, 90, 30},    // brown
    {180, 255, 60},   // lime
    {255, 170, 170},  // salmon
    {0, 130, 130},    // dark cyan
    {120, 0, 90},     // plum
}};

/// The palette colour of the controlled vehicle `index` in fleet order.
inline Rgb fleetColour(std::size_t index) { return kFleetPalette[index % kFleetPalette.size()]; }

/// sumo-gui's polygons for planned paths: the followed ego's, and each other
/// controlled vehicle's.
inline constexpr const char* kEgoPlanPolygon = "ccpilot_plan";
inline std::string fleetPlanPolygon(const std::string& vehicle) { return "ccpilot_plan:" + vehicle; }

/// The size of the X screen DISPLAY names; NoDisplayError, saying why, when
/// DISPLAY is unset or cannot be opened.
WindowSize screenSize();

/// Whether sumo-gui can open a window (screenSize() succeeds).
bool displayAvailable();

}  // namespace ccpilot::sumo
