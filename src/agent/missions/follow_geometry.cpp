#include "follow_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <sstream>

namespace skyweave::agent::follow {
namespace {

template <class T>
void put(std::vector<uint8_t>& out, size_t at, T v) {
  // little-endian on the wire whatever the host (the NCU framing's convention, docs/ncu-protocol.md)
  using U = std::make_unsigned_t<T>;
  const U u = static_cast<U>(v);
  for (size_t i = 0; i < sizeof(T); ++i) out[at + i] = static_cast<uint8_t>(u >> (8 * i));
}

template <class T>
T get(std::span<const uint8_t> in, size_t at) {
  using U = std::make_unsigned_t<T>;
  U u = 0;
  for (size_t i = 0; i < sizeof(T); ++i) u = static_cast<U>(u | (static_cast<U>(in[at + i]) << (8 * i)));
  return static_cast<T>(u);
}

template <class T>
T saturate(double v) {
  const double lo = static_cast<double>(std::numeric_limits<T>::min());
  const double hi = static_cast<double>(std::numeric_limits<T>::max());
  if (!std::isfinite(v)) return 0;
  return static_cast<T>(std::lround(std::clamp(v, lo, hi)));
}

Vec3 horizontal(const Vec3& v) { return Vec3(v.x(), v.y(), 0.0); }

}  // namespace

std::vector<uint8_t> encode(const Beacon& b) {
  std::vector<uint8_t> out(Beacon::kBytes, 0);
  out[0] = 'L';
  out[1] = 'F';
  out[2] = Beacon::kVersion;
  out[3] = b.flags;
  put<uint16_t>(out, 4, b.id);
  put<uint32_t>(out, 6, b.seq);
  put<int32_t>(out, 10, saturate<int32_t>(b.lat_deg * 1e7));
  put<int32_t>(out, 14, saturate<int32_t>(b.lon_deg * 1e7));
  put<int32_t>(out, 18, saturate<int32_t>(b.rel_alt_m * 1000.0));
  put<int16_t>(out, 22, saturate<int16_t>(b.velocity_ned_m_s.x() * 100.0));
  put<int16_t>(out, 24, saturate<int16_t>(b.velocity_ned_m_s.y() * 100.0));
  put<int16_t>(out, 26, saturate<int16_t>(b.velocity_ned_m_s.z() * 100.0));
  put<uint16_t>(out, 28, b.age_ms);
  return out;
}

std::optional<Beacon> decode(std::span<const uint8_t> in) {
  if (in.size() != Beacon::kBytes || in[0] != 'L' || in[1] != 'F' || in[2] != Beacon::kVersion) return std::nullopt;
  Beacon b;
  b.flags = in[3];
  b.id = get<uint16_t>(in, 4);
  b.seq = get<uint32_t>(in, 6);
  b.lat_deg = get<int32_t>(in, 10) * 1e-7;
  b.lon_deg = get<int32_t>(in, 14) * 1e-7;
  if (std::abs(b.lat_deg) > 90.0 || std::abs(b.lon_deg) > 180.0) return std::nullopt;
  b.rel_alt_m = get<int32_t>(in, 18) * 1e-3;
  b.velocity_ned_m_s = Vec3(get<int16_t>(in, 22), get<int16_t>(in, 24), get<int16_t>(in, 26)) * 0.01;
  b.age_ms = get<uint16_t>(in, 28);
  return b;
}

FollowPoint follow_point(const Vec3& leader_ned_m, const Vec3& leader_velocity_ned_m_s, double gap_m,
                         const std::optional<Vec3>& last_heading, const Vec3& follower_ned_m, double min_speed_m_s) {
  const Vec3 v = horizontal(leader_velocity_ned_m_s);
  Vec3 heading;
  if (v.norm() >= min_speed_m_s) {
    heading = v.normalized();
  } else if (last_heading) {
    heading = *last_heading;
  } else {
    const Vec3 away = horizontal(follower_ned_m - leader_ned_m);
    heading = away.norm() > 1e-6 ? Vec3(-away.normalized()) : Vec3(1.0, 0.0, 0.0);
  }
  return {horizontal(leader_ned_m) - gap_m * heading, heading};
}

namespace {
// Path mode keeps a trail point only once the leader moved this far (a hovering leader's jitter adds none) and
// forgets the trail beyond this many gaps behind the leader
constexpr double kTrailStep_m = 0.5;
constexpr double kTrailKeepGaps = 3.0;
}  // namespace

bool LeaderTrack::add(const Vec3& leader_ned_m, const Vec3& leader_velocity_ned_m_s, uint32_t seq, double fix_time_s,
                      const Vec3& follower_ned_m) {
  if (last_ && seq <= last_->seq) return false;  // reordered or repeated
  const Vec3 leader = horizontal(leader_ned_m);
  const Vec3 leader_v = horizontal(leader_velocity_ned_m_s);
  std::optional<Vec3> heading;
  if (last_) heading = last_->point.heading;
  const FollowPoint p = follow_point(leader, leader_v, gap_m_, heading, follower_ned_m);
  if (mode_ == Mode::Heading) {
    Vec3 point_v = leader_v;
    // the point's own velocity from the last two fixes: on a turn it sweeps round faster than the leader flies
    if (last_ && fix_time_s - last_->time_s > 1e-3 && fix_time_s - last_->time_s < 2.0)
      point_v = (p.position_ned_m - last_->point.position_ned_m) / (fix_time_s - last_->time_s);
    if (point_v.norm() > max_speed_m_s_) point_v *= max_speed_m_s_ / point_v.norm();
    point_velocity_ = point_v;
  } else {
    if (trail_.empty()) {
      const Vec3 towards = leader - horizontal(follower_ned_m);
      if (towards.norm() > 1e-6) first_bearing_ = towards.normalized();
    }
    if (trail_.empty() || (leader - trail_.back()).norm() >= kTrailStep_m) trail_.push_back(leader);
    // keep kTrailKeepGaps gaps of trail behind the newest point
    double behind_m = 0.0;
    for (size_t i = trail_.size() - 1; i > 0; --i) {
      behind_m += (trail_[i] - trail_[i - 1]).norm();
      if (behind_m > kTrailKeepGaps * gap_m_) {
        trail_.erase(trail_.begin(), trail_.begin() + static_cast<std::ptrdiff_t>(i - 1));
        break;
      }
    }
  }
  last_ = Fix{fix_time_s, seq, leader, leader_v, p};
  return true;
}

Vec3 LeaderTrack::predicted_leader(double now_s) const {
  return last_->leader_position + last_->leader_velocity * std::max(0.0, now_s - last_->time_s);
}

FollowPoint LeaderTrack::along_path(double now_s) const {
  // walk back from where the leader is now: to its last fix, then along the trail, until gap_m is used up
  std::vector<Vec3> back{predicted_leader(now_s)};
  for (size_t i = trail_.size(); i-- > 0;) back.push_back(trail_[i]);
  double left_m = gap_m_;
  for (size_t i = 0; i + 1 < back.size(); ++i) {
    const Vec3 seg = back[i + 1] - back[i];
    const double len = seg.norm();
    if (len < 1e-9) continue;
    if (len >= left_m) return {back[i] + seg * (left_m / len), Vec3(-seg / len)};
    left_m -= len;
  }
  // the trail is shorter than the gap: continue it straight behind its oldest part (before the leader has moved:
  // on the line from the leader to where the follower was)
  Vec3 dir = first_bearing_.value_or(Vec3(1.0, 0.0, 0.0));
  if (trail_.size() >= 2) {
    dir = (trail_[1] - trail_[0]).normalized();
  } else if ((back.front() - back.back()).norm() >= kTrailStep_m) {
    dir = (back.front() - back.back()).normalized();
  }
  return {back.back() - dir * left_m, dir};
}

FollowPoint LeaderTrack::target(double now_s) const {
  if (!last_) return {};
  if (mode_ == Mode::Path) return along_path(now_s);
  FollowPoint p = last_->point;
  p.position_ned_m += point_velocity_ * std::max(0.0, now_s - last_->time_s);
  return p;
}

Vec3 LeaderTrack::target_velocity_ned_m_s(double now_s) const {
  if (!last_) return Vec3::Zero();
  if (mode_ == Mode::Heading) return point_velocity_;
  // along the path the point moves as fast as the leader, in the direction the path runs there
  return along_path(now_s).heading * std::min(last_->leader_velocity.norm(), max_speed_m_s_);
}

Route::Route(const std::vector<Vec3>& corners, double turn_radius_m, double step_m) {
  std::vector<Vec3> c;
  for (const Vec3& p : corners) {
    const Vec3 h = horizontal(p);
    if (c.empty() || (h - c.back()).norm() > 1e-6) c.push_back(h);  // repeated corners add nothing
  }
  points_.push_back(c.front());
  auto line_to = [&](const Vec3& to) {
    const Vec3 from = points_.back();
    const double len = (to - from).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(len / step_m)));
    for (int i = 1; i <= n; ++i) points_.push_back(from + (to - from) * (static_cast<double>(i) / n));
  };
  for (size_t i = 1; i + 1 < c.size(); ++i) {
    const Vec3 in = c[i] - c[i - 1], out = c[i + 1] - c[i];
    const Vec3 a = in.normalized(), b = out.normalized();
    const double theta = std::acos(std::clamp(a.dot(b), -1.0, 1.0));
    if (theta < 1e-6 || turn_radius_m <= 0.0) {
      line_to(c[i]);
      continue;
    }
    const double t = std::tan(std::min(theta, M_PI - 1e-3) / 2.0);
    // the arc must fit in half of each adjacent leg, so neighbouring arcs never overlap
    const double d = std::min({turn_radius_m * t, in.norm() / 2.0, out.norm() / 2.0});
    const double r = d / t;
    const Vec3 start = c[i] - a * d;
    line_to(start);
    const double turn = a.x() * b.y() - a.y() * b.x() > 0 ? 1.0 : -1.0;  // +1: towards east of north
    const Vec3 normal = turn * Vec3(-a.y(), a.x(), 0.0);
    const Vec3 centre = start + normal * r;
    const Vec3 r0 = start - centre;
    const int n = std::max(2, static_cast<int>(std::ceil(r * theta / step_m)));
    for (int k = 1; k <= n; ++k) {
      const double phi = turn * theta * k / n;
      const double cs = std::cos(phi), sn = std::sin(phi);
      points_.push_back(centre + Vec3(r0.x() * cs - r0.y() * sn, r0.x() * sn + r0.y() * cs, 0.0));
    }
  }
  if (c.size() > 1) line_to(c.back());
  cumulative_m_.push_back(0.0);
  for (size_t i = 1; i < points_.size(); ++i) cumulative_m_.push_back(cumulative_m_.back() + (points_[i] - points_[i - 1]).norm());
}

size_t Route::segment(double s_m) const {
  if (points_.size() < 2) return 0;
  const auto it = std::upper_bound(cumulative_m_.begin(), cumulative_m_.end(), s_m);
  const size_t i = static_cast<size_t>(std::distance(cumulative_m_.begin(), it));
  return std::clamp<size_t>(i, 1, points_.size() - 1) - 1;
}

Vec3 Route::position(double s_m) const {
  if (points_.size() < 2) return points_.front();
  const size_t i = segment(s_m);
  const double len = cumulative_m_[i + 1] - cumulative_m_[i];
  const double f = len > 0 ? std::clamp((s_m - cumulative_m_[i]) / len, 0.0, 1.0) : 0.0;
  return points_[i] + (points_[i + 1] - points_[i]) * f;
}

Vec3 Route::tangent(double s_m) const {
  if (points_.size() < 2) return Vec3::Zero();
  const size_t i = segment(s_m);
  const Vec3 d = points_[i + 1] - points_[i];
  return d.norm() > 0 ? Vec3(d.normalized()) : Vec3::Zero();
}

Progress route_progress(double t_s, double length_m, double speed_m_s, double accel_m_s2) {
  // top speed: the cruise speed, or what the route's half allows when it is too short to reach it
  const double v = std::min(speed_m_s, std::sqrt(accel_m_s2 * length_m));
  const double ramp_s = v / accel_m_s2;
  const double ramp_m = 0.5 * v * ramp_s;
  const double cruise_s = (length_m - 2.0 * ramp_m) / v;
  const double total_s = 2.0 * ramp_s + cruise_s;
  if (t_s <= 0.0) return {0.0, 0.0, false};
  if (t_s >= total_s) return {length_m, 0.0, true};
  if (t_s < ramp_s) return {0.5 * accel_m_s2 * t_s * t_s, accel_m_s2 * t_s, false};
  if (t_s < ramp_s + cruise_s) return {ramp_m + v * (t_s - ramp_s), v, false};
  const double left_s = total_s - t_s;
  return {length_m - 0.5 * accel_m_s2 * left_s * left_s, accel_m_s2 * left_s, false};
}

std::optional<std::vector<Vec3>> parse_route(const std::string& text, std::string& why) {
  std::vector<Vec3> corners;
  std::stringstream all(text);
  std::string pair;
  while (std::getline(all, pair, ';')) {
    const size_t comma = pair.find(',');
    if (comma == std::string::npos) {
      why = "corner '" + pair + "' is not NORTH,EAST";
      return std::nullopt;
    }
    const std::string n = pair.substr(0, comma), e = pair.substr(comma + 1);
    char* end_n = nullptr;
    char* end_e = nullptr;
    const double north = std::strtod(n.c_str(), &end_n);
    const double east = std::strtod(e.c_str(), &end_e);
    auto blank = [](const char* p) {
      while (*p == ' ') ++p;
      return *p == '\0';
    };
    if (n.find_first_not_of(' ') == std::string::npos || e.find_first_not_of(' ') == std::string::npos ||
        !blank(end_n) || !blank(end_e) || !std::isfinite(north) || !std::isfinite(east)) {
      why = "corner '" + pair + "' is not two numbers NORTH,EAST";
      return std::nullopt;
    }
    corners.emplace_back(north, east, 0.0);
  }
  if (corners.size() < 2) {
    why = "a route needs at least two corners, e.g. \"0,0;0,60\"";
    return std::nullopt;
  }
  double length_m = 0.0;
  for (size_t i = 1; i < corners.size(); ++i) length_m += (corners[i] - corners[i - 1]).norm();
  if (length_m < 1.0) {
    why = "the route is shorter than 1 m";
    return std::nullopt;
  }
  return corners;
}

}  // namespace skyweave::agent::follow
