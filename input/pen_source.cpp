#include "input/pen_source.hpp"

#include <hidapi/hidapi.h>

#include <thread>

#include "input/device_enumeration.hpp"
#include "input/evdev_device.hpp"
#include "input/evdev_pen_decoder.hpp"
#include "input/pen_report_decoder.hpp"
#include "input/replay_summary.hpp"
#include "input/wacom_models.hpp"

namespace hexpen::input {
namespace {

class EvdevSource : public PenSource {
 public:
  explicit EvdevSource(const std::string& path) : device_(path), decoder_(device_.device()) {}

  Status read(std::vector<PenSample>& out, int timeout_ms) override {
    events_.clear();
    auto status = device_.read(events_, timeout_ms);
    for (const auto& e : events_) {
      if (auto s = decoder_.expire(e.time_us)) out.push_back(*s);
      if (auto s = decoder_.feed(e)) out.push_back(*s);
    }
    if (status == LiveEvdevDevice::ReadStatus::Removed) return Status::Ended;
    if (status == LiveEvdevDevice::ReadStatus::Timeout) {
      const auto now = std::chrono::duration_cast<std::chrono::microseconds>(
                           std::chrono::system_clock::now().time_since_epoch()).count();
      if (auto s = decoder_.expire(now)) out.push_back(*s);
      return Status::Timeout;
    }
    return Status::Samples;
  }
  std::string describe() const override { return device_.device().name + " (" + device_.path() + ")"; }
  std::pair<double, double> area_mm() const override { return evdev_area_mm(device_.device()); }

 private:
  LiveEvdevDevice device_;
  EvdevPenDecoder decoder_;
  std::vector<EvdevEvent> events_;
};

class HidrawSource : public PenSource {
 public:
  explicit HidrawSource(const std::string& path) : path_(path) {
    if (hid_init() != 0) throw RecordingError(path + ": hidapi cannot start");
    dev_ = hid_open_path(path.c_str());
    if (!dev_) throw RecordingError(path + ": cannot open (see udev/ in the README)");
    hid_device_info* info = hid_get_device_info(dev_);
    const std::uint16_t vendor = info ? info->vendor_id : 0, product = info ? info->product_id : 0;
    auto descriptor = read_hidraw_report_descriptor(path);
    decoder_ = make_pen_report_decoder(vendor, product, descriptor, path);
    if (!decoder_) {
      hid_close(dev_);
      throw RecordingError(path + ": no decoder knows this device's reports");
    }
    if (vendor == kWacomVendor && find_wacom_model(product)) {
      auto mode = wacom_tablet_mode_report();
      hid_send_feature_report(dev_, mode.data(), mode.size());
    }
  }
  ~HidrawSource() override {
    if (dev_) hid_close(dev_);
  }

  Status read(std::vector<PenSample>& out, int timeout_ms) override {
    std::uint8_t buf[512];
    int n = hid_read_timeout(dev_, buf, sizeof buf, timeout_ms);
    if (n < 0) return Status::Ended;
    if (n == 0) return Status::Timeout;
    const auto now = std::chrono::duration_cast<std::chrono::microseconds>(
                         std::chrono::system_clock::now().time_since_epoch()).count();
    if (auto s = decoder_->decode(std::span<const std::uint8_t>(buf, n), now)) out.push_back(*s);
    return Status::Samples;
  }
  std::string describe() const override { return path_ + " (" + decoder_->protocol() + ")"; }

 private:
  std::string path_;
  hid_device* dev_ = nullptr;
  std::unique_ptr<PenReportDecoder> decoder_;
};

class RecordingSource : public PenSource {
 public:
  RecordingSource(const std::string& path, RecordingFormat format, std::size_t device, bool paced)
      : path_(path), paced_(paced) {
    auto r = replay_recording(path, format, /*keep_samples=*/true);
    if (device >= r.devices.size())
      throw RecordingError(path + ": has no device " + std::to_string(device));
    samples_ = std::move(r.devices[device].samples);
    area_ = {r.devices[device].width_mm, r.devices[device].height_mm};
  }

  Status read(std::vector<PenSample>& out, int timeout_ms) override {
    if (next_ >= samples_.size()) return Status::Ended;
    if (!paced_) {
      out.insert(out.end(), samples_.begin() + next_, samples_.end());
      next_ = samples_.size();
      return Status::Samples;
    }
    // Paced: release the samples whose time has come, waiting at most timeout_ms for the next.
    const auto now = std::chrono::steady_clock::now();
    if (next_ == 0) start_ = now, first_us_ = samples_.front().time_us;
    auto due = [&](const PenSample& s) { return start_ + std::chrono::microseconds(s.time_us - first_us_); };
    if (due(samples_[next_]) > now) {
      auto wait = due(samples_[next_]) - now;
      if (timeout_ms >= 0 && wait > std::chrono::milliseconds(timeout_ms)) {
        std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
        return Status::Timeout;
      }
      std::this_thread::sleep_for(wait);
    }
    const auto then = std::chrono::steady_clock::now();
    while (next_ < samples_.size() && due(samples_[next_]) <= then) out.push_back(samples_[next_++]);
    return Status::Samples;
  }
  std::string describe() const override { return path_; }
  std::pair<double, double> area_mm() const override { return area_; }

 private:
  std::string path_;
  bool paced_;
  std::pair<double, double> area_{};
  std::vector<PenSample> samples_;
  std::size_t next_ = 0;
  std::chrono::steady_clock::time_point start_;
  std::int64_t first_us_ = 0;
};

}  // namespace

std::vector<std::uint8_t> wacom_tablet_mode_report() { return {0x02, 0x02}; }

std::unique_ptr<PenSource> open_evdev_source(const std::string& path) {
  return std::make_unique<EvdevSource>(path);
}

std::unique_ptr<PenSource> open_hidraw_source(const std::string& path) {
  return std::make_unique<HidrawSource>(path);
}

std::unique_ptr<PenSource> open_recording_source(const std::string& path, RecordingFormat format,
                                                 std::size_t device_index, bool paced) {
  return std::make_unique<RecordingSource>(path, format, device_index, paced);
}

}  // namespace hexpen::input
