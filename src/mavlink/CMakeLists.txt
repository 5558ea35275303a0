# alloc_test.cpp counts calls to a replaced global operator new; under AddressSanitizer, which owns the allocator,
# that count means nothing (and GCC rejects the replacement's malloc/free pairing), so sanitizer builds leave it out.
set(skyweave_mavlink_tests crc_test.cpp messages_test.cpp codec_test.cpp parser_test.cpp sha256_test.cpp
    signing_test.cpp tlog_test.cpp frame_test.cpp enums_test.cpp)
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize=address")
  list(APPEND skyweave_mavlink_tests alloc_test.cpp)
endif()
skyweave_add_component(mavlink
  SOURCES frame.cpp codec.cpp registry.cpp parser.cpp sha256.cpp signing.cpp tlog.cpp
  PUBLIC_DEPS skyweave::core
  TESTS ${skyweave_mavlink_tests})
