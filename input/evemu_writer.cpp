#include "input/evemu_writer.hpp"

#include <linux/input-event-codes.h>

#include <cerrno>
#include <cstring>

namespace hexpen::input {

EvemuWriter::EvemuWriter(const std::string& path, const EvdevDevice& d) : path_(path) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw RecordingError(path + ": cannot create: " + std::strerror(errno));
  std::fprintf(file_, "# EVEMU 1.3\n# written by hexpen record\nN: %s\n", d.name.c_str());
  std::fprintf(file_, "I: %04x %04x %04x %04x\n", d.bustype, d.vendor, d.product, d.version);
  std::fprintf(file_, "P: 00 00 00 00 00 00 00 00\n");
  // Event-type bits, then the EV_KEY and EV_ABS bitmasks, 8 bytes a line as evemu writes them.
  unsigned types = 1u << EV_SYN | (d.keys.empty() ? 0 : 1u << EV_KEY) | (d.abs.empty() ? 0 : 1u << EV_ABS) |
                   1u << EV_MSC;
  std::fprintf(file_, "B: 00 %02x %02x %02x %02x 00 00 00 00\n", types & 0xff, (types >> 8) & 0xff,
               (types >> 16) & 0xff, (types >> 24) & 0xff);
  auto mask = [&](int type, int max_code, auto has) {
    const int bytes = (max_code + 8) / 8;
    for (int start = 0; start < bytes; start += 8) {
      std::fprintf(file_, "B: %02x", type);
      for (int b = start; b < start + 8; ++b) {
        unsigned byte = 0;
        for (int bit = 0; bit < 8; ++bit)
          if (b < bytes && has(b * 8 + bit)) byte |= 1u << bit;
        std::fprintf(file_, " %02x", byte);
      }
      std::fprintf(file_, "\n");
    }
  };
  mask(EV_KEY, KEY_MAX, [&](int code) { return d.has_key(static_cast<std::uint16_t>(code)); });
  mask(EV_ABS, ABS_MAX, [&](int code) { return d.has_abs(static_cast<std::uint16_t>(code)); });
  for (const auto& [code, a] : d.abs)
    std::fprintf(file_, "A: %02x %d %d %d %d %d\n", code, a.minimum, a.maximum, a.fuzz, a.flat, a.resolution);
  std::fflush(file_);
}

EvemuWriter::~EvemuWriter() {
  if (file_) std::fclose(file_);
}

void EvemuWriter::write(const EvdevEvent& e) {
  std::fprintf(file_, "E: %lld.%06lld %04x %04x %d\n", static_cast<long long>(e.time_us / 1000000),
               static_cast<long long>(e.time_us % 1000000), e.type, e.code, e.value);
  if (e.type == EV_SYN && e.code == SYN_REPORT) {
    ++frames_;
    if (std::fflush(file_) != 0) throw RecordingError(path_ + ": cannot write: " + std::strerror(errno));
  }
}

}  // namespace hexpen::input
