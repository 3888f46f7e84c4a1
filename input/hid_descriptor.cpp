#include "input/hid_descriptor.hpp"

#include <algorithm>
#include <map>

#include "input/evdev_recording.hpp"  // RecordingError

namespace hexpen::input {
namespace {

struct Globals {
  std::uint16_t usage_page = 0;
  std::int32_t logical_min = 0, logical_max = 0, physical_min = 0, physical_max = 0;
  std::int8_t unit_exponent = 0;
  std::uint32_t unit = 0, report_size = 0, report_count = 0;
  std::uint8_t report_id = 0;
};

std::int32_t sign_extend(std::uint32_t v, int bytes) {
  if (bytes == 1) return static_cast<std::int8_t>(v);
  if (bytes == 2) return static_cast<std::int16_t>(v);
  return static_cast<std::int32_t>(v);
}

}  // namespace

bool HidField::in_collection(std::uint32_t collection_usage) const {
  return std::find(collections.begin(), collections.end(), collection_usage) != collections.end();
}

std::size_t HidDescriptor::input_report_bytes(std::uint8_t report_id) const {
  std::uint32_t bits = 0;
  for (const auto& f : fields)
    if (f.kind == HidField::Kind::Input && f.report_id == report_id)
      bits = std::max(bits, f.bit_offset + f.bit_size);
  return (bits + 7) / 8 + (uses_report_ids ? 1 : 0);
}

HidDescriptor parse_hid_descriptor(std::span<const std::uint8_t> d, const std::string& source) {
  HidDescriptor out;
  Globals g;
  std::vector<Globals> stack;
  std::vector<std::uint32_t> usages;
  std::uint32_t usage_min = 0, usage_max = 0;
  bool have_range = false;
  std::vector<std::uint32_t> collections;
  // Next free bit per (kind, report ID).
  std::map<std::pair<int, int>, std::uint32_t> offsets;

  auto fail = [&](std::size_t at, const std::string& what) {
    throw RecordingError(source + ": report descriptor byte " + std::to_string(at) + ": " + what);
  };
  auto full_usage = [&](std::uint32_t data, int size) {
    return size == 4 ? data : hid_usage(g.usage_page, static_cast<std::uint16_t>(data));
  };

  std::size_t i = 0;
  while (i < d.size()) {
    const std::size_t at = i;
    const std::uint8_t prefix = d[i++];
    if (prefix == 0xfe) {  // long item: skip its data
      if (i + 2 > d.size()) fail(at, "truncated long item");
      i += 2 + d[i];
      if (i > d.size()) fail(at, "truncated long item");
      continue;
    }
    const int size = (prefix & 3) == 3 ? 4 : (prefix & 3);
    if (i + size > d.size()) fail(at, "item runs past the end");
    std::uint32_t data = 0;
    for (int b = 0; b < size; ++b) data |= static_cast<std::uint32_t>(d[i + b]) << (8 * b);
    i += size;
    const int type = (prefix >> 2) & 3, tag = prefix >> 4;

    if (type == 1) {  // global
      switch (tag) {
        case 0: g.usage_page = static_cast<std::uint16_t>(data); break;
        case 1: g.logical_min = sign_extend(data, size); break;
        case 2: g.logical_max = g.logical_min >= 0 ? static_cast<std::int32_t>(data) : sign_extend(data, size); break;
        case 3: g.physical_min = sign_extend(data, size); break;
        case 4: g.physical_max = g.physical_min >= 0 ? static_cast<std::int32_t>(data) : sign_extend(data, size); break;
        // A 4-bit signed nibble, as the spec says and devices write it (0x0e = -2).
        case 5: g.unit_exponent = static_cast<std::int8_t>(data & 0x8 ? int(data & 0xf) - 16 : int(data & 0xf)); break;
        case 6: g.unit = data; break;
        case 7: g.report_size = data; break;
        case 8:
          if (data == 0 || data > 255) fail(at, "report ID out of range");
          g.report_id = static_cast<std::uint8_t>(data);
          out.uses_report_ids = true;
          break;
        case 9: g.report_count = data; break;
        case 10: stack.push_back(g); break;
        case 11:
          if (stack.empty()) fail(at, "Pop without Push");
          g = stack.back();
          stack.pop_back();
          break;
        default: break;
      }
      continue;
    }
    if (type == 2) {  // local
      switch (tag) {
        case 0: usages.push_back(full_usage(data, size)); break;
        case 1: usage_min = full_usage(data, size), have_range = true; break;
        case 2: usage_max = full_usage(data, size), have_range = true; break;
        default: break;
      }
      continue;
    }
    if (type == 0) {  // main
      if (tag == 10) {  // Collection
        collections.push_back(usages.empty() ? (have_range ? usage_min : 0) : usages.front());
      } else if (tag == 12) {  // End Collection
        if (collections.empty()) fail(at, "End Collection without Collection");
        collections.pop_back();
      } else if (tag == 8 || tag == 9 || tag == 11) {  // Input, Output, Feature
        const auto kind = tag == 8 ? HidField::Kind::Input : tag == 9 ? HidField::Kind::Output
                                                                       : HidField::Kind::Feature;
        // As Linux: fields up to 256 bits are legal; values are read from their low 32 bits.
        if (g.report_size > 256) fail(at, "report size above 256 bits");
        if (std::uint64_t(g.report_count) * g.report_size > 65536 * 8) fail(at, "report longer than 64 KiB");
        std::uint32_t& offset = offsets[{static_cast<int>(kind), g.report_id}];
        const bool variable = data & 0x02;
        std::vector<std::uint32_t> field_usages = usages;
        if (field_usages.empty() && have_range && usage_max >= usage_min && usage_max - usage_min < 4096)
          for (std::uint32_t u = usage_min; u <= usage_max; ++u) field_usages.push_back(u);
        // Vendor blobs can hold thousands of bytes: fields past the first kMaxFieldsPerItem of an
        // item are not pen data, so they only advance the offset.
        constexpr std::uint32_t kMaxFieldsPerItem = 256;
        for (std::uint32_t n = 0; n < g.report_count; ++n) {
          if (n >= kMaxFieldsPerItem) {
            offset += g.report_size * (g.report_count - n);
            break;
          }
          HidField f;
          f.kind = kind;
          f.report_id = g.report_id;
          f.bit_offset = offset;
          f.bit_size = g.report_size;
          f.variable = variable;
          f.constant = data & 0x01;
          f.relative = data & 0x04;
          // Fewer usages than fields: the last usage applies to the rest (HID 1.11, 6.2.2.8).
          if (!field_usages.empty())
            f.usage = variable ? field_usages[std::min<std::size_t>(n, field_usages.size() - 1)]
                               : field_usages.front();
          f.logical_min = g.logical_min;
          f.logical_max = g.logical_max;
          // Physical extents of 0 and 0 mean "same as logical".
          bool no_physical = g.physical_min == 0 && g.physical_max == 0;
          f.physical_min = no_physical ? g.logical_min : g.physical_min;
          f.physical_max = no_physical ? g.logical_max : g.physical_max;
          f.unit = g.unit;
          f.unit_exponent = g.unit_exponent;
          f.collections = collections;
          offset += g.report_size;
          if (offset > 65536 * 8) fail(at, "report longer than 64 KiB");
          out.fields.push_back(std::move(f));
        }
      }
      usages.clear();
      have_range = false;
      continue;
    }
    fail(at, "reserved item type");
  }
  return out;
}

std::int32_t hid_field_value(const HidField& f, std::span<const std::uint8_t> report, bool uses_ids) {
  const std::size_t base = uses_ids ? 8 : 0;
  const std::uint32_t bits = std::min<std::uint32_t>(f.bit_size, 32);
  const std::size_t first = base + f.bit_offset, last = first + bits;
  if (bits == 0 || base + f.bit_offset + f.bit_size > report.size() * 8) return 0;
  std::uint64_t v = 0;
  for (std::size_t bit = first; bit < last; ++bit)
    if (report[bit / 8] & (1u << (bit % 8))) v |= std::uint64_t{1} << (bit - first);
  if (f.signed_values() && bits < 32 && (v & (std::uint64_t{1} << (bits - 1))))
    v |= ~std::uint64_t{0} << bits;
  return static_cast<std::int32_t>(static_cast<std::int64_t>(v));
}

}  // namespace hexpen::input
