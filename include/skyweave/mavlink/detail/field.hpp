#pragma once
// Field descriptors for the message table (messages.hpp) and the compile-time layout computed from them:
// wire offsets (base fields stably sorted by element size 8/4/2/1, extensions after in XML order), base/full
// payload lengths and CRC_EXTRA. Generic little-endian put/get used by the codec. Internal: use codec.hpp.
#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>

#include "skyweave/mavlink/crc.hpp"

namespace skyweave::mavlink::detail {

/// Scalar MAVLink wire types and their XML spelling (hashed into CRC_EXTRA).
template <class T> struct ScalarName;
template <> struct ScalarName<uint8_t> { static constexpr std::string_view value = "uint8_t"; };
template <> struct ScalarName<int8_t> { static constexpr std::string_view value = "int8_t"; };
template <> struct ScalarName<char> { static constexpr std::string_view value = "char"; };
template <> struct ScalarName<uint16_t> { static constexpr std::string_view value = "uint16_t"; };
template <> struct ScalarName<int16_t> { static constexpr std::string_view value = "int16_t"; };
template <> struct ScalarName<uint32_t> { static constexpr std::string_view value = "uint32_t"; };
template <> struct ScalarName<int32_t> { static constexpr std::string_view value = "int32_t"; };
template <> struct ScalarName<uint64_t> { static constexpr std::string_view value = "uint64_t"; };
template <> struct ScalarName<int64_t> { static constexpr std::string_view value = "int64_t"; };
template <> struct ScalarName<float> { static constexpr std::string_view value = "float"; };
template <> struct ScalarName<double> { static constexpr std::string_view value = "double"; };

/// Element type and count of a member: scalars have count 0, std::array<E, N> has count N.
template <class T> struct WireShape {
  using Element = T;
  static constexpr size_t count = 0;
};
template <class E, size_t N> struct WireShape<std::array<E, N>> {
  using Element = E;
  static constexpr size_t count = N;
};

/// One entry of a message's field table: MAVLink name, member pointer, extension marker.
template <class M, class T>
struct Field {
  std::string_view name;
  T M::*member;
  bool is_extension;
  using Type = T;
  using Element = typename WireShape<T>::Element;
  static constexpr size_t kCount = WireShape<T>::count;
  static constexpr size_t kElementSize = sizeof(Element);
  static constexpr size_t kWireSize = kElementSize * (kCount == 0 ? 1 : kCount);
  static constexpr std::string_view kTypeName = ScalarName<Element>::value;
};

template <class M, class T>
constexpr Field<M, T> base_field(std::string_view name, T M::*member) { return {name, member, false}; }
template <class M, class T>
constexpr Field<M, T> ext_field(std::string_view name, T M::*member) { return {name, member, true}; }

/// Type-erased description of one field, for constexpr layout and CRC_EXTRA computation.
struct FieldMeta {
  std::string_view name;
  std::string_view type_name;
  size_t element_size = 0;
  size_t count = 0;  // 0 = scalar
  size_t wire_size = 0;
  bool is_extension = false;
};

template <class FieldT>
constexpr FieldMeta meta_of(const FieldT& f) {
  return {f.name, FieldT::kTypeName, FieldT::kElementSize, FieldT::kCount, FieldT::kWireSize, f.is_extension};
}

/// Field indices (XML order) in wire order: base fields by element size 8,4,2,1 (stable), then extensions.
template <size_t N>
constexpr std::array<size_t, N> wire_order(const std::array<FieldMeta, N>& meta) {
  std::array<size_t, N> order{};
  size_t k = 0;
  for (size_t size : {size_t{8}, size_t{4}, size_t{2}, size_t{1}}) {
    for (size_t i = 0; i < N; ++i) {
      if (!meta[i].is_extension && meta[i].element_size == size) order[k++] = i;
    }
  }
  for (size_t i = 0; i < N; ++i) {
    if (meta[i].is_extension) order[k++] = i;
  }
  return order;
}

/// Layout of message M computed from M::fields(). Everything here is a compile-time constant.
template <class M>
struct Layout {
  static constexpr auto kFields = M::fields();
  static constexpr size_t kN = std::tuple_size_v<decltype(kFields)>;
  static constexpr std::array<FieldMeta, kN> kMeta =
      std::apply([](const auto&... f) { return std::array<FieldMeta, kN>{meta_of(f)...}; }, kFields);
  static constexpr std::array<size_t, kN> kWireOrder = wire_order(kMeta);

  static constexpr std::array<size_t, kN> offsets() {
    std::array<size_t, kN> off{};
    size_t pos = 0;
    for (size_t i : kWireOrder) {
      off[i] = pos;
      pos += kMeta[i].wire_size;
    }
    return off;
  }
  static constexpr std::array<size_t, kN> kOffsets = offsets();

  static constexpr size_t length(bool with_extensions) {
    size_t n = 0;
    for (const FieldMeta& m : kMeta) {
      if (with_extensions || !m.is_extension) n += m.wire_size;
    }
    return n;
  }
  static constexpr size_t kBaseLen = length(false);
  static constexpr size_t kFullLen = length(true);

  /// CRC over "NAME " then, per base field in wire order, "type name " plus one length byte for arrays; folded to 8 bits.
  static constexpr uint8_t crc_extra() {
    uint16_t crc = crc_accumulate(std::string_view(M::kName), kCrcInit);
    crc = crc_accumulate(uint8_t{' '}, crc);
    for (size_t i : kWireOrder) {
      const FieldMeta& m = kMeta[i];
      if (m.is_extension) continue;
      crc = crc_accumulate(m.type_name, crc);
      crc = crc_accumulate(uint8_t{' '}, crc);
      crc = crc_accumulate(m.name, crc);
      crc = crc_accumulate(uint8_t{' '}, crc);
      if (m.count != 0) crc = crc_accumulate(static_cast<uint8_t>(m.count), crc);
    }
    return static_cast<uint8_t>((crc & 0xFF) ^ (crc >> 8));
  }
  static constexpr uint8_t kCrcExtra = crc_extra();

  static_assert(kFullLen >= 1 && kFullLen <= 255, "MAVLink payload must be 1..255 bytes");
};

// ---- little-endian scalar/array put and get ----

template <class T>
inline void put_le(uint8_t* p, const T& v) {
  if constexpr (WireShape<T>::count != 0) {
    using E = typename WireShape<T>::Element;
    for (size_t i = 0; i < WireShape<T>::count; ++i) put_le<E>(p + i * sizeof(E), v[i]);
  } else if constexpr (std::is_same_v<T, float>) {
    put_le<uint32_t>(p, std::bit_cast<uint32_t>(v));
  } else if constexpr (std::is_same_v<T, double>) {
    put_le<uint64_t>(p, std::bit_cast<uint64_t>(v));
  } else {
    using U = std::make_unsigned_t<T>;
    const U u = static_cast<U>(v);
    for (size_t i = 0; i < sizeof(T); ++i) p[i] = static_cast<uint8_t>(u >> (8 * i));
  }
}

template <class T>
inline void get_le(const uint8_t* p, T& v) {
  if constexpr (WireShape<T>::count != 0) {
    using E = typename WireShape<T>::Element;
    for (size_t i = 0; i < WireShape<T>::count; ++i) get_le<E>(p + i * sizeof(E), v[i]);
  } else if constexpr (std::is_same_v<T, float>) {
    uint32_t u = 0;
    get_le<uint32_t>(p, u);
    v = std::bit_cast<float>(u);
  } else if constexpr (std::is_same_v<T, double>) {
    uint64_t u = 0;
    get_le<uint64_t>(p, u);
    v = std::bit_cast<double>(u);
  } else {
    using U = std::make_unsigned_t<T>;
    U u = 0;
    for (size_t i = 0; i < sizeof(T); ++i) u = static_cast<U>(u | static_cast<U>(static_cast<U>(p[i]) << (8 * i)));
    v = static_cast<T>(u);
  }
}

/// Writes every field of `msg` at its wire offset into `payload` (kFullLen bytes).
template <class M>
inline void pack(const M& msg, uint8_t* payload) {
  using L = Layout<M>;
  [&]<size_t... I>(std::index_sequence<I...>) {
    (put_le(payload + L::kOffsets[I], msg.*(std::get<I>(L::kFields).member)), ...);
  }(std::make_index_sequence<L::kN>{});
}

/// Reads every field of a message from `payload` (kFullLen bytes, already zero-filled).
template <class M>
inline void unpack(const uint8_t* payload, M& msg) {
  using L = Layout<M>;
  [&]<size_t... I>(std::index_sequence<I...>) {
    (get_le(payload + L::kOffsets[I], msg.*(std::get<I>(L::kFields).member)), ...);
  }(std::make_index_sequence<L::kN>{});
}

}  // namespace skyweave::mavlink::detail
