#pragma once
// A live evdev device opened through libevdev. Its events go to the same EvdevPenDecoder as a
// recording's, so the recordings test this path. libevdev handles SYN_DROPPED itself: after an
// overflow it replays the state changes the kernel dropped (LIBEVDEV_READ_FLAG_SYNC).
#include <string>
#include <vector>

#include "input/evdev_recording.hpp"

struct libevdev;

namespace hexpen::input {

class EvdevDeviceError : public RecordingError {
 public:
  using RecordingError::RecordingError;
};

class LiveEvdevDevice {
 public:
  // Throws EvdevDeviceError naming the path (no such device, no permission: see udev/).
  explicit LiveEvdevDevice(const std::string& path);
  ~LiveEvdevDevice();
  LiveEvdevDevice(const LiveEvdevDevice&) = delete;
  LiveEvdevDevice& operator=(const LiveEvdevDevice&) = delete;

  const EvdevDevice& device() const { return device_; }
  const std::string& path() const { return path_; }

  enum class ReadStatus { Events, Timeout, Removed };
  // Appends the events available within `timeout_ms` (-1 waits). Removed: the device went away
  // (unplugged); the caller ends any stroke in progress and stops reading.
  ReadStatus read(std::vector<EvdevEvent>& out, int timeout_ms);

 private:
  std::string path_;
  int fd_ = -1;
  libevdev* dev_ = nullptr;
  EvdevDevice device_;
};

// The device description libevdev gives for an open device (also used for enumeration).
EvdevDevice describe_evdev(const libevdev* dev);

}  // namespace hexpen::input
