// libFuzzer target: the NCU's datagram framing (docs/ncu-protocol.md), which every packet arriving from a real
// network goes through (skyweave agent, bridged MAVs, external agents). Malformed input yields a reason, never an
// exception; a datagram that decodes encodes back to the very same bytes.
#include <cstdint>
#include <cstdlib>
#include <variant>

#include "skyweave/io/ncu_wire.hpp"

using namespace skyweave;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto decoded = io::decode_ncu({data, size});
  if (const auto* d = std::get_if<io::NcuDatagram>(&decoded)) {
    const auto again = io::encode_ncu(d->header, d->payload);
    if (again.size() != size || !std::equal(again.begin(), again.end(), data)) std::abort();
  } else if (std::get<std::string>(decoded).empty()) {
    std::abort();  // a refusal must say why
  }
  return 0;
}
