#include "view_frames.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "skyweave/core/assert.hpp"
#include "skyweave/core/settings.hpp"

namespace skyweave::io {
namespace {
// little-endian on every machine skyweave builds for (x86-64, aarch64); the page reads with DataView/typed arrays
static_assert(std::endian::native == std::endian::little, "the view's binary frames are little-endian");

// The frame is sized first and filled through a cursor: one memcpy of a known size per value, which the compiler
// turns into a plain store (std::string::append per value cost ~25 instructions; 13 columns of 1000 MAVs add up).
class Cursor {
 public:
  explicit Cursor(char* at) : at_(at) {}
  template <class T>
  void put(T v) {
    std::memcpy(at_, &v, sizeof v);
    at_ += sizeof v;
  }
  template <class Item, class Get>
  void column(const std::vector<Item>& items, Get get) {
    for (const auto& x : items) put(get(x));
  }
  void bytes(std::string_view b) {
    std::memcpy(at_, b.data(), b.size());
    at_ += b.size();
  }
  char* at() const { return at_; }

 private:
  char* at_;
};
size_t up4(size_t n) { return (n + 3) / 4 * 4; }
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

  const size_t n = s.mavs.size(), p = s.packets.size(), json_bytes = up4(head.size());
  const size_t columns_at = 16 + json_bytes, small_at = columns_at + 4 * (5 * n + 2 * p) + 2 * (n + 2 * p);
  out.assign(up4(small_at) + 3 * n + p, '\0');  // keeps its capacity: no allocation once frames stop growing
  Cursor c(out.data());
  c.put<uint32_t>(kViewFrameMagic);
  c.put(static_cast<uint32_t>(json_bytes));
  c.put(static_cast<uint32_t>(n));
  c.put(static_cast<uint32_t>(p));
  c.bytes(head);
  std::memset(c.at(), ' ', json_bytes - head.size());
  Cursor cols(out.data() + columns_at);
  using engine::MavSample, engine::PacketSample;
  cols.column(s.mavs, [](const MavSample& m) { return m.north_m; });
  cols.column(s.mavs, [](const MavSample& m) { return m.east_m; });
  cols.column(s.mavs, [](const MavSample& m) { return m.alt_m; });
  cols.column(s.mavs, [](const MavSample& m) { return m.speed_m_s; });
  cols.column(s.mavs, [](const MavSample& m) { return m.battery_v; });
  cols.column(s.packets, [](const PacketSample& q) { return static_cast<float>(q.tx_time.seconds()); });
  cols.column(s.packets, [](const PacketSample& q) { return static_cast<float>(q.rss_dbm); });  // NaN: no radio
  cols.column(s.mavs, [](const MavSample& m) { return static_cast<uint16_t>(m.id); });
  cols.column(s.packets, [](const PacketSample& q) { return static_cast<uint16_t>(q.src); });
  cols.column(s.packets, [](const PacketSample& q) { return static_cast<uint16_t>(q.dst); });
  Cursor small(out.data() + up4(small_at));  // the zero bytes between are the padding
  small.column(s.mavs, [&failures](const MavSample& m) {
    return static_cast<uint8_t>(view_state(m, failures.failed(m.id)));
  });
  small.column(s.mavs, [](const MavSample& m) { return static_cast<uint8_t>(m.armed ? 1 : 0); });
  small.bytes(mode_index);
  small.column(s.packets, [](const PacketSample& q) { return static_cast<uint8_t>(q.delivered ? 1 : 0); });
  SKYWEAVE_ASSERT(small.at() == out.data() + out.size(), "view frame: columns and size disagree");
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
