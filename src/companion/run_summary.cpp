#include "run_summary.hpp"

#include <csignal>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace skyweave::companion {
namespace {

using Json = nlohmann::ordered_json;

Json mav_json(const SummaryInputs& in) {
  Json m;
  m["id"] = in.options.id;
  m["mission"] = in.options.mission;
  m["outcome"] = in.result.outcome;
  m["mission_finished"] = in.result.mission_finished;
  m["flight_time_s"] = in.flight_time_s;
  m["energy_j"] = in.mcu.telemetry().energy_j;  // the flight controller's BATTERY_STATUS (100 J steps)
  Json ev = Json::object();
  for (const auto& [kind, times] : in.recorder.mav_summaries()[in.options.id].event_times_s) ev[kind] = times;
  m["events"] = ev;
  return m;
}

Json fc_json(const SummaryInputs& in) {
  Json f;
  f["endpoint"] = in.fc.endpoint().text;
  f["sysid"] = in.options.sysid;
  f["connected_at_end"] = in.fc.connected();
  f["connections"] = in.link_connections;
  f["losses"] = in.link_losses;
  f["dropped_bytes"] = in.fc.dropped_bytes();
  f["ignored_datagrams"] = in.fc.ignored_datagrams();
  f["frames_received"] = in.mcu.frames_received();
  f["frames_dropped"] = in.mcu.frames_dropped();
  if (in.signing != nullptr) {
    const FcSigningStats& s = *in.signing;
    f["signing"] = Json{{"signed_sent", s.signed_sent},      {"accepted", s.accepted}, {"unsigned_dropped", s.unsigned_dropped},
                        {"bad_signature", s.bad_signature}, {"replayed", s.replayed}, {"too_old", s.too_old}};
  } else {
    f["signing"] = nullptr;
  }
  return f;
}

Json ncu_json(const SummaryInputs& in) {
  const NcuStats& s = in.ncu.stats();
  Json n;
  n["local"] = in.ncu.local_address();
  n["broadcast"] = in.ncu.broadcast_address();
  n["sent"] = s.sent;
  n["received"] = s.received;
  n["received_before_start"] = in.packets_before_start;
  n["hellos_sent"] = s.hellos_sent;
  n["hellos_received"] = s.hellos_received;
  n["malformed"] = s.malformed;
  n["last_malformed"] = s.last_malformed;
  n["own_echoes"] = s.own_echoes;
  n["wrong_destination"] = s.wrong_destination;
  n["no_route"] = s.no_route;
  n["send_errors"] = s.send_errors;
  Json peers = Json::object();
  for (const auto& [id, e] : in.ncu.peers().entries())
    peers[std::to_string(id)] = Json{{"address", e.address.text()}, {"static", e.is_static}};
  n["peers"] = peers;
  return n;
}

}  // namespace

void write_summary(const SummaryInputs& in) {
  Json j;
  j["scenario"] = "agent-" + in.options.mission + "-mav" + std::to_string(in.options.id);
  j["runtime"] = "agent";  // a companion computer beside a real flight controller, not the emulator
  j["sim_time_s"] = in.end.seconds();  // time since the agent started (the steady clock)
  j["wall_time_s"] = in.end.seconds();
  j["speed_x_real_time"] = 1.0;
  j["interrupted"] = in.result.signal != 0;
  j["signal"] = in.result.signal != 0 ? Json(signal_name(in.result.signal)) : Json(nullptr);
  j["packets_sent"] = in.packets_sent;
  j["packet_records"] = in.recorder.packets_recorded();
  j["packet_records_delivered"] = in.recorder.packets_delivered();
  j["packet_losses"] = in.recorder.losses();
  j["mavs"] = Json::array({mav_json(in)});
  j["all_missions_finished"] = in.result.mission_finished;
  j["fc_link"] = fc_json(in);
  j["ncu"] = ncu_json(in);
  const std::string path = in.options.log_dir + "/summary.json";
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) {
    std::fprintf(stderr, "skyweave: %s: cannot write\n", path.c_str());
    return;
  }
  const std::string text = j.dump(2);
  std::fputs(text.c_str(), f);
  std::fputc('\n', f);
  std::fclose(f);
}

}  // namespace skyweave::companion
