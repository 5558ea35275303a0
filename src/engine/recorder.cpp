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
                 "time_s,mav,lat_deg,lon_deg,alt_m,rel_alt_m,vn_m_s,ve_m_s,vd_m_s,roll_deg,pitch_deg,yaw_deg,mode,armed"),
      packets_(out_dir + "/packets.csv",
               via_column
                   ? "packet_id,src,dst,size_bytes,tx_time_s,rx_time_s,delivered,distance_m,rss_dbm,snr_db,hops,loss,lost_at,via"
                   : "packet_id,src,dst,size_bytes,tx_time_s,rx_time_s,delivered,distance_m,rss_dbm,snr_db,hops,loss,lost_at"),
      via_column_(via_column) {}

void Recorder::event(SimTime t, MavId mav, const std::string& kind, const std::string& detail) {
  std::fprintf(events_.get(), "%.4f,%u,%s,%s\n", t.seconds(), static_cast<unsigned>(mav), csv_field(kind).c_str(),
               csv_field(detail).c_str());
  mavs_[mav].event_times_s[kind].push_back(t.seconds());
}

void Recorder::telemetry(SimTime t, const TelemetryRow& r) {
  std::fprintf(telemetry_.get(), "%.3f,%u,%.8f,%.8f,%.3f,%.3f,%.3f,%.3f,%.3f,%.2f,%.2f,%.2f,%s,%d\n", t.seconds(),
               static_cast<unsigned>(r.mav), r.position.lat_deg, r.position.lon_deg, r.position.alt_m, r.rel_alt_m,
               r.velocity_ned_m_s.x(), r.velocity_ned_m_s.y(), r.velocity_ned_m_s.z(), r.roll_deg, r.pitch_deg, r.yaw_deg,
               r.mode.c_str(), r.armed ? 1 : 0);
}

namespace {
void put_optional_double(std::FILE* f, double v, const char* fmt) {
  if (std::isnan(v)) return;
  std::fprintf(f, fmt, v);
}
}  // namespace

void Recorder::packet(const net::PacketRecord& r, bool bridged) {
  std::FILE* f = packets_.get();
  std::fprintf(f, "%" PRIu64 ",%u,%u,%zu,%.6f,", r.packet_id, static_cast<unsigned>(r.src), static_cast<unsigned>(r.dst),
               r.size_bytes, r.tx_time.seconds());
  if (r.rx_time) std::fprintf(f, "%.6f", r.rx_time->seconds());
  std::fprintf(f, ",%d,", r.delivered() ? 1 : 0);
  put_optional_double(f, r.distance_m, "%.3f");  // NaN when the destination is not in the scenario
  std::fputc(',', f);
  put_optional_double(f, r.rss_dbm, "%.2f");
  std::fputc(',', f);
  put_optional_double(f, r.snr_db, "%.2f");
  std::fputc(',', f);
  if (r.hops >= 0) std::fprintf(f, "%d", r.hops);
  std::fprintf(f, ",%s,", net::to_string(r.loss));
  if (r.lost_at != 0) std::fprintf(f, "%u", static_cast<unsigned>(r.lost_at));
  if (via_column_) std::fputs(bridged ? ",bridge" : ",sim", f);
  std::fputc('\n', f);
  ++packet_rows_;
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
