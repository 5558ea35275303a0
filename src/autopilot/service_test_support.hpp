#pragma once
// Test harness for per-link service behaviour: an extra ground-station link on a Gcs's Copter (a second client,
// as a GCS beside the agent), read after each Gcs::step() with drain().
#include <vector>

#include "copter_test_support.hpp"

namespace skyweave::autopilot::testing {

struct ExtraLink {
  Copter& copter;
  Copter::ChannelId ch;
  mavlink::Sender tx;
  mavlink::Parser rx;
  std::vector<mavlink::Frame> frames;

  ExtraLink(Copter& c, uint8_t sysid, uint8_t compid) : copter(c), ch(c.open_channel()), tx(sysid, compid) {}
  template <class M>
  void send(const M& m) {
    mavlink::FrameBuffer fb;
    tx.send(m, fb);
    copter.receive(ch, fb.bytes());
  }
  /// Collects what the Copter sent on this link since the last drain().
  void drain() {
    mavlink::FrameBuffer& ob = copter.outbox(ch);
    rx.feed(ob.bytes(), [&](const mavlink::Frame& f) { frames.push_back(f); });
    ob.clear();
  }
  template <class M>
  std::vector<M> received() const {
    std::vector<M> out;
    for (const auto& f : frames) {
      if (auto m = mavlink::decode<M>(f)) out.push_back(*m);
    }
    return out;
  }
};

/// Runs `g` for `seconds`, draining `link` after every step.
inline void run_with(Gcs& g, ExtraLink& link, double seconds) {
  const int n = static_cast<int>(std::lround(seconds / g.copter.loop_period().seconds()));
  for (int i = 0; i < n; ++i) {
    g.step();
    link.drain();
  }
}

/// Messages of id `msgid` among `ids`.
inline long count_of(const std::vector<uint32_t>& ids, uint32_t msgid) {
  return static_cast<long>(std::count(ids.begin(), ids.end(), msgid));
}

}  // namespace skyweave::autopilot::testing
