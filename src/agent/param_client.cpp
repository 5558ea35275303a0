// ParamClient: the client half of the MAVLink parameter protocol (mavlink.io "Parameter Protocol"), with
// QGroundControl's ParameterManager timings and ArduPilot's quirks (set echoes carry index 65535; an unknown
// name or a NaN value gets no reply; a read-only parameter echoes its old value).
#include "skyweave/agent/param_client.hpp"

#include <cmath>
#include <cstdio>
#include <deque>
#include <set>

#include "skyweave/mavlink/codec.hpp"
#include "skyweave/mavlink/enums.hpp"
#include "skyweave/mavlink/messages.hpp"

namespace skyweave::agent {

std::string to_string(const ParamResult& r) {
  std::string s;
  switch (r.code) {
    case ParamResult::Code::Success: s = "success"; break;
    case ParamResult::Code::Timeout: s = "timeout"; break;
    case ParamResult::Code::Rejected: s = "rejected"; break;
    case ParamResult::Code::Incomplete: s = "incomplete"; break;
    case ParamResult::Code::Busy: s = "busy"; break;
  }
  if (!r.detail.empty()) s += " (" + r.detail + ")";
  return s;
}

namespace {

constexpr uint16_t kNoIndex = 65535;
constexpr size_t kMaxNameLen = 16;

std::string wire_name(const std::string& name) { return name.substr(0, kMaxNameLen); }

ParamResult result(ParamResult::Code code, std::string detail) {
  ParamResult r;
  r.code = code;
  r.detail = std::move(detail);
  return r;
}

std::string value_text(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", static_cast<double>(v));
  return buf;
}

}  // namespace

struct ParamClient::Impl {
  Impl(MavlinkTransport& t, Options o, Clock c)
      : transport(t), options(o), clock(std::move(c)), own_sender(o.own_sysid, o.own_compid) {}

  struct Op {
    bool is_set = false;
    std::string name;  // as on the wire (at most 16 chars)
    float value = 0.0f;
    uint8_t type = mavlink::to_wire(mavlink::MavParamType::Real32);
    ValueCallback done;
    bool started = false;
    int attempts = 0;
    SimTime deadline;                    // of the next retry, set when sent
    std::optional<ParamEntry> mismatch;  // a differing value with a real index (maybe a stale list value)
  };

  MavlinkTransport& transport;
  Options options;
  Clock clock;
  mavlink::Sender own_sender;
  mavlink::FrameBuffer scratch;

  std::map<std::string, ParamEntry> cache;
  std::function<void(const ParamEntry&)> value_cb;

  // list download
  bool list_active = false;
  ListCallback list_done;
  bool count_known = false;
  std::vector<std::optional<ParamEntry>> slots;
  std::vector<int> tries;
  std::set<uint16_t> outstanding;  // indices re-requested in the current batch
  size_t received = 0;
  int list_requests = 0;
  SimTime list_deadline;  // of the list's next repeat, re-read batch or timeout

  std::deque<Op> ops;

  template <class M>
  void send(M msg) {
    scratch.clear();
    mavlink::Sender& s = options.shared_sender ? *options.shared_sender : own_sender;
    s.send(msg, scratch);
    transport.write(scratch.bytes());
  }

  void send_request_list() {
    mavlink::ParamRequestList r{};
    r.target_system = options.target_sysid;
    r.target_component = options.target_compid;
    send(r);
    ++list_requests;
  }

  void send_read(const std::string& name, int16_t index) {
    mavlink::ParamRequestRead r{};
    r.target_system = options.target_sysid;
    r.target_component = options.target_compid;
    mavlink::set_string(r.param_id, name);
    r.param_index = index;
    send(r);
  }

  void send_op(Op& op) {
    if (op.is_set) {
      mavlink::ParamSet s{};
      s.target_system = options.target_sysid;
      s.target_component = options.target_compid;
      mavlink::set_string(s.param_id, op.name);
      s.param_value = op.value;
      s.param_type = op.type;
      send(s);
    } else {
      send_read(op.name, -1);
    }
    op.started = true;
    ++op.attempts;
    op.deadline = clock() + (op.is_set ? options.set_timeout : options.read_timeout);
  }

  void finish_list(ParamResult r) {
    ListCallback cb = std::move(list_done);
    std::vector<ParamEntry> out;
    if (r.ok())
      for (auto& s : slots) out.push_back(*s);
    list_active = false;
    list_done = nullptr;
    slots.clear();
    tries.clear();
    outstanding.clear();
    if (cb) cb(r, out);
  }

  void finish_op(ParamResult r, const ParamEntry& e) {
    Op op = std::move(ops.front());
    ops.pop_front();
    if (op.done) op.done(r, e);
    if (!ops.empty() && !ops.front().started) send_op(ops.front());
  }

  // Re-reads up to a batch of missing indices; false when every missing one has used its tries.
  bool request_missing() {
    outstanding.clear();
    for (size_t i = 0; i < slots.size() && outstanding.size() < options.missing_batch; ++i) {
      if (slots[i] || tries[i] >= options.missing_tries) continue;
      ++tries[i];
      outstanding.insert(static_cast<uint16_t>(i));
      send_read("", static_cast<int16_t>(i));
    }
    return !outstanding.empty();
  }

  void give_up_missing() {
    std::string which;
    size_t missing = 0;
    for (size_t i = 0; i < slots.size(); ++i) {
      if (slots[i]) continue;
      if (missing++ < 10) which += (which.empty() ? "" : ", ") + std::to_string(i);
    }
    if (missing > 10) which += ", ...";
    finish_list(result(ParamResult::Code::Incomplete,
                       std::to_string(missing) + " of " + std::to_string(slots.size()) + " parameters missing after " +
                           std::to_string(options.missing_tries) + " reads each (index " + which + ")"));
  }

  void on_value(const mavlink::ParamValue& v, SimTime now) {
    ParamEntry e;
    e.name = mavlink::get_string(v.param_id);
    e.value = v.param_value;
    e.type = v.param_type;
    e.index = v.param_index;
    e.count = v.param_count;
    ParamEntry& c = cache[e.name];
    const uint16_t known_index = c.name.empty() ? kNoIndex : c.index;
    c = e;
    if (c.index == kNoIndex) c.index = known_index;
    if (value_cb) value_cb(c);

    if (list_active && e.index != kNoIndex) on_list_value(e, now);

    if (!ops.empty() && ops.front().started && ops.front().name == e.name) {
      Op& op = ops.front();
      if (!op.is_set) {
        finish_op(ParamResult{}, c);
      } else if (e.value == op.value) {
        finish_op(ParamResult{}, c);
      } else if (e.index == kNoIndex) {
        finish_op(result(ParamResult::Code::Rejected,
                         e.name + ": vehicle kept " + value_text(e.value) + ", not " + value_text(op.value)),
                  c);
      } else {
        op.mismatch = c;
      }
    }
  }

  void on_list_value(const ParamEntry& e, SimTime now) {
    if (!count_known) {
      count_known = true;
      slots.assign(e.count, std::nullopt);
      tries.assign(e.count, 0);
      if (e.count == 0) {
        finish_list(ParamResult{});
        return;
      }
    }
    list_deadline = now + options.gap_timeout;
    if (e.index >= slots.size() || slots[e.index]) return;
    slots[e.index] = e;
    ++received;
    if (received == slots.size()) {
      finish_list(ParamResult{});
      return;
    }
    // a whole re-read batch answered: ask for the next one at once rather than after the gap timeout
    if (outstanding.erase(e.index) && outstanding.empty()) request_missing();
  }

  void poll_list(SimTime now) {
    if (now < list_deadline) return;
    if (!count_known) {
      if (list_requests > options.list_retries) {
        finish_list(result(ParamResult::Code::Timeout,
                           "no PARAM_VALUE after " + std::to_string(list_requests) + " PARAM_REQUEST_LIST"));
        return;
      }
      send_request_list();
      list_deadline = now + options.list_timeout;
      return;
    }
    if (!request_missing()) {
      give_up_missing();
      return;
    }
    list_deadline = now + options.gap_timeout;
  }

  void poll_op(SimTime now) {
    if (ops.empty()) return;
    Op& op = ops.front();
    if (!op.started) send_op(op);
    if (now < op.deadline) return;
    const int retries = op.is_set ? options.set_retries : options.read_retries;
    if (op.attempts > retries) {
      const std::string verb = op.is_set ? "PARAM_SET " : "PARAM_REQUEST_READ ";
      if (op.mismatch) {
        const ParamEntry m = *op.mismatch;
        finish_op(result(ParamResult::Code::Rejected, op.name + ": vehicle reports " + value_text(m.value) +
                                                          ", not " + value_text(op.value)),
                  m);
      } else {
        ParamEntry none;
        none.name = op.name;
        finish_op(result(ParamResult::Code::Timeout,
                         op.name + ": no PARAM_VALUE after " + std::to_string(op.attempts) + " " + verb),
                  none);
      }
      return;
    }
    send_op(op);
  }
};

// Recomputes busy_ when a public call that may start or end a request returns, also by an exception. Callbacks it
// runs may call in again; each nested call recomputes on its way out and the outermost one has the last word.
struct ParamClient::BusyUpdate {
  ParamClient& client;
  ~BusyUpdate() { client.busy_ = client.impl_->list_active || !client.impl_->ops.empty(); }
};

ParamClient::ParamClient(MavlinkTransport& transport, Options options, Clock clock)
    : impl_(std::make_unique<Impl>(transport, options, std::move(clock))) {}
ParamClient::~ParamClient() = default;

void ParamClient::on_frame(const mavlink::Frame& f) {
  const BusyUpdate update{*this};
  Impl& m = *impl_;
  if (f.sysid != m.options.target_sysid || f.compid != m.options.target_compid) return;
  if (f.msgid != mavlink::ParamValue::kId) return;
  m.on_value(*mavlink::decode<mavlink::ParamValue>(f), m.clock());
}

void ParamClient::poll_busy() {
  const BusyUpdate update{*this};
  Impl& m = *impl_;
  const SimTime now = m.clock();
  if (m.list_active) m.poll_list(now);
  m.poll_op(now);
}

void ParamClient::request_list(ListCallback done) {
  const BusyUpdate update{*this};
  Impl& m = *impl_;
  if (m.list_active) {
    if (done) done(result(ParamResult::Code::Busy, "a parameter list download is running"), {});
    return;
  }
  m.list_active = true;
  m.list_done = std::move(done);
  m.count_known = false;
  m.slots.clear();
  m.tries.clear();
  m.outstanding.clear();
  m.received = 0;
  m.list_requests = 0;
  m.list_deadline = m.clock() + m.options.list_timeout;
  m.send_request_list();
}

bool ParamClient::list_in_progress() const { return impl_->list_active; }

void ParamClient::read(const std::string& name, ValueCallback done) {
  const BusyUpdate update{*this};
  Impl& m = *impl_;
  Impl::Op op;
  op.name = wire_name(name);
  op.done = std::move(done);
  m.ops.push_back(std::move(op));
  if (m.ops.size() == 1) m.send_op(m.ops.front());
}

void ParamClient::set(const std::string& name, float value, ValueCallback done, uint8_t type) {
  const BusyUpdate update{*this};
  Impl& m = *impl_;
  Impl::Op op;
  op.is_set = true;
  op.name = wire_name(name);
  op.value = value;
  if (type != 0) {
    op.type = type;
  } else if (auto it = m.cache.find(op.name); it != m.cache.end()) {
    op.type = it->second.type;
  }
  op.done = std::move(done);
  m.ops.push_back(std::move(op));
  if (m.ops.size() == 1) m.send_op(m.ops.front());
}

std::optional<ParamEntry> ParamClient::get(const std::string& name) const {
  auto it = impl_->cache.find(wire_name(name));
  if (it == impl_->cache.end()) return std::nullopt;
  return it->second;
}

const std::map<std::string, ParamEntry>& ParamClient::cache() const { return impl_->cache; }
void ParamClient::on_value(std::function<void(const ParamEntry&)> cb) { impl_->value_cb = std::move(cb); }

}  // namespace skyweave::agent
