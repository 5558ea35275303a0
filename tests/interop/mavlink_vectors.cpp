// skyweave_mavlink_vectors: test vectors for the node-mavlink interoperability test (roundtrip.test.mjs).
//
//   skyweave_mavlink_vectors write FRAMES_V2 FRAMES_V1 EXPECTED_JSON
//     For every message type skyweave defines, one v2 frame (FRAMES_V2) and, for ids <= 255, one v1 frame (FRAMES_V1)
//     carrying deterministic non-zero values in every field (extensions and every array element included), plus a
//     JSON file with the values, the frame headers and skyweave's layout of each message (wire offsets, lengths,
//     CRC_EXTRA), so the other implementation can be checked against all of it.
//   skyweave_mavlink_vectors decode FRAMES [CHUNK]
//     Parses a file of concatenated frames (as written by another implementation) with skyweave's streaming parser
//     and prints every decoded frame's header and field values, plus the parser's error counters, as JSON on stdout.
//     With CHUNK, the bytes are fed to the parser CHUNK bytes at a time (as a socket delivers them).
//   skyweave_mavlink_vectors sign KEY_HEX LINK_ID TIMESTAMP_10US FRAMES_SIGNED
//     The same messages and headers as `write`, signed (timestamp + index for message index).
//   skyweave_mavlink_vectors verify KEY_HEX LOCAL_TIMESTAMP_10US FRAMES
//     Parses FRAMES and prints, per frame, skyweave's SignatureVerifier result (one verifier for the whole file).
//
// 64-bit integers travel as decimal strings (JSON numbers lose precision past 2^53); char arrays as strings.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

#include "skyweave/mavlink/codec.hpp"
#include "skyweave/mavlink/messages.hpp"
#include "skyweave/mavlink/parser.hpp"
#include "skyweave/mavlink/signing.hpp"

namespace mav = skyweave::mavlink;
using nlohmann::json;

namespace {

// ---- deterministic non-zero values ----

// seed: distinct per (message, field, element) so a swapped field or element shows up as a wrong value.
uint64_t seed_of(uint32_t msgid, size_t field, size_t element) { return msgid * 1000ULL + field * 37ULL + element * 5ULL + 1ULL; }

template <class E>
E value_for(uint64_t s) {
  if constexpr (std::is_same_v<E, float>) {
    // dyadic rationals are exact in float, JSON and JS doubles; both signs, fractions and magnitudes up to ~600
    const int64_t k = static_cast<int64_t>((s * 37ULL) % 20000ULL) - 10000;
    const float v = static_cast<float>(k) / 16.0F + 0.0625F;
    return v;
  } else if constexpr (std::is_same_v<E, double>) {
    return static_cast<double>(static_cast<int64_t>((s * 37ULL) % 20000ULL) - 10000) / 16.0 + 0.0625;
  } else if constexpr (std::is_same_v<E, uint8_t>) {
    return static_cast<uint8_t>(1 + (s * 73ULL) % 254ULL);
  } else if constexpr (std::is_same_v<E, int8_t>) {
    const int v = static_cast<int>((s * 73ULL) % 254ULL) - 127;
    return static_cast<int8_t>(v == 0 ? -5 : v);
  } else if constexpr (std::is_same_v<E, uint16_t>) {
    return static_cast<uint16_t>(1 + (s * 7919ULL) % 65534ULL);
  } else if constexpr (std::is_same_v<E, int16_t>) {
    const int v = static_cast<int>((s * 7919ULL) % 65534ULL) - 32767;
    return static_cast<int16_t>(v == 0 ? -77 : v);
  } else if constexpr (std::is_same_v<E, uint32_t>) {
    const auto v = static_cast<uint32_t>(s * 2654435761ULL);
    return v == 0 ? 0x80000001U : v;
  } else if constexpr (std::is_same_v<E, int32_t>) {
    const auto v = static_cast<int32_t>(static_cast<uint32_t>(s * 2246822519ULL));
    return v == 0 ? -123456 : v;
  } else if constexpr (std::is_same_v<E, uint64_t>) {
    return s * 0x9E3779B97F4A7C15ULL;
  } else if constexpr (std::is_same_v<E, int64_t>) {
    return static_cast<int64_t>(s * 0xC2B2AE3D27D4EB4FULL);
  } else {
    static_assert(sizeof(E) == 0, "unhandled MAVLink element type");
  }
}

// Char arrays: printable text. Even ids fill the whole array (the not-NUL-terminated case), odd ids leave 3 NULs.
template <size_t N>
void fill_text(std::array<char, N>& a, uint32_t msgid, size_t field) {
  const size_t len = (msgid % 2 == 0) ? N : N - 3;
  for (size_t i = 0; i < N; ++i) {
    a[i] = i < len ? static_cast<char>('A' + (seed_of(msgid, field, i) % 26)) : '\0';
  }
}

template <class T>
void fill_member(T& v, uint32_t msgid, size_t field) {
  using Shape = mav::detail::WireShape<T>;
  using E = typename Shape::Element;
  if constexpr (Shape::count == 0) {
    v = value_for<E>(seed_of(msgid, field, 0));
  } else if constexpr (std::is_same_v<E, char>) {
    fill_text(v, msgid, field);
  } else {
    for (size_t i = 0; i < Shape::count; ++i) v[i] = value_for<E>(seed_of(msgid, field, i));
  }
}

template <mav::Message M>
M make_filled() {
  M msg{};
  constexpr auto fields = M::fields();
  [&]<size_t... I>(std::index_sequence<I...>) {
    (fill_member(msg.*(std::get<I>(fields).member), M::kId, I), ...);
  }(std::make_index_sequence<std::tuple_size_v<decltype(fields)>>{});
  return msg;
}

// ---- JSON ----

template <class E>
json element_json(E v) {
  if constexpr (std::is_same_v<E, uint64_t> || std::is_same_v<E, int64_t>) {
    return std::to_string(v);
  } else if constexpr (std::is_floating_point_v<E>) {
    return static_cast<double>(v);
  } else {
    return static_cast<int64_t>(v);
  }
}

template <class T>
json member_json(const T& v) {
  using Shape = mav::detail::WireShape<T>;
  using E = typename Shape::Element;
  if constexpr (Shape::count == 0) {
    return element_json(v);
  } else if constexpr (std::is_same_v<E, char>) {
    return mav::get_string(v);
  } else {
    json a = json::array();
    for (size_t i = 0; i < Shape::count; ++i) a.push_back(element_json(v[i]));
    return a;
  }
}

template <mav::Message M>
json values_json(const M& msg) {
  json j = json::object();
  constexpr auto fields = M::fields();
  std::apply([&](const auto&... f) { ((j[std::string(f.name)] = member_json(msg.*(f.member))), ...); }, fields);
  return j;
}

template <mav::Message M>
json schema_json() {
  using L = mav::detail::Layout<M>;
  json fields = json::array();
  for (size_t i = 0; i < L::kN; ++i) {
    const auto& m = L::kMeta[i];
    fields.push_back({{"name", std::string(m.name)},
                      {"type", std::string(m.type_name)},
                      {"count", m.count},
                      {"extension", m.is_extension},
                      {"offset", L::kOffsets[i]}});
  }
  return fields;
}

void write_bytes(std::ofstream& out, const std::vector<uint8_t>& bytes) {
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

std::string hex(const std::vector<uint8_t>& bytes) {
  std::string s;
  char b[4];
  for (uint8_t x : bytes) {
    std::snprintf(b, sizeof b, "%02x", x);
    s += b;
  }
  return s;
}

// The header `write` uses for the index-th message type.
mav::Header header_for(size_t index) {
  return mav::Header{static_cast<uint8_t>(1 + (index * 7) % 250), static_cast<uint8_t>(1 + (index * 13) % 200),
                     static_cast<uint8_t>(index * 3)};
}

int write_vectors(const std::string& v2_path, const std::string& v1_path, const std::string& json_path) {
  std::ofstream v2(v2_path, std::ios::binary);
  std::ofstream v1(v1_path, std::ios::binary);
  if (!v2 || !v1) {
    std::cerr << "skyweave_mavlink_vectors: cannot write " << v2_path << " / " << v1_path << "\n";
    return 1;
  }
  json messages = json::array();
  size_t index = 0;
  mav::for_each_message_type([&](auto type) {
    using M = typename decltype(type)::type;
    const M msg = make_filled<M>();
    // a different header per message, so header fields are checked too
    const mav::Header h = header_for(index);
    const std::vector<uint8_t> frame = mav::encode(msg, h);
    write_bytes(v2, frame);
    json j = {{"id", M::kId},
              {"name", M::kName},
              {"crc_extra", mav::MessageTraits<M>::kCrcExtra},
              {"base_len", mav::MessageTraits<M>::kBaseLen},
              {"full_len", mav::MessageTraits<M>::kFullLen},
              {"header", {{"sysid", h.sysid}, {"compid", h.compid}, {"seq", h.seq}}},
              {"fields", schema_json<M>()},
              {"values", values_json(msg)},
              {"v2_hex", hex(frame)}};
    if constexpr (M::kId <= 255) {
      std::array<uint8_t, mav::kMaxFrameBytes> buf{};
      const size_t n = mav::encode_v1(msg, h, std::span<uint8_t, mav::kMaxFrameBytes>(buf));
      const std::vector<uint8_t> f1(buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(n));
      write_bytes(v1, f1);
      j["v1_hex"] = hex(f1);
    }
    messages.push_back(std::move(j));
    ++index;
  });
  std::ofstream js(json_path);
  js << json{{"message_count", mav::kMessageCount}, {"messages", messages}}.dump(1) << "\n";
  return js ? 0 : 1;
}

int decode_file(const std::string& path, size_t chunk) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::cerr << "skyweave_mavlink_vectors: cannot read " << path << "\n";
    return 1;
  }
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  mav::Parser parser;
  json frames = json::array();
  const auto on_frame = [&](const mav::Frame& f) {
    json j = {{"id", f.msgid},   {"version", f.version}, {"len", f.len},  {"sysid", f.sysid},
              {"compid", f.compid}, {"seq", f.seq},       {"signed", f.is_signed}};
    const bool known = mav::visit(f, [&](const auto& msg) {
      j["name"] = std::decay_t<decltype(msg)>::kName;
      j["values"] = values_json(msg);
    });
    if (!known) j["name"] = nullptr;
    frames.push_back(std::move(j));
  };
  // chunk > 0 feeds the bytes in pieces of that size, as a socket would deliver them
  const size_t step = chunk == 0 ? std::max<size_t>(bytes.size(), 1) : chunk;
  for (size_t off = 0; off < bytes.size(); off += step) {
    parser.feed(std::span<const uint8_t>(bytes).subspan(off, std::min(step, bytes.size() - off)), on_frame);
  }
  const auto& s = parser.stats();
  std::cout << json{{"frames", frames},
                    {"stats",
                     {{"frames_ok", s.frames_ok},
                      {"crc_errors", s.crc_errors},
                      {"unknown_msgid", s.unknown_msgid},
                      {"bytes_dropped", s.bytes_dropped},
                      {"bad_incompat_flags", s.bad_incompat_flags},
                      {"buffered", parser.buffered()}}}}
                   .dump()
            << "\n";
  return 0;
}

bool parse_key(const std::string& hex_text, mav::SigningKey& key) {
  if (hex_text.size() != 64) return false;
  for (size_t i = 0; i < 32; ++i) {
    unsigned v = 0;
    if (std::sscanf(hex_text.c_str() + 2 * i, "%2x", &v) != 1) return false;
    key.secret[i] = static_cast<uint8_t>(v);
  }
  return true;
}

int sign_vectors(const mav::SigningKey& key, uint8_t link_id, uint64_t ts, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  size_t index = 0;
  mav::for_each_message_type([&](auto type) {
    using M = typename decltype(type)::type;
    std::array<uint8_t, mav::kMaxFrameBytes> buf{};
    const size_t n = mav::encode_signed(make_filled<M>(), header_for(index), key, link_id, ts + index,
                                        std::span<uint8_t, mav::kMaxFrameBytes>(buf));
    out.write(reinterpret_cast<const char*>(buf.data()), static_cast<std::streamsize>(n));
    ++index;
  });
  return out ? 0 : 1;
}

int verify_file(const mav::SigningKey& key, uint64_t local_ts, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return 1;
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  mav::Parser parser;
  mav::SignatureVerifier verifier(key);
  json results = json::array();
  parser.feed(std::span<const uint8_t>(bytes), [&](const mav::Frame& f) {
    results.push_back({{"id", f.msgid}, {"result", std::string(mav::to_string(verifier.verify(f, local_ts)))}});
  });
  std::cout << json{{"results", results}, {"crc_errors", parser.stats().crc_errors}}.dump() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() == 4 && args[0] == "write") return write_vectors(args[1], args[2], args[3]);
  if (args.size() == 2 && args[0] == "decode") return decode_file(args[1], 0);
  if (args.size() == 3 && args[0] == "decode") return decode_file(args[1], std::stoul(args[2]));
  mav::SigningKey key;
  if (args.size() == 5 && args[0] == "sign" && parse_key(args[1], key)) {
    return sign_vectors(key, static_cast<uint8_t>(std::stoul(args[2])), std::stoull(args[3]), args[4]);
  }
  if (args.size() == 4 && args[0] == "verify" && parse_key(args[1], key)) return verify_file(key, std::stoull(args[2]), args[3]);
  std::cerr << "usage: skyweave_mavlink_vectors write FRAMES_V2 FRAMES_V1 EXPECTED_JSON\n"
               "       skyweave_mavlink_vectors decode FRAMES [CHUNK]\n"
               "       skyweave_mavlink_vectors sign KEY_HEX LINK_ID TIMESTAMP_10US FRAMES_SIGNED\n"
               "       skyweave_mavlink_vectors verify KEY_HEX LOCAL_TIMESTAMP_10US FRAMES\n";
  return 2;
}
