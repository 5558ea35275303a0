#include "skyweave/net/faults.hpp"

#include <cmath>
#include <map>

namespace skyweave::net {
namespace {

// Windows end within a year of simulated time: far beyond any run, and well inside SimTime's int64 nanoseconds.
constexpr double kMaxFaultTimeS = 365.0 * 24 * 3600;

std::string window_key(size_t i) { return std::string(kFaultsKey) + "." + std::to_string(i); }

bool has_prefix(const Settings& s, const std::string& prefix) {
  const auto it = s.values().lower_bound(prefix + ".");
  return it != s.values().end() && it->first.rfind(prefix + ".", 0) == 0;
}

/// The faults' own keys, as a Settings of their own (so reject_unused() looks at these and nothing else).
Settings faults_only(const Settings& network) {
  Settings out(network.context());
  for (const auto& [key, value] : network.values())
    if (key == kFaultsKey || key.rfind(std::string(kFaultsKey) + ".", 0) == 0) out.set(key, value.text, value.where);
  return out;
}

std::vector<std::vector<MavId>> read_groups(const Settings& s, const std::string& key, const std::set<MavId>* ids) {
  if (s.has(key)) s.fail(key, "expected a list of groups of MAV ids, e.g. [[1, 2], [3]]");
  std::vector<std::vector<MavId>> groups;
  std::set<MavId> seen;
  for (size_t g = 0; has_prefix(s, key + "." + std::to_string(g)) || s.has(key + "." + std::to_string(g)); ++g) {
    const std::string gkey = key + "." + std::to_string(g);
    if (s.has(gkey)) s.fail(gkey, "expected a group: a list of MAV ids such as [1, 2]");
    std::vector<MavId> group;
    for (size_t k = 0; s.has(gkey + "." + std::to_string(k)); ++k) {
      const std::string idkey = gkey + "." + std::to_string(k);
      const long long id = s.get_int(idkey, 0);
      if (id < 1 || id >= kBroadcastId) s.fail(idkey, "expected a MAV id in [1, 65534], got " + std::to_string(id));
      const auto mav = static_cast<MavId>(id);
      if (ids && !ids->count(mav)) s.fail(idkey, "MAV " + std::to_string(id) + " is not in the scenario");
      if (!seen.insert(mav).second) s.fail(idkey, "MAV " + std::to_string(id) + " is in two groups");
      group.push_back(mav);
    }
    groups.push_back(std::move(group));
  }
  if (groups.empty()) s.fail(key, "expected at least one group of MAV ids");
  return groups;
}

FaultWindow read_window(const Settings& s, size_t i, const std::set<MavId>* ids) {
  const std::string w = window_key(i);
  if (s.has(w)) s.fail(w, "expected a mapping {from_s, to_s, loss: total} or {from_s, to_s, partition: [[...], ...]}");
  FaultWindow f;
  for (const char* field : {"from_s", "to_s"})
    if (!s.has(w + "." + field)) s.fail(s.values().lower_bound(w + ".")->first, std::string("missing '") + field + "'");
  const double from_s = s.get_double_in(w + ".from_s", 0.0, 0.0, kMaxFaultTimeS);
  const double to_s = s.get_double_in(w + ".to_s", 0.0, 0.0, kMaxFaultTimeS);
  if (!(to_s > from_s)) s.fail(w + ".to_s", "must be later than from_s (" + s.get_string(w + ".from_s", "") + ")");
  f.from = SimTime() + Duration::from_seconds(from_s);
  f.to = SimTime() + Duration::from_seconds(to_s);
  const bool loss = s.has(w + ".loss");
  const bool partition = s.has(w + ".partition") || has_prefix(s, w + ".partition");
  if (loss == partition)
    s.fail(w + ".from_s", partition ? "give either 'loss' or 'partition', not both" : "missing 'loss: total' or 'partition'");
  if (loss) {
    (void)s.get_choice(w + ".loss", "total", {"total"});
    f.kind = FaultWindow::Kind::TotalLoss;
  } else {
    f.kind = FaultWindow::Kind::Partition;
    f.groups = read_groups(s, w + ".partition", ids);
  }
  return f;
}

int group_of(const std::vector<std::vector<MavId>>& groups, MavId id) {
  for (size_t g = 0; g < groups.size(); ++g)
    for (const MavId m : groups[g])
      if (m == id) return static_cast<int>(g);
  return -1;  // the MAVs in no group are one more group
}

/// The decorator: see with_faults().
class FaultyNetwork final : public NetworkModel {
 public:
  FaultyNetwork(std::unique_ptr<NetworkModel> inner, FaultSchedule schedule)
      : inner_(std::move(inner)), schedule_(std::move(schedule)) {}

  std::string name() const override { return inner_->name(); }
  void add_node(MavId id, const NodeState& initial) override {
    positions_[id] = initial.position_ned_m;
    inner_->add_node(id, initial);
  }
  void update_node(MavId id, const NodeState& state) override {
    positions_[id] = state.position_ned_m;
    inner_->update_node(id, state);
  }
  void submit(const Packet& p) override {
    if (!every_receiver_cut(p)) {
      inner_->submit(p);
      return;
    }
    for (const MavId dst : receivers(p)) lost_.push_back(lost_record(p, dst));
  }
  void advance_to(SimTime until, std::vector<Delivery>& deliveries, std::vector<PacketRecord>& records) override {
    const size_t first_delivery = deliveries.size(), first_record = records.size();
    inner_->advance_to(until, deliveries, records);
    std::erase_if(deliveries, [&, i = size_t{0}](const Delivery& d) mutable {
      return i++ >= first_delivery && schedule_.cut(d.src, d.dst, d.tx_time) != LossReason::None;
    });
    apply_cuts(records, first_record);
    records.insert(records.end(), lost_.begin(), lost_.end());
    lost_.clear();
  }
  void finish(SimTime end, std::vector<PacketRecord>& records) override {
    const size_t first_record = records.size();
    inner_->finish(end, records);
    apply_cuts(records, first_record);
    records.insert(records.end(), lost_.begin(), lost_.end());
    lost_.clear();
  }
  std::optional<TrafficCounters> counters(MavId id) const override { return inner_->counters(id); }

 private:
  // the MAVs a packet is meant for, as the models count them: the destination, or every other node
  std::vector<MavId> receivers(const Packet& p) const {
    if (p.dst != kBroadcastId) return {p.dst};
    std::vector<MavId> out;
    for (const auto& [id, position] : positions_)
      if (id != p.src) out.push_back(id);
    return out;
  }
  bool every_receiver_cut(const Packet& p) const {
    if (!positions_.count(p.src) || (p.dst != kBroadcastId && !positions_.count(p.dst))) return false;  // model's call
    const auto to = receivers(p);
    for (const MavId dst : to)
      if (schedule_.cut(p.src, dst, p.tx_time) == LossReason::None) return false;
    return !to.empty();
  }
  PacketRecord lost_record(const Packet& p, MavId dst) const {
    PacketRecord r;
    r.packet_id = p.id;
    r.src = p.src;
    r.dst = dst;
    r.size_bytes = p.size_bytes();
    r.tx_time = p.tx_time;
    r.distance_m = (positions_.at(dst) - positions_.at(p.src)).norm();
    r.loss = schedule_.cut(p.src, dst, p.tx_time);
    return r;
  }
  // records the model made final: those across a cut are lost for the fault's reason, whatever the model said
  void apply_cuts(std::vector<PacketRecord>& records, size_t first) const {
    for (size_t i = first; i < records.size(); ++i) {
      PacketRecord& r = records[i];
      const LossReason why = schedule_.cut(r.src, r.dst, r.tx_time);
      if (why == LossReason::None) continue;
      r.rx_time.reset();
      r.hops = -1;
      r.loss = why;
      r.lost_at = 0;
    }
  }

  std::unique_ptr<NetworkModel> inner_;
  FaultSchedule schedule_;
  std::map<MavId, Vec3> positions_;  // every node, for broadcast receivers and lost packets' distances
  std::vector<PacketRecord> lost_;   // packets never handed to the model, reported at the next advance
};

}  // namespace

bool FaultWindow::cuts(MavId src, MavId dst, SimTime t) const {
  if (t < from || t >= to) return false;
  if (kind == Kind::TotalLoss) return true;
  return group_of(groups, src) != group_of(groups, dst);
}

LossReason FaultSchedule::cut(MavId src, MavId dst, SimTime t) const {
  for (const auto& w : windows)
    if (w.cuts(src, dst, t)) return w.kind == FaultWindow::Kind::TotalLoss ? LossReason::TotalLoss : LossReason::Partition;
  return LossReason::None;
}

FaultSchedule fault_schedule_from_settings(const Settings& network, const std::set<MavId>* vehicle_ids) {
  const Settings all = faults_only(network);
  FaultSchedule schedule;
  if (all.values().empty()) return schedule;
  KeyUse use;
  const Settings s = all.tracked_by(use);
  if (s.has(kFaultsKey) && !s.get_string(kFaultsKey, "").empty())
    s.fail(kFaultsKey, "expected a list of fault windows, e.g. [{from_s: 30, to_s: 40, loss: total}]");
  (void)s.get_string(kFaultsKey, "");  // `faults:` with nothing after it: none
  for (size_t i = 0; has_prefix(s, window_key(i)) || s.has(window_key(i)); ++i)
    schedule.windows.push_back(read_window(s, i, vehicle_ids));
  s.reject_unused();  // misspelt fields, and windows numbered past a gap (`--set network.faults.5.from_s=...`)
  return schedule;
}

std::unique_ptr<NetworkModel> with_faults(std::unique_ptr<NetworkModel> model, FaultSchedule schedule) {
  if (schedule.empty()) return model;
  return std::make_unique<FaultyNetwork>(std::move(model), std::move(schedule));
}

}  // namespace skyweave::net
