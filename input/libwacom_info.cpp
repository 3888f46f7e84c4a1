#include "input/libwacom_info.hpp"

// libwacom's header has no extern "C" guard of its own.
extern "C" {
#include <libwacom/libwacom.h>
}

#include <memory>

namespace hexpen::input {

std::optional<LibwacomInfo> lookup_libwacom(std::uint16_t vendor, std::uint16_t product) {
  // The database takes tens of milliseconds to load: once per process.
  static const std::unique_ptr<WacomDeviceDatabase, decltype(&libwacom_database_destroy)> db(
      libwacom_database_new(), &libwacom_database_destroy);
  if (!db) return std::nullopt;
  std::unique_ptr<WacomDevice, decltype(&libwacom_destroy)> device(
      libwacom_new_from_usbid(db.get(), vendor, product, nullptr), &libwacom_destroy);
  if (!device) return std::nullopt;
  LibwacomInfo info;
  if (const char* name = libwacom_get_name(device.get())) info.name = name;
  if (const char* model = libwacom_get_model_name(device.get())) info.model = model;
  int count = 0;
  const int* ids = libwacom_get_supported_styli(device.get(), &count);
  for (int i = 0; i < count; ++i)
    if (const WacomStylus* stylus = libwacom_stylus_get_for_id(db.get(), ids[i]))
      if (const char* name = libwacom_stylus_get_name(stylus)) info.styli.emplace_back(name);
  return info;
}

}  // namespace hexpen::input
