#include "input/device_enumeration.hpp"

#include <hidapi/hidapi.h>
#include <libudev.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>

#include "input/evdev_device.hpp"
#include "input/tablet_detection.hpp"
#include "input/wacom_models.hpp"

namespace hexpen::input {
namespace {

// Vendors whose hidraw nodes we list: Wacom, Huion, XP-Pen/UGEE, UC-Logic, N-trig.
constexpr std::uint16_t kTabletVendors[] = {kWacomVendor, 0x256c, 0x28bd, 0x5543, 0x1b96};

void add_evdev_tablets(std::vector<DetectedTablet>& out) {
  std::unique_ptr<udev, decltype(&udev_unref)> u(udev_new(), &udev_unref);
  if (!u) return;
  std::unique_ptr<udev_enumerate, decltype(&udev_enumerate_unref)> e(udev_enumerate_new(u.get()),
                                                                     &udev_enumerate_unref);
  udev_enumerate_add_match_subsystem(e.get(), "input");
  udev_enumerate_add_match_sysname(e.get(), "event*");
  udev_enumerate_scan_devices(e.get());
  udev_list_entry* entry;
  udev_list_entry_foreach(entry, udev_enumerate_get_list_entry(e.get())) {
    std::unique_ptr<udev_device, decltype(&udev_device_unref)> dev(
        udev_device_new_from_syspath(u.get(), udev_list_entry_get_name(entry)), &udev_device_unref);
    if (!dev) continue;
    const char* node = udev_device_get_devnode(dev.get());
    if (!node) continue;
    const char* tablet = udev_device_get_property_value(dev.get(), "ID_INPUT_TABLET");
    DetectedTablet t;
    t.kind = "evdev";
    t.path = node;
    try {
      LiveEvdevDevice live(node);
      t.evdev = live.device();
      if (!is_pen_tablet(t.evdev)) continue;
      t.name = t.evdev.name;
      t.vendor = t.evdev.vendor;
      t.product = t.evdev.product;
    } catch (const RecordingError& err) {
      if (!tablet || std::string(tablet) != "1") continue;  // unreadable and not a tablet
      t.problem = err.what();
    }
    out.push_back(std::move(t));
  }
}

void add_hidraw_tablets(std::vector<DetectedTablet>& out) {
  if (hid_init() != 0) return;
  for (std::uint16_t vendor : kTabletVendors) {
    hid_device_info* list = hid_enumerate(vendor, 0);
    for (hid_device_info* i = list; i; i = i->next) {
      DetectedTablet t;
      t.kind = "hidraw";
      t.path = i->path ? i->path : "";
      t.vendor = i->vendor_id;
      t.product = i->product_id;
      if (i->product_string) {
        std::wstring w(i->product_string);
        t.name.assign(w.begin(), w.end());
      }
      t.report_descriptor_bytes = read_hidraw_report_descriptor(t.path).size();
      if (!t.report_descriptor_bytes) t.problem = "report descriptor not readable from sysfs";
      out.push_back(std::move(t));
    }
    hid_free_enumeration(list);
  }
  hid_exit();
}

}  // namespace

std::vector<std::uint8_t> read_hidraw_report_descriptor(const std::string& hidraw_path) {
  const std::string node = std::filesystem::path(hidraw_path).filename().string();
  std::ifstream in("/sys/class/hidraw/" + node + "/device/report_descriptor", std::ios::binary);
  if (!in) return {};
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<DetectedTablet> find_tablets() {
  std::vector<DetectedTablet> out;
  add_evdev_tablets(out);
  add_hidraw_tablets(out);
  return out;
}

}  // namespace hexpen::input
