// `skyweave view RUN_DIR`: a finished run's telemetry, events and packets, served to the view's page frame by frame
// at the times its slider asks for (the same frame messages as the live view, view_frames.hpp).
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "skyweave/analysis/run_data.hpp"
#include "skyweave/core/geo.hpp"
#include "skyweave/core/settings.hpp"
#include "skyweave/io/live_view.hpp"
#include "view_frames.hpp"
#include "web_server.hpp"

namespace skyweave::io {
namespace {
// the packets a replay frame carries: those sent in this many simulated seconds up to the frame's time (the page
// draws links from them, as it does from the live view's recent packets)
constexpr double kPacketWindowS = 2.0;

struct CompactSample {  // one MAV at one telemetry time: 24 bytes, so a 1000-MAV run's samples fit easily
  float north_m = 0, east_m = 0, alt_m = 0, speed_m_s = 0, battery_v = 0;
  uint16_t mode = 0;
  bool armed = false;
  bool present = false;  // false before the MAV's first row
};
}  // namespace

struct RunReplay::Impl {
  std::vector<MavId> ids;
  std::vector<double> times;                       // telemetry sample times, increasing
  std::vector<std::vector<CompactSample>> samples;  // [time index][MAV index]
  std::vector<std::string> modes;
  std::vector<engine::EventSample> events;          // in time order
  std::map<MavId, std::vector<std::pair<double, bool>>> airborne_changes;  // TAKEOFF (true) / LAND (false)
  std::vector<engine::PacketSample> packets;        // by tx time
  nlohmann::json hello;
  std::string frame_bytes;  // the last frame sent (its buffer reused)
  std::unique_ptr<WebServer> server;  // last: its thread stops before the data goes

  void load(const std::string& dir);
  bool airborne(MavId id, double t) const;
  engine::RunSnapshot snapshot_at(double t) const;
  void message(WebServer::ConnectionId id, const std::string& text);
};

void RunReplay::Impl::load(const std::string& dir) {
  const analysis::RunData run = analysis::load_run(dir);
  const std::vector<analysis::TelemetrySample> rows = analysis::load_telemetry_rows(dir);
  if (rows.empty()) throw ConfigError(dir + "/telemetry.csv: no telemetry rows to replay");
  for (const auto& r : rows) ids.push_back(r.mav);
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  std::map<MavId, size_t> index;
  for (size_t i = 0; i < ids.size(); ++i) index[ids[i]] = i;
  // metres from the first row's position: the run folder does not keep the scenario's home, and only the MAVs'
  // places relative to each other matter on the plane
  const LocalFrame frame(GeoPoint{rows.front().lat_deg, rows.front().lon_deg, 0.0});
  std::map<std::string, uint16_t> mode_index;
  std::vector<CompactSample> current(ids.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    const Vec3 ned = frame.to_ned(GeoPoint{r.lat_deg, r.lon_deg, 0.0});
    const auto [it, added] = mode_index.emplace(r.mode, static_cast<uint16_t>(modes.size()));
    if (added) modes.push_back(r.mode);
    CompactSample& c = current[index[r.mav]];
    c.north_m = static_cast<float>(ned.x());
    c.east_m = static_cast<float>(ned.y());
    c.alt_m = static_cast<float>(r.rel_alt_m);
    c.speed_m_s = static_cast<float>(std::sqrt(r.vn_m_s * r.vn_m_s + r.ve_m_s * r.ve_m_s + r.vd_m_s * r.vd_m_s));
    c.battery_v = static_cast<float>(r.battery_v);
    c.mode = it->second;
    c.armed = r.armed;
    c.present = true;
    if (i + 1 == rows.size() || rows[i + 1].time_s != r.time_s) {  // a sample time is complete
      times.push_back(r.time_s);
      samples.push_back(current);
    }
  }
  for (const auto& e : run.events) {
    events.push_back({SimTime::from_seconds(e.time_s), e.mav, e.event, e.detail});
    if (e.event == "TAKEOFF" || e.event == "LAND") airborne_changes[e.mav].push_back({e.time_s, e.event == "TAKEOFF"});
  }
  std::stable_sort(events.begin(), events.end(), [](const auto& a, const auto& b) { return a.time < b.time; });
  for (const auto& p : run.packets)
    packets.push_back({SimTime::from_seconds(p.tx_time_s), p.src, p.dst, p.rx_time_s.has_value(),
                       p.rss_dbm.value_or(NAN)});
  std::stable_sort(packets.begin(), packets.end(), [](const auto& a, const auto& b) { return a.tx_time < b.tx_time; });
  nlohmann::json log = nlohmann::json::array();
  for (const auto& e : events) log.push_back(event_json(e));
  hello = {{"type", "hello"},  {"source", "replay"},        {"scenario", run.scenario}, {"network", run.network},
           {"ids", ids},       {"start_s", times.front()},  {"end_s", std::max(times.back(), run.sim_time_s)},
           {"paced", false},   {"states", kViewStateNames}, {"packet_window_s", kPacketWindowS},
           {"log", std::move(log)}};
}

bool RunReplay::Impl::airborne(MavId id, double t) const {
  const auto it = airborne_changes.find(id);
  if (it == airborne_changes.end()) return false;
  bool up = false;
  for (const auto& [time_s, takeoff] : it->second) {
    if (time_s > t) break;
    up = takeoff;
  }
  return up;
}

engine::RunSnapshot RunReplay::Impl::snapshot_at(double t) const {
  engine::RunSnapshot s;
  // the last sample at or before t (the first one before the run's first sample)
  const size_t k = static_cast<size_t>(std::max<std::ptrdiff_t>(
      0, std::upper_bound(times.begin(), times.end(), t) - times.begin() - 1));
  s.now = SimTime::from_seconds(std::max(t, 0.0));
  for (size_t i = 0; i < ids.size(); ++i) {
    const CompactSample& c = samples[k][i];
    if (!c.present) continue;
    engine::MavSample m;
    m.id = ids[i];
    m.north_m = c.north_m;
    m.east_m = c.east_m;
    m.alt_m = c.alt_m;
    m.speed_m_s = c.speed_m_s;
    m.battery_v = c.battery_v;
    m.mode.assign(modes[c.mode]);
    m.armed = c.armed;
    m.airborne = airborne(m.id, t);
    s.mavs.push_back(std::move(m));
  }
  const SimTime end = s.now, begin = SimTime::from_seconds(t - kPacketWindowS);
  auto first = std::upper_bound(packets.begin(), packets.end(), begin,
                                [](SimTime v, const engine::PacketSample& p) { return v < p.tx_time; });
  for (auto p = first; p != packets.end() && p->tx_time <= end; ++p) {
    if (s.packets.size() >= engine::RunSnapshot::kMaxPackets) {
      ++s.packets_left_out;
      continue;
    }
    s.packets.push_back(*p);
  }
  return s;
}

// {"cmd": "seek", "t": seconds}: the frame at that time, to that page only
void RunReplay::Impl::message(WebServer::ConnectionId id, const std::string& text) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (!j.is_object() || j.value("cmd", "") != "seek" || !j.contains("t") || !j["t"].is_number()) return;
  const double t = j["t"].get<double>();
  if (!std::isfinite(t)) return;
  const engine::RunSnapshot s = snapshot_at(t);
  FailureMarks failures;
  for (const auto& e : events) {
    if (e.time > s.now) break;
    failures.note(e);
  }
  frame_binary(s, failures, FrameInfo{}, frame_bytes);
  server->send(id, frame_bytes, true);
}

RunReplay::RunReplay(const std::string& run_dir, std::string page, ViewOptions options) : impl_(std::make_unique<Impl>()) {
  Impl& im = *impl_;
  im.load(run_dir);
  Impl* raw = &im;  // the server lives inside Impl, so its handlers never outlive it
  WebServer::Handlers handlers{[raw](WebServer::ConnectionId id) { raw->server->send(id, raw->hello.dump()); },
                               [raw](WebServer::ConnectionId id, const std::string& text) { raw->message(id, text); }};
  im.server = listen_for_view(options, std::move(page), std::move(handlers), "--port");
  im.server->start();
}

RunReplay::~RunReplay() = default;
uint16_t RunReplay::port() const { return impl_->server->port(); }
double RunReplay::start_s() const { return impl_->times.front(); }
double RunReplay::end_s() const { return impl_->hello["end_s"].get<double>(); }
size_t RunReplay::vehicles() const { return impl_->ids.size(); }

}  // namespace skyweave::io
