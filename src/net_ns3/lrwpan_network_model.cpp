// Ns3LrWpanModel: skyweave's NetworkModel on ns-3.37's IEEE 802.15.4 model (lr-wpan), in lock-step.
// - Scene: one node per MAV, LrWpanNetDevice on one SingleModelSpectrumChannel (the chosen loss model +
//   ConstantSpeed delay), 2.4 GHz O-QPSK 250 kb/s on `channel`, PAN 0, short address = MAV id,
//   ConstantPosition mobility moved by every update_node (installed before the devices, which take the
//   node's mobility when they are configured).
// - Packets ride directly in MAC data frames (MCPS-DATA.request, no IP: the usual set-up for 802.15.4 mesh
//   research without 6LoWPAN): unicast with ACK request (ns-3's macMaxFrameRetries = 3, i.e. 4 attempts),
//   broadcast to 0xffff without. The MSDU is skyweave's wire header + the application bytes, so at most
//   116 - 22 = 94 application bytes fit one frame (127-byte PSDU - 11 bytes of MAC header and FCS).
// - Loss reasons from MCPS-DATA.confirm: NO_ACK = retry_limit, CHANNEL_ACCESS_FAILURE = channel_busy,
//   TRANSACTION_OVERFLOW = queue_overflow, TRANSACTION_EXPIRED = queue_timeout, FRAME_TOO_LONG.
// - RSS is the channel's loss model evaluated between the two nodes (deterministic for every loss model we
//   offer, and exactly what the PHY receives); SNR/SINR is PhyRxEnd's.
#include <ns3/constant-position-mobility-model.h>
#include <ns3/lr-wpan-mac-header.h>
#include <ns3/lr-wpan-mac.h>
#include <ns3/lr-wpan-net-device.h>
#include <ns3/lr-wpan-phy.h>
#include <ns3/lr-wpan-helper.h>
#include <ns3/lr-wpan-spectrum-value-helper.h>
#include <ns3/mac16-address.h>
#include <ns3/mobility-helper.h>
#include <ns3/node-container.h>
#include <ns3/packet.h>
#include <ns3/propagation-delay-model.h>
#include <ns3/propagation-loss-model.h>
#include <ns3/simulator.h>
#include <ns3/single-model-spectrum-channel.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "lrwpan_network_model.hpp"
#include "ns3_model_base.hpp"
#include "packet_ledger.hpp"
#include "skyweave/core/assert.hpp"
#include "wire_header.hpp"

namespace skyweave::net_ns3 {
namespace {

using net::Delivery;
using net::LossReason;
using net::NetworkModel;
using net::NodeState;
using net::Packet;
using net::PacketRecord;
using net::TrafficCounters;

constexpr uint16_t kPanId = 0;
constexpr size_t kMaxMsduBytes = 127 - 11;  // PSDU limit minus FC, seq, dst PAN, dst and src short address, FCS

ns3::Mac16Address short_address(MavId id) {
  const uint8_t bytes[2] = {static_cast<uint8_t>(id >> 8), static_cast<uint8_t>(id & 0xff)};
  ns3::Mac16Address a;
  a.CopyFrom(bytes);
  return a;
}

LossReason confirm_loss(ns3::LrWpanMcpsDataConfirmStatus status) {
  switch (status) {
    case ns3::IEEE_802_15_4_NO_ACK: return LossReason::RetryLimit;
    case ns3::IEEE_802_15_4_CHANNEL_ACCESS_FAILURE: return LossReason::ChannelBusy;
    case ns3::IEEE_802_15_4_TRANSACTION_OVERFLOW: return LossReason::QueueOverflow;
    case ns3::IEEE_802_15_4_TRANSACTION_EXPIRED: return LossReason::QueueTimeout;
    case ns3::IEEE_802_15_4_FRAME_TOO_LONG: return LossReason::FrameTooLong;
    default: return LossReason::Unknown;
  }
}

class Ns3LrWpanModel final : public Ns3ModelBase {
 public:
  using Ns3ModelBase::Ns3ModelBase;

  ~Ns3LrWpanModel() override { ns3::Simulator::Destroy(); }  // trace sinks point at this object

  void submit(const Packet& packet) override {
    ensure_built();
    const size_t src = book_.index(packet.src);
    ledger_.open(packet, book_.receivers(packet));
    const bool broadcast = packet.dst == kBroadcastId;
    if (!broadcast && (!book_.has(packet.dst) || packet.dst == packet.src)) return;  // recorded by the ledger
    if (kWireHeaderBytes + packet.size_bytes() > kMaxMsduBytes) {
      ledger_.note_loss(packet.id, packet.src, LossReason::FrameTooLong);
      return;
    }
    ns3::Ptr<ns3::Packet> p = wire_packet(packet);  // the MSDU

    ns3::McpsDataRequestParams params;
    params.m_srcAddrMode = ns3::SHORT_ADDR;
    params.m_dstAddrMode = ns3::SHORT_ADDR;
    params.m_dstPanId = kPanId;
    params.m_dstAddr = broadcast ? ns3::Mac16Address("ff:ff") : short_address(packet.dst);
    params.m_msduHandle = static_cast<uint8_t>(packet.id & 0xff);
    params.m_txOptions = broadcast ? ns3::TX_OPTION_NONE : ns3::TX_OPTION_ACK;

    ns3::Ptr<ns3::LrWpanMac> mac = devices_[src]->GetMac();
    const uint64_t id = packet.id;
    ns3::Simulator::ScheduleWithContext(nodes_.Get(static_cast<uint32_t>(src))->GetId(), ns3::NanoSeconds(send_delay_ns(packet)),
                                        [this, src, mac, params, p, id]() {
                                          // confirms come back per handle in request order
                                          awaiting_confirm_[src][params.m_msduHandle].push_back(id);
                                          mac->McpsDataRequest(params, p);
                                        });
  }

 private:
  struct LastRx {
    int64_t at_ns = -1;
    double sinr = NAN;  // linear
  };

  // 802.15.4 reserves short addresses 0xfffe (none assigned) and 0xffff (broadcast)
  void add_checked_node(MavId id) override {
    if (id >= 0xFFFE)
      throw ConfigError("network: radio 802.15.4 uses the MAV id as short address: MAV id " + std::to_string(id) +
                        " is reserved (ids up to 65533)");
  }

  void build() override {
    const uint32_t n = static_cast<uint32_t>(book_.size());
    nodes_.Create(n);
    ns3::MobilityHelper mobility;
    mobility.SetMobilityModel("ns3::ConstantPositionMobilityModel");
    mobility.Install(nodes_);

    loss_ = make_loss_model();
    auto channel = ns3::CreateObject<ns3::SingleModelSpectrumChannel>();
    channel->AddPropagationLossModel(loss_);
    channel->SetPropagationDelayModel(ns3::CreateObject<ns3::ConstantSpeedPropagationDelayModel>());
    // kept for the model's lifetime: LrWpanHelper's destructor disposes of the channel (and its receivers)
    helper_ = std::make_unique<ns3::LrWpanHelper>();
    helper_->SetChannel(channel);
    ns3::NetDeviceContainer devices = helper_->Install(nodes_);
    helper_->AssignStreams(devices, 0);  // CSMA/CA backoffs and the error model: explicit streams

    ns3::LrWpanSpectrumValueHelper psd;
    last_rx_.assign(n, {});
    awaiting_confirm_.assign(n, {});
    for (uint32_t i = 0; i < n; ++i) {
      auto dev = ns3::DynamicCast<ns3::LrWpanNetDevice>(devices.Get(i));
      devices_.push_back(dev);
      mobility_.push_back(nodes_.Get(i)->GetObject<ns3::MobilityModel>());
      configure_device(i, dev, psd);
    }
    if (cfg_.pcap) helper_->EnablePcap(cfg_.pcap_dir + "/ns3", devices, false);
  }

  ns3::Ptr<ns3::PropagationLossModel> make_loss_model() const {
    switch (cfg_.propagation) {
      case Ns3Propagation::Friis: return ns3::CreateObject<ns3::FriisPropagationLossModel>();
      case Ns3Propagation::Fixed: return ns3::CreateObject<ns3::FixedRssLossModel>();
      case Ns3Propagation::LogDistance: break;
    }
    return ns3::CreateObject<ns3::LogDistancePropagationLossModel>();
  }

  void configure_device(uint32_t i, ns3::Ptr<ns3::LrWpanNetDevice> dev, ns3::LrWpanSpectrumValueHelper& psd) {
    ns3::Ptr<ns3::LrWpanPhy> phy = dev->GetPhy();
    phy->SetMobility(mobility_[i]);
    ns3::LrWpanPhyPibAttributes pib;
    pib.phyCurrentChannel = static_cast<uint8_t>(cfg_.lrwpan_channel);
    phy->PlmeSetAttributeRequest(ns3::phyCurrentChannel, &pib);  // then the PSDs of that channel
    phy->SetTxPowerSpectralDensity(psd.CreateTxPowerSpectralDensity(cfg_.lrwpan_tx_power_dbm, cfg_.lrwpan_channel));
    phy->SetNoisePowerSpectralDensity(psd.CreateNoisePowerSpectralDensity(cfg_.lrwpan_channel));

    ns3::Ptr<ns3::LrWpanMac> mac = dev->GetMac();
    mac->SetPanId(kPanId);
    mac->SetShortAddress(short_address(book_.id(i)));
    mac->SetMcpsDataIndicationCallback(ns3::McpsDataIndicationCallback(
        [this, i](ns3::McpsDataIndicationParams params, ns3::Ptr<ns3::Packet> p) { on_indication(i, params, p); }));
    mac->SetMcpsDataConfirmCallback(
        ns3::McpsDataConfirmCallback([this, i](ns3::McpsDataConfirmParams params) { on_confirm(i, params); }));
    phy->TraceConnectWithoutContext("PhyRxEnd", ns3::Callback<void, ns3::Ptr<const ns3::Packet>, double>(
                                                    [this, i](ns3::Ptr<const ns3::Packet>, double sinr) {
                                                      last_rx_[i] = {ns3::Simulator::Now().GetNanoSeconds(), sinr};
                                                    }));
    phy->TraceConnectWithoutContext("PhyTxBegin", ns3::Callback<void, ns3::Ptr<const ns3::Packet>>(
                                                      [this, i](ns3::Ptr<const ns3::Packet> psdu) { count_tx(i, psdu); }));
  }

  // Data frames only (ACKs are MAC-generated); every frame carries skyweave data: there is no routing.
  void count_tx(uint32_t i, ns3::Ptr<const ns3::Packet> psdu) {
    ns3::LrWpanMacHeader header;
    if (psdu->GetSize() <= 5 || psdu->PeekHeader(header) == 0 || !header.IsData()) return;
    counters_[i].data_tx_bytes += psdu->GetSize();
    ++counters_[i].data_tx_packets;
  }

  void on_indication(uint32_t i, const ns3::McpsDataIndicationParams&, ns3::Ptr<ns3::Packet> p) {
    if (p->GetSize() < kWireHeaderBytes) return;
    uint8_t head[kWireHeaderBytes];
    p->CopyData(head, kWireHeaderBytes);
    const auto h = decode_wire_header(head, kWireHeaderBytes);
    if (!h || !book_.has(h->src)) return;
    const SimTime at = Ns3Session::now();
    ArrivalInfo info;
    const size_t src = book_.index(h->src);
    // what the PHY received: the channel's (deterministic) loss between the two MAVs now
    info.rss_dbm = loss_->CalcRxPower(cfg_.lrwpan_tx_power_dbm, mobility_[src], mobility_[i]);
    if (last_rx_[i].at_ns == at.count_ns() && last_rx_[i].sinr > 0) info.snr_db = 10.0 * std::log10(last_rx_[i].sinr);
    info.hops = 1;
    ledger_.arrive(h->packet_id, h->src, p->GetSize() - kWireHeaderBytes, book_.id(i), at, info);
  }

  void on_confirm(uint32_t i, const ns3::McpsDataConfirmParams& params) {
    auto& queue = awaiting_confirm_[i][params.m_msduHandle];
    if (queue.empty()) return;
    const uint64_t id = queue.front();
    queue.pop_front();
    if (params.m_status != ns3::IEEE_802_15_4_SUCCESS)
      ledger_.note_loss(id, book_.id(i), confirm_loss(params.m_status), book_.id(i));
  }

  std::unique_ptr<ns3::LrWpanHelper> helper_;
  ns3::NodeContainer nodes_;
  std::vector<ns3::Ptr<ns3::LrWpanNetDevice>> devices_;
  ns3::Ptr<ns3::PropagationLossModel> loss_;
  std::vector<LastRx> last_rx_;
  std::vector<std::map<uint8_t, std::deque<uint64_t>>> awaiting_confirm_;  // node -> MSDU handle -> packet ids
};

}  // namespace

std::unique_ptr<NetworkModel> make_lrwpan_network_model(Ns3Config cfg, const Settings& settings,
                                                        const RngStreams& streams) {
  return std::make_unique<Ns3LrWpanModel>(std::move(cfg), settings, streams);
}

}  // namespace skyweave::net_ns3
