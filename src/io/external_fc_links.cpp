#include "skyweave/io/external_fc_links.hpp"

#include <iostream>
#include <sstream>

#include "skyweave/engine/external_fc.hpp"
#include "skyweave/mavlink/parser.hpp"

namespace skyweave::io {

void check_external_fc_endpoints(const engine::ScenarioConfig& scenario) {
  for (const auto& v : scenario.vehicles)
    if (v.fc.external()) (void)parse_endpoint(v.fc.connect, v.fc.where);
}

double run_speed(const engine::ScenarioConfig& scenario, std::optional<double> requested) {
  const engine::VehicleConfig* external = nullptr;
  for (const auto& v : scenario.vehicles)
    if (!external && v.fc.external()) external = &v;
  if (!external) return requested.value_or(0.0);
  if (!requested || *requested == 1.0) return 1.0;
  std::ostringstream os;
  os << "--speed ";
  if (*requested == 0.0) {
    os << "max";
  } else {
    os << *requested;
  }
  os << ": vehicle " << external->id << " has an external flight controller (" << external->fc.connect
     << "), which flies in real time, so the run is paced to real time; drop --speed or give --speed 1";
  throw ConfigError(os.str());
}

struct ExternalFcLinks::Impl {
  struct Pair {
    engine::ExternalFlightController* fc;
    std::unique_ptr<ByteLink> link;
  };
  std::vector<Pair> pairs;
  std::vector<uint8_t> buf;

  // what the link did since the last tick goes to the engine (events.csv) and, for people watching, to stderr
  void report(Pair& p, SimTime now) {
    for (const LinkEvent& e : p.link->take_events()) {
      std::cerr << "skyweave: MAV " << p.fc->id() << " flight controller " << e.detail << "\n";
      if (e.kind == LinkEvent::Kind::Connected) {
        p.fc->on_link_up(now, e.detail);
      } else {
        p.fc->on_link_lost(now, e.detail);
      }
    }
  }
};

ExternalFcLinks::ExternalFcLinks(engine::Simulation& sim, ByteLink::Options options) : impl_(std::make_unique<Impl>()) {
  // udpin: follow only a sender of valid MAVLink, so a stray datagram cannot divert the agent's commands
  if (!options.adopt_sender) options.adopt_sender = [](std::span<const uint8_t> d) { return mavlink::holds_frame(d); };
  for (engine::ExternalFlightController* fc : sim.external_flight_controllers())
    impl_->pairs.push_back({fc, std::make_unique<ByteLink>(parse_endpoint(fc->endpoint(), "MAV " + std::to_string(fc->id())), options)});
}

ExternalFcLinks::~ExternalFcLinks() = default;

void ExternalFcLinks::exchange(SimTime now) {
  for (auto& p : impl_->pairs) {
    p.link->poll(std::chrono::steady_clock::now());  // connect when due, read what arrived
    impl_->report(p, now);
    impl_->buf.clear();
    p.link->take_received(impl_->buf);
    if (!impl_->buf.empty()) p.fc->on_bytes_from_fc(impl_->buf, now);
    impl_->buf.clear();
    p.fc->take_bytes_to_fc(impl_->buf);
    if (!impl_->buf.empty()) {
      p.link->write(impl_->buf);
      p.link->poll(std::chrono::steady_clock::now());  // send now rather than a tick later
      impl_->report(p, now);
    }
  }
}

size_t ExternalFcLinks::connected_count() const {
  size_t n = 0;
  for (const auto& p : impl_->pairs) n += p.link->connected() ? 1 : 0;
  return n;
}

}  // namespace skyweave::io
