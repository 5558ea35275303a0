// Non-template tail of encoding: header bytes, v2 zero truncation and the checksum.
#include "skyweave/mavlink/codec.hpp"

#include "skyweave/mavlink/crc.hpp"

namespace skyweave::mavlink::detail {

namespace {
void put_checksum(uint8_t* frame, size_t covered_end, uint8_t crc_extra) {
  // the checksum covers every byte after the magic up to the end of the payload, then CRC_EXTRA
  uint16_t crc = crc_accumulate(std::span<const uint8_t>(frame + 1, covered_end - 1), kCrcInit);
  crc = crc_accumulate(crc_extra, crc);
  frame[covered_end] = static_cast<uint8_t>(crc & 0xFF);
  frame[covered_end + 1] = static_cast<uint8_t>(crc >> 8);
}
}  // namespace

size_t finish_v2(uint8_t* frame, size_t full_len, const Header& h, uint32_t msgid, uint8_t crc_extra) {
  // drop trailing zero bytes, but always keep the first payload byte
  size_t len = full_len;
  while (len > 1 && frame[kHeaderLenV2 + len - 1] == 0) --len;
  frame[0] = kMagicV2;
  frame[1] = static_cast<uint8_t>(len);
  frame[2] = 0;  // incompat_flags: unsigned
  frame[3] = 0;  // compat_flags
  frame[4] = h.seq;
  frame[5] = h.sysid;
  frame[6] = h.compid;
  frame[7] = static_cast<uint8_t>(msgid & 0xFF);
  frame[8] = static_cast<uint8_t>((msgid >> 8) & 0xFF);
  frame[9] = static_cast<uint8_t>((msgid >> 16) & 0xFF);
  put_checksum(frame, kHeaderLenV2 + len, crc_extra);
  return kHeaderLenV2 + len + kChecksumLen;
}

size_t finish_v1(uint8_t* frame, size_t len, const Header& h, uint8_t msgid, uint8_t crc_extra) {
  frame[0] = kMagicV1;
  frame[1] = static_cast<uint8_t>(len);
  frame[2] = h.seq;
  frame[3] = h.sysid;
  frame[4] = h.compid;
  frame[5] = msgid;
  put_checksum(frame, kHeaderLenV1 + len, crc_extra);
  return kHeaderLenV1 + len + kChecksumLen;
}

}  // namespace skyweave::mavlink::detail
