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

// Whether sumo-gui has exited (reaping it), allowing it a moment to finish:
// its socket closes while the process is still on its way out.
bool sumoGuiExited() {
  constexpr auto kExitGrace = std::chrono::seconds(1);
  const auto deadline = std::chrono::steady_clock::now() + kExitGrace;
  while (sumo_gui_pid > 0) {
    if (::waitpid(sumo_gui_pid, nullptr, WNOHANG) == sumo_gui_pid) {
      sumo_gui_pid = -1;
    } else {
      if (std::chrono::steady_clock::now() > deadline) return false;
      std::this_thread::sleep_for(kStartPoll);
    }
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
const std::string kPlanPolygon = "ccpilot_plan", kManoeuvreLabel = "ccpilot_manoeuvre";
const libsumo::TraCIColor kEgoColour(230, 20, 20), kPlanColour(0, 170, 255), kLabelColour(0, 0, 0, 0);
constexpr double kViewWidth = 200.0;     // [m] of road across the window
constexpr double kPlanSampleStep = 1.0;  // [m] between drawn points of the planned path
constexpr double kPlanLineWidth = 0.3;   // [m]
constexpr double kLabelOffset = 9.0;     // [m] left of the ego, clear of its lane
constexpr int kPlanLayer = 100;          // above lanes and vehicles

// The manoeuvre label is a POI's type, shown as text readable on road and ground.
constexpr const char* kViewSettings = R"(<viewsettings>
    <scheme name="ccpilot">
        <vehicles vehicleQuality="2"/>
        <pois poiType_show="1" poiType_size="40" poiType_color="255,140,0" poiType_constantSize="1"/>
    </scheme>
</viewsettings>
)";

fs::path uniqueSettingsFile() {
  static std::atomic<int> counter{0};
  return fs::temp_directory_path() /
         ("ccpilot_view_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".xml");
}

}  // namespace

GuiView::GuiView(bool quit_at_end) : settings_file_(uniqueSettingsFile()), quit_at_end_(quit_at_end) {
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
  cmd.insert(cmd.end(), {"--start", "true", "--gui-settings-file", settings_file_.string(), "--window-size", "1280,800",
                         "--window-pos", "0,0"});
  if (quit_at_end_) cmd.insert(cmd.end(), {"--quit-on-end", "true"});
  return cmd;
}

void GuiView::followEgo(const std::string& ego, double x, double y) {
  guarded([&] {
    libtraci::Vehicle::setColor(ego, kEgoColour);
    // Zoom is relative to the whole network; scale it to kViewWidth of road.
    const auto visible = libtraci::GUI::getBoundary(kView).value;
    const double width = visible.size() == 2 ? visible[1].x - visible[0].x : 0.0;
    if (width > 0) libtraci::GUI::setZoom(kView, libtraci::GUI::getZoom(kView) * width / kViewWidth);
    // Tracking takes over only once the ego is on the road; centre on it until then.
    libtraci::GUI::setOffset(kView, x, y);
    libtraci::GUI::trackVehicle(kView, ego);
  });
}

void GuiView::showPlan(const geometry::Path& plan, const std::string& manoeuvre) {
  if (plan.empty()) {
    if (plan_shown_) {
      guarded([&] {
        libtraci::Polygon::remove(kPlanPolygon, kPlanLayer);
        libtraci::POI::remove(kManoeuvreLabel);
      });
      plan_shown_ = false;
    }
    return;
  }
  libsumo::TraCIPositionVector shape;
  for (const auto& sample : plan.sample(kPlanSampleStep)) {
    libsumo::TraCIPosition p;
    p.x = sample.q.x;
    p.y = sample.q.y;
    shape.value.push_back(p);
  }
  const auto& q = plan.start();
  const double label_x = q.x - kLabelOffset * std::sin(q.theta), label_y = q.y + kLabelOffset * std::cos(q.theta);
  guarded([&] {
    if (!plan_shown_) {
      libtraci::Polygon::add(kPlanPolygon, shape, kPlanColour, false, "plan", kPlanLayer, kPlanLineWidth);
      libtraci::POI::add(kManoeuvreLabel, label_x, label_y, kLabelColour, manoeuvre, kPlanLayer);
      return;
    }
    libtraci::Polygon::setShape(kPlanPolygon, shape);
    libtraci::POI::setPosition(kManoeuvreLabel, label_x, label_y);
    libtraci::POI::setType(kManoeuvreLabel, manoeuvre);
  });
  plan_shown_ = true;
}

void GuiView::screenshot(const fs::path& png) const {
  guarded([&] { libtraci::GUI::screenshot(kView, png.string()); });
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
