skyweave_add_component(mavlink
  SOURCES frame.cpp codec.cpp registry.cpp parser.cpp sha256.cpp signing.cpp tlog.cpp
  PUBLIC_DEPS skyweave::core
  TESTS crc_test.cpp messages_test.cpp codec_test.cpp parser_test.cpp sha256_test.cpp signing_test.cpp tlog_test.cpp
        frame_test.cpp alloc_test.cpp enums_test.cpp)
