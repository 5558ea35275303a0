#include "skyweave/io/pacer.hpp"

#include <thread>

namespace skyweave::io {

WallClockPacer::WallClockPacer(double factor) : factor_(factor), start_(std::chrono::steady_clock::now()) {}

void WallClockPacer::wait_until(SimTime sim_now) {
  const auto target = start_ + std::chrono::nanoseconds(static_cast<int64_t>(sim_now.count_ns() / factor_));
  const auto now = std::chrono::steady_clock::now();
  if (target > now) {
    lag_s_ = 0.0;
    std::this_thread::sleep_until(target);
  } else {
    lag_s_ = std::chrono::duration<double>(now - target).count() * factor_;
  }
}

double WallClockPacer::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

}  // namespace skyweave::io
