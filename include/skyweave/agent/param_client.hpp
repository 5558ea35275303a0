#pragma once
// The agent's client of the MAVLink parameter protocol, beside the Mcu on the same transport (fed with on_frame,
// ticked with poll; timers run on the agent's clock, from the instant a request is sent).
// Behaviour as QGroundControl's ParameterManager: PARAM_REQUEST_LIST repeated after 5000 ms of silence (4 repeats);
// once values flow, every 3000 ms without a new one the missing indices are re-read by index with
// PARAM_REQUEST_READ (10 at a time, 5 tries each); PARAM_SET waits 1000 ms for the echoed PARAM_VALUE, 2 retries.
// Values are C-cast floats, as ArduPilot sends them. Every PARAM_VALUE updates the cache, whoever caused it.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "skyweave/agent/mcu.hpp"
#include "skyweave/core/time.hpp"
#include "skyweave/mavlink/frame.hpp"

namespace skyweave::mavlink {
class Sender;
}

namespace skyweave::agent {

struct ParamResult {
  enum class Code {
    Success,
    Timeout,     // no answer after all retries
    Rejected,    // PARAM_SET echoed a different value (read-only or clamped parameter)
    Incomplete,  // the list ended with indices still missing after their retries
    Busy,        // a list download is already running
  };
  Code code = Code::Success;
  std::string detail;
  bool ok() const { return code == Code::Success; }
};
std::string to_string(const ParamResult& r);

struct ParamEntry {
  std::string name;
  float value = 0.0f;
  uint8_t type = 9;        // MAV_PARAM_TYPE (9 REAL32)
  uint16_t index = 65535;  // 65535 when the value came from a set echo and the index is not known yet
  uint16_t count = 0;      // param_count the vehicle reported
};

class ParamClient {
 public:
  struct Options {
    uint8_t own_sysid = 1;
    uint8_t own_compid = 191;
    uint8_t target_sysid = 1;
    uint8_t target_compid = 1;
    Duration list_timeout = Duration::ms(5000);
    int list_retries = 4;
    Duration gap_timeout = Duration::ms(3000);
    int missing_tries = 5;
    size_t missing_batch = 10;
    Duration read_timeout = Duration::ms(1000);
    int read_retries = 4;  // 5 tries, as for missing indices
    Duration set_timeout = Duration::ms(1000);
    int set_retries = 2;
    /// When set, frames are sent with this sender (e.g. the Mcu's), so the link keeps one sequence counter.
    mavlink::Sender* shared_sender = nullptr;
  };
  using ListCallback = std::function<void(const ParamResult&, const std::vector<ParamEntry>& by_index)>;
  using ValueCallback = std::function<void(const ParamResult&, const ParamEntry&)>;

  ParamClient(MavlinkTransport& transport, Options options, Clock clock);
  ~ParamClient();
  ParamClient(const ParamClient&) = delete;
  ParamClient& operator=(const ParamClient&) = delete;

  void on_frame(const mavlink::Frame& frame);
  /// Inline: the agent polls every tick, and with no request under way this reads only busy_ (the state behind
  /// impl_ is cold; touching it every tick cost cache misses at 1000 MAVs, issue 12).
  void poll() {
    if (busy_) poll_busy();
  }

  /// Downloads every parameter; `done` gets them ordered by index (each index exactly once) on success.
  void request_list(ListCallback done);
  bool list_in_progress() const;
  /// Reads one parameter by name (queued behind other reads/sets).
  void read(const std::string& name, ValueCallback done);
  /// Sets one parameter and waits for the echo. `type` 0 = the cached type, else REAL32 if unknown.
  void set(const std::string& name, float value, ValueCallback done, uint8_t type = 0);

  /// The cached value of a parameter, if any PARAM_VALUE named it.
  std::optional<ParamEntry> get(const std::string& name) const;
  const std::map<std::string, ParamEntry>& cache() const;
  /// Every PARAM_VALUE received (e.g. a ground station changed a parameter).
  void on_value(std::function<void(const ParamEntry&)> cb);

 private:
  struct Impl;
  struct BusyUpdate;
  void poll_busy();
  std::unique_ptr<Impl> impl_;
  bool busy_ = false;  // a list download or a read/set under way; kept by BusyUpdate
};

}  // namespace skyweave::agent
