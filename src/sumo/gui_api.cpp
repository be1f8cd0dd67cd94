// The only translation unit that includes libtraci (see gui_api.hpp).
// libtraci.h comes first: TraCIDefs.h, which gui_api.hpp includes, picks the
// namespace (libtraci or libsumo) when it is first included.
#include <libsumo/libtraci.h>

#include "gui_api.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

extern char** environ;

namespace ccpilot::sumo {
namespace fs = std::filesystem;

namespace {

// sumo-gui is started here rather than by libtraci::Simulation::start, which
// prints "Could not connect … Retrying in 1 second" on stdout while the window
// loads and keeps retrying for a minute when sumo-gui has already failed.
pid_t sumo_gui_pid = -1;
constexpr auto kStartTimeout = std::chrono::seconds(60);
constexpr auto kStartPoll = std::chrono::milliseconds(50);

int freeLocalPort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof address;
  const bool ok = fd >= 0 && ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0 &&
                  ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) == 0;
  if (fd >= 0) ::close(fd);
  if (!ok) throw std::runtime_error("no free local TCP port for sumo-gui's TraCI server");
  return ntohs(address.sin_port);
}

// Whether some process listens on `port` (Linux /proc/net/tcp{,6}, state 0A).
// Probing by connecting would use up the single client sumo-gui accepts.
bool listening(int port) {
  for (const char* table : {"/proc/net/tcp", "/proc/net/tcp6"}) {
    std::ifstream in(table);
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      std::istringstream fields(line);
      std::string slot, local, remote, state;
      fields >> slot >> local >> remote >> state;
      const auto colon = local.rfind(':');
      if (state == "0A" && colon != std::string::npos && std::stoi(local.substr(colon + 1), nullptr, 16) == port)
        return true;
    }
  }
  return false;
}

std::string exitDescription(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "was killed by signal " + std::to_string(WTERMSIG(status));
  return "stopped";
}

// Whether sumo-gui has exited, now (reaping it).
bool sumoGuiGone() {
  if (sumo_gui_pid > 0 && ::waitpid(sumo_gui_pid, nullptr, WNOHANG) == sumo_gui_pid) sumo_gui_pid = -1;
  return sumo_gui_pid <= 0;
}

// Whether sumo-gui has exited, allowing it a moment to finish: its socket
// closes while the process is still on its way out.
bool sumoGuiExited() {
  constexpr auto kExitGrace = std::chrono::seconds(1);
  const auto deadline = std::chrono::steady_clock::now() + kExitGrace;
  while (!sumoGuiGone()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(kStartPoll);
  }
  return true;
}

// A libtraci call. Once the user has closed the window every call fails on the
// socket; that is reported as GuiClosedError rather than as a socket error.
template <class Call>
auto guarded(Call call) -> decltype(call()) {
  try {
    return call();
  } catch (const std::exception&) {
    if (sumoGuiExited()) throw GuiClosedError("the sumo-gui window was closed");
    throw;
  }
}

}  // namespace

std::pair<int, std::string> Gui::Simulation::start(const std::vector<std::string>& cmd) {
  if (sumo_gui_pid > 0) throw std::runtime_error("sumo-gui is already running");
  const int port = freeLocalPort();
  std::vector<std::string> args = cmd;
  args.insert(args.end(), {"--remote-port", std::to_string(port)});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  if (const int error = ::posix_spawnp(&pid, argv[0], nullptr, nullptr, argv.data(), environ))
    throw std::runtime_error("cannot start " + cmd.front() + ": " + std::strerror(error));
  const auto deadline = std::chrono::steady_clock::now() + kStartTimeout;
  while (!listening(port)) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid)
      throw std::runtime_error(cmd.front() + " " + exitDescription(status) + " before accepting a TraCI connection");
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGTERM);
      ::waitpid(pid, nullptr, 0);
      throw std::runtime_error(cmd.front() + " did not open its TraCI port within 60 s");
    }
    std::this_thread::sleep_for(kStartPoll);
  }
  sumo_gui_pid = pid;
  // Writing to the socket of a closed window must fail with an error, not end the process.
  std::signal(SIGPIPE, SIG_IGN);
  return guarded([&] { return libtraci::Simulation::init(port, 0); });
}

void Gui::Simulation::close() {
  try {
    libtraci::Simulation::close();
  } catch (const std::exception&) {
    if (sumoGuiExited()) return;  // the window was closed first: nothing left to close
    ::kill(std::exchange(sumo_gui_pid, -1), SIGTERM);
    throw;
  }
  // Without --quit-on-end this waits for the user to close the window.
  const pid_t pid = std::exchange(sumo_gui_pid, -1);
  if (pid > 0) ::waitpid(pid, nullptr, 0);
}
void Gui::Simulation::step() {
  guarded([&] { libtraci::Simulation::step(); });
}
double Gui::Simulation::getTime() {
  return guarded([&] { return libtraci::Simulation::getTime(); });
}
double Gui::Simulation::getDeltaT() {
  return guarded([&] { return libtraci::Simulation::getDeltaT(); });
}
std::vector<std::string> Gui::Simulation::getLoadedIDList() {
  return guarded([&] { return libtraci::Simulation::getLoadedIDList(); });
}
int Gui::Simulation::getMinExpectedNumber() {
  return guarded([&] { return libtraci::Simulation::getMinExpectedNumber(); });
}
double Gui::Simulation::getEndTime() {
  return guarded([&] { return libtraci::Simulation::getEndTime(); });
}
std::vector<std::string> Gui::Simulation::getStartingTeleportIDList() {
  return guarded([&] { return libtraci::Simulation::getStartingTeleportIDList(); });
}

std::vector<std::string> Gui::Vehicle::getIDList() {
  return guarded([&] { return libtraci::Vehicle::getIDList(); });
}
libsumo::TraCIPosition Gui::Vehicle::getPosition(const std::string& id) {
  return guarded([&] { return libtraci::Vehicle::getPosition(id); });
}
double Gui::Vehicle::getAngle(const std::string& id) {
  return guarded([&] { return libtraci::Vehicle::getAngle(id); });
}
double Gui::Vehicle::getSpeed(const std::string& id) {
  return guarded([&] { return libtraci::Vehicle::getSpeed(id); });
}
double Gui::Vehicle::getAcceleration(const std::string& id) {
  return guarded([&] { return libtraci::Vehicle::getAcceleration(id); });
}
double Gui::Vehicle::getLength(const std::string& id) {
  return guarded([&] { return libtraci::Vehicle::getLength(id); });
}
double Gui::Vehicle::getWidth(const std::string& id) {
  return guarded([&] { return libtraci::Vehicle::getWidth(id); });
}
double Gui::Vehicle::getMaxSpeed(const std::string& id) {
  return guarded([&] { return libtraci::Vehicle::getMaxSpeed(id); });
}
std::string Gui::Vehicle::getVehicleClass(const std::string& id) {
  return guarded([&] { return libtraci::Vehicle::getVehicleClass(id); });
}
std::string Gui::Vehicle::getRoadID(const std::string& id) {
  return guarded([&] { return libtraci::Vehicle::getRoadID(id); });
}
int Gui::Vehicle::getLaneIndex(const std::string& id) {
  return guarded([&] { return libtraci::Vehicle::getLaneIndex(id); });
}
double Gui::Vehicle::getLateralLanePosition(const std::string& id) {
  return guarded([&] { return libtraci::Vehicle::getLateralLanePosition(id); });
}
void Gui::Vehicle::setLaneChangeMode(const std::string& id, int mode) {
  guarded([&] { libtraci::Vehicle::setLaneChangeMode(id, mode); });
}
void Gui::Vehicle::setSpeedMode(const std::string& id, int mode) {
  guarded([&] { libtraci::Vehicle::setSpeedMode(id, mode); });
}
void Gui::Vehicle::moveToXY(const std::string& id, const std::string& edge, int lane, double x, double y, double angle,
                            int keep_route) {
  guarded([&] { libtraci::Vehicle::moveToXY(id, edge, lane, x, y, angle, keep_route); });
}
void Gui::Vehicle::changeLane(const std::string& id, int lane, double duration) {
  guarded([&] { libtraci::Vehicle::changeLane(id, lane, duration); });
}
void Gui::Vehicle::add(const std::string& id, const std::string& route, const std::string& type) {
  guarded([&] { libtraci::Vehicle::add(id, route, type, "now"); });
}
void Gui::Vehicle::remove(const std::string& id) {
  guarded([&] { libtraci::Vehicle::remove(id); });
}

double Gui::Vehicle::getSpeedFactor(const std::string& id) {
  return guarded([&] { return libtraci::Vehicle::getSpeedFactor(id); });
}
std::string Gui::Vehicle::getLaneID(const std::string& id) {
  return guarded([&] { return libtraci::Vehicle::getLaneID(id); });
}
std::vector<std::string> Gui::Vehicle::getRoute(const std::string& id) {
  return guarded([&] { return libtraci::Vehicle::getRoute(id); });
}
int Gui::Vehicle::getRouteIndex(const std::string& id) {
  return guarded([&] { return libtraci::Vehicle::getRouteIndex(id); });
}
std::vector<libsumo::TraCINextTLSData> Gui::Vehicle::getNextTLS(const std::string& id) {
  return guarded([&] { return libtraci::Vehicle::getNextTLS(id); });
}
double Gui::Vehicle::getMinGap(const std::string& id) {
  return guarded([&] { return libtraci::Vehicle::getMinGap(id); });
}
double Gui::Vehicle::getLanePosition(const std::string& id) {
  return guarded([&] { return libtraci::Vehicle::getLanePosition(id); });
}
double Gui::Lane::getLength(const std::string& id) {
  return guarded([&] { return libtraci::Lane::getLength(id); });
}
std::vector<std::string> Gui::Lane::getFoes(const std::string& id, const std::string& to) {
  return guarded([&] { return libtraci::Lane::getFoes(id, to); });
}
std::vector<std::string> Gui::Lane::getInternalFoes(const std::string& id) {
  return guarded([&] { return libtraci::Lane::getInternalFoes(id); });
}
std::vector<std::string> Gui::Lane::getLastStepVehicleIDs(const std::string& id) {
  return guarded([&] { return libtraci::Lane::getLastStepVehicleIDs(id); });
}
std::string Gui::Vehicle::getRouteID(const std::string& id) {
  return guarded([&] { return libtraci::Vehicle::getRouteID(id); });
}
void Gui::Vehicle::setRoute(const std::string& id, const std::vector<std::string>& edges) {
  guarded([&] { libtraci::Vehicle::setRoute(id, edges); });
}
std::string Gui::Vehicle::getParameter(const std::string& id, const std::string& key) {
  return guarded([&] { return libtraci::Vehicle::getParameter(id, key); });
}
std::vector<libsumo::TraCIConnection> Gui::Lane::getLinks(const std::string& id) {
  return guarded([&] { return libtraci::Lane::getLinks(id); });
}
std::string Gui::Lane::getEdgeID(const std::string& id) {
  return guarded([&] { return libtraci::Lane::getEdgeID(id); });
}

std::vector<std::string> Gui::Lane::getAllowed(const std::string& id) {
  return guarded([&] { return libtraci::Lane::getAllowed(id); });
}
std::vector<std::string> Gui::Lane::getDisallowed(const std::string& id) {
  return guarded([&] { return libtraci::Lane::getDisallowed(id); });
}
libsumo::TraCIPositionVector Gui::Lane::getShape(const std::string& id) {
  return guarded([&] { return libtraci::Lane::getShape(id); });
}
double Gui::Lane::getWidth(const std::string& id) {
  return guarded([&] { return libtraci::Lane::getWidth(id); });
}
double Gui::Lane::getMaxSpeed(const std::string& id) {
  return guarded([&] { return libtraci::Lane::getMaxSpeed(id); });
}

int Gui::Edge::getLaneNumber(const std::string& id) {
  return guarded([&] { return libtraci::Edge::getLaneNumber(id); });
}

void Gui::Route::add(const std::string& id, const std::vector<std::string>& edges) {
  guarded([&] { libtraci::Route::add(id, edges); });
}

namespace {

const std::string kView = "View #0";
const std::string kManoeuvreLabel = "ccpilot_manoeuvre";
const libsumo::TraCIColor kEgoColour(230, 20, 20), kPlanColour(0, 170, 255), kLabelColour(0, 0, 0, 0);
constexpr double kPlanSampleStep = 1.0;  // [m] between drawn points of the planned path
constexpr double kPlanLineWidth = 0.3;   // [m]
constexpr double kLabelOffset = 9.0;     // [m] left of the ego, clear of its lane
constexpr int kPlanLayer = 100;          // above lanes and vehicles

// Lanes are coloured by this lane parameter (sumo-gui's "by param (numerical,
// lanewise)" scheme, laneEdgeMode 32 in SUMO 1.15): 1 on the ego's lane, -1 on
// lanes no vehicle may use, unset (read as a huge value) or 0 elsewhere.
const std::string kLaneRoleParam = "ccpilot.lane";
const std::string kEgoLaneRole = "1", kRoadRole = "0", kClosedLaneRole = "-1";

// Lane markings are sumo-gui's own (white, 0.1 m, dashed between lanes of one
// direction): drawn only at lane width exaggeration 1 and above 5 px/m, hence
// the view's width (ViewOptions). Road grey on grass, the ego's lane blue-grey;
// vehicle ids in white on a dark box; the manoeuvre label is a POI's type.
constexpr const char* kViewSettings = R"xml(<viewsettings>
    <scheme name="ccpilot">
        <opengl antialiase="0" dither="0"/>
        <background backgroundColor="120,150,100" showGrid="0"/>
        <edges laneEdgeMode="32" laneParam="ccpilot.lane" laneShowBorders="1" showLinkDecals="0" widthExaggeration="1">
            <colorScheme name="by param (numerical, lanewise)" interpolated="0">
                <entry color="150,150,140" threshold="-1"/>
                <entry color="90,90,90" threshold="0"/>
                <entry color="70,95,135" threshold="1"/>
                <entry color="90,90,90" threshold="2"/>
            </colorScheme>
        </edges>
        <vehicles vehicleQuality="2" vehicleName_show="1" vehicleName_size="60" vehicleName_color="255,255,255"
                  vehicleName_bgColor="0,0,0,140" vehicleName_constantSize="1"/>
        <pois poiType_show="1" poiType_size="60" poiType_color="255,200,60" poiType_bgColor="0,0,0,140" poiType_constantSize="1"/>
    </scheme>
</viewsettings>
)xml";

fs::path uniqueSettingsFile() {
  static std::atomic<int> counter{0};
  return fs::temp_directory_path() /
         ("ccpilot_view_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".xml");
}

}  // namespace

GuiView::GuiView(bool quit_at_end, const ViewOptions& view)
    : settings_file_(uniqueSettingsFile()),
      quit_at_end_(quit_at_end),
      view_(view),
      window_(view.window.value_or(screenSize())) {  // screenSize() also checks the display
  std::ofstream out(settings_file_);
  out << kViewSettings;
  if (!out) throw std::runtime_error("cannot write the sumo-gui view settings " + settings_file_.string());
}

GuiView::~GuiView() {
  std::error_code ignored;
  fs::remove(settings_file_, ignored);
}

std::vector<std::string> GuiView::command(const std::vector<std::string>& sumo_command) const {
  std::vector<std::string> cmd{"sumo-gui"};
  cmd.insert(cmd.end(), sumo_command.begin() + 1, sumo_command.end());
  cmd.insert(cmd.end(), {"--start", "true", "--gui-settings-file", settings_file_.string(), "--window-size",
                         std::to_string(window_.width) + "," + std::to_string(window_.height), "--window-pos", "0,0"});
  if (quit_at_end_) cmd.insert(cmd.end(), {"--quit-on-end", "true"});
  return cmd;
}

namespace {

// sumo-gui lays its window out after it has accepted the TraCI connection:
// until then the view's canvas is 1×1 px, its visible boundary square, and a
// screenshot taken then is 1×1 px. Waits until the boundary is not square and
// has not changed over a few reads (a square canvas waits out the timeout).
void awaitLayout() {
  constexpr auto kPoll = std::chrono::milliseconds(20), kTimeout = std::chrono::milliseconds(5000);
  constexpr int kStableReads = 3;
  const auto deadline = std::chrono::steady_clock::now() + kTimeout;
  std::vector<libsumo::TraCIPosition> last;
  for (int stable = 0; stable < kStableReads && std::chrono::steady_clock::now() < deadline;) {
    const auto corners = libtraci::GUI::getBoundary(kView).value;
    if (corners.size() != 2) break;  // not a boundary: nothing to wait for
    const double width = corners[1].x - corners[0].x, height = corners[1].y - corners[0].y;
    const bool laid_out = std::abs(width - height) > 1e-9 * width;
    const bool same = last.size() == 2 && corners[0].x == last[0].x && corners[0].y == last[0].y &&
                      corners[1].x == last[1].x && corners[1].y == last[1].y;
    stable = laid_out && same ? stable + 1 : 0;
    last = corners;
    std::this_thread::sleep_for(kPoll);
  }
}

}  // namespace

void GuiView::followEgo(const std::string& ego, double x, double y, const std::string& lane) {
  guarded([&] {
    if (!prepared_) {
      awaitLayout();
      // A lane that allows no class at all (a verge): getAllowed says so only
      // together with getDisallowed, both being empty for "every class".
      for (const auto& id : libtraci::Lane::getIDList())
        if (id.front() != ':' && libtraci::Lane::getAllowed(id).empty() && !libtraci::Lane::getDisallowed(id).empty())
          libtraci::Lane::setParameter(id, kLaneRoleParam, kClosedLaneRole);
      prepared_ = true;
    }
    // The whole view from the ego's pose alone, every frame: the same time
    // gives the same picture. A boundary 1 m high is fitted by its width.
    centre_x_ = x;
    centre_y_ = y;
    setView();
    if (lane.empty()) return;
    libtraci::Vehicle::setColor(ego, kEgoColour);
    if (lane == ego_lane_) return;
    if (!ego_lane_.empty()) libtraci::Lane::setParameter(ego_lane_, kLaneRoleParam, kRoadRole);
    libtraci::Lane::setParameter(lane, kLaneRoleParam, kEgoLaneRole);
    ego_lane_ = lane;
  });
}

namespace {

libsumo::TraCIPositionVector planShape(const geometry::Path& plan) {
  libsumo::TraCIPositionVector shape;
  for (const auto& sample : plan.sample(kPlanSampleStep)) {
    libsumo::TraCIPosition p;
    p.x = sample.q.x;
    p.y = sample.q.y;
    shape.value.push_back(p);
  }
  return shape;
}

libsumo::TraCIColor traciColour(Rgb c) { return libsumo::TraCIColor(c.r, c.g, c.b); }

}  // namespace

void GuiView::showPlan(const geometry::Path& plan, const std::string& manoeuvre) {
  if (plan.empty()) {
    if (plan_shown_) {
      guarded([&] {
        libtraci::Polygon::remove(kEgoPlanPolygon, kPlanLayer);
        libtraci::POI::remove(kManoeuvreLabel);
      });
      plan_shown_ = false;
    }
    return;
  }
  const auto shape = planShape(plan);
  const auto& q = plan.start();
  const double label_x = q.x - kLabelOffset * std::sin(q.theta), label_y = q.y + kLabelOffset * std::cos(q.theta);
  guarded([&] {
    if (!plan_shown_) {
      libtraci::Polygon::add(kEgoPlanPolygon, shape, kPlanColour, false, "plan", kPlanLayer, kPlanLineWidth);
      libtraci::POI::add(kManoeuvreLabel, label_x, label_y, kLabelColour, manoeuvre, kPlanLayer);
      return;
    }
    libtraci::Polygon::setShape(kEgoPlanPolygon, shape);
    libtraci::POI::setPosition(kManoeuvreLabel, label_x, label_y);
    libtraci::POI::setType(kManoeuvreLabel, manoeuvre);
  });
  plan_shown_ = true;
}

void GuiView::colourControlled(const std::string& vehicle, std::size_t index) {
  const Rgb colour = fleetColour(index);
  colour_of_[vehicle] = colour;
  guarded([&] { libtraci::Vehicle::setColor(vehicle, traciColour(colour)); });
}

void GuiView::showFleetPlans(const std::map<std::string, FleetPlan>& plans) {
  guarded([&] {
    for (auto shown = fleet_plans_shown_.begin(); shown != fleet_plans_shown_.end();) {
      if (plans.count(shown->first)) {
        ++shown;
        continue;
      }
      libtraci::Polygon::remove(fleetPlanPolygon(shown->first), kPlanLayer);
      shown = fleet_plans_shown_.erase(shown);
    }
    // Hundreds of controlled vehicles replan about once a second each: only
    // the lines that changed since the last frame are sent.
    for (const auto& [vehicle, plan] : plans) {
      const auto [shown, added] = fleet_plans_shown_.try_emplace(vehicle, plan.revision);
      if (!added && shown->second == plan.revision) continue;
      shown->second = plan.revision;
      const auto shape = planShape(*plan.path);
      if (!added) {
        libtraci::Polygon::setShape(fleetPlanPolygon(vehicle), shape);
        continue;
      }
      const auto colour = colour_of_.find(vehicle);
      libtraci::Polygon::add(fleetPlanPolygon(vehicle), shape,
                             traciColour(colour != colour_of_.end() ? colour->second : fleetColour(0)), false,
                             "plan", kPlanLayer, kPlanLineWidth);
    }
  });
}

std::vector<std::string> GuiView::polygonIds() const {
  return guarded([&] { return libtraci::Polygon::getIDList(); });
}

void GuiView::setView() const {
  libtraci::GUI::setBoundary(kView, centre_x_ - 0.5 * view_.width_m, centre_y_ - 0.5, centre_x_ + 0.5 * view_.width_m,
                             centre_y_ + 0.5);
}

bool GuiView::viewIsSet() const {
  const auto corners = libtraci::GUI::getBoundary(kView).value;
  if (corners.size() != 2) return false;
  const double tolerance = 1e-6 * view_.width_m;
  return std::abs(0.5 * (corners[0].x + corners[1].x) - centre_x_) < tolerance &&
         std::abs(0.5 * (corners[0].y + corners[1].y) - centre_y_) < tolerance &&
         std::abs((corners[1].x - corners[0].x) - view_.width_m) < tolerance;
}

// A boundary set by TraCI while sumo-gui's drawing thread paints is
// sometimes lost: read back, the view is then an earlier frame's, and so is
// the next screenshot's (about one frame in 150 without this; presumably the
// paint writes back the boundary it read, fitted to the canvas). Before a
// screenshot the view is read back until it has held for a few consecutive
// reads, and set again whenever it was lost.
void GuiView::settleView() const {
  constexpr auto kPoll = std::chrono::milliseconds(4);
  constexpr auto kTimeout = std::chrono::seconds(10);
  constexpr int kHeldReads = 3;
  const auto deadline = std::chrono::steady_clock::now() + kTimeout;
  for (int held = 0; held < kHeldReads;) {
    if (std::chrono::steady_clock::now() > deadline)
      throw std::runtime_error("sumo-gui does not keep the view set for the screenshot");
    std::this_thread::sleep_for(kPoll);
    if (viewIsSet()) {
      ++held;
    } else {
      held = 0;
      setView();
    }
  }
}

void GuiView::screenshot(const fs::path& png) {
  guarded([&] {
    settleView();
    libtraci::GUI::screenshot(kView, png.string());
  });
  pending_screenshots_.push_back(png);
}

namespace {

// A PNG is complete once it ends with its IEND chunk (length, "IEND", CRC).
bool pngComplete(const fs::path& png) {
  std::ifstream in(png, std::ios::binary | std::ios::ate);
  constexpr std::streamoff kIendChunk = 12;
  if (!in || in.tellg() < kIendChunk) return false;
  in.seekg(-kIendChunk, std::ios::end);
  char tail[kIendChunk] = {};
  in.read(tail, kIendChunk);
  return in && std::memcmp(tail + 4, "IEND", 4) == 0;
}

}  // namespace

void GuiView::awaitScreenshots() {
  constexpr auto kPoll = std::chrono::milliseconds(2);
  constexpr auto kTimeout = std::chrono::seconds(60);
  const auto deadline = std::chrono::steady_clock::now() + kTimeout;
  for (const auto& png : pending_screenshots_)
    while (!pngComplete(png)) {
      if (sumoGuiGone()) throw GuiClosedError("the sumo-gui window was closed");
      if (std::chrono::steady_clock::now() > deadline)
        throw std::runtime_error("sumo-gui did not save the screenshot " + png.string() + " within 60 s");
      std::this_thread::sleep_for(kPoll);
    }
  pending_screenshots_.clear();
}

StepPacer::StepPacer(std::chrono::duration<double> period)
    : period_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(period)),
      next_(std::chrono::steady_clock::now() + period_) {}

void StepPacer::wait() {
  if (period_.count() <= 0) return;
  std::this_thread::sleep_until(next_);
  next_ += period_;
  // Behind schedule (a slow step): carry on from now rather than rush to catch up.
  next_ = std::max(next_, std::chrono::steady_clock::now());
}

}  // namespace ccpilot::sumo
