#pragma once
// Internal: the 802.11b discrete-event simulator behind make_wifi_model(). Split over three sources:
// wifi_model.cpp (NetworkModel interface, event loop, records), wifi_phy.cpp (channel, signals, reception),
// wifi_mac.cpp (DCF). Events run in (time, insertion seq) order; nothing iterates an unordered container.
#include <deque>
#include <map>
#include <optional>
#include <queue>
#include <vector>

#include "skyweave/net/wifi_airtime.hpp"
#include "skyweave/net/wifi_model.hpp"

namespace skyweave::net::detail {

class WifiModel final : public NetworkModel {
 public:
  WifiModel(const WifiConfig& config, const RngStreams& streams);

  std::string name() const override { return "wifi"; }
  void add_node(MavId id, const NodeState& initial) override;
  void update_node(MavId id, const NodeState& state) override;
  void submit(const Packet& packet) override;
  void advance_to(SimTime until, std::vector<Delivery>& deliveries, std::vector<PacketRecord>& records) override;
  void finish(SimTime end, std::vector<PacketRecord>& records) override;
  std::optional<TrafficCounters> counters(MavId id) const override;

 private:
  using NodeIndex = uint32_t;

  enum class EventKind : uint8_t { Enqueue, Access, TxEnd, SignalStart, SignalEnd, DetectEnd, HeaderEnd, AckTimeout, SendAck, NavEnd };
  struct Event {
    SimTime time;
    uint64_t seq;
    EventKind kind;
    NodeIndex node;
    uint64_t a;  // meaning per kind: packet id, frame uid, generation counter
    uint64_t b;
  };
  struct Later {
    bool operator()(const Event& x, const Event& y) const { return x.time != y.time ? x.time > y.time : x.seq > y.seq; }
  };

  // --- channel ---
  enum class FrameKind : uint8_t { Data, Ack };
  struct SignalPlan {  // where and how strongly one frame arrives
    NodeIndex node;
    double power_w;
    double rss_dbm;
  };
  struct Frame {
    FrameKind kind = FrameKind::Data;
    NodeIndex tx_node = 0;
    MavId dst = kBroadcastId;  // data: destination; ACK: the data sender it acknowledges
    uint64_t packet_id = 0;
    DsssRate rate = DsssRate::k1Mbps;
    Duration duration;
    Duration nav;  // Duration field: SIFS + ACK for unicast data
    std::vector<SignalPlan> plans;
    int open_signals = 0;
    bool tx_done = false;
  };
  struct Signal {  // a frame's energy present at one receiver
    uint64_t frame_uid;
    double power_w;
  };
  struct Reception {  // the frame a receiver is synchronised to (or detecting)
    uint64_t frame_uid = 0;
    uint64_t gen = 0;
    double power_w = 0.0;
    double rss_dbm = 0.0;
    SimTime start, end;
    DsssRate rate = DsssRate::k1Mbps;
    bool detecting = true;  // within the 4 us preamble-detection window
    bool header_ok = false;
    SimTime last_change;         // start of the current constant-interference chunk
    double interference_w = 0.0;  // other signals during that chunk
    double log_header = 0.0;      // ln success of the 48-bit PLCP header so far
    double log_payload = 0.0;     // ln success of the MPDU so far
    double min_sinr = INFINITY;   // worst payload chunk
  };

  // --- MAC ---
  enum class MacState : uint8_t { Idle, Contending, Transmitting, AwaitingAck };
  struct Queued {
    uint64_t packet_id;
    MavId dst;
    size_t size_bytes;
    SimTime enqueued;
    int failures = 0;
  };

  struct Node {
    MavId id = 0;
    NodeState state;
    // PHY
    bool transmitting = false;
    std::vector<Signal> signals;
    double energy_w = 0.0;
    double max_signal_w = 0.0;
    std::optional<Reception> rx;
    uint64_t rx_gen = 0;
    // DCF
    MacState mac = MacState::Idle;
    std::deque<Queued> queue;
    std::optional<Queued> current;  // head-of-line frame being sent / retried
    uint32_t cw = 31;
    uint32_t slots = 0;    // remaining backoff slots
    SimTime backoff_start;  // backoff may count from here (ns-3 m_backoffStart)
    bool busy = false;     // medium state as last evaluated
    SimTime idle_since;    // end of the last busy period
    SimTime eifs_grant;    // after a failed reception: no access before this
    SimTime nav_end;
    uint64_t access_gen = 0;
    uint64_t ack_gen = 0;
    bool ack_deferred = false;  // ACK timeout hit while receiving: decide at the end of that reception
    Rng backoff_rng{0};
    Rng rx_rng{0};
    TrafficCounters counters;
  };

  // --- bookkeeping for PacketRecords ---
  struct Target {
    MavId dst;
    double distance_m;
    double rss_dbm = NAN;
    double snr_db = NAN;
    bool done = false;
  };
  struct Track {
    Packet packet;
    std::vector<Target> targets;  // sorted by dst
    size_t open = 0;
  };

  // wifi_model.cpp
  void push(SimTime at, EventKind kind, NodeIndex node, uint64_t a = 0, uint64_t b = 0);
  void dispatch(const Event& e);
  Target* find_target(Track& track, MavId dst);
  void finalize_target(uint64_t packet_id, MavId dst, std::optional<SimTime> rx_time);
  void lose_packet(uint64_t packet_id);  // every open target of the packet
  void deliver(NodeIndex rx, const Frame& frame, const Reception& r);

  // wifi_phy.cpp
  void start_tx(NodeIndex n, Frame frame);
  void on_tx_end(NodeIndex n, uint64_t uid);
  void on_signal_start(NodeIndex n, uint64_t uid, size_t plan);
  void on_signal_end(NodeIndex n, uint64_t uid);
  void on_detect_end(NodeIndex n, uint64_t gen);
  void on_header_end(NodeIndex n, uint64_t gen);
  void begin_detection(NodeIndex n, uint64_t uid, const Frame& frame, double power_w, double rss_dbm);
  void abort_rx(NodeIndex n);
  void close_chunk(Node& node);
  void refresh_energy(Node& node);
  void release_signal(uint64_t uid);
  bool is_busy(const Node& node) const;
  double rss_dbm(const Node& from, const Node& to) const;

  // wifi_mac.cpp
  void medium_changed(NodeIndex n);
  void mac_enqueue(NodeIndex n, uint64_t packet_id);
  void purge_expired(NodeIndex n);
  void update_backoff(Node& node);
  void generate_backoff(Node& node);
  void schedule_access(NodeIndex n);
  void on_access(NodeIndex n, uint64_t gen);
  void on_data_tx_end(NodeIndex n, const Frame& frame);
  void on_ack_timeout(NodeIndex n, uint64_t gen);
  void on_send_ack(NodeIndex n, uint64_t packet_id, NodeIndex to);
  void on_frame_received(NodeIndex n, const Frame& frame, bool success, const Reception& r);
  void exchange_finished(NodeIndex n);
  void ack_failed(NodeIndex n);
  SimTime access_grant(const Node& node) const;

  WifiConfig config_;
  RngStreams streams_;
  double noise_w_;
  double drop_below_dbm_;  // rx sensitivity + 10 log10(22/20), as YansWifiChannel
  double cca_ed_w_;
  double cca_sensitivity_w_;

  SimTime now_;
  uint64_t next_seq_ = 0;
  uint64_t next_frame_uid_ = 1;
  std::priority_queue<Event, std::vector<Event>, Later> events_;
  std::vector<Node> nodes_;
  std::map<MavId, NodeIndex> index_;
  std::map<uint64_t, Frame> frames_;
  std::map<uint64_t, Track> tracks_;
  std::vector<Delivery> out_deliveries_;
  std::vector<PacketRecord> out_records_;
};

}  // namespace skyweave::net::detail
