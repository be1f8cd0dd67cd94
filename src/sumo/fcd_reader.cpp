#include "ccpilot/sumo/fcd_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <iterator>
#include <pugixml.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "ccpilot/sumo/sumo_frame.hpp"

namespace ccpilot::sumo {
namespace {

/// Locates errors in the file text: "<file>:<line>".
class FcdSource {
 public:
  FcdSource(std::filesystem::path file, std::string text) : file_(std::move(file)), text_(std::move(text)) {}

  const std::string& text() const { return text_; }

  [[noreturn]] void fail(std::ptrdiff_t offset, const std::string& what) const {
    const auto end =
        text_.begin() + std::clamp<std::ptrdiff_t>(offset, 0, static_cast<std::ptrdiff_t>(text_.size()));
    const auto line = 1 + std::count(text_.begin(), end, '\n');
    throw std::runtime_error(file_.string() + ":" + std::to_string(line) + ": " + what);
  }

 private:
  std::filesystem::path file_;
  std::string text_;
};

std::string readText(const std::filesystem::path& file) {
  std::ifstream stream(file, std::ios::binary);
  if (!stream) throw std::runtime_error("cannot open fcd file '" + file.string() + "'");
  return {std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
}

/// The whole attribute value as a finite number, or nullopt if it does not parse.
std::optional<double> parseNumber(std::string_view text) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

/// Reads numeric attributes of one element, naming it in errors.
class ElementReader {
 public:
  ElementReader(const FcdSource& source, pugi::xml_node node, std::string context)
      : source_(source), node_(node), context_(std::move(context)) {}

  double required(const char* name) const {
    const pugi::xml_attribute attribute = node_.attribute(name);
    if (!attribute) fail(std::string("missing attribute ") + name);
    return number(attribute);
  }

  std::optional<double> optional(const char* name) const {
    const pugi::xml_attribute attribute = node_.attribute(name);
    if (!attribute) return std::nullopt;
    return number(attribute);
  }

  [[noreturn]] void fail(const std::string& what) const {
    source_.fail(node_.offset_debug(), context_ + ": " + what);
  }

 private:
  double number(const pugi::xml_attribute& attribute) const {
    const auto value = parseNumber(attribute.value());
    if (!value)
      fail(std::string("attribute ") + attribute.name() + "=\"" + attribute.value() +
           "\" is not a finite number");
    return *value;
  }

  const FcdSource& source_;
  pugi::xml_node node_;
  std::string context_;
};

std::string timeLabel(double t) {
  std::ostringstream label;
  label << t;
  return label.str();
}

}  // namespace

const std::vector<FcdSample>& FcdData::vehicle(const std::string& id) const {
  const auto found = vehicles.find(id);
  if (found == vehicles.end())
    throw std::runtime_error("fcd file '" + file.string() + "' has no vehicle '" + id + "'");
  return found->second;
}

FcdData readFcd(const std::filesystem::path& file) {
  const FcdSource source(file, readText(file));
  pugi::xml_document document;
  const pugi::xml_parse_result parsed = document.load_buffer(source.text().data(), source.text().size());
  if (!parsed) source.fail(parsed.offset, std::string("not well-formed XML: ") + parsed.description());
  const pugi::xml_node root = document.document_element();
  if (std::string_view(root.name()) != "fcd-export")
    source.fail(root.offset_debug(),
                std::string("not an fcd file: root element is <") + root.name() + ">, expected <fcd-export>");

  FcdData data;
  data.file = file;
  for (const pugi::xml_node& timestep : root.children("timestep")) {
    const double t = ElementReader(source, timestep, "<timestep>").required("time");
    for (const pugi::xml_node& vehicle : timestep.children("vehicle")) {
      const std::string id = vehicle.attribute("id").value();
      const ElementReader reader(source, vehicle, "vehicle '" + id + "' at time " + timeLabel(t));
      if (id.empty()) reader.fail("missing attribute id");
      FcdSample sample;
      sample.t = t;
      sample.x = reader.required("x");
      sample.y = reader.required("y");
      sample.angle_deg = reader.required("angle");
      sample.speed_mps = reader.required("speed");
      sample.lane = vehicle.attribute("lane").value();
      sample.pos_m = reader.optional("pos");
      sample.pos_lat_m = reader.optional("posLat");
      sample.acceleration_mps2 = reader.optional("acceleration");
      std::vector<FcdSample>& track = data.vehicles[id];
      if (!track.empty() && !(t > track.back().t))
        reader.fail("time does not increase (previous sample at " + timeLabel(track.back().t) + ")");
      track.push_back(std::move(sample));
    }
  }
  return data;
}

std::vector<control::TimedPose> toTimedPoses(const std::vector<FcdSample>& samples) {
  std::vector<control::TimedPose> poses;
  poses.reserve(samples.size());
  for (const FcdSample& sample : samples)
    poses.push_back({sample.t, sample.x, sample.y, fromSumoAngleDeg(sample.angle_deg)});
  return poses;
}

}  // namespace ccpilot::sumo
