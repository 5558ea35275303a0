#include "skyweave/io/signal_name.hpp"

#include <cstring>

namespace skyweave::io {

std::string signal_name(int signal) {
  const char* abbrev = sigabbrev_np(signal);  // glibc 2.32: "INT" for SIGINT
  return abbrev ? std::string("SIG") + abbrev : "signal " + std::to_string(signal);
}

}  // namespace skyweave::io
