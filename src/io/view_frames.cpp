#include "view_frames.hpp"

#include <cmath>
#include <map>
#include <stdexcept>

#include "skyweave/core/settings.hpp"

namespace skyweave::io {
namespace {
// a tenth of a metre (or m/s, V) is finer than the page can show for a swarm, and keeps frames small
double tenths(double v) { return std::isfinite(v) ? std::round(v * 10.0) / 10.0 : 0.0; }
}  // namespace

ViewState view_state(const engine::MavSample& m, bool failed) {
  if (failed) return ViewState::Failed;
  if (m.airborne) return (m.mode == "LAND" || m.mode == "RTL") ? ViewState::Landing : ViewState::Flying;
  return m.armed ? ViewState::Armed : ViewState::Ground;
}

void FailureMarks::note(const engine::EventSample& e) {
  const bool failed_outcome = e.kind == "MISSION_END" && (e.detail == "failed" || e.detail.rfind("failed:", 0) == 0);
  if (e.kind == "FAILSAFE" || e.kind == "mission_error" || failed_outcome) failed_.insert(e.mav);
}

void RecentEvents::add(const engine::EventSample& e) {
  events_.push_back(e);
  if (events_.size() > capacity_) events_.pop_front();
}

nlohmann::json RecentEvents::to_json() const {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& e : events_) out.push_back(event_json(e));
  return out;
}

nlohmann::json event_json(const engine::EventSample& e) {
  return nlohmann::json::array({std::round(e.time.seconds() * 1000.0) / 1000.0, e.mav, e.kind, e.detail});
}

std::string frame_json(const engine::RunSnapshot& s, const FailureMarks& failures, const FrameInfo& info) {
  nlohmann::json j;
  j["type"] = "frame";
  j["t"] = std::round(s.now.seconds() * 1000.0) / 1000.0;
  j["speed_x"] = std::round(info.speed_x * 10.0) / 10.0;
  j["paused"] = info.paused;
  j["over"] = info.over;
  nlohmann::json ids = nlohmann::json::array(), north = nlohmann::json::array(), east = nlohmann::json::array(),
                 alt = nlohmann::json::array(), speed = nlohmann::json::array(), battery = nlohmann::json::array(),
                 state = nlohmann::json::array(), armed = nlohmann::json::array(), mode = nlohmann::json::array(),
                 modes = nlohmann::json::array();
  std::map<std::string, int> mode_index;  // each mode name once per frame
  size_t airborne = 0;
  for (const engine::MavSample& m : s.mavs) {
    ids.push_back(m.id);
    north.push_back(tenths(m.north_m));
    east.push_back(tenths(m.east_m));
    alt.push_back(tenths(m.alt_m));
    speed.push_back(tenths(m.speed_m_s));
    battery.push_back(std::round(m.battery_v * 100.0) / 100.0);
    state.push_back(static_cast<int>(view_state(m, failures.failed(m.id))));
    armed.push_back(m.armed ? 1 : 0);
    const auto [it, added] = mode_index.emplace(m.mode, static_cast<int>(modes.size()));
    if (added) modes.push_back(m.mode);
    mode.push_back(it->second);
    airborne += m.airborne ? 1 : 0;
  }
  j["airborne"] = airborne;
  j["ids"] = std::move(ids);
  j["north"] = std::move(north);
  j["east"] = std::move(east);
  j["alt"] = std::move(alt);
  j["speed"] = std::move(speed);
  j["battery"] = std::move(battery);
  j["state"] = std::move(state);
  j["armed"] = std::move(armed);
  j["mode"] = std::move(mode);
  j["modes"] = std::move(modes);
  nlohmann::json events = nlohmann::json::array();
  for (const auto& e : s.events) events.push_back(event_json(e));
  j["events"] = std::move(events);
  j["events_left_out"] = s.events_left_out;
  nlohmann::json packets = nlohmann::json::array();
  for (const auto& p : s.packets) {
    nlohmann::json rss = std::isnan(p.rss_dbm) ? nlohmann::json(nullptr) : nlohmann::json(std::round(p.rss_dbm * 10) / 10);
    packets.push_back(nlohmann::json::array({std::round(p.tx_time.seconds() * 1000.0) / 1000.0, p.src, p.dst,
                                             p.delivered ? 1 : 0, rss}));
  }
  j["packets"] = std::move(packets);
  j["packets_left_out"] = s.packets_left_out;
  return j.dump();
}

std::unique_ptr<WebServer> listen_for_view(const ViewOptions& options, std::string page, WebServer::Handlers handlers,
                                             const char* option) {
  WebServer::Options wo;
  wo.address = options.address;
  wo.port = options.port;
  wo.page = std::move(page);
  std::unique_ptr<WebServer> server;
  try {
    server = std::make_unique<WebServer>(std::move(wo), std::move(handlers));
  } catch (const std::runtime_error& e) {
    throw ConfigError(std::string(option) + ": " + e.what());
  }
  return server;
}

}  // namespace skyweave::io
