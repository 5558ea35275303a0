// Reads a tlog the way MAVProxy / pymavlink do (8-byte big-endian µs timestamp, then one frame) and says what is in
// it, for the `skyweave agent` script tests: records, bytes that were not records, frames from the flight
// controller (component 1) and from the agent (component 191, MAV_COMP_ID_ONBOARD_COMPUTER), the first and last
// timestamps, and whether time ever went backwards. Usage: skyweave_test_tlog_check FILE
#include <cstdio>

#include "skyweave/core/settings.hpp"
#include "skyweave/mavlink/parser.hpp"
#include "skyweave/mavlink/tlog.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s FILE\n", argv[0]);
    return 2;
  }
  try {
    skyweave::mavlink::TlogReader reader(argv[1]);
    unsigned long long records = 0, from_fc = 0, from_agent = 0, invalid = 0, backwards = 0, first = 0, last = 0;
    while (auto r = reader.next()) {
      if (records == 0) first = r->unix_us;
      if (records > 0 && r->unix_us < last) ++backwards;
      last = r->unix_us;
      ++records;
      const auto frame = skyweave::mavlink::parse_frame(r->frame);
      if (!frame) {
        ++invalid;
      } else if (frame->compid == 191) {
        ++from_agent;
      } else {
        ++from_fc;
      }
    }
    std::printf("records %llu skipped %llu invalid %llu from_fc %llu from_agent %llu first_us %llu last_us %llu "
                "backwards %llu\n",
                records, static_cast<unsigned long long>(reader.bytes_skipped()), invalid, from_fc, from_agent, first,
                last, backwards);
    return 0;
  } catch (const skyweave::ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
