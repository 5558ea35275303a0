#pragma once
// Internal: the 802.11b discrete-event simulator behind make_wifi_model(). Split over three sources:
// wifi_model.cpp (NetworkModel interface, event loop, records), wifi_phy.cpp (channel, signals, reception),
// wifi_mac.cpp (DCF). Events run in (time, insertion seq) order; nothing iterates an unordered container.
#include <algorithm>
#include <deque>
#include <map>
#include <optional>
#include <tuple>
#include <unordered_map>
#include <utility>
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
  void update_nodes(std::span<const MavId> ids, std::span<const NodeState> states) override;
  void submit(const Packet& packet) override;
  void advance_to(SimTime until, std::vector<Delivery>& deliveries, std::vector<PacketRecord>& records) override;
  void finish(SimTime end, std::vector<PacketRecord>& records) override;
  std::optional<TrafficCounters> counters(MavId id) const override;

 private:
  using NodeIndex = uint32_t;
  static constexpr NodeIndex kNoNode = UINT32_MAX;

  enum class EventKind : uint8_t { Enqueue, Access, TxEnd, SignalStart, SignalEnd, DetectEnd, HeaderEnd, AckTimeout, SendAck, NavEnd };
  struct Event {
    SimTime time;
    uint64_t seq;
    EventKind kind;
    NodeIndex node;
    uint64_t a;  // meaning per kind: packet id, frame uid, generation counter
    uint64_t b;
  };
  // Min-queue on (time, seq): a 4-ary heap (fewer levels than std::priority_queue's binary heap). (time, seq)
  // is a total order, so any correct heap pops events in exactly the same order.
  class EventQueue {
   public:
    bool empty() const { return heap_.empty(); }
    const Event& top() const { return heap_.front(); }
    void push(const Event& e) {
      size_t i = heap_.size();
      heap_.push_back(e);
      while (i > 0) {
        const size_t parent = (i - 1) / 4;
        if (!before(e, heap_[parent])) break;
        heap_[i] = heap_[parent];
        i = parent;
      }
      heap_[i] = e;
    }
    void pop() {
      const Event last = heap_.back();
      heap_.pop_back();
      const size_t n = heap_.size();
      if (n == 0) return;
      size_t i = 0;
      for (;;) {
        const size_t first = 4 * i + 1;
        if (first >= n) break;
        size_t best = first;
        const size_t end = std::min(first + 4, n);
        for (size_t c = first + 1; c < end; ++c)
          if (before(heap_[c], heap_[best])) best = c;
        if (!before(heap_[best], last)) break;
        heap_[i] = heap_[best];
        i = best;
      }
      heap_[i] = last;
    }

   private:
    static bool before(const Event& x, const Event& y) { return x.time != y.time ? x.time < y.time : x.seq < y.seq; }
    std::vector<Event> heap_;
  };

  // --- channel ---
  enum class FrameKind : uint8_t { Data, Ack };
  struct SignalPlan {  // where and how strongly one frame arrives
    NodeIndex node;
    double power_w;
    double rss_dbm;
    SimTime end;       // when it has passed that node
    uint64_t end_seq;  // the SignalEnd event's sequence number, reserved at transmission start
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
    NodeIndex rank = 0;  // position of id among all node ids (broadcast targets are in id order)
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
  void emit_record(Track& track, Target& target, std::optional<SimTime> rx_time, LossReason loss = LossReason::None,
                   MavId lost_at = 0);  // marks it done
  // every open target of the packet; lost_at 0 = each receiver itself
  void lose_packet(uint64_t packet_id, LossReason reason, MavId lost_at);
  NodeIndex index_of(MavId id) const;    // kNoNode if unknown
  void sort_deliveries(std::vector<Delivery>& v);
  void sort_records(std::vector<PacketRecord>& v);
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
  double rss_at_dbm(double distance_m) const;
  Target* target_at(Track& track, const Node& tx, const Node& rx);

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
  double undetectable_below_w_;  // a hair under the preamble gate's minimum RSSI (no rounding-edge cases)

  SimTime now_;
  uint64_t next_seq_ = 0;
  uint64_t next_frame_uid_ = 1;
  EventQueue events_;
  std::vector<Node> nodes_;
  std::map<MavId, NodeIndex> index_;     // in id order
  std::vector<NodeIndex> slot_of_id_;     // MavId -> index (kNoNode), for lookups
  std::unordered_map<uint64_t, Frame> frames_;  // by uid; looked up, never iterated
  std::map<uint64_t, Track> tracks_;
  std::vector<Delivery> out_deliveries_;
  std::vector<PacketRecord> out_records_;
  // scratch for sorting the outputs
  std::vector<std::pair<std::tuple<SimTime, uint64_t, MavId>, size_t>> delivery_keys_;
  std::vector<std::pair<std::pair<uint64_t, MavId>, size_t>> record_keys_;
  std::vector<Delivery> delivery_scratch_;
  std::vector<PacketRecord> record_scratch_;
};

}  // namespace skyweave::net::detail
