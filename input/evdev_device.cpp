#include "input/evdev_device.hpp"

#include <fcntl.h>
#include <libevdev/libevdev.h>
#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace hexpen::input {

EvdevDevice describe_evdev(const libevdev* cdev) {
  auto* dev = const_cast<libevdev*>(cdev);  // libevdev's getters take non-const pointers
  EvdevDevice d;
  if (const char* name = libevdev_get_name(dev)) d.name = name;
  d.bustype = static_cast<std::uint16_t>(libevdev_get_id_bustype(dev));
  d.vendor = static_cast<std::uint16_t>(libevdev_get_id_vendor(dev));
  d.product = static_cast<std::uint16_t>(libevdev_get_id_product(dev));
  d.version = static_cast<std::uint16_t>(libevdev_get_id_version(dev));
  for (unsigned code = 0; code <= ABS_MAX; ++code)
    if (const input_absinfo* a = libevdev_get_abs_info(dev, code))
      d.abs[static_cast<std::uint16_t>(code)] = {a->minimum, a->maximum, a->fuzz, a->flat, a->resolution};
  for (unsigned code = 0; code <= KEY_MAX; ++code)
    if (libevdev_has_event_code(dev, EV_KEY, code)) d.keys.insert(static_cast<std::uint16_t>(code));
  return d;
}

LiveEvdevDevice::LiveEvdevDevice(const std::string& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) {
    std::string why = std::strerror(errno);
    if (errno == EACCES) why += " (install udev/70-hexpen-tablets.rules, see README)";
    throw EvdevDeviceError(path + ": cannot open: " + why);
  }
  int rc = libevdev_new_from_fd(fd_, &dev_);
  if (rc < 0) {
    ::close(fd_);
    throw EvdevDeviceError(path + ": not an evdev device: " + std::strerror(-rc));
  }
  device_ = describe_evdev(dev_);
}

LiveEvdevDevice::~LiveEvdevDevice() {
  libevdev_free(dev_);
  if (fd_ >= 0) ::close(fd_);
}

LiveEvdevDevice::ReadStatus LiveEvdevDevice::read(std::vector<EvdevEvent>& out, int timeout_ms) {
  pollfd p{fd_, POLLIN, 0};
  int ready = ::poll(&p, 1, timeout_ms);
  if (ready == 0) return ReadStatus::Timeout;
  if (ready < 0) return errno == EINTR ? ReadStatus::Timeout : ReadStatus::Removed;
  if (p.revents & (POLLHUP | POLLERR | POLLNVAL)) return ReadStatus::Removed;
  unsigned flag = LIBEVDEV_READ_FLAG_NORMAL;
  for (;;) {
    input_event ev;
    int rc = libevdev_next_event(dev_, flag, &ev);
    if (rc == LIBEVDEV_READ_STATUS_SYNC) {
      flag = LIBEVDEV_READ_FLAG_SYNC;  // replay what the overflow dropped
    } else if (rc == -EAGAIN) {
      if (flag == LIBEVDEV_READ_FLAG_SYNC) {
        flag = LIBEVDEV_READ_FLAG_NORMAL;
        continue;
      }
      return ReadStatus::Events;
    } else if (rc < 0) {
      return ReadStatus::Removed;  // -ENODEV: unplugged
    }
    out.push_back({static_cast<std::int64_t>(ev.input_event_sec) * 1000000 + ev.input_event_usec,
                   ev.type, ev.code, ev.value});
  }
}

}  // namespace hexpen::input
