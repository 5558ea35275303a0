#include "time_sync.hpp"

#include "vehicle.hpp"

namespace skyweave::autopilot {

TimeSync::TimeSync(const Vehicle& vehicle, MessageRouter& router) : vehicle_(vehicle) {
  router.on<mavlink::Timesync>(
      [this](Channel& ch, const mavlink::Frame& f, const mavlink::Timesync& m) { handle(ch, f, m); });
}

void TimeSync::handle(Channel& ch, const mavlink::Frame& f, const mavlink::Timesync& m) const {
  if (m.tc1 != 0) return;
  mavlink::Timesync r;
  r.tc1 = vehicle_.now().count_ns();
  r.ts1 = m.ts1;
  r.target_system = f.sysid;
  r.target_component = f.compid;
  ch.send(r);
}

}  // namespace skyweave::autopilot
