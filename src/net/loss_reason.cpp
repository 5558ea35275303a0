// Names of LossReason as they appear in packets.csv and summary.json; never rename one (analysis scripts key on them).
#include "skyweave/core/assert.hpp"
#include "skyweave/net/network_model.hpp"

namespace skyweave::net {

const char* to_string(LossReason reason) {
  switch (reason) {
    case LossReason::None: return "";
    case LossReason::Unknown: return "unknown";
    case LossReason::NotReceived: return "not_received";
    case LossReason::OutOfRange: return "out_of_range";
    case LossReason::RandomLoss: return "random_loss";
    case LossReason::RetryLimit: return "retry_limit";
    case LossReason::NoRoute: return "no_route";
    case LossReason::TtlExpired: return "ttl_expired";
    case LossReason::QueueOverflow: return "queue_overflow";
    case LossReason::QueueTimeout: return "queue_timeout";
    case LossReason::ArpFailed: return "arp_failed";
    case LossReason::ChannelBusy: return "channel_busy";
    case LossReason::FrameTooLong: return "frame_too_long";
    case LossReason::NoSuchNode: return "no_such_node";
    case LossReason::InFlight: return "in_flight";
    case LossReason::TotalLoss: return "total_loss";
    case LossReason::Partition: return "partition";
  }
  SKYWEAVE_ASSERT(false, "unnamed LossReason");
  return "";
}

}  // namespace skyweave::net
