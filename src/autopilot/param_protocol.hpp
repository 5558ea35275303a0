#pragma once
// The PARAM protocol as ArduPilot speaks it (ArduPilot GCS_Param.cpp): PARAM_REQUEST_LIST -> banner STATUSTEXTs, then
// every parameter as PARAM_VALUE (index 0..N-1, count N), paced per step; PARAM_REQUEST_READ by name or index;
// PARAM_SET stores and broadcasts the new value with index 65535; unknown names and NaN/Inf get no reply.
#include <cstddef>
#include <functional>
#include <string>

#include "channel.hpp"
#include "message_router.hpp"

namespace skyweave::autopilot {

class Vehicle;

class ParamProtocol {
 public:
  ParamProtocol(Vehicle& vehicle, MessageRouter& router, ChannelSet& channels);
  ParamProtocol(const ParamProtocol&) = delete;
  ParamProtocol& operator=(const ParamProtocol&) = delete;

  /// Called after a PARAM_SET stored a value (name, stored value), e.g. to re-rate SRn_ streams at once.
  using OnSet = std::function<void(const std::string& name, double value)>;
  void on_set(OnSet fn) { on_set_ = std::move(fn); }
  void open(int channel_id) { downloads_.open(channel_id); }
  void close(int channel_id) {
    if (const Download* d = downloads_.find(channel_id); d != nullptr && d->active) --active_downloads_;
    downloads_.close(channel_id);
  }
  /// Sends the next PARAM_VALUEs of every list download in progress (once per step). Inline: most steps there is
  /// none.
  void pump() {
    if (active_downloads_ != 0) pump_downloads();
  }

 private:
  /// A PARAM_REQUEST_LIST download on one channel.
  struct Download {
    bool active = false;
    size_t next = 0;
  };
  void pump_downloads();
  mavlink::ParamValue param_value(size_t index, bool broadcast_index) const;
  void request_list(Channel& ch);
  void request_read(Channel& ch, const mavlink::ParamRequestRead& m) const;
  void set(const mavlink::ParamSet& m);

  Vehicle& vehicle_;
  ChannelSet& channels_;
  PerChannel<Download> downloads_;
  size_t active_downloads_ = 0;  // so pump() costs nothing per step while no list download is under way
  OnSet on_set_;
};

}  // namespace skyweave::autopilot
