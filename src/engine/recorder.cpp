#include "recorder.hpp"

#include <cinttypes>
#include <cmath>
#include <stdexcept>

#include "skyweave/core/settings.hpp"

namespace skyweave::engine {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

CsvFile::CsvFile(const std::string& path, const char* header) {
  f_ = std::fopen(path.c_str(), "w");
  if (!f_) throw ConfigError(path + ": cannot create output file");
  std::fputs(header, f_);
  std::fputc('\n', f_);
}

CsvFile::~CsvFile() {
  if (f_) std::fclose(f_);
}

Recorder::Recorder(const std::string& out_dir, bool via_column)
    : events_(out_dir + "/events.csv", "time_s,mav,event,detail"),
      telemetry_(out_dir + "/telemetry.csv",
                 "time_s,mav,lat_deg,lon_deg,alt_m,rel_alt_m,vn_m_s,ve_m_s,vd_m_s,roll_deg,pitch_deg,yaw_deg,mode,armed,"
                 "current_a,energy_j,pressure_pa,speed_m_s,battery_v"),
      packets_(out_dir + "/packets.csv",
               via_column
                   ? "packet_id,src,dst,size_bytes,tx_time_s,rx_time_s,delivered,distance_m,rss_dbm,snr_db,hops,loss,lost_at,via"
                   : "packet_id,src,dst,size_bytes,tx_time_s,rx_time_s,delivered,distance_m,rss_dbm,snr_db,hops,loss,lost_at"),
      via_column_(via_column) {}

void Recorder::event(SimTime t, MavId mav, const std::string& kind, const std::string& detail) {
  std::fprintf(events_.get(), "%.4f,%u,%s,%s\n", t.seconds(), static_cast<unsigned>(mav), csv_field(kind).c_str(),
               csv_field(detail).c_str());
  mavs_[mav].event_times_s[kind].push_back(t.seconds());
  if (!pending_) return;
  if (pending_->events.size() < RunSnapshot::kMaxEvents) {
    pending_->events.push_back({t, mav, kind, detail});
  } else {
    ++pending_->events_left_out;
  }
}

void Recorder::result(MavId mav, const std::string& key, std::variant<double, std::string> value) {
  auto& results = mavs_[mav].results;
  for (auto& [k, v] : results)
    if (k == key) {
      v = std::move(value);
      return;
    }
  results.emplace_back(key, std::move(value));
}

void format_telemetry(CsvLine& l, SimTime t, const TelemetryRow& r) {
  l.fixed(t.seconds(), 3).ch(',').integer(r.mav).ch(',').fixed(r.position.lat_deg, 8).ch(',');
  l.fixed(r.position.lon_deg, 8).ch(',').fixed(r.position.alt_m, 3).ch(',').fixed(r.rel_alt_m, 3).ch(',');
  l.fixed(r.velocity_ned_m_s.x(), 3).ch(',').fixed(r.velocity_ned_m_s.y(), 3).ch(',').fixed(r.velocity_ned_m_s.z(), 3);
  l.ch(',').fixed(r.roll_deg, 2).ch(',').fixed(r.pitch_deg, 2).ch(',').fixed(r.yaw_deg, 2).ch(',').text(r.mode);
  l.ch(',').ch(r.armed ? '1' : '0').ch(',').fixed(r.current_a, 2).ch(',').fixed(r.energy_j, 1).ch(',');
  l.fixed(r.pressure_pa, 1).ch(',').fixed(r.speed_m_s, 3).ch(',').fixed(r.battery_v, 3).ch('\n');
}

void Recorder::telemetry(SimTime t, const TelemetryRow& r) {
  format_telemetry(line_, t, r);
  line_.write_to(telemetry_.get());
}

void Recorder::copy_packet(const net::PacketRecord& r) {
  if (pending_->packets.size() >= RunSnapshot::kMaxPackets) {
    ++pending_->packets_left_out;
    return;
  }
  pending_->packets.push_back({r.tx_time, r.src, r.dst, r.delivered(), r.rss_dbm});
}

namespace {
void put_optional_double(CsvLine& l, double v, int precision) {
  if (!std::isnan(v)) l.fixed(v, precision);
}
}  // namespace

void Recorder::packet(const net::PacketRecord& r, bool bridged) {
  CsvLine& l = line_;
  l.integer(r.packet_id).ch(',').integer(r.src).ch(',').integer(r.dst).ch(',').integer(r.size_bytes).ch(',');
  l.fixed(r.tx_time.seconds(), 6).ch(',');
  if (r.rx_time) l.fixed(r.rx_time->seconds(), 6);
  l.ch(',').ch(r.delivered() ? '1' : '0').ch(',');
  put_optional_double(l, r.distance_m, 3);  // NaN when the destination is not in the scenario
  l.ch(',');
  put_optional_double(l, r.rss_dbm, 2);
  l.ch(',');
  put_optional_double(l, r.snr_db, 2);
  l.ch(',');
  if (r.hops >= 0) l.integer(static_cast<uint64_t>(r.hops));
  l.ch(',').text(net::to_string(r.loss)).ch(',');
  if (r.lost_at != 0) l.integer(r.lost_at);
  if (via_column_) l.text(bridged ? ",bridge" : ",sim");
  l.ch('\n').write_to(packets_.get());
  ++packet_rows_;
  if (pending_) copy_packet(r);
  if (r.delivered()) {
    ++delivered_rows_;
  } else {
    ++losses_[static_cast<size_t>(r.loss == net::LossReason::None ? net::LossReason::Unknown : r.loss)];
  }
}

std::map<std::string, uint64_t> Recorder::losses() const {
  std::map<std::string, uint64_t> named;
  for (size_t i = 0; i < losses_.size(); ++i)
    if (losses_[i] > 0) named[net::to_string(static_cast<net::LossReason>(i))] = losses_[i];
  return named;
}

void Recorder::maybe_flush(SimTime t) {
  if (t - last_flush_ >= Duration::s(1)) {
    flush_all();
    last_flush_ = t;
  }
}

void Recorder::flush_all() {
  events_.flush();
  telemetry_.flush();
  packets_.flush();
}

}  // namespace skyweave::engine
