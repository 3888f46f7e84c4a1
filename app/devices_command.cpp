// `hexpen devices` lists the pen tablets attached now; `hexpen record` records one as evemu text.
#include <linux/input-event-codes.h>

#include <chrono>
#include <csignal>
#include <iostream>

#include "app/cli.hpp"
#include "input/device_enumeration.hpp"
#include "input/evdev_device.hpp"
#include "input/evemu_writer.hpp"
#include "input/libwacom_info.hpp"
#include "input/tablet_detection.hpp"

namespace hexpen::app {
namespace {

void list_devices() {
  auto tablets = input::find_tablets();
  if (tablets.empty()) {
    std::cout << "no tablets found (none attached, or /dev/input and /dev/hidraw* not readable:"
                 " see udev/ in the README)\n";
    return;
  }
  for (const auto& t : tablets) {
    std::cout << t.kind << " " << t.path << "  " << usb_id(t.vendor, t.product) << "  "
              << t.name << "\n";
    if (!t.problem.empty()) std::cout << "    " << t.problem << "\n";
    for (const auto& [code, a] : t.evdev.abs)
      std::cout << "    axis " << code << ": " << a.minimum << ".." << a.maximum << ", resolution "
                << a.resolution << "\n";
    if (t.kind == "hidraw") std::cout << "    report descriptor: " << t.report_descriptor_bytes << " bytes\n";
    if (auto info = input::lookup_libwacom(t.vendor, t.product)) {
      std::cout << "    libwacom: " << info->name << (info->model.empty() ? "" : " (" + info->model + ")")
                << "\n";
      for (const auto& s : info->styli) std::cout << "      stylus: " << s << "\n";
    }
  }
}

volatile std::sig_atomic_t g_stop = 0;

struct RecordOptions {
  std::string device;
  std::string out;
  double seconds = 0;
};

void record(const RecordOptions& opt) {
  std::string path = opt.device;
  if (path.empty()) {
    for (const auto& t : input::find_tablets())
      if (t.kind == "evdev" && t.problem.empty()) {
        path = t.path;
        break;
      }
    if (path.empty()) throw UserError("no readable tablet found; name one with --device /dev/input/eventN");
  }
  input::LiveEvdevDevice device(path);
  if (!input::is_pen_tablet(device.device()))
    std::cerr << "hexpen: warning: " << path << " does not look like a pen tablet\n";
  input::EvemuWriter writer(opt.out, device.device());
  std::signal(SIGINT, [](int) { g_stop = 1; });
  std::signal(SIGTERM, [](int) { g_stop = 1; });
  std::cerr << "recording " << device.device().name << " (" << path << ") to " << opt.out
            << "; Ctrl-C stops\n";
  const auto start = std::chrono::steady_clock::now();
  std::vector<input::EvdevEvent> events;
  while (!g_stop) {
    if (opt.seconds > 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > opt.seconds)
      break;
    events.clear();
    auto status = device.read(events, 100);
    for (const auto& e : events) writer.write(e);
    if (status == input::LiveEvdevDevice::ReadStatus::Removed) {
      std::cerr << "hexpen: " << path << " went away; the recording ends here\n";
      break;
    }
  }
  std::cerr << writer.frames() << " frames written\n";
}

}  // namespace

void add_device_commands(CLI::App& app) {
  CLI::App* devices = app.add_subcommand("devices", "List the pen tablets attached (evdev and hidraw)");
  devices->callback(list_devices);

  auto opt = std::make_shared<RecordOptions>();
  CLI::App* rec = app.add_subcommand("record", "Record a tablet's events as evemu-record text");
  rec->add_option("--device", opt->device, "evdev node, e.g. /dev/input/event5 (default: the first tablet)");
  rec->add_option("--out", opt->out, "The .evemu file to write (flushed every frame)")->required();
  rec->add_option("--seconds", opt->seconds, "Stop after this long (default: at Ctrl-C)");
  rec->callback([opt] { record(*opt); });
}

}  // namespace hexpen::app
