#include "view_frames.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>

#include "skyweave/core/settings.hpp"

namespace skyweave::io {
namespace {
// little-endian on every machine skyweave builds for (x86-64, aarch64); the page reads with DataView/typed arrays
static_assert(std::endian::native == std::endian::little, "the view's binary frames are little-endian");

template <class T>
void put(std::string& out, T v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}
void pad4(std::string& out, char with) { out.append((4 - out.size() % 4) % 4, with); }
template <class Sample, class Get>
void column(std::string& out, const std::vector<Sample>& items, Get get) {
  for (const auto& x : items) put(out, get(x));
}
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

// Layout (PROTOCOL.md): a 16-byte head (magic, JSON length, MAVs, packets), the JSON part (scalars, mode names,
// events), then the columns: float32 first, uint16 next, uint8 last, so every typed array is aligned for the page.
void frame_binary(const engine::RunSnapshot& s, const FailureMarks& failures, const FrameInfo& info, std::string& out) {
  std::vector<std::string_view> modes;  // each mode name once per frame, in order of first use
  std::string mode_index;               // one byte per MAV
  mode_index.reserve(s.mavs.size());
  size_t airborne = 0;
  for (const engine::MavSample& m : s.mavs) {
    const size_t k = static_cast<size_t>(std::find(modes.begin(), modes.end(), m.mode.view()) - modes.begin());
    if (k == modes.size()) modes.push_back(m.mode.view());
    mode_index.push_back(static_cast<char>(std::min<size_t>(k, 255)));
    airborne += m.airborne ? 1 : 0;
  }
  nlohmann::json j;
  j["type"] = "frame";
  j["t"] = std::round(s.now.seconds() * 1000.0) / 1000.0;
  j["speed_x"] = std::round(info.speed_x * 10.0) / 10.0;
  j["paused"] = info.paused;
  j["over"] = info.over;
  j["airborne"] = airborne;
  j["modes"] = std::vector<std::string>(modes.begin(), modes.end());
  nlohmann::json events = nlohmann::json::array();
  for (const auto& e : s.events) events.push_back(event_json(e));
  j["events"] = std::move(events);
  j["events_left_out"] = s.events_left_out;
  j["packets_left_out"] = s.packets_left_out;
  const std::string head = j.dump();

  out.clear();
  put<uint32_t>(out, kFrameMagic);
  put<uint32_t>(out, static_cast<uint32_t>((head.size() + 3) / 4 * 4));
  put<uint32_t>(out, static_cast<uint32_t>(s.mavs.size()));
  put<uint32_t>(out, static_cast<uint32_t>(s.packets.size()));
  out += head;
  pad4(out, ' ');
  using engine::MavSample, engine::PacketSample;
  column(out, s.mavs, [](const MavSample& m) { return m.north_m; });
  column(out, s.mavs, [](const MavSample& m) { return m.east_m; });
  column(out, s.mavs, [](const MavSample& m) { return m.alt_m; });
  column(out, s.mavs, [](const MavSample& m) { return m.speed_m_s; });
  column(out, s.mavs, [](const MavSample& m) { return m.battery_v; });
  column(out, s.packets, [](const PacketSample& p) { return static_cast<float>(p.tx_time.seconds()); });
  column(out, s.packets, [](const PacketSample& p) { return static_cast<float>(p.rss_dbm); });  // NaN: no radio
  column(out, s.mavs, [](const MavSample& m) { return static_cast<uint16_t>(m.id); });
  column(out, s.packets, [](const PacketSample& p) { return static_cast<uint16_t>(p.src); });
  column(out, s.packets, [](const PacketSample& p) { return static_cast<uint16_t>(p.dst); });
  pad4(out, '\0');
  column(out, s.mavs, [&failures](const MavSample& m) { return static_cast<uint8_t>(view_state(m, failures.failed(m.id))); });
  column(out, s.mavs, [](const MavSample& m) { return static_cast<uint8_t>(m.armed ? 1 : 0); });
  out += mode_index;
  column(out, s.packets, [](const PacketSample& p) { return static_cast<uint8_t>(p.delivered ? 1 : 0); });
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
