// MissionClient: the client half of the MAVLink mission protocol (mavlink.io "Mission Protocol"; behaviour of the
// server as ArduPilot's MissionItemProtocol, timings as QGroundControl's PlanManager, error handling as MAVSDK's
// MissionTransferClient).
#include "skyweave/agent/mission_client.hpp"

#include <cmath>
#include <optional>

#include "skyweave/mavlink/codec.hpp"
#include "skyweave/mavlink/enums.hpp"
#include "skyweave/mavlink/messages.hpp"
#include "skyweave/mission/mission_wire.hpp"

namespace skyweave::agent {

using mission::MissionItem;

std::string to_string(const MissionResult& r) {
  std::string s;
  switch (r.code) {
    case MissionResult::Code::Success: s = "success"; break;
    case MissionResult::Code::Rejected:
      s = "rejected: " + std::string(mavlink::to_string(static_cast<mavlink::MavMissionResult>(r.ack)));
      break;
    case MissionResult::Code::Timeout: s = "timeout"; break;
    case MissionResult::Code::Busy: s = "busy"; break;
    case MissionResult::Code::ProtocolError: s = "protocol error"; break;
    case MissionResult::Code::Cancelled: s = "cancelled"; break;
  }
  if (!r.detail.empty()) s += " (" + r.detail + ")";
  return s;
}

namespace {

enum class Op { None, Upload, Download, Clear, SetCurrent };

const char* op_name(Op op) {
  switch (op) {
    case Op::Upload: return "upload";
    case Op::Download: return "download";
    case Op::Clear: return "clear";
    case Op::SetCurrent: return "set current";
    case Op::None: break;
  }
  return "none";
}

}  // namespace

struct MissionClient::Impl {
  Impl(MavlinkTransport& t, Options o, Clock c)
      : transport(t), options(o), clock(std::move(c)), own_sender(o.own_sysid, o.own_compid) {}

  MavlinkTransport& transport;
  Options options;
  Clock clock;
  mavlink::Sender own_sender;
  mavlink::FrameBuffer scratch;

  // the running transfer
  Op op = Op::None;
  uint8_t type = 0;
  std::vector<MissionItem> items;  // upload: to send; download: received
  uint16_t count = 0;
  bool count_known = false;        // download
  int highest_sent = -1;           // upload: highest seq answered
  uint16_t next = 0;               // download: next seq wanted
  uint16_t target_seq = 0;         // set current
  int retries = 0;
  SimTime deadline;  // of the running transfer's next retry or timeout
  ResultCallback done;
  DownloadCallback download_done;

  // tracking
  std::optional<uint16_t> current;
  uint16_t total = 0;
  uint8_t state = 0;
  std::optional<uint16_t> reached;
  SeqCallback current_cb;
  SeqCallback reached_cb;

  template <class M>
  void send(M msg) {
    scratch.clear();
    mavlink::Sender& s = options.shared_sender ? *options.shared_sender : own_sender;
    s.send(msg, scratch);
    transport.write(scratch.bytes());
  }

  bool addressed_to_us(uint8_t sys, uint8_t comp) const {
    return sys == options.own_sysid && (comp == options.own_compid || comp == 0);
  }

  void touch(SimTime now) { deadline = now + options.timeout; }

  // A mission-protocol message addressed to the flight controller, for the current list type.
  template <class M>
  M addressed() const {
    M m{};
    m.target_system = options.target_sysid;
    m.target_component = options.target_compid;
    if constexpr (requires { m.mission_type; }) m.mission_type = type;
    return m;
  }

  void send_ack(uint8_t result) {
    auto a = addressed<mavlink::MissionAck>();
    a.type = result;
    send(a);
  }

  void send_count() {
    auto c = addressed<mavlink::MissionCount>();
    c.count = count;
    send(c);
  }

  void send_item(uint16_t seq) {
    const MissionItem& it = items[seq];
    auto m = addressed<mavlink::MissionItemInt>();
    mission::fill_wire(it, m);
    m.seq = seq;
    send(m);
  }

  void send_request_list() { send(addressed<mavlink::MissionRequestList>()); }

  void send_request(uint16_t seq) {
    auto r = addressed<mavlink::MissionRequestInt>();
    r.seq = seq;
    send(r);
  }

  void send_clear() { send(addressed<mavlink::MissionClearAll>()); }

  void send_set_current() {
    auto s = addressed<mavlink::MissionSetCurrent>();
    s.seq = target_seq;
    send(s);
  }

  void begin(Op o, uint8_t mission_type) {
    op = o;
    type = mission_type;
    retries = 0;
    touch(clock());
    count_known = false;
    highest_sent = -1;
    next = 0;
  }

  void finish(MissionResult r) {
    // reset before calling back, so the callback may start the next transfer
    const Op was = op;
    ResultCallback d = std::move(done);
    DownloadCallback dd = std::move(download_done);
    std::vector<MissionItem> got = std::move(items);
    op = Op::None;
    items.clear();
    done = nullptr;
    download_done = nullptr;
    if (!r.ok() && r.detail.empty()) r.detail = op_name(was);
    if (was == Op::Download) {
      if (dd) dd(r, r.ok() ? std::move(got) : std::vector<MissionItem>{});
    } else if (d) {
      d(r);
    }
  }

  void fail(MissionResult::Code code, std::string detail, uint8_t ack = 0) {
    MissionResult r;
    r.code = code;
    r.ack = ack;
    r.detail = std::string(op_name(op)) + ": " + detail;
    finish(std::move(r));
  }

  void on_request(uint16_t seq, uint8_t mission_type, SimTime now) {
    if (op != Op::Upload || mission_type != type) return;
    if (seq >= count) {
      send_ack(to_wire(mavlink::MavMissionResult::OperationCancelled));
      fail(MissionResult::Code::ProtocolError,
           "vehicle requested item " + std::to_string(seq) + " of " + std::to_string(count));
      return;
    }
    // answer exactly what was asked, even a repeat or an out-of-order seq: the vehicle knows what it is missing
    send_item(seq);
    if (static_cast<int>(seq) > highest_sent) highest_sent = seq;
    retries = 0;
    touch(now);
  }

  void on_ack(const mavlink::MissionAck& a) {
    if (op == Op::None || op == Op::SetCurrent || a.mission_type != type) return;
    if (a.type != to_wire(mavlink::MavMissionResult::Accepted)) {
      fail(MissionResult::Code::Rejected,
           "vehicle answered " + std::string(mavlink::to_string(static_cast<mavlink::MavMissionResult>(a.type))),
           a.type);
      return;
    }
    if (op == Op::Upload) {
      if (count == 0 || highest_sent == count - 1) finish(MissionResult{});
      else
        fail(MissionResult::Code::ProtocolError, "vehicle accepted after " + std::to_string(highest_sent + 1) + " of " +
                                                     std::to_string(count) + " items");
    } else if (op == Op::Clear) {
      finish(MissionResult{});
    }
    // during a download an ACCEPTED ack from the vehicle is meaningless; the download goes on
  }

  void on_count(const mavlink::MissionCount& c, SimTime now) {
    if (op != Op::Download || c.mission_type != type || count_known) return;
    count_known = true;
    count = c.count;
    items.clear();
    retries = 0;
    if (count == 0) {
      send_ack(to_wire(mavlink::MavMissionResult::Accepted));
      finish(MissionResult{});
      return;
    }
    send_request(0);
    touch(now);
  }

  void on_item(MissionItem it, SimTime now) {
    if (op != Op::Download || !count_known || it.mission_type != type) return;
    if (it.seq != next) return;  // a duplicate answer to one of our retries
    items.push_back(it);
    ++next;
    retries = 0;
    if (next == count) {
      send_ack(to_wire(mavlink::MavMissionResult::Accepted));
      finish(MissionResult{});
      return;
    }
    send_request(next);
    touch(now);
  }

  void on_current_msg(const mavlink::MissionCurrent& c) {
    total = c.total;
    state = c.mission_state;
    const bool changed = !current || *current != c.seq;
    current = c.seq;
    if (op == Op::SetCurrent && c.seq == target_seq) finish(MissionResult{});
    if (changed && current_cb) current_cb(c.seq);
  }

  void on_timeout(SimTime now) {
    if (++retries > options.max_retries) {
      if (op == Op::Upload || op == Op::Download) send_ack(to_wire(mavlink::MavMissionResult::OperationCancelled));
      std::string what;
      switch (op) {
        case Op::Upload:
          what = highest_sent < 0 ? "no MISSION_REQUEST for MISSION_COUNT"
                                  : "no request after item " + std::to_string(highest_sent);
          break;
        case Op::Download:
          what = count_known ? "no MISSION_ITEM_INT " + std::to_string(next) : "no MISSION_COUNT";
          break;
        case Op::Clear: what = "no MISSION_ACK"; break;
        case Op::SetCurrent: what = "MISSION_CURRENT never reported " + std::to_string(target_seq); break;
        case Op::None: break;
      }
      fail(MissionResult::Code::Timeout, what + " after " + std::to_string(options.max_retries + 1) + " attempts");
      return;
    }
    switch (op) {
      case Op::Upload:
        // before the first request the COUNT may have been lost; afterwards the vehicle re-requests
        if (highest_sent < 0) send_count();
        break;
      case Op::Download:
        if (count_known) send_request(next);
        else send_request_list();
        break;
      case Op::Clear: send_clear(); break;
      case Op::SetCurrent: send_set_current(); break;
      case Op::None: break;
    }
    touch(now);
  }

  bool start_or_busy(Op o, uint8_t mission_type, const ResultCallback& d, const DownloadCallback& dd) {
    if (op == Op::None) {
      begin(o, mission_type);
      return true;
    }
    MissionResult r;
    r.code = MissionResult::Code::Busy;
    r.detail = std::string(op_name(op)) + " in progress";
    if (dd) dd(r, {});
    else if (d) d(r);
    return false;
  }
};

// Recomputes busy_ when a public call that may start or end an operation returns, also by an exception. Callbacks
// it runs may call in again; each nested call recomputes on its way out and the outermost one has the last word.
struct MissionClient::BusyUpdate {
  MissionClient& client;
  ~BusyUpdate() { client.busy_ = client.impl_->op != Op::None; }
};

MissionClient::MissionClient(MavlinkTransport& transport, Options options, Clock clock)
    : impl_(std::make_unique<Impl>(transport, options, std::move(clock))) {}
MissionClient::~MissionClient() = default;

void MissionClient::on_frame(const mavlink::Frame& f) {
  const BusyUpdate update{*this};
  Impl& m = *impl_;
  if (f.sysid != m.options.target_sysid || f.compid != m.options.target_compid) return;
  const SimTime now = m.clock();
  switch (f.msgid) {
    case mavlink::MissionRequest::kId: {
      const auto r = mavlink::decode<mavlink::MissionRequest>(f);
      if (m.addressed_to_us(r->target_system, r->target_component)) m.on_request(r->seq, r->mission_type, now);
      break;
    }
    case mavlink::MissionRequestInt::kId: {
      const auto r = mavlink::decode<mavlink::MissionRequestInt>(f);
      if (m.addressed_to_us(r->target_system, r->target_component)) m.on_request(r->seq, r->mission_type, now);
      break;
    }
    case mavlink::MissionAck::kId: {
      const auto a = mavlink::decode<mavlink::MissionAck>(f);
      if (m.addressed_to_us(a->target_system, a->target_component)) m.on_ack(*a);
      break;
    }
    case mavlink::MissionCount::kId: {
      const auto c = mavlink::decode<mavlink::MissionCount>(f);
      if (m.addressed_to_us(c->target_system, c->target_component)) m.on_count(*c, now);
      break;
    }
    case mavlink::MissionItemInt::kId: {
      const auto i = mavlink::decode<mavlink::MissionItemInt>(f);
      if (m.addressed_to_us(i->target_system, i->target_component)) m.on_item(mission::from_wire(*i), now);
      break;
    }
    case mavlink::MissionItem::kId: {
      const auto i = mavlink::decode<mavlink::MissionItem>(f);
      if (m.addressed_to_us(i->target_system, i->target_component)) m.on_item(mission::from_wire(*i), now);
      break;
    }
    case mavlink::MissionCurrent::kId:
      m.on_current_msg(*mavlink::decode<mavlink::MissionCurrent>(f));
      break;
    case mavlink::MissionItemReached::kId: {
      const uint16_t seq = mavlink::decode<mavlink::MissionItemReached>(f)->seq;
      m.reached = seq;
      if (m.reached_cb) m.reached_cb(seq);
      break;
    }
    default:
      break;
  }
}

void MissionClient::poll_busy() {
  const BusyUpdate update{*this};
  Impl& m = *impl_;
  const SimTime now = m.clock();
  if (now >= m.deadline) m.on_timeout(now);
}

void MissionClient::upload(const mission::MissionPlan& plan, ResultCallback done) {
  upload_items(plan.items, mavlink::to_wire(mavlink::MavMissionType::Mission), std::move(done));
}

void MissionClient::upload_items(std::vector<MissionItem> items, uint8_t mission_type, ResultCallback done) {
  const BusyUpdate update{*this};
  Impl& m = *impl_;
  if (!m.start_or_busy(Op::Upload, mission_type, done, nullptr)) return;
  if (items.size() > 65535) {
    m.done = std::move(done);
    m.fail(MissionResult::Code::ProtocolError, "too many items (" + std::to_string(items.size()) + ")");
    return;
  }
  mission::renumber(items, mission_type);
  m.items = std::move(items);
  m.count = static_cast<uint16_t>(m.items.size());
  m.done = std::move(done);
  m.send_count();
}

void MissionClient::download(DownloadCallback done, uint8_t mission_type) {
  const BusyUpdate update{*this};
  Impl& m = *impl_;
  if (!m.start_or_busy(Op::Download, mission_type, nullptr, done)) return;
  m.download_done = std::move(done);
  m.items.clear();
  m.send_request_list();
}

void MissionClient::clear(ResultCallback done, uint8_t mission_type) {
  const BusyUpdate update{*this};
  Impl& m = *impl_;
  if (!m.start_or_busy(Op::Clear, mission_type, done, nullptr)) return;
  m.done = std::move(done);
  m.send_clear();
}

void MissionClient::set_current(uint16_t seq, ResultCallback done) {
  const BusyUpdate update{*this};
  Impl& m = *impl_;
  if (!m.start_or_busy(Op::SetCurrent, mavlink::to_wire(mavlink::MavMissionType::Mission), done, nullptr)) return;
  m.done = std::move(done);
  m.target_seq = seq;
  m.send_set_current();
}

void MissionClient::cancel() {
  const BusyUpdate update{*this};
  Impl& m = *impl_;
  if (m.op == Op::None) return;
  if (m.op == Op::Upload || m.op == Op::Download) m.send_ack(to_wire(mavlink::MavMissionResult::OperationCancelled));
  m.fail(MissionResult::Code::Cancelled, "cancelled by the agent");
}

bool MissionClient::busy() const { return impl_->op != Op::None; }
void MissionClient::on_current(SeqCallback cb) { impl_->current_cb = std::move(cb); }
void MissionClient::on_item_reached(SeqCallback cb) { impl_->reached_cb = std::move(cb); }
std::optional<uint16_t> MissionClient::current_seq() const { return impl_->current; }
uint16_t MissionClient::total() const { return impl_->total; }
uint8_t MissionClient::mission_state() const { return impl_->state; }
std::optional<uint16_t> MissionClient::last_reached() const { return impl_->reached; }

}  // namespace skyweave::agent
