#pragma once
// sumo-gui through libtraci, for `ccpilot run --gui` and `ccpilot replay`.
//
// libsumo.h and libtraci.h cannot share a translation unit: libtraci.h defines
// LIBTRACI and includes libsumo.h, which is `#pragma once`, so the second of the
// two declares nothing. gui_api.cpp is therefore the only file that includes
// libtraci.h, and forwards the calls ccpilot makes. Gui's members have libsumo's
// names and signatures, so the run loop is one template over libsumo's classes
// or these (value types such as libsumo::TraCIPosition are shared).
#include <libsumo/TraCIDefs.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "ccpilot/geometry/path.hpp"
#include "ccpilot/sumo/gui_view.hpp"

namespace ccpilot::sumo {

/// The user closed the sumo-gui window (any call after that fails with this).
class GuiClosedError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Gui {
  struct Simulation {
    /// Starts cmd (binary first: sumo-gui) with a TraCI port and connects to it;
    /// throws if it exits or does not listen within a minute.
    static std::pair<int, std::string> start(const std::vector<std::string>& cmd);
    /// Without --quit-on-end this returns only when the user closes the window.
    static void close();
    static void step();
    static double getTime();
    static double getDeltaT();
    static std::vector<std::string> getLoadedIDList();
    static int getMinExpectedNumber();
    static double getEndTime();
    static std::vector<std::string> getStartingTeleportIDList();
  };
  struct Vehicle {
    static std::vector<std::string> getIDList();
    static libsumo::TraCIPosition getPosition(const std::string& id);
    static double getAngle(const std::string& id);
    static double getSpeed(const std::string& id);
    static double getAcceleration(const std::string& id);
    static double getLength(const std::string& id);
    static double getWidth(const std::string& id);
    static double getMaxSpeed(const std::string& id);
    static std::string getVehicleClass(const std::string& id);
    static std::string getRoadID(const std::string& id);
    static int getLaneIndex(const std::string& id);
    static double getLateralLanePosition(const std::string& id);
    static void setLaneChangeMode(const std::string& id, int mode);
    static void setSpeedMode(const std::string& id, int mode);
    static void moveToXY(const std::string& id, const std::string& edge, int lane, double x, double y, double angle,
                         int keep_route);
    static void changeLane(const std::string& id, int lane, double duration);
    /// Departs at the next step, wherever moveToXY puts it.
    static void add(const std::string& id, const std::string& route, const std::string& type);
    static void remove(const std::string& id);
    static double getSpeedFactor(const std::string& id);
    static double getMinGap(const std::string& id);
    static std::string getLaneID(const std::string& id);
    static std::vector<std::string> getRoute(const std::string& id);
    static int getRouteIndex(const std::string& id);
    static std::vector<libsumo::TraCINextTLSData> getNextTLS(const std::string& id);
    static double getLanePosition(const std::string& id);
    static std::string getRouteID(const std::string& id);
    static void setRoute(const std::string& id, const std::vector<std::string>& edges);
    static std::string getParameter(const std::string& id, const std::string& key);
  };
  struct Lane {
    static std::vector<std::string> getAllowed(const std::string& id);
    static std::vector<std::string> getDisallowed(const std::string& id);
    static libsumo::TraCIPositionVector getShape(const std::string& id);
    static double getWidth(const std::string& id);
    static double getMaxSpeed(const std::string& id);
    static std::vector<libsumo::TraCIConnection> getLinks(const std::string& id);
    static std::string getEdgeID(const std::string& id);
    static double getLength(const std::string& id);
    static std::vector<std::string> getFoes(const std::string& id, const std::string& to);
    static std::vector<std::string> getInternalFoes(const std::string& id);
    static std::vector<std::string> getLastStepVehicleIDs(const std::string& id);
  };
  struct Edge {
    static int getLaneNumber(const std::string& id);
  };
  struct Route {
    static void add(const std::string& id, const std::vector<std::string>& edges);
  };
};

/// What ccpilot shows in sumo-gui, live or replayed: a view `width_m` across
/// centred on the ego in every frame, the ego red, the lane it is on
/// highlighted, the lane markings (drawn by sumo-gui from the gui-settings file
/// below), other vehicles with their ids, the path planned at the step as a
/// line from the ego and the manoeuvre as a label beside it; in a fleet, the
/// other controlled vehicles each in its own colour (kFleetPalette) with its
/// current plan as a line of that colour.
class GuiView {
 public:
  /// A controlled vehicle's current plan; `revision` tells plans apart (the
  /// time it was planned at): a line is sent to sumo-gui only when it changes.
  struct FleetPlan {
    const geometry::Path* path = nullptr;
    long revision = 0;
  };

  /// quit_at_end: sumo-gui exits when the client closes (screenshots, tests);
  /// otherwise the window stays open until the user closes it. Without
  /// view.window the window is the X screen's size (NoDisplayError if none).
  explicit GuiView(bool quit_at_end, const ViewOptions& view = {});
  ~GuiView();
  GuiView(const GuiView&) = delete;
  GuiView& operator=(const GuiView&) = delete;

  /// `sumo_command` (binary first) for sumo-gui, with the view's options added.
  std::vector<std::string> command(const std::vector<std::string>& sumo_command) const;
  /// Before a step: centres the view on `centre` (x, y) [m], the ego's middle
  /// where the step puts it, at the view's width. `lane`: the ego's lane, or
  /// empty while the ego is not in the simulation; then nothing is coloured.
  void followEgo(const std::string& ego, double x, double y, const std::string& lane);
  /// Draws `plan` (empty: hides the line) and labels it with `manoeuvre`.
  void showPlan(const geometry::Path& plan, const std::string& manoeuvre);
  /// Colours controlled vehicle `vehicle`, just added, with fleetColour(index)
  /// (the followed ego is red instead: followEgo).
  void colourControlled(const std::string& vehicle, std::size_t index);
  /// Before a step: one line per vehicle of `plans` (the controlled vehicles
  /// but the ego) in its colour; the lines of vehicles not in `plans` go.
  void showFleetPlans(const std::map<std::string, FleetPlan>& plans);
  /// The ids of sumo-gui's polygons: kEgoPlanPolygon for the ego's plan,
  /// fleetPlanPolygon(id) for the other controlled vehicles'.
  std::vector<std::string> polygonIds() const;
  /// Saves the view as PNG after the next simulation step.
  void screenshot(const std::filesystem::path& png);
  /// After that step: waits until sumo-gui has saved every screenshot asked
  /// for. sumo-gui draws them in its own thread while it goes on serving
  /// TraCI, so without this a later step's poses or view could get into them.
  void awaitScreenshots();

 private:
  void setView() const;
  bool viewIsSet() const;
  void settleView() const;

  std::filesystem::path settings_file_;
  bool quit_at_end_;
  ViewOptions view_;
  WindowSize window_;
  bool plan_shown_ = false;
  std::map<std::string, Rgb> colour_of_;         ///< controlled vehicles but the ego
  std::map<std::string, long> fleet_plans_shown_;  ///< vehicle -> revision drawn
  bool prepared_ = false;
  std::string ego_lane_;
  std::vector<std::filesystem::path> pending_screenshots_;
  double centre_x_ = 0.0, centre_y_ = 0.0;  ///< of the view [m], as followEgo set it
};

/// Sleeps so that successive wait() calls are `period` apart in wall time
/// (a zero period never sleeps): a real-time factor for the GUI, whose own
/// delay setting has no effect while a TraCI client drives it.
class StepPacer {
 public:
  explicit StepPacer(std::chrono::duration<double> period);
  void wait();

 private:
  std::chrono::steady_clock::duration period_;
  std::chrono::steady_clock::time_point next_;
};

}  // namespace ccpilot::sumo
