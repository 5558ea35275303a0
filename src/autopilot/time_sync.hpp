#pragma once
// TIMESYNC (MAVLink's time-synchronisation protocol): a request (tc1 = 0) is answered with the vehicle's time in
// ns in tc1 and the requester's ts1 echoed, addressed back to it, as ArduPilot's GCS_MAVLINK::handle_timesync
// does. Replies (tc1 != 0) are ignored: the vehicle never asks. SYSTEM_TIME is ordinary telemetry.
#include "message_router.hpp"

namespace skyweave::autopilot {

class Vehicle;

class TimeSync {
 public:
  TimeSync(const Vehicle& vehicle, MessageRouter& router);
  TimeSync(const TimeSync&) = delete;
  TimeSync& operator=(const TimeSync&) = delete;

 private:
  void handle(Channel& ch, const mavlink::Frame& f, const mavlink::Timesync& m) const;

  const Vehicle& vehicle_;
};

}  // namespace skyweave::autopilot
